// Fuzz target: the PNG reader of compare (image/png_io.h read_png16), and the text and dpi
// readers that read the same files' chunks.
#include "fuzz_support.h"
#include "image/png_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatcam;
  const std::filesystem::path file = fuzz::input_file(data, size, "input.png");
  fuzz::expect_answer([&] { image::read_png16(file); });
  fuzz::expect_answer([&] { image::read_png_text(file); });
  fuzz::expect_answer([&] { image::read_png_dpi(file); });
  return 0;
}
