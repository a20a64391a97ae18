// Spot lights, ranges and the lights of model files (docs/lighting.md).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "image/environment_map.h"
#include "model/model.h"
#include "scene/detail/lights.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"
#include "test_paths.h"

namespace {

using quatcam::render::Light;
using namespace quatcam::scene;
using quatcam::scene::test::expect_scene_error;
using quatcam::scene::test::expect_near_vector;
using quatcam::scene::test::parse;
namespace fs = std::filesystem;

const fs::path kLightsDir = fs::path(quatcam::test::kAssetsDir) / "golden/lights";
constexpr double kDeg = std::numbers::pi / 180.0;

constexpr double kTolerance = 1e-6;

TEST(SceneLights, SpotLightWithATargetAndARangeIsRead) {
  const Scene scene = parse(
      "lights:\n"
      "  - {type: spot, position: [0, 2, 0], target: [0, 0, 2], inner_cone_deg: 10, outer_cone_deg: 25, range: 5,\n"
      "     intensity: 7}\n"
      "  - {type: spot, position: [1, 1, 1], direction: [0, -3, 0]}\n"
      "  - {type: point, position: [0, 1, 0], range: 0.5}\n");
  ASSERT_EQ(scene.lights.size(), 3u);
  const Light& a = scene.lights[0];
  EXPECT_EQ(a.type, Light::Type::spot);
  expect_near_vector(a.position_world, Eigen::Vector3d(0, 2, 0), kTolerance);
  expect_near_vector(a.direction_world, Eigen::Vector3d(0, -2, 2).normalized(), kTolerance);
  EXPECT_FLOAT_EQ(a.inner_cone_rad, static_cast<float>(10 * kDeg));
  EXPECT_FLOAT_EQ(a.outer_cone_rad, static_cast<float>(25 * kDeg));
  EXPECT_EQ(a.range_m, 5.0f);
  EXPECT_EQ(a.intensity, 7.0f);
  const Light& b = scene.lights[1];
  expect_near_vector(b.direction_world, Eigen::Vector3d(0, -1, 0), kTolerance);
  EXPECT_EQ(b.inner_cone_rad, 0.0f);  // glTF's defaults: 0 and 45 degrees
  EXPECT_FLOAT_EQ(b.outer_cone_rad, static_cast<float>(45 * kDeg));
  EXPECT_EQ(b.range_m, 0.0f);  // unlimited
  EXPECT_EQ(scene.lights[2].range_m, 0.5f);
}

TEST(SceneLights, BadSpotAndRangeValuesAreErrorsAtTheValue) {
  expect_scene_error("lights: [{type: spot, position: [0, 1, 0], direction: [0, -1, 0], inner_cone_deg: 30, outer_cone_deg: 20}]\n",
                     1, 83, "inner_cone_deg must be at least 0 and less than outer_cone_deg (20), got 30");
  expect_scene_error("lights: [{type: spot, position: [0, 1, 0], direction: [0, -1, 0], outer_cone_deg: 95}]\n",
                     1, 83, "outer_cone_deg must be more than 0 and at most 90");
  expect_scene_error("lights: [{type: point, position: [0, 1, 0], range: -2}]\n", 1, 52,
                     "range must be a positive distance in metres, got -2");
  expect_scene_error("lights: [{type: directional, direction: [0, -1, 0], range: 2}]\n", 1, 60,
                     "range is a point or spot light's key; this light is directional");
  expect_scene_error("lights: [{type: point, position: [0, 1, 0], outer_cone_deg: 20}]\n", 1, 61,
                     "outer_cone_deg is a spot light's key; this light is point");
  expect_scene_error("lights: [{type: spot, position: [0, 1, 0]}]\n", 1, 10,
                     "a spot light needs a direction (of travel) or a target");
  expect_scene_error("lights: [{type: spot, position: [0, 1, 0], direction: [0, -1, 0], target: [0, 0, 0]}]\n", 1, 75,
                     "a spot light has a direction or a target, not both");
  expect_scene_error("lights: [{type: spot, position: [0, 1, 0], target: [0, 1, 0]}]\n", 1, 52,
                     "target must differ from the light's position");
  expect_scene_error("lights: [{type: sopt, position: [0, 1, 0]}]\n", 1, 17, "did you mean 'spot'?");
}

TEST(SceneLights, ShadowKeysOfLightsAndOfTheRenderAreRead) {
  const Scene scene = parse(
      "render: {shadows: false, shadow_map_size: 512, shadow_cascades: 3}\n"
      "lights:\n"
      "  - {type: directional, direction: [0, -1, 0]}\n"
      "  - {type: spot, position: [0, 2, 0], target: [0, 0, 0], shadows: false}\n"
      "  - {type: point, position: [0, 2, 0]}\n"
      "  - {type: point, position: [0, 2, 0], shadows: false}\n");
  EXPECT_FALSE(scene.render.shadows.enabled);
  EXPECT_EQ(scene.render.shadows.map_size, 512);
  EXPECT_EQ(scene.render.shadows.cascades, 3);
  EXPECT_EQ(parse("render: {shadow_cascades: auto}\n").render.shadows.cascades, 0);
  ASSERT_EQ(scene.lights.size(), 4u);
  EXPECT_TRUE(scene.lights[0].casts_shadow);   // directional and spot lights cast by default
  EXPECT_FALSE(scene.lights[1].casts_shadow);
  EXPECT_FALSE(scene.lights[2].casts_shadow);  // point lights never do
  EXPECT_FALSE(scene.lights[3].casts_shadow);
  const Scene defaults = parse("lights: [{type: spot, position: [0, 2, 0], target: [0, 0, 0]}]\n");
  EXPECT_TRUE(defaults.render.shadows.enabled);
  EXPECT_EQ(defaults.render.shadows.map_size, 2048);
  EXPECT_EQ(defaults.render.shadows.cascades, 0);  // auto
  EXPECT_TRUE(defaults.lights[0].casts_shadow);
  // The draw list carries the scene's setting; the default rig (no lights) casts none.
  const Scene rig = parse("objects: [{primitive: cube}]\n");
  const quatcam::render::DrawList list = build_draw_list(rig, poses_at(rig, 0.0), 64, 48);
  EXPECT_TRUE(list.shadows.enabled);
  ASSERT_FALSE(list.lights.empty());
  for (const Light& light : list.lights) EXPECT_FALSE(light.casts_shadow);
}

TEST(SceneLights, BadShadowKeysAreErrorsAtTheValue) {
  expect_scene_error("lights: [{type: point, position: [0, 1, 0], shadows: true}]\n", 1, 54,
                     "a point light casts no shadow (shadow maps are drawn for directional and spot lights)");
  expect_scene_error("lights: [{type: ambient, shadows: true}]\n", 1, 35, "an ambient light casts no shadow");
  expect_scene_error("lights: [{type: directional, direction: [0, -1, 0], shadows: 2}]\n", 1, 62, "shadows");
  expect_scene_error("render: {shadow_map_size: 1000}\n", 1, 27,
                     "shadow_map_size must be a power of two from 64 to 8192 (texels per side), got 1000");
  expect_scene_error("render: {shadow_map_size: 16384}\n", 1, 27, "got 16384");
  expect_scene_error("render: {shadows: maybe}\n", 1, 19, "shadows");
  expect_scene_error("render: {shadow_cascades: 5}\n", 1, 27,
                     "shadow_cascades must be auto or an integer from 1 to 4 (maps per directional light), got '5'");
  expect_scene_error("render: {shadow_cascades: many}\n", 1, 27, "got 'many'");
  expect_scene_error("render: {shadow_cascades: 0}\n", 1, 27, "got '0'");
}

TEST(SceneLights, GltfLightsFollowTheirNodesAndTheModelsAnimation) {
  const Scene scene = load_scene(kLightsDir / "model_lights.yaml");
  const quatcam::model::Model& model = *scene.models.begin()->second;
  ASSERT_EQ(model.lights.size(), 2u);
  EXPECT_EQ(model.lights[0].name, "spot");  // the light's own name, not its node's (assimp's)
  EXPECT_EQ(model.lights[1].name, "bulb");
  for (const double t : {0.0, 0.5}) {
    const std::vector<Light> lights = detail::scene_lights(scene, poses_at(scene, t));
    ASSERT_EQ(lights.size(), 2u);
    const Light& spot = lights[0];
    EXPECT_EQ(spot.type, Light::Type::spot);
    expect_near_vector(spot.position_world, Eigen::Vector3d(-0.6, 2.0, 0.2), kTolerance);
    expect_near_vector(spot.direction_world, Eigen::Vector3d(0, -1, 0), kTolerance);  // the node turns its -Z straight down
    EXPECT_NEAR(spot.inner_cone_rad, 20 * kDeg, 1e-6);
    EXPECT_NEAR(spot.outer_cone_rad, 30 * kDeg, 1e-6);
    EXPECT_FLOAT_EQ(spot.intensity, 12.0f);
    EXPECT_LT((spot.color - Eigen::Vector3f(1.0f, 0.85f, 0.6f)).norm(), 1e-6f);
    const Light& bulb = lights[1];
    EXPECT_EQ(bulb.type, Light::Type::point);
    expect_near_vector(bulb.position_world, Eigen::Vector3d(-1.0 + 2.0 * (t / 1.0), 0.6, -1.2), kTolerance);  // 'slide': x from -1 to +1 in 1 s
    EXPECT_EQ(bulb.range_m, 2.0f);  // from the file: assimp 5.2.5 drops it
  }
  // No scene lights: the model's lights replace the default rig.
  EXPECT_EQ(build_draw_list(scene, poses_at(scene, 0.0), 160, 120).lights.size(), 2u);
}

TEST(SceneLights, ModelLightsMoveWithTheObjectAndAddToTheScenesLights) {
  const std::string model = (kLightsDir / "model_lights.gltf").string();
  const Scene scene = parse_scene(
      "lights: [{type: ambient, intensity: 0.1}]\n"
      "objects:\n"
      "  - {model: '" + model + "', position: [1, 0, 0], orientation: {axis: [0, 0, 1], angle_deg: 90}, scale: 2}\n",
      "scene.yaml");
  const std::vector<Light> lights = detail::scene_lights(scene, poses_at(scene, 0.0));
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_EQ(lights[0].type, Light::Type::ambient);
  // Rotated 90 degrees about Z and scaled 2: (x, y, z) -> (1 - 2y, 2x, 2z); down turns to +X.
  expect_near_vector(lights[1].position_world, Eigen::Vector3d(1.0 - 4.0, -1.2, 0.4), kTolerance);
  expect_near_vector(lights[1].direction_world, Eigen::Vector3d(1, 0, 0), kTolerance);
}

TEST(SceneLights, LightsFalseLeavesAModelsLightsOut) {
  const std::string model = (kLightsDir / "model_lights.gltf").string();
  const Scene scene = parse_scene("objects:\n  - {model: '" + model + "', lights: false}\n", "scene.yaml");
  EXPECT_TRUE(detail::scene_lights(scene, poses_at(scene, 0.0)).empty());
  EXPECT_EQ(build_draw_list(scene, poses_at(scene, 0.0), 160, 120).lights.size(), 4u);  // the default rig
  expect_scene_error("objects:\n  - {primitive: cube, lights: false}\n", 2, 31,
                     "lights: says whether a model's own lights are used; this object has no model");
}

TEST(SceneLights, TooManyLightsWithTheModelsIsAnErrorAtTheModel) {
  std::string text = "lights:\n";
  for (int i = 0; i < 15; ++i) text += "  - {type: ambient, intensity: 0.01}\n";
  text += "objects:\n  - {model: '" + (kLightsDir / "model_lights.gltf").string() + "'}\n";
  expect_scene_error(text, 18, 13, "make 17; at most 16 are supported (`lights: false`");
}

TEST(ModelLights, ColladaLightsArePlacedAtTheirNodes) {
  // lights.dae (Blender, Z up): a point 'Lamp' at (0, 1, 1), a 'Sun', a 'Spot' (falloff_angle 45),
  // a 'Hemi' (ambient) and an 'Area' lamp exported as a point light.
  const auto model = quatcam::model::load_model(fs::path(quatcam::test::kAssimpModelsDir) / "Collada/lights.dae",
                                                quatcam::SourceLoc{"scene.yaml", 1, 1});
  ASSERT_EQ(model->lights.size(), 5u);
  EXPECT_EQ(model->lights[0].name, "Lamp");
  EXPECT_EQ(model->lights[0].light.type, Light::Type::point);
  EXPECT_EQ(model->lights[1].light.type, Light::Type::directional);
  EXPECT_EQ(model->lights[3].light.type, Light::Type::ambient);
  const quatcam::model::ModelLight& spot = model->lights[2];
  EXPECT_EQ(spot.light.type, Light::Type::spot);
  EXPECT_NEAR(spot.light.inner_cone_rad, 45 * kDeg, 1e-5);
  EXPECT_NEAR(spot.light.outer_cone_rad, 90 * kDeg, 1e-5);  // assimp's 135 degrees, clamped
  EXPECT_EQ(model->nodes[model->lights[0].node].name, "Lamp");
}

// Environment light (docs/lighting.md "Environment light").
TEST(SceneEnvironment, FileIsReadRelativeToTheSceneAndLeavesOutTheDefaultRig) {
  const fs::path file = fs::path(quatcam::test::kAssetsDir) / "golden/environment/scene.yaml";
  const Scene scene = parse_scene(
      "environment: {file: ../../environments/sky.hdr, intensity: 2, rotation_deg: 90, background: false}\n"
      "objects:\n  - {primitive: sphere}\n", file);
  EXPECT_TRUE(scene.environment.enabled);
  EXPECT_NEAR(scene.environment.rotation_rad, std::numbers::pi / 2, 1e-6);
  EXPECT_GT(scene.environment.irradiance_sh[0].x(), 0.0f);
  EXPECT_TRUE(build_draw_list(scene, poses_at(scene, 0.0), 160, 120).lights.empty());
  EXPECT_TRUE(build_draw_list(scene, poses_at(scene, 0.0), 160, 120).environment.enabled);
  const Scene doubled = parse_scene("environment: {file: ../../environments/sky.hdr, intensity: 4}\n", file);
  expect_near_vector(doubled.environment.irradiance_sh[2], 2.0f * scene.environment.irradiance_sh[2], 1e-5);
}

TEST(SceneEnvironment, ColorIsAUniformEnvironmentInLinearRgb) {
  const Scene scene = parse("environment: {color: [0.5, 0.25, 1]}\n");
  const Eigen::Vector3f expected = quatcam::image::uniform_irradiance_sh9(Eigen::Vector3f(0.5f, 0.25f, 1.0f))[0];
  expect_near_vector(scene.environment.irradiance_sh[0], expected, 1e-5);
  EXPECT_FALSE(parse("objects: []\n").environment.enabled);
}

TEST(SceneEnvironment, BackgroundAndBlurAreReadAndTheMapIsPrefilteredTimesTheIntensity) {
  const Scene scene = parse("environment: {color: [0.5, 0.25, 1], intensity: 2, background: true, background_blur: 0.25}\n");
  EXPECT_TRUE(scene.environment.background);
  EXPECT_FLOAT_EQ(scene.environment.background_blur, 0.25f);
  ASSERT_TRUE(scene.environment.specular);
  ASSERT_GT(scene.environment.specular->size(), 1u);
  const quatcam::image::RadianceMap& roughest = scene.environment.specular->back();
  EXPECT_NEAR(roughest.rgb[0], 1.0f, 1e-5f);
  EXPECT_NEAR(roughest.rgb[1], 0.5f, 1e-5f);
  EXPECT_NEAR(roughest.rgb[2], 2.0f, 1e-5f);
  const Scene plain = parse("environment: {color: [1, 1, 1]}\n");
  EXPECT_FALSE(plain.environment.background);
  EXPECT_FLOAT_EQ(plain.environment.background_blur, 0.0f);
}

TEST(SceneEnvironment, BadEnvironmentsAreErrorsAtTheirValue) {
  expect_scene_error("environment: {intensity: 1}\n", 1, 14, "needs a file");
  expect_scene_error("environment: {file: a.hdr, color: [1, 1, 1]}\n", 1, 14, "one of them");
  expect_scene_error("environment: {file: no_such_sky.hdr}\n", 1, 21, "cannot read environment 'no_such_sky.hdr'");
  expect_scene_error("environment: {color: [1, -1, 1]}\n", 1, 22, "must not be negative");
  expect_scene_error("environment: {color: [1, 1, 1], intensity: -2}\n", 1, 44, "intensity must not be negative");
  expect_scene_error("environment: {color: [1, 1, 1], background: yes please}\n", 1, 45, "expected true or false for background");
  expect_scene_error("environment: {color: [1, 1, 1], background_blur: 1.5}\n", 1, 50, "background_blur must be within 0…1");
  expect_scene_error("environment: {color: [1, 1, 1], background_blur: -0.1}\n", 1, 50, "background_blur must be within 0…1");
  expect_scene_error("render: {background: transparent}\nenvironment: {color: [1, 1, 1], background: true}\n", 2, 45,
                     "transparent render background");
  expect_scene_error("environment: {colour: [1, 1, 1]}\n", 1, 15, "colour");
}

}  // namespace
