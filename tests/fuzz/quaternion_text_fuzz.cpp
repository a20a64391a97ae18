// Fuzz target: the quaternion text parser (math/quaternion_text.h): quaternions in every
// notation, numbers, Euler orders and 3x3 matrices, from one text.
#include "fuzz_support.h"
#include "math/quaternion_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatcam;
  const std::string_view text = fuzz::as_text(data, size);
  const SourceLoc origin{"fuzz", 3, 7};
  fuzz::expect_answer([&] { math::parse_quaternion(text, origin); });
  fuzz::expect_answer([&] { math::parse_number(text, origin); });
  fuzz::expect_answer([&] { math::parse_euler_order(text, origin); });
  fuzz::expect_answer([&] { math::parse_matrix3(text, origin); });
  return 0;
}
