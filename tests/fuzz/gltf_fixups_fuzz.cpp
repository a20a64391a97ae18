// Fuzz target: the glTF fix-up reader (model/gltf_fixups.h apply_gltf_fixups), which reads a
// glTF 2 file's JSON (or .glb chunks) and buffers itself. The model it fixes up is the one
// assimp would give a file of unnamed nodes: a root holding nodes named "nodes[0]" ..
// "nodes[7]" (matched by name), so the fuzzer reaches animations and cameras without assimp.
// Input that starts with "glTF" is read as a .glb, other input as a .gltf.
#include <string>

#include "fuzz_support.h"
#include "model/gltf_fixups.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatcam;
  const bool glb = fuzz::as_text(data, size).substr(0, 4) == "glTF";
  model::Model model;
  model.file = fuzz::input_file(data, size, glb ? "input.glb" : "input.gltf");
  model.nodes.resize(9);
  model.nodes[0].name = "ROOT";
  for (std::size_t i = 1; i < model.nodes.size(); ++i) {
    model.nodes[i].name = "nodes[" + std::to_string(i - 1) + "]";
    model.nodes[i].parent = 0;
  }
  fuzz::expect_answer([&] { model::apply_gltf_fixups(model, SourceLoc{model.file.string(), 0, 0}); });
  return 0;
}
