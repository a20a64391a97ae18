#pragma once
// Where `render -o` puts the frames, and their file names, as users know them from Blender and
// ffmpeg:
//   -o DIR                     DIR/frame_NNNN.png (scene::frame_file_name: at least four digits)
//   -o DIR/shot_####.png       Blender: a run of n '#' is the number zero-padded to n digits
//   -o DIR/shot_%04d.png       ffmpeg / printf: %d, or %0Nd zero-padded to N digits; %% is '%'
//   -o DIR/still.png           one file, for a job of one frame (F3D's --output)
// The number in a name is the frame's global number plus --start-number (ffmpeg's name, 0 by
// default), so a --frames range, a shard or a resumed run names each frame as the whole run
// does. poses.json goes into the same folder and lists these names.

#include <filesystem>
#include <string>
#include <string_view>

namespace quatcam::pipeline {

/// The frames' folder and how a frame is named in it.
struct OutputNames {
  std::filesystem::path folder;  ///< DIR, or the pattern's folder ("." for a bare name)
  bool pattern = false;          ///< false: scene::frame_file_name's DIR/frame_NNNN.png
  std::string prefix;            ///< pattern: the file name before the number
  std::string suffix;            ///< pattern: the file name after the number (ends in ".png")
  int digits = 1;                ///< pattern: the number is zero-padded to this many digits
  bool single_file = false;      ///< pattern without a number: the one frame's file is prefix
  int start_number = 0;          ///< added to the frame number
};

/// Reads `-o OUTPUT` and --start-number. OUTPUT is a pattern when its last part holds '#' or
/// '%' or ends in ".png" (any case), else a folder. A pattern holds at most one number (one run
/// of '#', or one %d / %0Nd with N in 1…9; '%%' is a literal '%') in its file name, which must
/// end in ".png"; the folder part is taken literally. A name without a number is single_file:
/// it names the frame of a one-frame job (check_frame_count refuses it for more). Throws
/// InputError naming OUTPUT and what was expected: empty OUTPUT, two numbers, another '%'
/// conversion, another extension; and --start-number below 0 or above 10 million.
OutputNames parse_output_names(const std::string& output, int start_number = 0);

/// Throws InputError when `names` is single_file and the job writes frame_count != 1 frames
/// ("-o 'out/still.png' names one file, but the job renders 24 frames; expected …"); `output`
/// is -o as given.
void check_frame_count(const OutputNames& names, const std::string& output, int frame_count);

/// The file name (without folder) of `frame` in a render of a timeline of frame_count frames.
/// Throws PreconditionError for a negative frame or frame_count < 1.
std::string output_file_name(const OutputNames& names, int frame, int frame_count);

/// The file name of a frame's ground-truth output `kind` ("depth.png", "depth.exr", "normal.npy",
/// "instance.png", "flow.flo", …; docs/ground-truth.md): output_file_name with its ".png" (any
/// case) replaced by "." + kind, so frame_0007.png has frame_0007.depth.png beside it. An empty
/// kind gives output_file_name itself. A caller that lays files out otherwise (dataset layouts)
/// names them through RenderJobOptions::ground_truth_path instead.
std::string output_file_name(const OutputNames& names, int frame, int frame_count, std::string_view kind);

}  // namespace quatcam::pipeline
