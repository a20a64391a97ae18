#pragma once
// `compare`: two PNG images, two folders of them, or two pose files, compared under the given
// tolerances into the text (or JSON) that is printed and the exit code: 0 within tolerance,
// 1 beyond it. Bad input throws. The figures come from image::compare_files,
// image::compare_directories and scene::compare_camera_paths; the HTML report from
// image::write_report.

#include <optional>
#include <string>
#include <vector>

namespace quatcam::compare {

/// What the command line asks; an absent option was not given (which matters: an image option
/// given for pose files, or a pose option for images, is an error).
struct CompareRequest {
  std::string actual;    ///< the image, folder or pose file under test
  std::string expected;  ///< the reference
  // Images and folders.
  /// Per-channel delta (0..255 units, fractional allowed: one 16-bit level is 1/257) still
  /// counted equal; default 0.
  std::optional<double> threshold;
  std::optional<long> max_differing_pixels;
  std::optional<double> max_differing_fraction;
  std::optional<double> max_mean_delta;
  std::optional<double> min_ssim;
  std::optional<std::string> diff;          ///< difference image (folders: a folder of them)
  std::optional<std::string> side_by_side;  ///< expected | actual | difference
  std::optional<std::string> report;        ///< HTML report folder; given empty is an error
  std::optional<bool> ignore_antialiasing;
  // Pose files.
  std::optional<double> max_position_error;  ///< scene units; default 0
  std::optional<double> max_angle_deg;       ///< degrees; default 0
  bool json = false;  ///< one JSON object instead of lines of text
};

/// What a comparison produced.
struct CompareResult {
  /// For stdout, whole lines each ending in '\n': the figures (one line for two images, a line
  /// per file and the summary for folders or pose files), then the path of every file written,
  /// one a line, in the order of `written`. With --json one object instead, whose "written"
  /// lists the same paths (image modes).
  std::string text;
  /// The files written, in this order: --diff's image (folders: one per failing file), then
  /// --side-by-side's (likewise), then the report's index.html. Paths as given on the command
  /// line, joined with the folder's file names.
  std::vector<std::string> written;
  int exit_code = 0;  ///< 0 within tolerance, 1 beyond it (or a size mismatch)
};

/// Chooses the mode: two folders when either is a folder, two images when either is a PNG
/// file (by name or signature, image::is_png_file), else two pose files; and runs it.
/// Throws as the mode's function does.
CompareResult run_compare(const CompareRequest& options);

/// Two pose files (quatcam json or TUM): one line per frame and a summary, or JSON.
/// Throws InputError "OPTION applies to images; 'A' and 'B' are pose files" for an image
/// option given, for tolerances out of range (scene::validate) and unreadable files.
CompareResult compare_pose_files(const CompareRequest& options);

/// Two PNG images: one line of figures and the files written, or JSON. Throws InputError as check_image_options does, and for
/// unreadable images.
CompareResult compare_image_files(const CompareRequest& options);

/// Two folders: a line per file present in both ("PASS name: ...", "FAIL name: ..."), per file
/// on one side only ("ONLY IN ACTUAL name"), then a summary; or JSON. Throws as
/// compare_image_files does.
CompareResult compare_folders(const CompareRequest& options);

/// The checks of the image modes, before anything is compared or written: no pose option
/// ("--max-angle-deg applies to pose files, not images"), both files or both folders, a
/// non-empty --report folder proven writable (image::prepare_output_folder). Throws InputError.
void check_image_options(const CompareRequest& options);

}  // namespace quatcam::compare
