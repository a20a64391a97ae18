// The "nothing in view" test of a draw list: boxes in front of, behind and beside the camera,
// straddling the view volume, beyond far, invisible items, and labels.

#include "render/view_check.h"

#include <gtest/gtest.h>

#include "camera/camera.h"

namespace quatcam::render {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

/// A camera at the origin looking along -Z with a 90° vertical field of view, near 0.1, far 10.
DrawList empty_list() {
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(std::numbers::pi / 2.0, kWidth, kHeight);
  list.camera.near_m = 0.1;
  list.camera.far_m = 10.0;
  return list;
}

/// A unit cube (side 1) centred at `centre`.
DrawItem cube_at(const Eigen::Vector3d& centre) {
  auto mesh = std::make_shared<Mesh>();
  for (int c = 0; c < 8; ++c) {
    mesh->positions.emplace_back(c & 1 ? 0.5f : -0.5f, c & 2 ? 0.5f : -0.5f, c & 4 ? 0.5f : -0.5f);
  }
  DrawItem item;
  item.mesh = mesh;
  item.world_from_object = Eigen::Translation3d(centre);
  return item;
}

bool in_view_with(const DrawItem& item) {
  DrawList list = empty_list();
  list.items.push_back(item);
  return anything_in_view(list, kWidth, kHeight);
}

TEST(ViewCheck, AnEmptyListShowsNothing) { EXPECT_FALSE(anything_in_view(empty_list(), kWidth, kHeight)); }

TEST(ViewCheck, BoxesInFrontAreInViewOthersAreNot) {
  EXPECT_TRUE(in_view_with(cube_at({0.0, 0.0, -3.0})));
  EXPECT_FALSE(in_view_with(cube_at({0.0, 0.0, 3.0})));    // behind the camera
  EXPECT_FALSE(in_view_with(cube_at({20.0, 0.0, -3.0})));  // far to the right
  EXPECT_FALSE(in_view_with(cube_at({0.0, -20.0, -3.0})));  // far below
  EXPECT_FALSE(in_view_with(cube_at({0.0, 0.0, -12.0})));  // beyond far
  EXPECT_TRUE(in_view_with(cube_at({0.0, 0.0, -10.2})));   // straddles far
  EXPECT_TRUE(in_view_with(cube_at({0.0, 0.0, 0.0})));     // the camera inside the box
  // The half-width of the view at depth d is d * 4/3 (90° vertical, 4:3): the box's far face
  // (depth 3.5) reaches x = 4.67. Its left edge at 4.5 is inside, at 4.8 outside.
  EXPECT_TRUE(in_view_with(cube_at({5.0, 0.0, -3.0})));
  EXPECT_FALSE(in_view_with(cube_at({5.3, 0.0, -3.0})));
}

TEST(ViewCheck, TheCameraPoseAndScaleCount) {
  DrawList list = empty_list();
  list.items.push_back(cube_at({0.0, 0.0, 3.0}));
  // Turned 180° about +Y, the camera looks along +Z at the box.
  list.camera.world_from_camera = Eigen::Isometry3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()));
  EXPECT_TRUE(anything_in_view(list, kWidth, kHeight));
  DrawItem scaled = cube_at({5.3, 0.0, -3.0});  // twice the size: its left edge at 4.3
  scaled.world_from_object = Eigen::Translation3d(5.3, 0.0, -3.0) * Eigen::Scaling(2.0);
  EXPECT_TRUE(in_view_with(scaled));
}

TEST(ViewCheck, InvisibleItemsDoNotCountLabelsDo) {
  DrawItem ghost = cube_at({0.0, 0.0, -3.0});
  ghost.material.opacity = 0.0f;
  EXPECT_FALSE(in_view_with(ghost));
  DrawList list = empty_list();
  Label label;
  label.text = "v";
  label.anchor_world = {0.0, 0.0, -2.0};
  list.labels.push_back(label);
  EXPECT_TRUE(anything_in_view(list, kWidth, kHeight));
  list.labels[0].anchor_world = {0.0, 0.0, 2.0};
  EXPECT_FALSE(anything_in_view(list, kWidth, kHeight));
}

}  // namespace
}  // namespace quatcam::render
