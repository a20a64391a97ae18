#pragma once
// Helpers of the pipeline tests: an InputError's location and message, checked together.

#include <gtest/gtest.h>

#include <source_location>
#include <string>
#include <string_view>
#include <typeinfo>

#include "base/error.h"

namespace quatcam::pipeline::testing_support {

/// Expects f() to throw InputError at `loc` (empty: none) whose message is exactly `message`.
template <typename F>
void expect_input_error(F&& f, const SourceLoc& loc, std::string_view message,
                        std::source_location where = std::source_location::current()) {
  const testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                   "expect_input_error called here");
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, loc.file) << e.what();
    EXPECT_EQ(e.loc().line, loc.line) << e.what();
    EXPECT_EQ(e.loc().column, loc.column) << e.what();
    EXPECT_EQ(e.message(), message);
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected quatcam::InputError, got " << typeid(e).name() << ": " << e.what();
    return;
  }
  ADD_FAILURE() << "expected quatcam::InputError '" << message << "', nothing was thrown";
}

}  // namespace quatcam::pipeline::testing_support
