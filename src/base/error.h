#pragma once
// The error vocabulary shared by every module of quatcam. It sits in `math`, the bottom of the
// dependency table, so that every module may throw and catch the same types.
//
//  - InputError:        bad input from a user (scene file, model, PNG, arguments); carries where.
//  - Error:             a failure of the environment (OSMesa, GL, shader compile, disk).
//  - PreconditionError: a broken contract inside the library (a bug in the caller).
// Only `main` turns these into `quatcam: error: ...` and exit code 2.

#include <source_location>
#include <stdexcept>
#include <string>
#include <string_view>

namespace quatcam {

/// A place in an input file. line and column count from 1; 0 means "not known".
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
};

/// "file:line:column", "file:line", "file" or "" depending on what is known.
std::string to_string(const SourceLoc& loc);

/// A failure of the environment: what was attempted, with the driver's or system's text.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad user input. what() is "file:line:column: message" (just "message" without a file).
class InputError : public Error {
 public:
  InputError(SourceLoc loc, const std::string& message);
  explicit InputError(const std::string& message) : InputError(SourceLoc{}, message) {}
  const SourceLoc& loc() const noexcept { return loc_; }
  /// The message without the location prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  SourceLoc loc_;
  std::string message_;
};

/// A broken precondition inside the library. what() is
/// "precondition of FUNCTION failed: DETAIL (at file:line)".
class PreconditionError : public Error {
 public:
  PreconditionError(std::string_view function, const std::string& detail,
                    std::source_location where = std::source_location::current());
};

}  // namespace quatcam
