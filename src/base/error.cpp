#include "base/error.h"

namespace quatcam {
namespace {

std::string with_location(const SourceLoc& loc, const std::string& message) {
  const std::string where = to_string(loc);
  return where.empty() ? message : where + ": " + message;
}

}  // namespace

std::string to_string(const SourceLoc& loc) {
  if (loc.file.empty()) return {};
  std::string out = loc.file;
  if (loc.line > 0) {
    out += ':' + std::to_string(loc.line);
    if (loc.column > 0) out += ':' + std::to_string(loc.column);
  }
  return out;
}

InputError::InputError(SourceLoc loc, const std::string& message)
    : Error(with_location(loc, message)), loc_(std::move(loc)), message_(message) {}

PreconditionError::PreconditionError(std::string_view function, const std::string& detail,
                                     std::source_location where)
    : Error("precondition of " + std::string(function) + " failed: " + detail + " (at " +
            where.file_name() + ":" + std::to_string(where.line()) + ")") {}

}  // namespace quatcam
