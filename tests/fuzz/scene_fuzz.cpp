// Fuzz target: the scene parser (scene/scene.h parse_scene), scene file text into a scene,
// without rendering. The scene sits in a folder that does not exist, so relative model and
// trajectory paths name no file (absolute ones may).
#include <string>

#include "fuzz_support.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatcam;
  const std::string text(fuzz::as_text(data, size));
  fuzz::expect_answer([&] { scene::parse_scene(text, "/nonexistent/quatcam-fuzz/scene.yaml"); });
  return 0;
}
