#pragma once
// Test support for every module: run a callable, expect it to throw one of quatcam's error types
// and check what the error says, not only its type. expect_throws checks the type and a
// substring of what(); expect_input_error adds the SourceLoc (or its absence);
// expect_precondition_error checks the function's name and the offending value. Each returns
// the caught exception for further checks, and a failure prints what was thrown (type and
// what()) with the caller's line.

#include <gtest/gtest.h>

#include <cxxabi.h>

#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <source_location>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>

#include "base/error.h"

namespace quatcam::test {

/// The location of an InputError about a value that comes from no file (an option struct, a
/// command-line value): empty file, line and column 0; its what() is the bare message.
inline const SourceLoc kNoSourceLoc{};

/// The readable (demangled) name of a type, e.g. "quatcam::InputError".
inline std::string type_name(const std::type_info& type) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(
      abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

/// Runs `f` and expects it to throw E (or a type derived from E) whose what() contains
/// `substring`. Returns the caught exception (sliced to E) for further checks; nullopt after a
/// failure: nothing thrown, or another type (printed with its what()). E must derive from
/// std::exception and be more specific than it.
template <class E, class F>
std::optional<E> expect_throws(F&& f, std::string_view substring,
                               std::source_location where = std::source_location::current()) {
  const testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                   "expect_throws called here");
  const std::string expected = type_name(typeid(E));
  try {
    f();
  } catch (const E& e) {
    EXPECT_NE(std::string_view(e.what()).find(substring), std::string_view::npos)
        << type_name(typeid(e)) << " says '" << e.what() << "', which lacks '" << substring << "'";
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected " << expected << " containing '" << substring << "', got "
                  << type_name(typeid(e)) << ": " << e.what();
    return std::nullopt;
  } catch (...) {
    ADD_FAILURE() << "expected " << expected << " containing '" << substring
                  << "', got an exception not derived from std::exception";
    return std::nullopt;
  }
  ADD_FAILURE() << "expected " << expected << " containing '" << substring
                << "', nothing was thrown";
  return std::nullopt;
}

/// Runs `f` and expects quatcam::InputError at `at` (file, line and column as the message
/// counts them, from 1; 0 where not known; kNoSourceLoc for a value without a file), whose
/// message() contains `substring` and whose what() is "file:line:column: message" (the bare
/// message without a file).
template <class F>
std::optional<InputError> expect_input_error(
    F&& f, const SourceLoc& at, std::string_view substring,
    std::source_location where = std::source_location::current()) {
  std::optional<InputError> e = expect_throws<InputError>(std::forward<F>(f), substring, where);
  if (!e) return e;
  const testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                   "expect_input_error called here");
  EXPECT_EQ(e->loc().file, at.file) << e->what();
  EXPECT_EQ(e->loc().line, at.line) << e->what();
  EXPECT_EQ(e->loc().column, at.column) << e->what();
  EXPECT_NE(e->message().find(substring), std::string::npos)
      << "message '" << e->message() << "' lacks '" << substring << "'";
  const std::string prefix = at.file.empty() ? std::string() : to_string(at) + ": ";
  EXPECT_EQ(std::string(e->what()), prefix + e->message())
      << "what() does not start with '" << prefix << "' followed by the message";
  return e;
}

/// Runs `f` and expects quatcam::PreconditionError from `function` whose detail contains
/// `value` (the offending value as the message prints it): what() reads
/// "precondition of FUNCTION failed: ... VALUE ... (at file:line)".
template <class F>
std::optional<PreconditionError> expect_precondition_error(
    F&& f, std::string_view function, std::string_view value,
    std::source_location where = std::source_location::current()) {
  std::optional<PreconditionError> e =
      expect_throws<PreconditionError>(std::forward<F>(f), value, where);
  if (!e) return e;
  const testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                   "expect_precondition_error called here");
  const std::string what = e->what();
  const std::string head = "precondition of " + std::string(function) + " failed: ";
  EXPECT_EQ(what.rfind(head, 0), 0u) << "'" << what << "' does not start with '" << head << "'";
  EXPECT_NE(what.find(value, head.size()), std::string::npos)
      << "'" << what << "' names no '" << value << "' after its function";
  EXPECT_NE(what.find(" (at "), std::string::npos) << "'" << what << "' lacks its source line";
  return e;
}

}  // namespace quatcam::test
