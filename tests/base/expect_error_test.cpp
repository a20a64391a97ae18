// The error-checking helpers of tests/support/expect_error.h fail when the type, the message,
// the location or the function is wrong, and say what was thrown.

#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "base/error.h"
#include "support/expect_error.h"

namespace quatcam::test {
namespace {

using ::testing::HasSubstr;

[[noreturn]] void throw_input_at_3_7() {
  throw InputError(SourceLoc{"scene.yaml", 3, 7}, "expected a number");
}
[[noreturn]] void throw_input_without_file() { throw InputError("threshold 256 must be 0..255"); }
[[noreturn]] void throw_precondition() {
  throw PreconditionError("slerp", "t = nan is not finite");
}

/// The messages of the gtest failures that `f` reports, one per line; the failures do not count
/// against the running test.
template <class F>
std::string failures_of(F&& f) {
  testing::TestPartResultArray results;
  {
    const testing::ScopedFakeTestPartResultReporter reporter(
        testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    f();
  }
  std::string text;
  for (int i = 0; i < results.size(); ++i)
    text += std::string(results.GetTestPartResult(i).message()) + "\n";
  return text;
}

TEST(ExpectError, PassesWhenTypeMessageAndLocationMatch) {
  const auto e = expect_input_error(throw_input_at_3_7, SourceLoc{"scene.yaml", 3, 7}, "a number");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->message(), "expected a number");
  expect_input_error(throw_input_without_file, kNoSourceLoc, "threshold 256");
  expect_precondition_error(throw_precondition, "slerp", "t = nan");
  EXPECT_TRUE(expect_throws<Error>(throw_precondition, "not finite").has_value());
}

TEST(ExpectError, FailsOnAnotherMessageAndShowsWhatWasThrown) {
  EXPECT_THAT(failures_of([] { (void)expect_throws<InputError>(throw_input_at_3_7, "a string"); }),
              HasSubstr("says 'scene.yaml:3:7: expected a number', which lacks 'a string'"));
}

TEST(ExpectError, FailsOnAnotherLocation) {
  EXPECT_THAT(
      failures_of([] {
        (void)expect_input_error(throw_input_at_3_7, SourceLoc{"scene.yaml", 3, 8}, "a number");
      }),
      HasSubstr("e->loc().column"));
  EXPECT_THAT(
      failures_of([] { (void)expect_input_error(throw_input_at_3_7, kNoSourceLoc, "a number"); }),
      HasSubstr("e->loc().file"));
  EXPECT_THAT(failures_of([] {
                (void)expect_input_error(throw_input_without_file, SourceLoc{"scene.yaml", 1, 1},
                                         "threshold");
              }),
              HasSubstr("e->loc().line"));
}

TEST(ExpectError, FailsOnAnotherTypeOrNoThrow) {
  EXPECT_THAT(failures_of([] { (void)expect_throws<InputError>(throw_precondition, "t = nan"); }),
              HasSubstr("got quatcam::PreconditionError: precondition of slerp failed"));
  EXPECT_THAT(failures_of([] { (void)expect_throws<InputError>([] {}, "anything"); }),
              HasSubstr("nothing was thrown"));
  EXPECT_THAT(failures_of([] {
                (void)expect_throws<InputError>([] { throw std::runtime_error("disk full"); },
                                                "disk");
              }),
              HasSubstr("got std::runtime_error: disk full"));
}

TEST(ExpectError, FailsOnAnotherFunctionOrValue) {
  EXPECT_THAT(
      failures_of([] { (void)expect_precondition_error(throw_precondition, "nlerp", "t = nan"); }),
      HasSubstr("does not start with 'precondition of nlerp failed: '"));
  EXPECT_THAT(
      failures_of([] { (void)expect_precondition_error(throw_precondition, "slerp", "t = 0.5"); }),
      HasSubstr("lacks 't = 0.5'"));
}

}  // namespace
}  // namespace quatcam::test
