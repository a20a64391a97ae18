#pragma once
// Helpers shared by the image module's tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "test_paths.h"

namespace quatcam::image {

/// A fresh, empty folder under the build tree for the running test:
/// <build>/tests/image_scratch/<Suite>.<Test>.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(test::kBinaryDir) / "image_scratch" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace quatcam::image
