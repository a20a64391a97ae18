#pragma once
// Files written whole or not at all (CONVENTIONS: "Output files are written whole or not at
// all"): the bytes go to a temporary file in the target's folder, which is renamed over the
// target once it is complete. rename(2) within one folder (one file system) replaces the target
// in one step, so a reader sees the old file or the new one, never a part.
// Atomic against failures of this process, not against a power cut: there is no fsync.

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace quatcam::base {

/// Writes `bytes` to `path` whole or not at all: a temporary file ".NAME.tmp-XXXXXXXXXXXXXXXX"
/// in the same folder is written, closed, then renamed over `path` (replacing a file there).
/// Any bytes, NUL included; an empty view gives an empty file.
/// On any failure the temporary file is removed and `path` is left as it was.
/// Throws quatcam::Error naming `path` and the reason (the errno text, e.g. "No such file or
/// directory" for a missing folder, "Is a directory" when `path` is a folder), also when
/// `path` has no file name ("out/").
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

/// Creates `dir` (and its parents) when missing and proves it writable by creating and removing
/// a file in it, before any output is produced. `role` names the folder in messages ("output
/// folder (-o)", "--video's folder"). Throws InputError naming the role, the folder and the
/// reason: empty name, a file in the way (the file named, also when it is one of the parents:
/// "'a' is a file, not a folder"), creation failed, not writable.
std::filesystem::path prepare_output_folder(const std::string& dir, std::string_view role = "output folder");

/// The mechanism under write_file_atomic, for writers that stream into a FILE* (write_png hands
/// it to libpng). The constructor creates the temporary file in the target's folder (exclusive
/// create, a fresh random name on a clash); write into file(); commit() closes it and renames
/// it over the target. Destroyed without a successful commit() (an exception on the way), it
/// closes and removes the temporary file, never touching the target. Not copyable or movable.
class AtomicFile {
 public:
  /// Creates the temporary file. Throws quatcam::Error "cannot write 'PATH': ..." when `target`
  /// has no file name or the temporary file cannot be created (with the errno text).
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /// Closes and removes the temporary file unless commit() succeeded. Never throws.
  ~AtomicFile();

  /// The open temporary file (binary mode); nullptr after commit(). Never throws.
  std::FILE* file() const noexcept { return file_; }
  const std::filesystem::path& target() const noexcept { return target_; }
  const std::filesystem::path& temp_path() const noexcept { return temp_; }

  /// Writes `bytes` (any, NUL included) to the temporary file and flushes them to it, so that
  /// commit() only closes and renames. Throws quatcam::Error "cannot write 'TARGET': <errno
  /// text>" when the write or the flush fails (a full disk).
  void write(std::string_view bytes);

  /// Closes the temporary file (buffered data reaches the disk here, so a full disk shows up as
  /// an error) and renames it over the target. Throws quatcam::Error naming the target and the
  /// errno text; the destructor then removes the temporary file. Call at most once.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

}  // namespace quatcam::base
