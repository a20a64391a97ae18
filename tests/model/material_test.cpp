// Materials and textures of model files: glTF metallic-roughness with external, embedded (.glb)
// and data-URI textures, wrap modes, KHR_texture_transform, the classic materials of OBJ, and the
// checker (and warning) that stand in for a texture that cannot be read.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include "base/error.h"
#include "model/model.h"
#include "test_paths.h"

namespace quatcam::model::test {
namespace {

namespace fs = std::filesystem;

const fs::path kAssimp = quatcam::test::kAssimpModelsDir;
const fs::path kPbrAssets = fs::path(quatcam::test::kAssetsDir) / "golden/pbr";
const SourceLoc kLoc{"scene.yaml", 3, 12};
// Texture transforms are composed in float from a few float parameters.
constexpr float kFloatTolerance = 1e-5f;

const render::Material& first_material(const Model& model) {
  EXPECT_FALSE(model.parts.empty());
  return model.parts.front().material;
}

/// Image coordinates (s, t) of mesh coordinates (u, v) under a texture's transform.
Eigen::Vector2f image_coordinates(const render::TextureRef& texture, float u, float v) {
  return (texture.uv_transform * Eigen::Vector3f(u, v, 1.0f)).head<2>();
}

TEST(ModelMaterial, GltfBoxHasItsBaseColourTextureAndSamplerWrapModes) {
  const auto model = load_model(kAssimp / "glTF2/BoxTextured-glTF/BoxTextured.gltf", kLoc);
  const render::Material& m = first_material(*model);
  EXPECT_EQ(m.brdf, render::Brdf::gltf);
  ASSERT_TRUE(m.base_color_texture);
  EXPECT_EQ(m.base_color_texture.image->width, 211);  // CesiumLogoFlat.png
  EXPECT_EQ(m.base_color_texture.image->channels, 4);
  // The file's sampler: wrapS MIRRORED_REPEAT (33648), wrapT CLAMP_TO_EDGE (33071).
  EXPECT_EQ(m.base_color_texture.wrap_u, render::TextureWrap::mirrored_repeat);
  EXPECT_EQ(m.base_color_texture.wrap_v, render::TextureWrap::clamp_to_edge);
  EXPECT_EQ(m.roughness, 1.0f);
  EXPECT_EQ(m.metallic, 0.0f);
  EXPECT_FALSE(m.double_sided);
  EXPECT_EQ(m.alpha_mode, render::AlphaMode::opaque);
  EXPECT_TRUE(model->warnings.empty());
  const render::Mesh& mesh = *model->parts.front().mesh;
  EXPECT_EQ(mesh.uvs[0].size(), mesh.positions.size());
  EXPECT_EQ(mesh.tangents.size(), mesh.positions.size());  // aiProcess_CalcTangentSpace
}

TEST(ModelMaterial, EmbeddedGlbAndDataUriTexturesDecodeToTheSamePixelsAsTheFile) {
  const auto file = load_model(kAssimp / "glTF2/BoxTextured-glTF/BoxTextured.gltf", kLoc);
  const auto glb = load_model(kAssimp / "glTF2/BoxTextured-glTF-Binary/BoxTextured.glb", kLoc);
  const auto data_uri = load_model(kAssimp / "glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf", kLoc);
  const image::Image& expected = *first_material(*file).base_color_texture.image;
  for (const auto* model : {glb.get(), data_uri.get()}) {
    ASSERT_TRUE(first_material(*model).base_color_texture) << model->file;
    EXPECT_EQ(*first_material(*model).base_color_texture.image, expected) << model->file;
    EXPECT_TRUE(model->warnings.empty()) << model->file;
  }
}

TEST(ModelMaterial, UntransformedTextureFlipsVToTheImagesTopRow) {
  const auto model = load_model(kAssimp / "glTF2/BoxTextured-glTF/BoxTextured.gltf", kLoc);
  const render::TextureRef& t = first_material(*model).base_color_texture;
  // Mesh (u, v) = (0, 1) is glTF's (0, 0), the image's top-left corner.
  EXPECT_TRUE(image_coordinates(t, 0.0f, 1.0f).isApprox(Eigen::Vector2f(0.0f, 0.0f)));
  EXPECT_TRUE(image_coordinates(t, 1.0f, 0.0f).isApprox(Eigen::Vector2f(1.0f, 1.0f)));
}

TEST(ModelMaterial, TextureTransformGivesGltfsOffsetRotationAndScale) {
  const auto model = load_model(kAssimp / "glTF2/textureTransform/TextureTransformTest.gltf", kLoc);
  // glTF's uv' = T(offset) R(rotation) S(scale) uv, with R = [cos sin; -sin cos], on glTF's
  // coordinates (u, 1 - v) of the mesh's (u, v). The file's values per material:
  struct Case {
    std::string name;
    Eigen::Vector2f offset;
    float rotation;
    Eigen::Vector2f scale;
  };
  const Case cases[] = {{"Offset U", {0.5f, 0.0f}, 0.0f, {1.0f, 1.0f}},
                        {"Offset UV", {0.5f, 0.5f}, 0.0f, {1.0f, 1.0f}},
                        {"Rotation", {0.0f, 0.0f}, 0.39269908f, {1.0f, 1.0f}},
                        {"All", {-0.2f, -0.1f}, 0.3f, {1.5f, 1.5f}}};
  for (const Case& c : cases) {
    const ModelPart* part = nullptr;
    for (const ModelPart& p : model->parts) {
      if (p.mesh->name == c.name) part = &p;
    }
    ASSERT_NE(part, nullptr) << c.name;
    const render::TextureRef& t = part->material.base_color_texture;
    ASSERT_TRUE(t) << c.name;
    for (const Eigen::Vector2f& uv : {Eigen::Vector2f(0.0f, 0.0f), Eigen::Vector2f(1.0f, 0.0f), Eigen::Vector2f(0.25f, 0.75f)}) {
      const Eigen::Vector2f g(uv.x(), 1.0f - uv.y());
      const Eigen::Vector2f scaled = g.cwiseProduct(c.scale);
      const float cs = std::cos(c.rotation);
      const float sn = std::sin(c.rotation);
      const Eigen::Vector2f expected = Eigen::Vector2f(cs * scaled.x() + sn * scaled.y(), -sn * scaled.x() + cs * scaled.y()) + c.offset;
      EXPECT_TRUE(image_coordinates(t, uv.x(), uv.y()).isApprox(expected, kFloatTolerance))
          << c.name << ": (" << uv.transpose() << ") -> " << image_coordinates(t, uv.x(), uv.y()).transpose()
          << ", expected " << expected.transpose();
    }
  }
}

TEST(ModelMaterial, ObjDiffuseMapsWithWindowsPathsAreFound) {
  const auto model = load_model(kAssimp / "OBJ/spider.obj", kLoc);
  EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
  int textured = 0;
  for (const ModelPart& part : model->parts) {
    EXPECT_EQ(part.material.brdf, render::Brdf::gltf);
    textured += part.material.base_color_texture ? 1 : 0;
  }
  EXPECT_GT(textured, 0);  // .\SpiderTex.jpg and the others, '\' read as '/'
}

TEST(ModelMaterial, MissingTextureWarnsOnceAndDrawsTheChecker) {
  const fs::path file = kPbrAssets / "missing_texture.gltf";
  const auto model = load_model(file, kLoc);
  ASSERT_EQ(model->warnings.size(), 1u);
  EXPECT_EQ(model->warnings.front(),
            "model '" + file.string() + "', material 'Texture': texture '" +
                (kPbrAssets / "no_such_texture.png").string() + "' cannot be read: no such file");
  const render::Material& m = first_material(*model);
  ASSERT_TRUE(m.base_color_texture);
  const image::Image& checker = *m.base_color_texture.image;
  // Magenta at the top-left square, black in the next one.
  EXPECT_EQ(checker.pixels[0], 255);
  EXPECT_EQ(checker.pixels[1], 0);
  EXPECT_EQ(checker.pixels[2], 255);
  const std::size_t next_square = 4 * 8;
  EXPECT_EQ(checker.pixels[next_square + 0], 0);
  EXPECT_EQ(checker.pixels[next_square + 2], 0);
  EXPECT_EQ(m.base_color, Eigen::Vector3f::Ones());
}

TEST(ModelMaterial, ClassicOpacityMakesTheItemTranslucent) {
  const auto model = load_model(kAssimp / "3DS/cubes_with_alpha.3DS", kLoc);
  int translucent = 0;
  for (const ModelPart& p : model->parts) {
    if (p.material.translucent()) {
      ++translucent;
      EXPECT_FLOAT_EQ(p.material.opacity, 0.83f);  // the material 'Transparent'
    }
  }
  EXPECT_GT(translucent, 0);
}

TEST(ModelMaterial, AlphaModesAndCutoffAreRead) {
  const auto model = load_model(kPbrAssets / "alpha_modes.gltf", kLoc);
  std::map<std::string, const render::Material*> by_mesh;
  for (const ModelPart& p : model->parts) by_mesh[p.mesh->name] = &p.material;
  ASSERT_EQ(by_mesh.size(), 4u);
  EXPECT_EQ(by_mesh["opaque"]->alpha_mode, render::AlphaMode::opaque);
  EXPECT_EQ(by_mesh["mask"]->alpha_mode, render::AlphaMode::mask);
  EXPECT_EQ(by_mesh["mask"]->alpha_cutoff, 0.5f);
  EXPECT_EQ(by_mesh["blend"]->alpha_mode, render::AlphaMode::blend);
  EXPECT_TRUE(by_mesh["blend"]->translucent());
  EXPECT_FALSE(by_mesh["mask"]->translucent());
  EXPECT_TRUE(by_mesh["blend"]->double_sided);
}

}  // namespace
}  // namespace quatcam::model::test
