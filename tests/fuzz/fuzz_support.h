#pragma once
// Shared by the fuzz targets (tests/fuzz/*_fuzz.cpp): each defines LLVMFuzzerTestOneInput, built
// either with libFuzzer (QUATCAM_FUZZ=ON, clang) or with replay_main.cpp, which feeds it every
// file of the target's corpus as a regular test. A target passes when the parser returns or
// throws quatcam::InputError (bad input, said properly); anything else escaping it (another
// exception, a PreconditionError, a crash, a sanitizer report) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "base/error.h"

namespace quatcam::fuzz {

/// The fuzzer's bytes as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `parse`; bad input (InputError) is an answer, everything else escapes.
template <typename Parse>
void expect_answer(Parse&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

/// The bytes as a file named `name` in a folder of this process under TMPDIR, for readers that
/// take a path; the folder is made once and the file rewritten for every input (no leftovers
/// beyond one folder per process, removed at exit).
inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::filesystem::path d = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") /
                              ("quatcam-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    static const struct Cleanup {
      std::filesystem::path dir;
      ~Cleanup() {
        std::error_code ec;
        std::filesystem::remove_all(dir, ec);
      }
    } cleanup{d};
    return d;
  }();
  const std::filesystem::path file = dir / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

}  // namespace quatcam::fuzz
