#include "compare/compare_run.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "base/atomic_file.h"
#include "base/error.h"
#include "compare/image_compare.h"
#include "compare/pose_compare.h"
#include "compare/report.h"
#include "image/png_io.h"
#include "quatcam_version.h"

namespace quatcam::compare {
namespace {

template <typename T>
nlohmann::json or_null(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

// A figure in 0..255 units (max_delta, threshold): a JSON integer when it is one, as every
// figure of an 8-bit comparison is ("max_delta":3, never 3.0), else the exact double (one
// 16-bit level: 0.0038910505836575876, 1/257 to the last digit).
nlohmann::json units_json(double value) {
  return value == std::floor(value) ? nlohmann::json(static_cast<long>(value)) : nlohmann::json(value);
}

// max_delta, mean_delta, differing_pixels, differing_fraction, psnr (null when identical),
// ssim (null below 11x11), width, height, passed; and a few more. With a size mismatch the
// figures are null: there are none.
nlohmann::json to_json(const compare::Comparison& c, const std::string& actual,
                       const std::string& expected) {
  const bool figures = !c.size_mismatch;
  nlohmann::json out;
  out["actual"] = actual;
  out["expected"] = expected;
  out["width"] = c.width;
  out["height"] = c.height;
  out["expected_width"] = c.expected_width;
  out["expected_height"] = c.expected_height;
  out["size_mismatch"] = c.size_mismatch;
  out["threshold"] = units_json(c.threshold);
  out["max_delta"] = figures ? units_json(c.max_delta) : nlohmann::json(nullptr);
  out["mean_delta"] = figures ? nlohmann::json(c.mean_delta) : nlohmann::json(nullptr);
  out["differing_pixels"] = figures ? nlohmann::json(c.differing_pixels) : nlohmann::json(nullptr);
  out["differing_fraction"] =
      figures ? nlohmann::json(c.differing_fraction) : nlohmann::json(nullptr);
  out["antialiased_pixels"] = figures ? nlohmann::json(c.antialiased_pixels) : nlohmann::json(nullptr);
  out["psnr"] = or_null(c.psnr);
  out["ssim"] = or_null(c.ssim);
  out["passed"] = c.passed;
  return out;
}

// Directory mode: {"actual", "expected", "files": [one object per file, as above, plus "name"],
// "only_in_actual", "only_in_expected", "passed"}.
nlohmann::json to_json(const compare::DirectoryComparison& d, const CompareRequest& args) {
  nlohmann::json files = nlohmann::json::array();
  for (const compare::FileComparison& f : d.files) {
    nlohmann::json one = to_json(f.comparison, args.actual + "/" + f.name,
                                 args.expected + "/" + f.name);
    one["name"] = f.name;
    files.push_back(one);
  }
  nlohmann::json out;
  out["actual"] = args.actual;
  out["expected"] = args.expected;
  out["files"] = files;
  out["only_in_actual"] = d.only_in_actual;
  out["only_in_expected"] = d.only_in_expected;
  out["passed"] = d.passed;
  return out;
}

// Directory mode as text: one line per file ("PASS name: figures" / "FAIL name: figures"), one
// per file on one side only ("ONLY IN ACTUAL name"), then the summary.
std::string directory_text(const compare::DirectoryComparison& d) {
  std::string text;
  for (const compare::FileComparison& f : d.files)
    text += fmt::format("{} {}: {}\n", f.comparison.passed ? "PASS" : "FAIL", f.name,
                        to_string(f.comparison));
  for (const std::string& name : d.only_in_actual) text += fmt::format("ONLY IN ACTUAL {}\n", name);
  for (const std::string& name : d.only_in_expected) text += fmt::format("ONLY IN EXPECTED {}\n", name);
  text += fmt::format("{}\n", summary(d));
  return text;
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// Pose mode: {"actual", "expected", "format_actual", "format_expected", "frames": [{"frame",
// "time", "expected_time", "position_error", "angle_deg", "passed"}], "actual_count",
// "expected_count", "max_position_error", "max_angle_deg", "passed"}.
nlohmann::json to_json(const compare::PoseComparison& c, const poses::CameraPath& actual,
                       const poses::CameraPath& expected, const CompareRequest& args) {
  nlohmann::json frames = nlohmann::json::array();
  for (const compare::FramePoseError& f : c.frames)
    frames.push_back({{"frame", f.frame},
                      {"time", f.time_s},
                      {"expected_time", f.expected_time_s},
                      {"position_error", f.position_error},
                      {"angle_deg", degrees(f.angle_rad)},
                      {"passed", f.passed}});
  nlohmann::json out;
  out["actual"] = args.actual;
  out["expected"] = args.expected;
  out["format_actual"] = actual.format;
  out["format_expected"] = expected.format;
  out["frames"] = frames;
  out["actual_count"] = c.actual_count;
  out["expected_count"] = c.expected_count;
  out["max_position_error"] = c.max_position_error;
  out["max_angle_deg"] = degrees(c.max_angle_rad);
  out["passed"] = c.passed;
  return out;
}

/// The tolerances of the image modes; those not given keep CompareOptions' defaults.
CompareOptions image_options(const CompareRequest& args) {
  CompareOptions options;
  options.threshold = args.threshold.value_or(0);
  options.max_differing_pixels = args.max_differing_pixels;
  options.max_differing_fraction = args.max_differing_fraction;
  options.max_mean_delta = args.max_mean_delta;
  options.min_ssim = args.min_ssim;
  options.ignore_antialiasing = args.ignore_antialiasing.value_or(false);
  return options;
}

/// The PNG text of difference and side-by-side images.
std::vector<image::PngText> diff_text(const CompareRequest& args) {
  return {{"Software", "quatcam " QUATCAM_VERSION},
          {"Description", fmt::format("quatcam compare: '{}' against '{}', threshold {}",
                                      args.actual, args.expected,
                                      threshold_text(args.threshold.value_or(0.0)))}};
}

compare::Report empty_report(const CompareRequest& args) {
  compare::Report report;
  report.title = fmt::format("quatcam compare {} against {}", args.actual, args.expected);
  return report;
}

/// Writes the report into args.report and returns the path of its index.html.
std::string write_report(const CompareRequest& args, const compare::Report& report) {
  compare::write_report(*args.report, report);
  return (std::filesystem::path(*args.report) / "index.html").string();
}

/// The text of an image mode: `json` with "written" added, or the figures' `lines` followed by
/// the written paths, one a line.
std::string image_text(const CompareRequest& args, nlohmann::json json, const std::string& lines,
                       const std::vector<std::string>& written) {
  if (args.json) {
    json["written"] = written;
    return fmt::format("{}\n", json.dump());
  }
  std::string text = lines;
  for (const std::string& path : written) text += path + "\n";
  return text;
}

}  // namespace

CompareResult run_compare(const CompareRequest& options) {
  const bool actual_dir = std::filesystem::is_directory(options.actual);
  const bool expected_dir = std::filesystem::is_directory(options.expected);
  const bool images = actual_dir || expected_dir || image::is_png_file(options.actual) ||
                      image::is_png_file(options.expected);
  if (!images) return compare_pose_files(options);
  return actual_dir ? compare_folders(options) : compare_image_files(options);
}

CompareResult compare_pose_files(const CompareRequest& args) {
  const std::pair<const char*, bool> image_only[] = {
      {"--threshold", args.threshold.has_value()},
      {"--max-differing-pixels", args.max_differing_pixels.has_value()},
      {"--max-differing-fraction", args.max_differing_fraction.has_value()},
      {"--max-mean-delta", args.max_mean_delta.has_value()},
      {"--min-ssim", args.min_ssim.has_value()},
      {"--diff", args.diff.has_value()},
      {"--side-by-side", args.side_by_side.has_value()},
      {"--report", args.report.has_value()},
      {"--ignore-antialiasing", args.ignore_antialiasing.has_value()}};
  for (const auto& [name, given] : image_only)
    if (given)
      throw InputError(fmt::format("{} applies to images; '{}' and '{}' are pose files", name,
                                   args.actual, args.expected));
  compare::PoseCompareOptions pose_options;
  pose_options.max_position_error = args.max_position_error.value_or(0.0);
  pose_options.max_angle_rad = args.max_angle_deg.value_or(0.0) * std::numbers::pi / 180.0;
  validate(pose_options);
  const poses::CameraPath actual = poses::read_camera_path(args.actual);
  const poses::CameraPath expected = poses::read_camera_path(args.expected);
  const compare::PoseComparison c = compare::compare_camera_paths(actual, expected, pose_options);
  CompareResult result;
  if (args.json) {
    result.text = fmt::format("{}\n", to_json(c, actual, expected, args).dump());
  } else {
    for (const compare::FramePoseError& f : c.frames) result.text += fmt::format("{}\n", to_string(f));
    result.text += fmt::format("{}\n", to_string(c));
  }
  result.exit_code = c.passed ? 0 : 1;
  return result;
}

void check_image_options(const CompareRequest& args) {
  if (args.max_position_error) throw InputError("--max-position-error applies to pose files, not images");
  if (args.max_angle_deg) throw InputError("--max-angle-deg applies to pose files, not images");
  const bool actual_dir = std::filesystem::is_directory(args.actual);
  if (actual_dir != std::filesystem::is_directory(args.expected))
    throw InputError(fmt::format("compare takes two files or two folders; '{}' is a folder "
                                 "and '{}' is not",
                                 actual_dir ? args.actual : args.expected,
                                 actual_dir ? args.expected : args.actual));
  // The report folder is proven writable before any comparison (an error, exit 2).
  if (args.report && args.report->empty()) throw InputError("--report needs a folder");
  if (args.report) base::prepare_output_folder(*args.report);
}

CompareResult compare_image_files(const CompareRequest& args) {
  check_image_options(args);
  const std::string diff = args.diff.value_or("");
  const std::string side_by_side = args.side_by_side.value_or("");
  const compare::Comparison comparison = compare::compare_files(
      args.actual, args.expected, image_options(args), diff, diff_text(args), side_by_side);
  CompareResult result;
  if (!diff.empty()) result.written.push_back(diff);
  if (!side_by_side.empty()) result.written.push_back(side_by_side);
  if (args.report) {
    compare::Report report = empty_report(args);
    report.entries.push_back({args.actual, args.actual, args.expected, comparison});
    result.written.push_back(write_report(args, report));
  }
  result.text = image_text(args, to_json(comparison, args.actual, args.expected),
                           fmt::format("{}\n", to_string(comparison)), result.written);
  result.exit_code = comparison.passed ? 0 : 1;
  return result;
}

CompareResult compare_folders(const CompareRequest& args) {
  check_image_options(args);
  const compare::DirectoryComparison d =
      compare::compare_directories(args.actual, args.expected, image_options(args),
                                 args.diff.value_or(""), args.side_by_side.value_or(""), diff_text(args));
  CompareResult result;
  // compare_directories wrote an image for each failing file, into each folder given.
  for (const std::optional<std::string>& folder : {args.diff, args.side_by_side})
    if (folder && !folder->empty())
      for (const compare::FileComparison& f : d.files)
        if (!f.comparison.passed) result.written.push_back((std::filesystem::path(*folder) / f.name).string());
  if (args.report) {
    compare::Report report = empty_report(args);
    for (const compare::FileComparison& f : d.files)
      report.entries.push_back({f.name, std::filesystem::path(args.actual) / f.name,
                                std::filesystem::path(args.expected) / f.name, f.comparison});
    report.only_in_actual = d.only_in_actual;
    report.only_in_expected = d.only_in_expected;
    result.written.push_back(write_report(args, report));
  }
  result.text = image_text(args, to_json(d, args), directory_text(d), result.written);
  result.exit_code = d.passed ? 0 : 1;
  return result;
}

}  // namespace quatcam::compare
