#include "pipeline/output_names.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>

#include "base/error.h"
#include "scene/pose_sequence.h"

namespace quatcam::pipeline {
namespace {

/// Largest --start-number: frame numbers stay far from int overflow (timelines hold at most
/// 10 million frames, anim::make_timeline).
constexpr int kMaxStartNumber = 10'000'000;

bool ends_with_png(std::string_view name) {
  if (name.size() < 4) return false;
  std::string tail(name.substr(name.size() - 4));
  std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return tail == ".png";
}

[[noreturn]] void bad_pattern(const std::string& output, std::string_view why) {
  throw InputError(fmt::format("-o '{}' {}; expected a folder, or a file name pattern such as frame_####.png "
                               "(Blender) or frame_%04d.png (ffmpeg)",
                               output, why));
}

}  // namespace

OutputNames parse_output_names(const std::string& output, int start_number) {
  if (output.empty()) throw InputError("output (-o) is empty; expected a folder or a file name pattern");
  if (start_number < 0 || start_number > kMaxStartNumber) {
    throw InputError(fmt::format("--start-number {} is outside 0…{}", start_number, kMaxStartNumber));
  }
  OutputNames names;
  names.start_number = start_number;
  const std::filesystem::path path(output);
  const std::string name = path.filename().string();
  const bool is_pattern = name.find_first_of("#%") != std::string::npos || ends_with_png(name);
  if (!is_pattern) {
    names.folder = path;
    return names;
  }
  names.pattern = true;
  names.folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  if (!ends_with_png(name)) bad_pattern(output, "is a file name pattern (it holds '#' or '%') that does not end in .png");

  // Scan the name once: literal text into prefix (before the number) or suffix (after it).
  std::optional<int> digits;
  std::string* literal = &names.prefix;
  for (std::size_t i = 0; i < name.size();) {
    const char c = name[i];
    if (c == '#') {
      const std::size_t run = std::min(name.find_first_not_of('#', i), name.size()) - i;
      if (digits) bad_pattern(output, "holds two frame numbers");
      digits = static_cast<int>(run);
      literal = &names.suffix;
      i += run;
    } else if (c == '%') {
      if (i + 1 < name.size() && name[i + 1] == '%') {
        *literal += '%';
        i += 2;
        continue;
      }
      // %d or %0Nd, N a single digit 1…9 (ffmpeg's image2 muxer takes the same forms).
      int width = 1;
      std::size_t j = i + 1;
      if (j + 2 < name.size() && name[j] == '0' && name[j + 1] >= '1' && name[j + 1] <= '9') {
        width = name[j + 1] - '0';
        j += 2;
      }
      if (j >= name.size() || name[j] != 'd') {
        bad_pattern(output, fmt::format("holds '%' at character {} that is not %d, %0Nd (N 1…9) or %%", i + 1));
      }
      if (digits) bad_pattern(output, "holds two frame numbers");
      digits = width;
      literal = &names.suffix;
      i = j + 1;
    } else {
      *literal += c;
      ++i;
    }
  }
  if (!digits) {
    names.single_file = true;
    names.digits = 0;
    return names;
  }
  names.digits = *digits;
  return names;
}

void check_frame_count(const OutputNames& names, const std::string& output, int frame_count) {
  if (names.single_file && frame_count != 1) {
    bad_pattern(output, fmt::format("names one file, but the job renders {} frames: a name needs a place for the "
                                    "frame number ('#' or %d)",
                                    frame_count));
  }
}

std::string output_file_name(const OutputNames& names, int frame, int frame_count) {
  if (frame < 0 || frame_count < 1) {
    throw PreconditionError("output_file_name", fmt::format("frame {} of {} frames", frame, frame_count));
  }
  const int number = frame + names.start_number;
  if (!names.pattern) return scene::frame_file_name(number, frame_count + names.start_number);
  if (names.single_file) return names.prefix;
  return fmt::format("{}{:0{}}{}", names.prefix, number, names.digits, names.suffix);
}

std::string output_file_name(const OutputNames& names, int frame, int frame_count, std::string_view kind) {
  std::string name = output_file_name(names, frame, frame_count);
  if (kind.empty()) return name;
  // Every colour name ends in ".png" (parse_output_names and scene::frame_file_name see to it).
  if (name.size() >= 4) name.resize(name.size() - 4);
  return name + "." + std::string(kind);
}

}  // namespace quatcam::pipeline
