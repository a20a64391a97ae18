#pragma once
// How quatcam asks assimp to read a model file that it will draw: the one copy of the import
// flags and properties, used by model::load_model and by the corpus sweep's checker
// (tests/corpus/assimp_check.cpp), which loads every file with assimp alone to tell which ones
// quatcam must load too. Only model's .cpp files and tests include it.

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>

namespace quatcam::model::detail {

/// Triangulated, normals computed where the file has none (smooth up to 80 degrees between
/// faces), tangents for normal maps, identical vertices joined, each mesh split into meshes of
/// one primitive type (triangles, lines, points: all three are drawn), the data validated.
inline constexpr unsigned kDrawImportFlags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                             aiProcess_CalcTangentSpace |
                                             aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                             aiProcess_ValidateDataStructure | aiProcess_FindInvalidData;

/// The importer properties that go with kDrawImportFlags.
inline void configure_draw_import(Assimp::Importer& importer) {
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 80.0f);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, 0);  // keep points and lines
}

}  // namespace quatcam::model::detail
