#pragma once
// `figure`: each view of a figure file (or of the convention card of a scene's or pose file's
// camera) rendered at its size, composed in a grid with captions and a title into one PNG.

#include <filesystem>
#include <optional>
#include <string>

#include "render/context.h"

namespace quatcam::pipeline {

/// What the command line asks of a figure run.
struct FigureJobOptions {
  std::optional<std::string> figure_file;  ///< exactly one of figure_file and card_file
  std::optional<std::string> card_file;    ///< scene or pose file whose camera the card shows
  std::string output;                      ///< the PNG written (whole or not at all)
  int frame = 0;                           ///< the frame of card_file's camera
  std::optional<int> scale;                ///< --scale: every view and the text N times the pixels
  std::optional<int> samples;              ///< --samples: replaces each view's render.samples
  bool verbose = false;                    ///< GL backend, GL_RENDERER and the input's normalisations on stderr
  render::ContextOptions context;          ///< --backend, --device (render/context.h)
};

/// Renders every view at time 0 (each view's size as effective_size gives it, GL_MAX_SAMPLES
/// checked as check_samples does), composes them and writes options.output; returns its path.
/// Writes nothing on stdout. Throws InputError unless exactly one of figure_file and card_file
/// is given, for --scale or --samples out of range (before any file is read), and for errors of
/// the files; quatcam::Error for failures of GL or the disk.
std::filesystem::path run_figure_job(const FigureJobOptions& options);

}  // namespace quatcam::pipeline
