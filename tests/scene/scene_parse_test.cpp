// The scene document: defaults, every key, JSON input, every error with file:line:column, and
// what the parsed scene turns into (camera intrinsics, the draw list of a frame).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

#include "image/color.h"
#include "math/quaternion.h"
#include "math/rotation.h"
#include "render/draw_list.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"

namespace quatcam::scene::test {
namespace {

// Colours are floats: sRGB to linear in float against the same formula in double differs by a
// few float ulps (values <= 1, ulp 6e-8).
constexpr double kColorTolerance = 1e-6;
// Values typed in the scene and carried through at most one product in double.
constexpr double kExact = 1e-12;

/// sRGB to linear, IEC 61966-2-1, in double: the reference for the library's float version.
double srgb_to_linear_reference(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
Eigen::Vector3d srgb_to_linear_reference(double r, double g, double b) {
  return {srgb_to_linear_reference(r), srgb_to_linear_reference(g), srgb_to_linear_reference(b)};
}

// ---- defaults and every key --------------------------------------------------------------------

TEST(SceneParse, EmptyMappingGivesTheDocumentedDefaults) {
  const Scene scene = parse("{}");
  EXPECT_EQ(scene.file, kSceneFile);
  EXPECT_EQ(scene.render.width, 640);
  EXPECT_EQ(scene.render.height, 480);
  EXPECT_EQ(scene.render.samples, 4);
  EXPECT_EQ(scene.render.fps, 24.0);
  EXPECT_FALSE(scene.render.duration_s.has_value());
  EXPECT_FALSE(scene.render.transparent);
  // '#1a1a20' in linear RGB.
  expect_near_vector(scene.render.background,
                     srgb_to_linear_reference(0x1a / 255.0, 0x1a / 255.0, 0x20 / 255.0), kColorTolerance);
  ASSERT_TRUE(scene.camera.fov_y_deg.has_value());
  EXPECT_EQ(*scene.camera.fov_y_deg, 45.0);
  EXPECT_FALSE(scene.camera.intrinsics.has_value());
  EXPECT_EQ(scene.camera.near_m, 0.1);
  EXPECT_EQ(scene.camera.far_m, 100.0);
  EXPECT_EQ(scene.camera.world_from_camera.translation, Eigen::Vector3d(0, 0, 5));
  expect_same_rotation(scene.camera.world_from_camera.rotation, Eigen::Quaterniond::Identity(), 0.0);
  EXPECT_TRUE(scene.objects.empty());
  EXPECT_TRUE(scene.lights.empty());
  EXPECT_TRUE(scene.models.empty());
}

TEST(SceneParse, CameraWithoutPoseSitsAtTheOrigin) {
  // Only a scene without a camera section gets the default [0, 0, 5]; a camera section without
  // a position is at the origin, with fov 45 unless it says otherwise.
  const Scene scene = parse("camera: {near: 0.5}\n");
  EXPECT_EQ(*scene.camera.fov_y_deg, 45.0);
  EXPECT_EQ(scene.camera.near_m, 0.5);
  EXPECT_EQ(scene.camera.world_from_camera.translation, Eigen::Vector3d::Zero());
}

TEST(SceneParse, EveryRenderKeyIsRead) {
  const Scene scene = parse(
      "render:\n"
      "  width: 320\n"
      "  height: 200\n"
      "  samples: 1\n"
      "  background: '#ff8000'\n"
      "  fps: 30\n"
      "  duration: 2.5\n");
  EXPECT_EQ(scene.render.width, 320);
  EXPECT_EQ(scene.render.height, 200);
  EXPECT_EQ(scene.render.samples, 1);
  EXPECT_EQ(scene.render.fps, 30.0);
  ASSERT_TRUE(scene.render.duration_s.has_value());
  EXPECT_EQ(*scene.render.duration_s, 2.5);
  EXPECT_FALSE(scene.render.transparent);
  expect_near_vector(scene.render.background, srgb_to_linear_reference(1.0, 128 / 255.0, 0.0),
                     kColorTolerance);
  // The locations of the sizes are kept for limits checked later (GL_MAX_SAMPLES).
  EXPECT_EQ(scene.render.width_loc.line, 2);
  EXPECT_EQ(scene.render.width_loc.column, 10);
  EXPECT_EQ(scene.render.height_loc.line, 3);
  EXPECT_EQ(scene.render.samples_loc.line, 4);
  EXPECT_EQ(scene.render.samples_loc.column, 12);
  EXPECT_EQ(scene.render.samples_loc.file, kSceneFile);
}

TEST(SceneParse, TransparentBackgroundGivesRgba) {
  const Scene scene = parse("render: {background: transparent}\n");
  EXPECT_TRUE(scene.render.transparent);
}

TEST(SceneParse, HexColourIsSrgbConvertedToLinear) {
  const Scene scene = parse(
      "objects:\n"
      "  - {primitive: cube, material: {color: '#D9b38C'}}\n");
  const auto& color = scene.objects.at(0).material.base_color;
  ASSERT_TRUE(color.has_value());
  expect_near_vector(*color, srgb_to_linear_reference(0xd9 / 255.0, 0xb3 / 255.0, 0x8c / 255.0),
                     kColorTolerance);
}

TEST(SceneParse, ListColourIsSrgbConvertedToLinearOnBothBranches) {
  // 0.02 is on the linear branch (<= 0.04045), the others on the power branch; 0 and 1 are fixed.
  const Scene scene = parse(
      "render: {background: [0.02, 0.5, 1]}\n"
      "objects:\n"
      "  - {primitive: cube, material: {color: [0, 0.04045, 0.75]}}\n");
  expect_near_vector(scene.render.background, srgb_to_linear_reference(0.02, 0.5, 1.0), kColorTolerance);
  EXPECT_EQ(scene.render.background[2], 1.0f);
  expect_near_vector(*scene.objects.at(0).material.base_color,
                     srgb_to_linear_reference(0.0, 0.04045, 0.75), kColorTolerance);
  EXPECT_EQ((*scene.objects.at(0).material.base_color)[0], 0.0f);
}

TEST(SceneParse, SrgbToLinearFollowsIec61966) {
  for (const float c : {0.0f, 0.01f, 0.04045f, 0.04046f, 0.2f, 0.5f, 0.9f, 1.0f}) {
    SCOPED_TRACE(c);
    const Eigen::Vector3f linear = image::srgb_to_linear(Eigen::Vector3f(c, c, c));
    EXPECT_NEAR(linear[0], srgb_to_linear_reference(c), kColorTolerance);
  }
}

TEST(SceneParse, CameraKeysAreRead) {
  const Scene scene = parse(
      "camera:\n"
      "  fov_y_deg: 60\n"
      "  near: 0.25\n"
      "  far: 40\n"
      "  position: [1, 2, 3]\n"
      "  orientation: {axis: [0, 1, 0], angle_deg: 90}\n");
  EXPECT_EQ(*scene.camera.fov_y_deg, 60.0);
  EXPECT_EQ(scene.camera.near_m, 0.25);
  EXPECT_EQ(scene.camera.far_m, 40.0);
  EXPECT_EQ(scene.camera.world_from_camera.translation, Eigen::Vector3d(1, 2, 3));
  expect_same_rotation(scene.camera.world_from_camera.rotation,
                       math::from_axis_angle(Eigen::Vector3d::UnitY(), std::numbers::pi / 2), kExact);
}

TEST(SceneParse, ExplicitIntrinsicsAreRead) {
  const Scene scene = parse("camera: {intrinsics: {fx: 500, fy: 510, cx: 319.5, cy: 240.25}}\n");
  EXPECT_FALSE(scene.camera.fov_y_deg.has_value());
  ASSERT_TRUE(scene.camera.intrinsics.has_value());
  EXPECT_EQ(scene.camera.intrinsics->fx, 500.0);
  EXPECT_EQ(scene.camera.intrinsics->fy, 510.0);
  EXPECT_EQ(scene.camera.intrinsics->cx, 319.5);
  EXPECT_EQ(scene.camera.intrinsics->cy, 240.25);
}

TEST(SceneParse, ObjectKeysAreRead) {
  const Scene scene = parse(
      "objects:\n"
      "  - name: box\n"
      "    primitive: cube\n"
      "    position: [1, -2, 0.5]\n"
      "    orientation: {axis: [1, 0, 0], angle_deg: 30}\n"
      "    scale: 2\n"
      "  - primitive: sphere\n"
      "    scale: [1, 2, 3]\n"
      "  - {primitive: cylinder}\n"
      "  - {primitive: cone}\n"
      "  - {primitive: plane}\n");
  ASSERT_EQ(scene.objects.size(), 5u);
  const ObjectSpec& box = scene.objects[0];
  EXPECT_EQ(box.name, "box");
  ASSERT_TRUE(std::holds_alternative<Primitive>(box.source));
  EXPECT_EQ(std::get<Primitive>(box.source), Primitive::cube);
  EXPECT_EQ(box.parent_from_object.translation, Eigen::Vector3d(1, -2, 0.5));
  expect_same_rotation(box.parent_from_object.rotation,
                       math::from_axis_angle(Eigen::Vector3d::UnitX(), std::numbers::pi / 6), kExact);
  EXPECT_EQ(box.scale, Eigen::Vector3d(2, 2, 2));  // a number scales all three axes
  EXPECT_EQ(box.loc.line, 2);
  EXPECT_EQ(box.loc.column, 5);
  EXPECT_FALSE(box.material.base_color || box.material.roughness || box.material.metallic ||
               box.material.unlit);
  // Unnamed objects are named by their index.
  EXPECT_EQ(scene.objects[1].name, "object_1");
  EXPECT_EQ(std::get<Primitive>(scene.objects[1].source), Primitive::sphere);
  EXPECT_EQ(scene.objects[1].scale, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(scene.objects[1].parent_from_object.translation, Eigen::Vector3d::Zero());
  expect_same_rotation(scene.objects[1].parent_from_object.rotation, Eigen::Quaterniond::Identity(), 0.0);
  EXPECT_EQ(std::get<Primitive>(scene.objects[2].source), Primitive::cylinder);
  EXPECT_EQ(std::get<Primitive>(scene.objects[3].source), Primitive::cone);
  EXPECT_EQ(std::get<Primitive>(scene.objects[4].source), Primitive::plane);
}

TEST(SceneParse, MaterialOverrideKeepsOnlyTheGivenFields) {
  const Scene scene = parse(
      "objects:\n"
      "  - primitive: cube\n"
      "    material: {color: [1, 1, 1], roughness: 0.25, metallic: 1, unlit: true}\n"
      "  - primitive: cube\n"
      "    name: partial\n"
      "    material: {roughness: 0.75}\n");
  const MaterialOverride& all = scene.objects.at(0).material;
  ASSERT_TRUE(all.base_color && all.roughness && all.metallic && all.unlit);
  EXPECT_EQ(*all.base_color, Eigen::Vector3f(1, 1, 1));
  EXPECT_EQ(*all.roughness, 0.25f);
  EXPECT_EQ(*all.metallic, 1.0f);
  EXPECT_TRUE(*all.unlit);
  const MaterialOverride& partial = scene.objects.at(1).material;
  EXPECT_FALSE(partial.base_color.has_value());
  ASSERT_TRUE(partial.roughness.has_value());
  EXPECT_EQ(*partial.roughness, 0.75f);
  EXPECT_FALSE(partial.metallic.has_value());
  EXPECT_FALSE(partial.unlit.has_value());
}

TEST(SceneParse, LightsOfEachTypeAreRead) {
  const Scene scene = parse(
      "lights:\n"
      "  - {type: directional, direction: [0, -2, 0], color: '#ffffff', intensity: 3}\n"
      "  - {type: point, position: [1, 2, 3], color: [1, 0.5, 0], intensity: 20}\n"
      "  - {type: ambient, intensity: 0.1}\n");
  ASSERT_EQ(scene.lights.size(), 3u);
  const render::Light& sun = scene.lights[0];
  EXPECT_EQ(sun.type, render::Light::Type::directional);
  EXPECT_EQ(sun.direction_world, Eigen::Vector3d(0, -1, 0));  // normalised
  EXPECT_EQ(sun.color, Eigen::Vector3f(1, 1, 1));
  EXPECT_EQ(sun.intensity, 3.0f);
  const render::Light& lamp = scene.lights[1];
  EXPECT_EQ(lamp.type, render::Light::Type::point);
  EXPECT_EQ(lamp.position_world, Eigen::Vector3d(1, 2, 3));
  expect_near_vector(lamp.color, srgb_to_linear_reference(1.0, 0.5, 0.0), kColorTolerance);
  EXPECT_EQ(lamp.intensity, 20.0f);
  const render::Light& fill = scene.lights[2];
  EXPECT_EQ(fill.type, render::Light::Type::ambient);
  EXPECT_EQ(fill.color, Eigen::Vector3f(1, 1, 1));  // white unless given
  EXPECT_FLOAT_EQ(fill.intensity, 0.1f);
}

TEST(SceneParse, DirectionalLightDirectionIsNormalised) {
  const Scene scene = parse("lights: [{type: directional, direction: [-1, -2, -1]}]\n");
  expect_near_vector(scene.lights.at(0).direction_world, Eigen::Vector3d(-1, -2, -1).normalized(), kExact);
  EXPECT_EQ(scene.lights.at(0).intensity, 1.0f);
}

void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.render.width, b.render.width);
  EXPECT_EQ(a.render.height, b.render.height);
  EXPECT_EQ(a.render.samples, b.render.samples);
  EXPECT_EQ(a.render.background, b.render.background);
  EXPECT_EQ(a.render.transparent, b.render.transparent);
  EXPECT_EQ(a.render.fps, b.render.fps);
  EXPECT_EQ(a.render.duration_s, b.render.duration_s);
  EXPECT_EQ(a.camera.fov_y_deg, b.camera.fov_y_deg);
  EXPECT_EQ(a.camera.near_m, b.camera.near_m);
  EXPECT_EQ(a.camera.far_m, b.camera.far_m);
  EXPECT_EQ(a.camera.world_from_camera.translation, b.camera.world_from_camera.translation);
  EXPECT_EQ(a.camera.world_from_camera.rotation.coeffs(), b.camera.world_from_camera.rotation.coeffs());
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(a.objects[i].name, b.objects[i].name);
    EXPECT_EQ(a.objects[i].source, b.objects[i].source);
    EXPECT_EQ(a.objects[i].parent_from_object.translation, b.objects[i].parent_from_object.translation);
    EXPECT_EQ(a.objects[i].parent_from_object.rotation.coeffs(), b.objects[i].parent_from_object.rotation.coeffs());
    EXPECT_EQ(a.objects[i].scale, b.objects[i].scale);
    EXPECT_EQ(a.objects[i].material.base_color, b.objects[i].material.base_color);
    EXPECT_EQ(a.objects[i].material.roughness, b.objects[i].material.roughness);
    EXPECT_EQ(a.objects[i].material.metallic, b.objects[i].material.metallic);
    EXPECT_EQ(a.objects[i].material.unlit, b.objects[i].material.unlit);
  }
  ASSERT_EQ(a.lights.size(), b.lights.size());
  for (std::size_t i = 0; i < a.lights.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(a.lights[i].type, b.lights[i].type);
    EXPECT_EQ(a.lights[i].direction_world, b.lights[i].direction_world);
    EXPECT_EQ(a.lights[i].position_world, b.lights[i].position_world);
    EXPECT_EQ(a.lights[i].color, b.lights[i].color);
    EXPECT_EQ(a.lights[i].intensity, b.lights[i].intensity);
  }
}

TEST(SceneParse, JsonInputParsesLikeTheSameYaml) {
  const Scene yaml = parse(
      "render:\n"
      "  width: 800\n"
      "  height: 600\n"
      "  samples: 2\n"
      "  background: '#203040'\n"
      "  fps: 25\n"
      "  duration: 1.5\n"
      "camera:\n"
      "  fov_y_deg: 50\n"
      "  near: 0.2\n"
      "  far: 50\n"
      "  position: [0, 1, 5]\n"
      "  orientation: {look_at: [0, 0, 0], up: [0, 1, 0]}\n"
      "objects:\n"
      "  - name: box\n"
      "    primitive: cube\n"
      "    position: [0.5, 0, 0]\n"
      "    orientation: {euler_deg: [10, 20, 30], order: ZYX}\n"
      "    scale: [1, 2, 1]\n"
      "    material: {color: '#d9b38c', roughness: 0.5, metallic: 0.0, unlit: false}\n"
      "  - name: ball\n"
      "    primitive: sphere\n"
      "    orientation: {wxyz: [0.5, 0.5, 0.5, 0.5]}\n"
      "lights:\n"
      "  - {type: directional, direction: [-1, -2, -1], color: '#ffffff', intensity: 3.0}\n"
      "  - {type: ambient, intensity: 0.2}\n");
  const Scene json = parse(R"({
    "render": {"width": 800, "height": 600, "samples": 2, "background": "#203040",
               "fps": 25, "duration": 1.5},
    "camera": {"fov_y_deg": 50, "near": 0.2, "far": 50, "position": [0, 1, 5],
               "orientation": {"look_at": [0, 0, 0], "up": [0, 1, 0]}},
    "objects": [
      {"name": "box", "primitive": "cube", "position": [0.5, 0, 0],
       "orientation": {"euler_deg": [10, 20, 30], "order": "ZYX"}, "scale": [1, 2, 1],
       "material": {"color": "#d9b38c", "roughness": 0.5, "metallic": 0.0, "unlit": false}},
      {"name": "ball", "primitive": "sphere", "orientation": {"wxyz": [0.5, 0.5, 0.5, 0.5]}}
    ],
    "lights": [
      {"type": "directional", "direction": [-1, -2, -1], "color": "#ffffff", "intensity": 3.0},
      {"type": "ambient", "intensity": 0.2}
    ]
  })");
  expect_same_scene(json, yaml);
  EXPECT_EQ(json.render.width, 800);
  EXPECT_EQ(json.objects.size(), 2u);
  EXPECT_EQ(json.lights.size(), 2u);
}

TEST(SceneParse, JsonErrorsHaveLineAndColumnToo) {
  expect_scene_error("{\n  \"render\": {\"width\": \"abc\"}\n}\n", 2, 23, "expected an integer for width");
}

// ---- errors ------------------------------------------------------------------------------------

TEST(SceneError, MalformedYamlNamesWhere) {
  // An unclosed flow sequence: yaml-cpp notices at the end of the document.
  expect_scene_error("render:\n  width: [640\n", 3, 1, "malformed YAML/JSON");
  // A tab cannot indent: yaml-cpp notices at the ':' after the tab-indented key.
  expect_scene_error("render:\n\twidth: 640\n", 2, 7, "malformed YAML/JSON: illegal map value");
}

TEST(SceneError, EmptyFileIsAnError) {
  expect_scene_error("", 1, 1, "scene file is empty");
  expect_scene_error("# only a comment\n", 1, 1, "scene file is empty");
}

TEST(SceneError, DocumentThatIsNoMappingIsAnError) {
  expect_scene_error("- render\n", 1, 1, "expected a mapping for the scene, got a sequence of 1");
}

TEST(SceneError, UnknownTopLevelKeySuggestsNearest) {
  expect_scene_error("render: {}\nobject:\n  - primitive: cube\n", 2, 1,
                     "unknown key 'object' in the scene (did you mean 'objects'?)");
}

TEST(SceneError, UnknownNestedKeySuggestsNearest) {
  expect_scene_error(
      "objects:\n"
      "  - primitive: cube\n"
      "    positon: [0, 0, 0]\n",
      3, 5, "unknown key 'positon' in object (did you mean 'position'?)");
  expect_scene_error("camera:\n  fov_deg: 40\n", 2, 3, "did you mean 'fov_y_deg'?");
  expect_scene_error("render: {width: 10, hieght: 10}\n", 1, 21, "did you mean 'height'?");
  expect_scene_error("lights: [{type: point, positon: [0, 0, 0]}]\n", 1, 24, "did you mean 'position'?");
  expect_scene_error_at("objects:\n  - {primitive: cube, material: {colour: [1, 1, 1]}}\n", "colour",
                        "unknown key 'colour' in material (did you mean 'color'?)");
}

TEST(SceneError, KeysFromOtherToolsGetADirectHint) {
  // `fov` is 2 edits from `far`: the alias table points at fov_y_deg instead.
  expect_scene_error("camera:\n  fov: 60\n", 2, 3,
                     "unknown key 'fov' in camera (did you mean 'fov_y_deg'? the vertical field of view in degrees)");
  expect_scene_error("camera:\n  fovy: 60\n", 2, 3, "did you mean 'fov_y_deg'?");
  expect_scene_error("objects:\n  - {primitive: cube, rotation: {w: 1, x: 0, y: 0, z: 0}}\n", 2, 23,
                     "unknown key 'rotation' in object (did you mean 'orientation'?)");
  expect_scene_error("objects:\n  - {primitive: cube, quaternion: [1, 0, 0, 0]}\n", 2, 23, "did you mean 'orientation'?");
  expect_scene_error("objects:\n  - {primitive: cube, pos: [0, 0, 0]}\n", 2, 23, "did you mean 'position'?");
  expect_scene_error("camera:\n  translation: [0, 0, 5]\n", 2, 3, "did you mean 'position'?");
  expect_scene_error("camera:\n  look_at: [0, 0, 0]\n", 2, 3, "did you mean orientation: {look_at: [x, y, z]}?");
  expect_scene_error("camera:\n  lookat: [0, 0, 0]\n", 2, 3, "did you mean orientation: {look_at: [x, y, z]}?");
  expect_scene_error("camera:\n  width: 640\n", 2, 3,
                     "unknown key 'width' in camera (the image size belongs to render: render: {width: ..., height: ...})");
}

TEST(SceneError, TopLevelKeyListNamesDiagrams) {
  expect_scene_error("banana: 1\n", 1, 1, "(expected one of: render, camera, objects, lights, environment, labels, diagrams, rig, cameras)");
}

TEST(SceneError, LabelMarkupIsCheckedWhenTheSceneIsReadAtTheLabel) {
  // A `_` before the end has no subscript: an error at the label's place, before any output.
  expect_scene_error_at("objects:\n  - {primitive: cube, label: 'v_'}\n", "'v_'", "label 'v_': ");
  // A glyph the label font lacks (U+4E00, a CJK ideograph: DejaVu Sans has none).
  expect_scene_error_at("labels:\n  - {text: \"a \\u4E00\", at: [0, 0, 0]}\n", "{text", "no glyph for U+4E00");
}

TEST(SceneError, FarOffUnknownKeyListsTheExpectedKeys) {
  expect_scene_error(
      "objects:\n"
      "  - primitive: cube\n"
      "    frobnicate: 1\n",
      3, 5,
      "unknown key 'frobnicate' in object (expected one of: name, model, primitive, position, "
      "orientation, scale, material, parent, keyframes, interpolation, euler_order, "
      "constant_speed, target, up, orbit, ");  // later issues append keys
  expect_scene_error("banana: 1\n", 1, 1, "(expected one of: render, camera, objects, lights");
}

TEST(SceneError, DuplicateKeyIsAnError) {
  expect_scene_error(
      "render:\n"
      "  width: 640\n"
      "  width: 320\n",
      3, 3, "duplicate key 'width' in render (first given at line 2)");
}

TEST(SceneError, WrongTypeIsAnError) {
  expect_scene_error("render:\n  width: \"abc\"\n", 2, 10, "expected an integer for width, got 'abc'");
  expect_scene_error("render:\n  width: 12.5\n", 2, 10, "expected an integer for width");
  expect_scene_error("objects:\n  - primitive: cube\n    position: 3\n", 3, 15,
                     "expected a sequence of 3 numbers for position, got '3'");
  expect_scene_error("objects:\n  - primitive: cube\n    position: [1, 2]\n", 3, 15,
                     "expected a sequence of 3 numbers for position, got a sequence of 2");
  expect_scene_error("objects:\n  - primitive: cube\n    position: [1, x, 2]\n", 3, 19,
                     "expected a number for position, got 'x'");
  expect_scene_error("render: [640, 480]\n", 1, 9, "expected a mapping for render, got a sequence of 2");
  expect_scene_error("objects: {primitive: cube}\n", 1, 10, "expected a sequence for objects, got a mapping");
  expect_scene_error_at("objects:\n  - {primitive: cube, material: {unlit: maybe}}\n", "maybe",
                        "expected true or false for unlit, got 'maybe'");
  expect_scene_error_at("objects:\n  - {primitive: cube, scale: [1, 2]}\n", "[1, 2]",
                        "expected a sequence of 3 numbers for scale");
}

TEST(SceneError, NonPositiveSizeIsAnError) {
  expect_scene_error("render:\n  width: 0\n", 2, 10, "width must be a positive number of pixels, got 0");
  expect_scene_error("render:\n  height: -480\n", 2, 11, "height must be a positive number of pixels, got -480");
}

TEST(SceneError, SizeAboveTheLimitIsAnError) {
  expect_scene_error("render:\n  width: 20000\n", 2, 10, "width 20000 exceeds the limit of 16384 pixels per side");
  expect_scene_error("render:\n  height: 16385\n", 2, 11, "exceeds the limit of 16384");
  // The limit itself is accepted.
  EXPECT_EQ(parse("render: {width: 16384}\n").render.width, 16384);
  expect_scene_error("render:\n  width: 99999999999\n", 2, 10, "width = 99999999999 is out of range");
}

TEST(SceneError, ZeroSamplesIsAnError) {
  expect_scene_error("render:\n  samples: 0\n", 2, 12, "samples must be at least 1, got 0");
}

TEST(SceneError, NonPositiveFpsOrDurationIsAnError) {
  expect_scene_error("render:\n  fps: 0\n", 2, 8, "fps must be positive, got 0");
  expect_scene_error("render:\n  duration: -1\n", 2, 13, "duration must be positive, got -1");
  expect_scene_error("render:\n  fps: .inf\n", 2, 8, "expected a finite number for fps");
}

TEST(SceneError, FieldOfViewOutsideTheOpenRangeIsAnError) {
  expect_scene_error("camera:\n  fov_y_deg: 0\n", 2, 14, "fov_y_deg must be between 0 and 180 (exclusive), got 0");
  expect_scene_error("camera:\n  fov_y_deg: 180\n", 2, 14, "fov_y_deg must be between 0 and 180 (exclusive), got 180");
  expect_scene_error("camera:\n  fov_y_deg: -10\n", 2, 14, "got -10");
}

TEST(SceneError, BothFovAndIntrinsicsIsAnError) {
  expect_scene_error(
      "camera:\n"
      "  fov_y_deg: 45\n"
      "  intrinsics: {fx: 500, fy: 500, cx: 319.5, cy: 239.5}\n",
      3, 15, "camera has both fov_y_deg and intrinsics");
}

TEST(SceneError, IncompleteIntrinsicsIsAnError) {
  expect_scene_error("camera:\n  intrinsics: {fx: 500, fy: 500, cx: 319.5}\n", 2, 15, "intrinsics needs 'cy'");
  expect_scene_error("camera:\n  intrinsics: {fx: 0, fy: 500, cx: 319.5, cy: 239.5}\n", 2, 20,
                     "fx must be positive, got 0");
}

TEST(SceneError, FarNotBeyondNearIsAnError) {
  expect_scene_error("camera:\n  near: 1\n  far: 1\n", 3, 8, "far (1) must be greater than near (1)");
  expect_scene_error("camera:\n  far: 0.5\n  near: 2\n", 2, 8, "far (0.5) must be greater than near (2)");
  expect_scene_error("camera:\n  near: 0\n", 2, 9, "near must be positive, got 0");
}

TEST(SceneError, NearBeyondTheDefaultFarIsAnError) {
  // far defaults to 100: a near plane at 150 leaves nothing to see, whether or not far is given.
  expect_scene_error("camera:\n  near: 150\n", 2, 9, "must be greater than near (150)");
}

TEST(SceneError, ObjectWithNeitherOrBothSourcesIsAnError) {
  expect_scene_error("objects:\n  - name: nothing\n", 2, 5,
                     "object needs a model (a file), a primitive (cube, sphere, cylinder, cone, "
                     "plane) or a diagram shape (arrow, ");
  expect_scene_error("objects:\n  - {model: a.obj, primitive: cube}\n", 2, 5,
                     "object has both model and primitive; expected one of them");
}

TEST(SceneError, UnknownPrimitiveSuggestsNearest) {
  expect_scene_error("objects:\n  - primitive: cub\n", 2, 16, "unknown primitive 'cub' (did you mean 'cube'?)");
  expect_scene_error("objects:\n  - primitive: teapot\n", 2, 16,
                     "unknown primitive 'teapot' (expected one of: cube, sphere, cylinder, cone, plane)");
}

TEST(SceneError, DuplicateObjectNamesAreAnError) {
  expect_scene_error(
      "objects:\n"
      "  - {name: a, primitive: cube}\n"
      "  - {name: a, primitive: sphere}\n",
      3, 5, "duplicate object name 'a'");
}

TEST(SceneError, ZeroScaleIsAnError) {
  expect_scene_error_at("objects:\n  - {primitive: cube, scale: [1, 0, 1]}\n", "[1, 0, 1]",
                        "scale must not be zero");
  expect_scene_error_at("objects:\n  - {primitive: cube, scale: 0}\n", "0}", "scale must not be zero");
}

TEST(SceneError, MaterialValueOutOfRangeIsAnError) {
  expect_scene_error_at("objects:\n  - {primitive: cube, material: {roughness: 1.5}}\n", "1.5",
                        "roughness must be within 0…1, got 1.5");
  expect_scene_error_at("objects:\n  - {primitive: cube, material: {metallic: -0.1}}\n", "-0.1",
                        "metallic must be within 0…1, got -0.1");
}

TEST(SceneError, UnknownLightTypeIsAnError) {
  expect_scene_error_at("lights:\n  - {type: area}\n", "area",
                        "unknown light type 'area' (expected one of: directional, point, spot, ambient)");
  expect_scene_error_at("lights:\n  - {type: pont, position: [0, 0, 0]}\n", "pont",
                        "unknown light type 'pont' (did you mean 'point'?)");
  expect_scene_error("lights:\n  - {intensity: 2}\n", 2, 5, "light needs 'type'");
}

TEST(SceneError, LightWithoutItsPlacementIsAnError) {
  expect_scene_error("lights:\n  - {type: directional}\n", 2, 5, "light needs 'direction'");
  expect_scene_error("lights:\n  - {type: point}\n", 2, 5, "light needs 'position'");
  expect_scene_error_at("lights:\n  - {type: directional, direction: [0, 0, 0]}\n", "[0, 0, 0]",
                        "direction must not be zero");
  expect_scene_error_at("lights:\n  - {type: directional, direction: [0, -1, 0], position: [0, 0, 0]}\n",
                        "[0, 0, 0]", "a directional light has a direction, not a position");
  expect_scene_error_at("lights:\n  - {type: point, position: [0, 0, 0], direction: [0, -1, 0]}\n",
                        "[0, -1, 0]", "a point light has a position, not a direction");
  expect_scene_error_at("lights:\n  - {type: ambient, direction: [0, -1, 0]}\n", "[0, -1, 0]",
                        "an ambient light has no direction");
  expect_scene_error_at("lights:\n  - {type: point, position: [0, 0, 0], intensity: -1}\n", "-1}",
                        "intensity must not be negative, got -1");
}

TEST(SceneError, ColourOutOfRangeIsAnError) {
  expect_scene_error_at("lights:\n  - {type: ambient, color: [1.5, 0, 0]}\n", "[1.5, 0, 0]",
                        "colour component 1.5 of color is outside 0…1");
  expect_scene_error_at("render: {background: [0, -0.5, 0]}\n", "[0, -0.5, 0]",
                        "colour component -0.5 of background is outside 0…1");
  expect_scene_error("render: {background: '#12345'}\n", 1, 22, "expected a colour '#rrggbb' or [r, g, b] for background, got '#12345'");
  expect_scene_error("render: {background: '#12345g'}\n", 1, 22, "got '#12345g'");
  expect_scene_error("render: {background: red}\n", 1, 22, "got 'red'");
}

TEST(SceneError, UnquotedHashColourHintsAtQuoting) {
  // In YAML an unquoted # starts a comment, so the value is null.
  expect_scene_error(
      "render:\n"
      "  background: #1a1a20\n",
      2, 3, "quote '#rrggbb': an unquoted # starts a comment");
  expect_scene_error(
      "objects:\n"
      "  - primitive: cube\n"
      "    material:\n"
      "      color: #d9b38c\n",
      4, 7, "quote '#rrggbb'");
}

TEST(SceneError, KeyWithoutValueIsReportedAtTheKey) {
  // "width:" with nothing after it is null; the error names the key's line, not the next one.
  expect_scene_error("render:\n  width:\n  height: 10\n", 2, 3,
                     "expected an integer for width, got nothing (null)");
  expect_scene_error("objects:\n  - name:\n    primitive: cube\n", 2, 5,
                     "expected a string for name, got nothing (null)");
  expect_scene_error("objects:\n  - primitive: cube\n    orientation:\n", 3, 5,
                     "expected a mapping for orientation, got nothing (null)");
}

TEST(SceneError, TooManyLightsIsAnError) {
  std::string text = "lights:\n";
  for (int i = 0; i < 17; ++i) text += "  - {type: ambient, intensity: 0.01}\n";
  expect_scene_error(text, 2, 3, "17 lights given; at most 16 are supported");
  // Sixteen are fine.
  std::string sixteen = "lights:\n";
  for (int i = 0; i < 16; ++i) sixteen += "  - {type: ambient, intensity: 0.01}\n";
  EXPECT_EQ(parse(sixteen).lights.size(), 16u);
}

TEST(SceneError, MissingSceneFileIsAnError) {
  expect_input_error([] { (void)load_scene("no/such/scene.yaml"); }, 0, 0,
                     "cannot read scene file: no such file", "no/such/scene.yaml");
}

// ---- intrinsics and the draw list ----------------------------------------------------------------

TEST(CameraIntrinsics, FovGivesTheConventionsFormula) {
  const Scene scene = parse("camera: {fov_y_deg: 60}\n");
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1921, 1081}, std::pair{1, 1}}) {
    SCOPED_TRACE(fmt::format("{}x{}", w, h));
    const camera::Intrinsics k = camera_intrinsics(scene, w, h);
    const double fy = (h / 2.0) / std::tan(60.0 * std::numbers::pi / 180.0 / 2.0);
    EXPECT_NEAR(k.fy, fy, kExact * fy);
    EXPECT_EQ(k.fx, k.fy);
    EXPECT_EQ(k.cx, (w - 1) / 2.0);
    EXPECT_EQ(k.cy, (h - 1) / 2.0);
  }
}

TEST(CameraIntrinsics, DefaultFovIs45Degrees) {
  const camera::Intrinsics k = camera_intrinsics(parse("{}"), 640, 480);
  EXPECT_NEAR(k.fy, 240.0 / std::tan(22.5 * std::numbers::pi / 180.0), kExact * 600);
}

TEST(CameraIntrinsics, ExplicitIntrinsicsScaleWithTheImage) {
  const Scene scene = parse(
      "render: {width: 640, height: 480}\n"
      "camera: {intrinsics: {fx: 500, fy: 520, cx: 319.5, cy: 239.5}}\n");
  // The size they were given for: unchanged.
  const camera::Intrinsics same = camera_intrinsics(scene, 640, 480);
  EXPECT_EQ(same.fx, 500.0);
  EXPECT_EQ(same.fy, 520.0);
  EXPECT_EQ(same.cx, 319.5);
  EXPECT_EQ(same.cy, 239.5);
  // Twice the size: f' = 2 f, c' = (c + 0.5) 2 - 0.5, so the centre stays the centre.
  const camera::Intrinsics twice = camera_intrinsics(scene, 1280, 960);
  EXPECT_EQ(twice.fx, 1000.0);
  EXPECT_EQ(twice.fy, 1040.0);
  EXPECT_EQ(twice.cx, 639.5);
  EXPECT_EQ(twice.cy, 479.5);
  // Half the width only: the axes scale on their own.
  const camera::Intrinsics narrow = camera_intrinsics(scene, 320, 480);
  EXPECT_EQ(narrow.fx, 250.0);
  EXPECT_EQ(narrow.fy, 520.0);
  EXPECT_EQ(narrow.cx, 159.5);
  EXPECT_EQ(narrow.cy, 239.5);
}

TEST(DrawList, HasOneItemPerPrimitiveWithPoseAndScale) {
  const Scene scene = parse(
      "render: {background: transparent}\n"
      "camera: {near: 0.5, far: 20, position: [0, 1, 5]}\n"
      "objects:\n"
      "  - {primitive: cube, position: [1, 2, 3], orientation: {axis: [0, 0, 1], angle_deg: 90},\n"
      "     scale: [2, 3, 4], material: {color: [1, 1, 1], roughness: 0.2}}\n"
      "  - {primitive: sphere, scale: 0.5}\n"
      "  - {primitive: plane}\n");
  const render::DrawList list = build_draw_list(scene, poses_at(scene, 0.0), 320, 240);
  ASSERT_EQ(list.items.size(), 3u);
  for (const render::DrawItem& item : list.items) {
    ASSERT_NE(item.mesh, nullptr);
    EXPECT_FALSE(item.mesh->indices.empty());
  }
  // world_from_object = translation * rotation * scale, applied to a point of the object.
  const Eigen::Vector3d p(0.5, -0.5, 0.25);
  const Eigen::Quaterniond quarter_z = math::from_axis_angle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);
  const Eigen::Vector3d expected = Eigen::Vector3d(1, 2, 3) + math::rotate(quarter_z, Eigen::Vector3d(1.0, -1.5, 1.0));
  expect_near_vector(list.items[0].world_from_object * p, expected, kExact);
  expect_near_vector(list.items[1].world_from_object * p, 0.5 * p, kExact);
  expect_near_vector(list.items[2].world_from_object * p, p, kExact);
  // Different primitives, different meshes; the same primitive shares its mesh.
  EXPECT_NE(list.items[0].mesh, list.items[1].mesh);
  EXPECT_EQ(build_draw_list(scene, poses_at(scene, 0.0), 320, 240).items[0].mesh, list.items[0].mesh);
  // The override replaces only what it names.
  EXPECT_EQ(list.items[0].material.base_color, Eigen::Vector3f(1, 1, 1));
  EXPECT_EQ(list.items[0].material.roughness, 0.2f);
  EXPECT_EQ(list.items[0].material.metallic, render::Material{}.metallic);
  EXPECT_EQ(list.items[1].material.base_color, render::Material{}.base_color);
  // Camera and background.
  EXPECT_EQ(list.camera.world_from_camera.translation(), Eigen::Vector3d(0, 1, 5));
  EXPECT_EQ(list.camera.near_m, 0.5);
  EXPECT_EQ(list.camera.far_m, 20.0);
  EXPECT_EQ(list.camera.intrinsics.cx, camera_intrinsics(scene, 320, 240).cx);
  EXPECT_EQ(list.camera.intrinsics.fy, camera_intrinsics(scene, 320, 240).fy);
  EXPECT_TRUE(list.transparent_background);
}

TEST(DrawList, DefaultLightRigWhenTheSceneHasNone) {
  const Scene scene = parse(
      "camera: {position: [0, 0, 5], orientation: {axis: [0, 1, 0], angle_deg: 40}}\n"
      "objects: [{primitive: cube}]\n");
  const render::DrawList list = build_draw_list(scene, poses_at(scene, 0.0), 64, 48);
  ASSERT_EQ(list.lights.size(), 4u);
  int directional = 0, ambient = 0;
  for (const render::Light& light : list.lights) {
    directional += light.type == render::Light::Type::directional;
    ambient += light.type == render::Light::Type::ambient;
  }
  EXPECT_EQ(directional, 3);
  EXPECT_EQ(ambient, 1);
  // The rig is fixed to the camera: the same lights turned by the camera's rotation.
  const std::vector<render::Light> unturned = default_light_rig(math::Pose{});
  const Eigen::Quaterniond& q = scene.camera.world_from_camera.rotation;
  ASSERT_EQ(unturned.size(), list.lights.size());
  for (std::size_t i = 0; i < unturned.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(list.lights[i].type, unturned[i].type);
    EXPECT_EQ(list.lights[i].intensity, unturned[i].intensity);
    if (unturned[i].type != render::Light::Type::directional) continue;
    EXPECT_NEAR(list.lights[i].direction_world.norm(), 1.0, kExact);
    expect_near_vector(list.lights[i].direction_world, math::rotate(q, unturned[i].direction_world), kExact);
  }
  // The key light comes from in front of the subject: it travels away from the camera (-Z).
  EXPECT_LT(unturned[0].direction_world.z(), 0.0);
}

TEST(DrawList, SceneLightsReplaceTheDefaultRig) {
  const Scene scene = parse(
      "objects: [{primitive: cube}]\n"
      "lights:\n"
      "  - {type: point, position: [1, 2, 3], intensity: 5}\n");
  const render::DrawList list = build_draw_list(scene, poses_at(scene, 0.0), 64, 48);
  ASSERT_EQ(list.lights.size(), 1u);
  EXPECT_EQ(list.lights[0].type, render::Light::Type::point);
  EXPECT_EQ(list.lights[0].position_world, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(list.lights[0].intensity, 5.0f);
}

TEST(DrawList, StaticSceneIgnoresTime) {
  const Scene scene = parse("objects: [{primitive: cube, position: [1, 0, 0]}]\n");
  const ScenePoses at0 = poses_at(scene, 0.0);
  const ScenePoses at3 = poses_at(scene, 3.0);
  ASSERT_EQ(at0.world_from_object.size(), 1u);
  EXPECT_EQ(at0.world_from_object[0].translation, at3.world_from_object[0].translation);
  EXPECT_EQ(at0.world_from_camera.translation, Eigen::Vector3d(0, 0, 5));
}

}  // namespace
}  // namespace quatcam::scene::test
