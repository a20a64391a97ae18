// assimp_check FILE: reads FILE with assimp alone, with the flags and properties quatcam draws
// with (model/detail/import_settings.h) and none of quatcam's own checks, as `assimp info`
// would (Debian ships no assimp command). Exit 0 when assimp returns a scene with a root node
// (what quatcam's import accepts), 1 when it refuses the file (its reason on stdout), 2 on usage.
// The corpus sweep (sweep.sh) requires every file this loads to load in quatcam too.

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cstdio>

#include "model/detail/import_settings.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: assimp_check FILE\n");
    return 2;
  }
  Assimp::Importer importer;
  quatcam::model::detail::configure_draw_import(importer);
  const aiScene* scene = importer.ReadFile(argv[1], quatcam::model::detail::kDrawImportFlags);
  if (!scene || !scene->mRootNode) {
    std::printf("%s\n", importer.GetErrorString());
    return 1;
  }
  return 0;
}
