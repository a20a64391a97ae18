#pragma once
// The options `render` and `poses` share: what is drawn and at what size
// (pipeline::InputOptions). One definition, so the two commands take the same names with the
// same meaning and their poses never disagree.

#include <CLI/CLI.hpp>

#include <string>

#include "pipeline/frame_range.h"
#include "pipeline/scene_input.h"

namespace quatcam::cli {

/// --width, --height, --resolution WxH, --scale and --fps.
void add_size_options(CLI::App& cmd, pipeline::InputOptions& options);

/// --frames A:B, or Blender's --start A / --end B (not with --frames). `what` says what is done
/// with the frames ("render", "pose").
void add_frame_options(CLI::App& cmd, pipeline::FrameSelection& frames, const std::string& what);

/// The model-file options: --turntable, --animation, --camera, and F3D's --camera-position,
/// --camera-target, --up and --fov.
void add_model_options(CLI::App& cmd, pipeline::InputOptions& options);

}  // namespace quatcam::cli
