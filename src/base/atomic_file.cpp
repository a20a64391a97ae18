#include "base/atomic_file.h"

#include <fmt/format.h>

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <system_error>
#include <utility>

#include "base/error.h"
#include "base/interrupt.h"

namespace quatcam::base {
namespace {

namespace fs = std::filesystem;

std::string errno_text(int error) { return std::generic_category().message(error); }

// Attempts at a fresh random name before giving up; a clash of 64 random bits is already
// unlikely once, so the limit only ends a loop that something else keeps failing.
constexpr int kTempNameAttempts = 100;

// A name in the target's folder that no one else uses: ".NAME.tmp-XXXXXXXXXXXXXXXX", opened with
// "x" (exclusive create), retried on a clash. `temp` is set only once the file is ours, so the
// guard that removes it never touches someone else's file. Created and registered under one
// CleanupLock: a second Ctrl-C (base/interrupt.h) removes every temporary file that exists.
std::FILE* open_temp_file(const fs::path& target, fs::path& temp) {
  thread_local std::mt19937_64 random{std::random_device{}()};
  int error = 0;
  for (int attempt = 0; attempt < kTempNameAttempts; ++attempt) {
    const fs::path candidate = target.parent_path() /
                               fmt::format(".{}.tmp-{:016x}", target.filename().string(), random());
    const CleanupLock held;
    errno = 0;
    if (std::FILE* file = std::fopen(candidate.c_str(), "wbx")) {
      register_temporary_file(held, candidate);
      temp = candidate;
      return file;
    }
    error = errno;
    if (error != EEXIST) break;
  }
  throw Error(fmt::format("cannot write '{}': cannot create a temporary file in its folder: {}",
                          target.string(), errno_text(error)));
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  if (!target_.has_filename())
    throw Error(fmt::format("cannot write '{}': not a file name", target_.string()));
  file_ = open_temp_file(target_, temp_);
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !temp_.empty()) {
    const CleanupLock held;
    std::error_code ignored;  // a destructor never throws; nothing else can be done here
    fs::remove(temp_, ignored);
    forget_temporary_file(held, temp_);
  }
}

void AtomicFile::commit() {
  if (committed_ || !file_)
    throw PreconditionError("AtomicFile::commit",
                            fmt::format("'{}' was already committed or its commit failed",
                                        target_.string()));
  // Buffered data reaches the disk at fclose; a full disk shows up here.
  std::FILE* file = std::exchange(file_, nullptr);
  errno = 0;
  if (std::fclose(file) != 0)
    throw Error(fmt::format("cannot write '{}': {}", target_.string(), errno_text(errno)));

  std::error_code ec;
  {
    const CleanupLock held;
    fs::rename(temp_, target_, ec);
    if (!ec) forget_temporary_file(held, temp_);
  }
  if (ec)
    throw Error(fmt::format("cannot write '{}': cannot rename the temporary file '{}' to it: {}",
                            target_.string(), temp_.string(), ec.message()));
  committed_ = true;
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) {
    throw PreconditionError("AtomicFile::write", fmt::format("'{}' was already committed", target_.string()));
  }
  errno = 0;
  if ((!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) || std::fflush(file_) != 0)
    throw Error(fmt::format("cannot write '{}': {}", target_.string(), errno_text(errno)));
}

void write_file_atomic(const fs::path& path, std::string_view bytes) {
  AtomicFile out(path);
  out.write(bytes);
  out.commit();
}

std::filesystem::path prepare_output_folder(const std::string& dir, std::string_view role) {
  if (dir.empty()) throw InputError(fmt::format("{} is empty", role));
  const std::filesystem::path path(dir);
  std::error_code ec;
  // The nearest part of the path that exists must be a folder: "a/b/c" with a file "a" names "a".
  for (std::filesystem::path part = path; !part.empty(); part = part.parent_path()) {
    if (std::filesystem::exists(part, ec)) {
      if (!std::filesystem::is_directory(part, ec)) {
        throw InputError(part == path ? fmt::format("cannot write to {} '{}': it is a file, not a folder", role, dir)
                                      : fmt::format("cannot create {} '{}': '{}' is a file, not a folder", role, dir,
                                                    part.string()));
      }
      break;
    }
    if (part == part.parent_path()) break;
  }
  std::filesystem::create_directories(path, ec);
  if (ec) throw InputError(fmt::format("cannot create {} '{}': {}", role, dir, ec.message()));
  std::string probe = (path / ".quatcam-write-test-XXXXXX").string();
  const int fd = mkstemp(probe.data());
  if (fd < 0) {
    throw InputError(fmt::format("cannot write to {} '{}': {}", role, dir, std::strerror(errno)));
  }
  close(fd);
  std::filesystem::remove(probe, ec);
  return path;
}

}  // namespace quatcam::base
