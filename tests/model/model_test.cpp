// Models imported with assimp from files of Debian packages (assimp-testmodels, glmark2-data),
// what inspect_model reports about them, and every way a model file can be bad.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "base/error.h"
#include "model/model.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"
#include "test_paths.h"

namespace quatcam::model::test {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

namespace fs = std::filesystem;

const fs::path kAssimp = quatcam::test::kAssimpModelsDir;
const fs::path kGlmark2 = quatcam::test::kGlmark2ModelsDir;

// Where a scene would name the model; load_model passes it on unchanged.
const SourceLoc kLoc{"scene.yaml", 7, 12};

// Normals are floats normalised once: a few float ulps off unit length.
constexpr double kUnitNormalTolerance = 1e-5;
// Bounds come from float vertices read from text ("1" reads exactly, others to float).
constexpr double kFloatTolerance = 1e-6;

std::size_t triangle_count(const Model& model) {
  std::size_t n = 0;
  for (const ModelPart& part : model.parts) {
    if (part.mesh->topology == render::Topology::triangles) n += part.mesh->indices.size() / 3;
  }
  return n;
}

/// Every index in range and every per-vertex array as long as the positions.
void expect_consistent(const Model& model) {
  for (const ModelPart& part : model.parts) {
    ASSERT_NE(part.mesh, nullptr);
    const render::Mesh& mesh = *part.mesh;
    if (mesh.topology != render::Topology::triangles) continue;  // ModelPoints below
    EXPECT_EQ(mesh.indices.size() % 3, 0u) << mesh.name;
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
    EXPECT_TRUE(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size()) << mesh.name;
    for (const std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.positions.size()) << mesh.name;
  }
}

/// A folder of its own under the build tree, emptied first.
fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(quatcam::test::kBinaryDir) / "scene_test_scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// ---- load_model --------------------------------------------------------------------------------

TEST(LoadModel, BunnyGetsComputedUnitNormals) {
  const fs::path file = kGlmark2 / "bunny.obj";
  const auto model = load_model(file, kLoc);
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->file, file);
  ASSERT_EQ(model->parts.size(), 1u);
  expect_consistent(*model);
  EXPECT_EQ(triangle_count(*model), 69666u);
  // The glmark2 bunny is scaled to ±1 in x.
  EXPECT_NEAR(model->bounds.min().x(), -1.0, kFloatTolerance);
  EXPECT_NEAR(model->bounds.max().x(), 1.0, kFloatTolerance);
  EXPECT_NEAR(model->bounds.max().y(), 0.991233, kFloatTolerance);
  // The file has no normals ("vn" lines); they are computed, unit length, and mostly point
  // outwards (away from the centre of the bounds).
  const render::Mesh& mesh = *model->parts[0].mesh;
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  const Eigen::Vector3f centre = model->bounds.center().cast<float>();
  std::size_t outward = 0;
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    ASSERT_NEAR(mesh.normals[i].norm(), 1.0, kUnitNormalTolerance) << "normal " << i;
    outward += mesh.normals[i].dot(mesh.positions[i] - centre) > 0.0f ? 1 : 0;
  }
  EXPECT_GT(outward, mesh.normals.size() * 3 / 4);
}

TEST(LoadModel, GltfBinaryPlacesManyPartsByItsNodes) {
  const auto model = load_model(kAssimp / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", kLoc);
  expect_consistent(*model);
  EXPECT_GE(model->parts.size(), 34u);  // 34 meshes, each placed at least once
  std::size_t placed = 0;
  for (const ModelPart& part : model->parts) {
    placed += part.model_from_mesh.matrix().isApprox(Eigen::Matrix4d::Identity()) ? 0 : 1;
  }
  EXPECT_GT(placed, model->parts.size() / 2) << "the parts of the engine are placed by nodes";
  EXPECT_FALSE(model->bounds.isEmpty());
  // The bounds hold every part's vertices as placed.
  for (const ModelPart& part : model->parts) {
    for (const Eigen::Vector3f& p : part.mesh->positions) {
      const Eigen::Vector3d placed_p = part.model_from_mesh * p.cast<double>();
      const Eigen::AlignedBox3d box = model->bounds;
      ASSERT_TRUE(box.contains(placed_p) ||
                  (box.exteriorDistance(placed_p) < 1e-9 * box.diagonal().norm()));
    }
  }
}

TEST(LoadModel, WusonObjHas3732Triangles) {
  const auto model = load_model(kAssimp / "OBJ/WusonOBJ.obj", kLoc);
  expect_consistent(*model);
  EXPECT_EQ(triangle_count(*model), 3732u);
}

TEST(LoadModel, ObjBoxIsTwelveTrianglesWithFlatFaces) {
  const auto model = load_model(kAssimp / "OBJ/box.obj", kLoc);
  expect_consistent(*model);
  EXPECT_EQ(triangle_count(*model), 12u);
  // A box: every normal unit length and, smoothed only up to 80 degrees, along an axis.
  for (const ModelPart& part : model->parts) {
    for (const Eigen::Vector3f& n : part.mesh->normals) {
      EXPECT_NEAR(n.norm(), 1.0, kUnitNormalTolerance);
      EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, kUnitNormalTolerance) << n.transpose();
    }
  }
}

TEST(LoadModel, ColladaDuckLoads) {
  const auto model = load_model(kAssimp / "Collada/duck.dae", kLoc);
  expect_consistent(*model);
  EXPECT_EQ(triangle_count(*model), 4212u);
  EXPECT_FALSE(model->bounds.isEmpty());
}

TEST(LoadModel, FbxBoxLoads) {
  const auto model = load_model(kAssimp / "FBX/box.fbx", kLoc);
  expect_consistent(*model);
  EXPECT_EQ(triangle_count(*model), 12u);
}

// ---- inspect_model ---------------------------------------------------------------------------

TEST(InspectModel, CountsMeshesTrianglesAndMaterialsOfAnObj) {
  const ModelInfo info = inspect_model(kAssimp / "OBJ/WusonOBJ.obj");
  EXPECT_EQ(info.file, kAssimp / "OBJ/WusonOBJ.obj");
  EXPECT_FALSE(info.format.empty());
  ASSERT_EQ(info.meshes.size(), 1u);
  EXPECT_EQ(info.total_triangles, 3732u);
  EXPECT_EQ(info.meshes[0].triangles, 3732u);
  EXPECT_EQ(info.total_vertices, info.meshes[0].vertices);
  EXPECT_EQ(info.materials.size(), 1u);
  EXPECT_TRUE(info.cameras.empty());
  EXPECT_TRUE(info.animations.empty());
  EXPECT_FALSE(info.bounds.isEmpty());
}

TEST(InspectModel, ReportsTheBunnyAsItIs) {
  const ModelInfo info = inspect_model(kGlmark2 / "bunny.obj");
  ASSERT_EQ(info.meshes.size(), 1u);
  EXPECT_EQ(info.total_triangles, 69666u);
  EXPECT_FALSE(info.meshes[0].has_normals);  // inspect computes nothing
  EXPECT_NEAR(info.bounds.min().x(), -1.0, kFloatTolerance);
  EXPECT_NEAR(info.bounds.max().x(), 1.0, kFloatTolerance);
}

TEST(InspectModel, CountsThePartsOfTheGltfEngine) {
  const ModelInfo info = inspect_model(kAssimp / "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  EXPECT_EQ(info.meshes.size(), 34u);
  EXPECT_EQ(info.total_triangles, 75730u);
  EXPECT_EQ(info.materials.size(), 35u);  // assimp adds its default material
  EXPECT_GT(info.nodes, info.meshes.size());
}

TEST(InspectModel, FindsTheCamerasOfAGltf) {
  const ModelInfo info = inspect_model(kAssimp / "glTF2/cameras/Cameras.gltf");
  ASSERT_EQ(info.cameras.size(), 2u);  // one perspective, one orthographic
  EXPECT_EQ(info.meshes.size(), 1u);
  EXPECT_EQ(info.total_triangles, 2u);
  // The perspective camera: yfov 0.7 rad, aspect 1, znear 0.01, zfar 100 in the file.
  const ModelInfo::CameraInfo& camera = info.cameras[0];
  EXPECT_NEAR(camera.aspect, 1.0, kFloatTolerance);
  EXPECT_NEAR(camera.near_m, 0.01, kFloatTolerance);
  ASSERT_TRUE(camera.far_m);
  EXPECT_NEAR(*camera.far_m, 100.0, 100 * kFloatTolerance);
  // The field of view is what the file says. yfov is read as a float: 1e-5 degrees covers
  // its rounding.
  EXPECT_NEAR(camera.fov_y_deg, 0.7 * 180.0 / std::numbers::pi, 1e-5);
  EXPECT_NEAR(camera.horizontal_fov_deg, 0.7 * 180.0 / std::numbers::pi, 1e-5);  // aspect 1
}

TEST(InspectModel, ReportsTheFieldOfViewOfAColladaCamera) {
  // duck.dae: <yfov>37.8492</yfov> degrees, <aspect_ratio>1.5</aspect_ratio>.
  const ModelInfo info = inspect_model(kAssimp / "Collada/duck.dae");
  ASSERT_EQ(info.cameras.size(), 1u);
  const ModelInfo::CameraInfo& camera = info.cameras[0];
  EXPECT_NEAR(camera.aspect, 1.5, kFloatTolerance);
  // Floats through assimp's degree-radian conversions: 1e-4 degrees.
  EXPECT_NEAR(camera.fov_y_deg, 37.8492, 1e-4);
  const double half_y = 37.8492 / 2 * std::numbers::pi / 180.0;
  EXPECT_NEAR(camera.horizontal_fov_deg, 2 * std::atan(1.5 * std::tan(half_y)) * 180.0 / std::numbers::pi, 1e-4);
}

TEST(InspectModel, FindsTheCameraAndLightOfTheColladaDuck) {
  const ModelInfo info = inspect_model(kAssimp / "Collada/duck.dae");
  EXPECT_EQ(info.cameras.size(), 1u);
  ASSERT_EQ(info.lights.size(), 1u);
  EXPECT_FALSE(info.lights[0].type.empty());
  EXPECT_EQ(info.total_triangles, 4212u);
  ASSERT_EQ(info.materials.size(), 1u);
  EXPECT_FALSE(info.materials[0].textures.empty()) << "the duck is textured (duckCM.tga)";
}

TEST(InspectModel, FindsTheMorphAnimationOfAGltf) {
  const ModelInfo info =
      inspect_model(kAssimp / "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf");
  ASSERT_EQ(info.animations.size(), 1u);
  const ModelInfo::AnimationInfo& animation = info.animations[0];
  EXPECT_EQ(animation.name, "Square");
  // assimp counts glTF time in milliseconds: 1000 ticks per second; the animation runs 4.2 s
  // (4199.9976 ticks in float).
  EXPECT_EQ(animation.ticks_per_second, 1000.0);
  EXPECT_NEAR(animation.duration_s, 4.2, 1e-5);
  EXPECT_EQ(animation.channels, 0u);
  EXPECT_EQ(animation.mesh_channels, 0u);
  EXPECT_EQ(animation.morph_channels, 1u);
  EXPECT_EQ(info.meshes.size(), 1u);
  EXPECT_EQ(info.total_triangles, 12u);
}

// ---- errors ------------------------------------------------------------------------------------

void expect_model_error(const fs::path& file, std::string_view substring,
                        std::source_location where = std::source_location::current()) {
  expect_input_error([&] { (void)load_model(file, kLoc); }, kLoc.line, kLoc.column, substring,
                     kLoc.file, where);
}

TEST(ModelError, MissingFileIsAnErrorAtTheGivenLocation) {
  const fs::path file = kAssimp / "OBJ/no_such_model.obj";
  expect_model_error(file, fmt::format("cannot read model file '{}': no such file", file.string()));
  // inspect_model has no scene: the location is the file itself.
  expect_input_error([&] { (void)inspect_model(file); }, 0, 0, "no such file", file.string());
}

TEST(ModelError, DirectoryIsAnError) {
  expect_model_error(kAssimp / "OBJ", "it is a directory");
}

// assimp chooses a reader by the extension, else by the content: only what no reader takes is
// unsupported (issue 17: extension-less files that assimp reads were refused).
TEST(ModelError, AFileNoReaderTakesIsUnsupported) {
  const fs::path dir = scratch_dir("unsupported_extension");
  const fs::path file = dir / "x.xyz";
  std::ofstream(file) << "1 2 3\n4 5 6\n";
  expect_model_error(file, fmt::format("unsupported model format: assimp 5.2 has no reader for '{}' (neither its "
                                       "extension '.xyz' nor its content",
                                       file.string()));
  const fs::path bare = dir / "no_extension";
  std::ofstream(bare) << "1 2 3\n";
  expect_model_error(bare, "neither its extension '(none)' nor its content");
}

TEST(ModelLoad, TheFormatComesFromTheContentWhenTheNameHasNone) {
  const std::shared_ptr<const Model> stl = load_model(kAssimp / "STL" / "formatDetection", {});
  EXPECT_EQ(stl->parts.size(), 1u);
  const ModelInfo info = inspect_model(kAssimp / "3DS" / "testFormatDetection");
  EXPECT_EQ(info.format, "Discreet 3DS Importer");
  EXPECT_EQ(info.total_triangles, 1368u);
}

TEST(ModelLoad, GltfOneIsLeftToAssimpAndCamerasOnlyFilesLoad) {
  const std::shared_ptr<const Model> box = load_model(kAssimp / "glTF" / "BoxTextured-glTF" / "BoxTextured.gltf", {});
  EXPECT_FALSE(box->parts.empty());
  EXPECT_TRUE(box->corrections.empty());  // the glTF 2 fix-ups did not run
  const std::shared_ptr<const Model> cameras = load_model(kAssimp / "Collada" / "cameras.dae", {});
  EXPECT_EQ(cameras->cameras.size(), 3u);
}

// assimp's messages go to the sink set_import_log sets, never to the terminal.
TEST(ModelLoad, AssimpsMessagesGoToTheImportLog) {
  std::vector<std::string> lines;
  set_import_log([&](const fs::path& file, const std::string& line) { lines.push_back(file.filename().string() + ": " + line); });
  EXPECT_THROW((void)load_model(kAssimp / "OpenGEX" / "empty_camera.ogex", {}), InputError);
  set_import_log({});
  bool parser_line = false;
  for (const std::string& line : lines) parser_line = parser_line || line == "empty_camera.ogex: nullptr returned by creating DDLNode.";
  EXPECT_TRUE(parser_line) << testing::PrintToString(lines);
}

TEST(ModelError, FileAssimpRejectsPassesItsMessageOn) {
  // Both are files assimp 5.2.5 rejects cleanly (tests/... of assimp's own suite).
  expect_model_error(kAssimp / "invalid/malformed.obj", "assimp cannot load");
  expect_model_error(kAssimp / "invalid/malformed.obj", "OBJ: Invalid face index.");
  expect_model_error(kAssimp / "invalid/empty.ply", "is empty");
  expect_input_error([] { (void)inspect_model(kAssimp / "invalid/empty.3ds"); }, 0, 0,
                     "assimp cannot load", (kAssimp / "invalid/empty.3ds").string());
}

// Issue 12: points and lines are drawn, not dropped (render::Topology).
TEST(ModelPoints, FilesOfPointsOrLinesGiveMeshesOfThatTopology) {
  struct Case {
    const char* name;
    render::Topology topology;
  };
  for (const Case& c : {Case{"OBJ/testpoints.obj", render::Topology::points},
                        Case{"OBJ/testline.obj", render::Topology::lines},
                        Case{"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf", render::Topology::points},
                        Case{"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf", render::Topology::lines},
                        Case{"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf", render::Topology::lines},
                        Case{"glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf", render::Topology::lines}}) {
    SCOPED_TRACE(c.name);
    const std::shared_ptr<const Model> model = load_model(kAssimp / c.name, kLoc);
    ASSERT_FALSE(model->parts.empty());
    for (const ModelPart& part : model->parts) {
      EXPECT_EQ(part.mesh->topology, c.topology);
      EXPECT_FALSE(part.mesh->indices.empty());
      EXPECT_EQ(part.mesh->indices.size() % (c.topology == render::Topology::lines ? 2u : 1u), 0u);
      EXPECT_TRUE(part.mesh->normals.empty());  // unlit: none needed
    }
  }
}

TEST(ModelPoints, GltfLineLoopAndStripBecomeTheirSegments) {
  // Mesh_PrimitiveMode_09 is a LINE_LOOP of indices [0, 3, 2, 1] (4 segments, closed) and _10
  // a LINE_STRIP of [0, 3, 2, 1, 0] (4 segments): the same square outline.
  for (const char* name : {"Mesh_PrimitiveMode_09.gltf", "Mesh_PrimitiveMode_10.gltf"}) {
    SCOPED_TRACE(name);
    const std::shared_ptr<const Model> model =
        load_model(kAssimp / "glTF2/glTF-Asset-Generator/Mesh_PrimitiveMode" / name, kLoc);
    ASSERT_EQ(model->parts.size(), 1u);
    EXPECT_EQ(model->parts[0].mesh->topology, render::Topology::lines);
    EXPECT_EQ(model->parts[0].mesh->indices.size(), 8u);
  }
}

TEST(ModelPoints, VerticesOnlyPlyIsAPointCloudWithoutItsNonFinitePoints) {
  // assimp-testmodels' pond.0.ply: 70051 vertices and no faces (a scan), 639 of them with NaN
  // coordinates (missing returns), which are left out.
  const std::shared_ptr<const Model> model = load_model(kAssimp / "PLY/pond.0.ply", kLoc);
  std::size_t points = 0;
  for (const ModelPart& part : model->parts) {
    ASSERT_EQ(part.mesh->topology, render::Topology::points);
    for (std::uint32_t i : part.mesh->indices) ASSERT_TRUE(part.mesh->positions.at(i).allFinite());
    points += part.mesh->indices.size();
  }
  EXPECT_EQ(points, 70051u - 639u);
}

TEST(ModelError, SceneNamingAMissingModelReportsTheModelValue) {
  const fs::path dir = scratch_dir("missing_model");
  const fs::path scene_file = dir / "scene.yaml";
  std::ofstream(scene_file) << "objects:\n"
                               "  - primitive: cube\n"
                               "  - name: gone\n"
                               "    model: models/gone.obj\n";
  expect_input_error([&] { (void)scene::load_scene(scene_file); }, 4, 12,
                     fmt::format("cannot read model file '{}': no such file",
                                 (dir / "models/gone.obj").string()),
                     scene_file.string());
}

TEST(SceneModels, ModelPathsResolveRelativeToTheSceneFile) {
  const fs::path dir = scratch_dir("relative_model");
  fs::create_directories(dir / "models");
  fs::copy_file(kAssimp / "OBJ/box.obj", dir / "models/box.obj");
  const fs::path scene_file = dir / "scene.yaml";
  std::ofstream(scene_file) << "objects:\n"
                               "  - {name: a, model: models/box.obj, position: [1, 0, 0], scale: 2}\n"
                               "  - {name: b, model: models/box.obj}\n";
  const scene::Scene scene = scene::load_scene(scene_file);
  ASSERT_EQ(scene.objects.size(), 2u);
  const auto* path = std::get_if<fs::path>(&scene.objects[0].source);
  ASSERT_NE(path, nullptr);
  EXPECT_EQ(*path, dir / "models/box.obj");
  // "  - {name: a, model: " is 21 characters: the path starts at column 22.
  EXPECT_EQ(scene.objects[0].model_loc.line, 2);
  EXPECT_EQ(scene.objects[0].model_loc.column, 22);
  EXPECT_EQ(scene.models.size(), 1u);  // imported once, shared by both objects
  // The draw list places every part of the model by the object's pose and scale.
  const render::DrawList list = scene::build_draw_list(scene, scene::poses_at(scene, 0.0), 64, 48);
  const Model& model = *scene.models.begin()->second;
  ASSERT_EQ(list.items.size(), 2 * model.parts.size());
  const Eigen::Vector3d p(0.5, 0.5, 0.5);
  EXPECT_TRUE((list.items[0].world_from_object * p).isApprox(Eigen::Vector3d(1, 0, 0) + 2 * (model.parts[0].model_from_mesh * p)));
  EXPECT_EQ(list.items[0].mesh, model.parts[0].mesh);
}

// Issue 17: a model beyond the geometry limits is refused after assimp's import, before any
// of it is copied, naming the counts and the limits.
TEST(ModelLimits, GeometryBeyondTheLimitsIsRefusedNamingThem) {
  const ImportLimits saved = import_limits();
  ImportLimits small = saved;
  small.vertices = 1000;  // glmark2's bunny has 35,017 vertices after import
  set_import_limits(small);
  expect_model_error(kGlmark2 / "bunny.obj", "exceeds the model limit: 35017 vertices and 69666 faces, at most 1000 and 100000000");
  set_import_limits(saved);
  EXPECT_FALSE(load_model(kGlmark2 / "bunny.obj", {})->parts.empty());
}

}  // namespace
}  // namespace quatcam::model::test
