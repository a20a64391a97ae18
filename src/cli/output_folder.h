#pragma once
#include <filesystem>
#include <string>

namespace quatcam::cli {

/// Creates `dir` (and its parents) when missing and proves it writable by creating and removing
/// a file in it, before any rendering starts. Throws InputError naming the folder and the reason.
std::filesystem::path prepare_output_folder(const std::string& dir);

}  // namespace quatcam::cli
