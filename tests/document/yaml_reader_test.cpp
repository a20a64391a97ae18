// document::Value's messages: a value quoted in an error is cut to a few dozen characters and
// kept on one line, whatever the input holds.

#include "document/yaml_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"

namespace quatcam::document {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(QuoteExcerpt, ShortTextIsQuotedWhole) {
  EXPECT_EQ(quote_excerpt("fov_y_deg"), "fov_y_deg");
  EXPECT_EQ(quote_excerpt(std::string(kQuoteLimit, 'a')), std::string(kQuoteLimit, 'a'));
}

TEST(QuoteExcerpt, LongTextIsCutWithAnEllipsisAndLineBreaksAreShown) {
  EXPECT_EQ(quote_excerpt(std::string(kQuoteLimit + 1, 'a')), std::string(kQuoteLimit, 'a') + "…");
  EXPECT_EQ(quote_excerpt("v 1 2 3\nv 4 5 6\r\n\tf"), "v 1 2 3\\nv 4 5 6\\r\\n\\tf");
  // A UTF-8 character counts as one and is never cut in half.
  std::string greek;
  for (std::size_t i = 0; i < kQuoteLimit + 5; ++i) greek += "ω";
  std::string expected;
  for (std::size_t i = 0; i < kQuoteLimit; ++i) expected += "ω";
  EXPECT_EQ(quote_excerpt(greek), expected + "…");
}

TEST(ValueDescribe, HugeScalarIsQuotedInAFewDozenCharactersOnOneLine) {
  // An OBJ file given as a scene is one 2 MB plain scalar to YAML.
  std::string obj;
  for (int i = 0; i < 100'000; ++i) obj += "v 0.2965 0.1234 -0.5678\n";
  const std::string file = "bunny.obj";
  const Value value(YAML::Load(obj), &file);
  const std::string described = value.describe();
  EXPECT_LE(described.size(), kQuoteLimit + 10);  // quotes, ellipsis (3 bytes), \n escapes
  EXPECT_THAT(described, HasSubstr("'v 0.2965 0.1234 -0.5678"));
  EXPECT_THAT(described, Not(HasSubstr("\n")));
  try {
    const Map map(value, "the scene", {"render"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 120u);
    EXPECT_THAT(e.what(), HasSubstr("bunny.obj:1:1: expected a mapping for the scene, got 'v 0.2965"));
    EXPECT_THAT(e.what(), HasSubstr("…'"));
  }
}

}  // namespace
}  // namespace quatcam::document
