#include "cli/output_folder.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "base/error.h"

namespace quatcam::cli {

std::filesystem::path prepare_output_folder(const std::string& dir) {
  if (dir.empty()) throw InputError("output folder (-o) is empty");
  const std::filesystem::path path(dir);
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec)) {
    throw InputError(fmt::format("cannot write to output folder '{}': it is a file, not a folder", dir));
  }
  std::filesystem::create_directories(path, ec);
  if (ec) throw InputError(fmt::format("cannot create output folder '{}': {}", dir, ec.message()));
  std::string probe = (path / ".quatcam-write-test-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0) {
    throw InputError(fmt::format("cannot write to output folder '{}': {}", dir, std::strerror(errno)));
  }
  close(fd);
  std::filesystem::remove(probe, ec);
  return path;
}

}  // namespace quatcam::cli
