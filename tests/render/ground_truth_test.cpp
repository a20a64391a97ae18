// The ground-truth pass (Renderer::render_ground_truth) on the real OSMesa context, against
// geometry computed here: ray-plane and ray-sphere intersections from the intrinsics and pose,
// exact pixel counts of an orthographic view, and the homography K R K^-1 of a turning camera.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "base/error.h"
#include "diagram/primitives.h"
#include "render/context.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "support/expect_error.h"

namespace quatcam::render {
namespace {

using test::context;

constexpr int kW = 80;
constexpr int kH = 60;

/// A square of half-size `half` in the plane z = 0 of its frame, facing +Z.
std::shared_ptr<const Mesh> square(float half) { return test::square(half, 0.0f); }

/// A camera at the origin looking along -Z (OpenGL frame), 60 degrees vertical field of view.
DrawList perspective_list() {
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(60.0 * M_PI / 180.0, kW, kH);
  return list;
}

DrawItem item(std::shared_ptr<const Mesh> mesh, const Eigen::Affine3d& at, std::uint32_t id, std::uint32_t klass) {
  DrawItem out{std::move(mesh), at, Material{}};
  out.instance_id = id;
  out.class_id = klass;
  return out;
}

/// The ray of pixel (u, v) in the OpenCV camera frame, with z = 1.
Eigen::Vector3d ray_cv(const camera::Intrinsics& k, int u, int v) {
  return {(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0};
}

Eigen::Vector3d at(const GroundTruthImage& gt, const std::vector<float>& values, int u, int v) {
  const std::size_t p = 3 * gt.index(u, v);
  return {values[p], values[p + 1], values[p + 2]};
}

/// Pixel (u, v) back-projected with its depth (z) and the intrinsics: its surface point.
Eigen::Vector3d point_at(const GroundTruthImage& gt, const camera::Intrinsics& k, int u, int v) {
  return gt.depth[gt.index(u, v)] * ray_cv(k, u, v);
}

std::uint32_t instance_at(const GroundTruthImage& gt, int u, int v) { return gt.instance[gt.index(u, v)]; }

TEST(GroundTruth, DepthAndNormalOfATiltedPlaneAreTheRayPlaneIntersection) {
  Renderer renderer(context());
  DrawList list = perspective_list();
  // A plane 3 m in front, turned 35 degrees about X and 20 about Y: every pixel sees it.
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(20.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(35.0 * M_PI / 180.0, Eigen::Vector3d::UnitX())).toRotationMatrix();
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(0.2, -0.1, -3.0);
  list.items.push_back(item(square(50.0f), pose, 7, 3));
  const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 4}, {});
  GroundTruthRequest ray;
  ray.ray_depth = true;
  const GroundTruthImage gt_ray = renderer.render_ground_truth(list, {kW, kH, 1}, ray);
  ASSERT_EQ(gt.width, kW);
  // The plane in the OpenCV camera frame (the camera frame turned 180 degrees about X).
  const Eigen::Vector3d flip(1.0, -1.0, -1.0);
  const Eigen::Vector3d n_cv = (r * Eigen::Vector3d::UnitZ()).cwiseProduct(flip);
  const Eigen::Vector3d p0_cv = pose.translation().cwiseProduct(flip);
  double worst_depth = 0.0, worst_ray = 0.0, worst_point = 0.0, worst_normal_deg = 0.0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      ASSERT_EQ(instance_at(gt, u, v), 7u) << u << "," << v;
      const Eigen::Vector3d d = ray_cv(list.camera.intrinsics, u, v);
      const double z = n_cv.dot(p0_cv) / n_cv.dot(d);  // the ray-plane intersection's depth
      worst_depth = std::max(worst_depth, std::abs(gt.depth[gt.index(u, v)] - z));
      worst_ray = std::max(worst_ray, std::abs(gt_ray.depth[gt.index(u, v)] - z * d.norm()));
      // Back-projected with the intrinsics, the pixel lands on the plane.
      worst_point = std::max(worst_point, std::abs(n_cv.dot(point_at(gt, list.camera.intrinsics, u, v) - p0_cv)));
      // The normal turned towards the camera: n_cv points away from it (the plane faces +Z).
      const Eigen::Vector3d expected = n_cv.dot(d) < 0.0 ? n_cv : Eigen::Vector3d(-n_cv);
      const Eigen::Vector3d normal = at(gt, gt.normal, u, v);
      worst_normal_deg = std::max(worst_normal_deg, std::acos(std::min(1.0, normal.normalized().dot(expected))) * 180.0 / M_PI);
      EXPECT_NEAR(normal.norm(), 1.0, 1e-5);
    }
  }
  EXPECT_LT(worst_depth, 1e-4);
  EXPECT_LT(worst_ray, 1e-4);
  EXPECT_LT(worst_point, 1e-4);
  EXPECT_LT(worst_normal_deg, 0.01);
  EXPECT_EQ(gt.klass[0], 3u);
}

TEST(GroundTruth, NormalsFaceTheCameraUnderAMirroringTransformToo) {
  // A square facing the camera, and the same mirrored in x (its winding turned round): both
  // normals point back at the camera, -Z of the OpenCV frame. Only what is asked for is read.
  Renderer renderer(context());
  for (const double mirror : {1.0, -1.0}) {
    DrawList list = perspective_list();
    const Eigen::Affine3d pose = Eigen::Translation3d(0.0, 0.0, -3.0) * Eigen::Scaling(mirror, 1.0, 1.0);
    list.items.push_back(item(square(5.0f), pose, 4, 2));
    GroundTruthRequest request;
    request.classes = false;
    const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 1}, request);
    EXPECT_TRUE(gt.klass.empty());
    ASSERT_EQ(gt.normal.size(), 3u * kW * kH);
    for (int v = 0; v < kH; v += 7)
      for (int u = 0; u < kW; u += 7) EXPECT_NEAR(at(gt, gt.normal, u, v).z(), -1.0, 1e-6) << mirror << " " << u << "," << v;
    request.normals = false;
    EXPECT_TRUE(renderer.render_ground_truth(list, {kW, kH, 1}, request).normal.empty());
  }
}

TEST(GroundTruth, SphereDepthWithinTheTessellationAndNormalsWithinATenthOfADegree) {
  Renderer renderer(context());
  DrawList list = perspective_list();
  // make_sphere: diameter 1; scaled to radius 1, 4 m in front. 512 x 256 segments: the chord of
  // a segment lies at most r (1 - cos(pi / 256)) = 7.5e-5 m inside the sphere (rings: pi/256 too).
  const double radius = 1.0;
  const Eigen::Vector3d centre_gl(0.3, 0.2, -4.0);
  Eigen::Affine3d pose = Eigen::Translation3d(centre_gl) * Eigen::Scaling(2.0 * radius);
  list.items.push_back(item(diagram::make_sphere(512, 256), pose, 1, 1));
  const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 1}, {});
  const Eigen::Vector3d c(centre_gl.x(), -centre_gl.y(), -centre_gl.z());
  const double sagitta = radius * (1.0 - std::cos(M_PI / 256.0));
  int covered = 0, background_ok = 0, missed = 0;
  double worst_radius = 0.0, worst_normal_deg = 0.0, worst_depth = 0.0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d d = ray_cv(list.camera.intrinsics, u, v);
      // Ray-sphere: |s d - c|^2 = r^2, the nearer root.
      const double a = d.squaredNorm(), b = -2.0 * d.dot(c), cc = c.squaredNorm() - radius * radius;
      const double disc = b * b - 4 * a * cc;
      const Eigen::Vector3d point = point_at(gt, list.camera.intrinsics, u, v);
      if (instance_at(gt, u, v) == 0) {
        // Off the sphere, or so near its silhouette that the polygon misses it.
        if (disc < 0.0) ++background_ok; else ++missed;
        EXPECT_EQ(gt.depth[gt.index(u, v)], 0.0f);
        continue;
      }
      ++covered;
      ASSERT_GE(disc, 0.0) << u << "," << v;
      const double z = (-b - std::sqrt(disc)) / (2 * a);
      worst_depth = std::max(worst_depth, std::abs(point.z() - z));
      worst_radius = std::max(worst_radius, std::abs((point - c).norm() - radius));
      const Eigen::Vector3d expected = (point - c).normalized();  // the sphere's normal there
      const Eigen::Vector3d normal = at(gt, gt.normal, u, v).normalized();
      worst_normal_deg = std::max(worst_normal_deg, std::acos(std::min(1.0, normal.dot(expected))) * 180.0 / M_PI);
    }
  }
  EXPECT_GT(covered, 300);
  EXPECT_LT(missed, 10);
  // The rendered point lies on the mesh, within the sagitta (plus float rounding) of the sphere.
  EXPECT_LT(worst_radius, sagitta + 1e-4);
  EXPECT_LT(worst_normal_deg, 0.1);
  // Depth along the ray: the sagitta divided by the cosine at the silhouette grows, so this is
  // looser (and only bounds grazing pixels); most pixels are far closer.
  EXPECT_LT(worst_depth, 0.05);
}

TEST(GroundTruth, IdsAreNeverBlendedAndVisibleFractionsMatchTheOverlap) {
  Renderer renderer(context());
  DrawList list;
  // Orthographic, 10 pixels per metre, pixel edges on multiples of 0.1 m: squares of half-size
  // 1 m cover exactly 20 x 20 pixels.
  list.camera.projection = camera::Projection::orthographic;
  list.camera.ortho_height_m = kH / 10.0;
  list.camera.intrinsics.cx = (kW - 1) / 2.0;
  list.camera.intrinsics.cy = (kH - 1) / 2.0;
  list.items.push_back(item(square(1.0f), Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, -5.0)), 2, 1));
  list.items.push_back(item(square(1.0f), Eigen::Affine3d(Eigen::Translation3d(1.0, 0.0, -3.0)), 1, 1));
  // A third one, excluded from the ground truth, in front of everything.
  list.items.push_back(item(square(3.0f), Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, -1.0)), 9, 9));
  list.items.back().ground_truth = false;
  GroundTruthRequest request;
  request.coverage = true;
  const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 4}, request);
  std::set<std::uint32_t> ids(gt.instance.begin(), gt.instance.end());
  EXPECT_EQ(ids, (std::set<std::uint32_t>{0, 1, 2}));
  long long visible[3] = {0, 0, 0};
  for (std::uint32_t id : gt.instance) ++visible[id];
  EXPECT_EQ(visible[1], 400);
  EXPECT_EQ(visible[2], 200);  // half of it behind the nearer square
  ASSERT_EQ(gt.coverage.size(), 2u);
  EXPECT_EQ(gt.coverage[0].id, 1u);
  EXPECT_EQ(gt.coverage[1].box.pixels, 400);  // drawn alone: all of it
  // Its silhouette (BOP's mask/): the same 400 pixels, 1 per pixel, rows top first.
  ASSERT_EQ(gt.coverage[1].mask.size(), static_cast<std::size_t>(kW * kH));
  EXPECT_EQ(std::count(gt.coverage[1].mask.begin(), gt.coverage[1].mask.end(), 1), 400);
  EXPECT_EQ(gt.coverage[1].mask[static_cast<std::size_t>(20 * kW + 30)], 1);
  EXPECT_EQ(gt.coverage[1].mask[static_cast<std::size_t>(19 * kW + 30)], 0);
  EXPECT_EQ(gt.coverage[1].box.u_min, 30);
  EXPECT_EQ(gt.coverage[1].box.u_max, 49);
  EXPECT_EQ(gt.coverage[1].box.v_min, 20);
  EXPECT_EQ(gt.coverage[1].box.v_max, 39);
  EXPECT_EQ(gt.coverage[0].box.u_min, 40);
  EXPECT_EQ(gt.coverage[0].box.u_max, 59);
}

TEST(GroundTruth, AnInstanceDrawnAloneCoversWhatItShowsUnoccludedWhereverItLies) {
  // Drawn alone, an instance covers its visible pixels and those hidden behind others: with
  // nothing in front of it, exactly its visible ones. A floor reaching behind the camera (its
  // bounds cross the camera plane), a square at the image's right edge (partly outside) and one
  // in the middle: each instance's silhouette is where the full pass shows its id.
  Renderer renderer(context());
  DrawList list = perspective_list();
  Eigen::Affine3d floor = Eigen::Translation3d(0.0, -1.0, 0.0) * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX());
  list.items.push_back(item(square(30.0f), floor, 1, 1));
  list.items.push_back(item(square(0.5f), Eigen::Affine3d(Eigen::Translation3d(3.0, 0.6, -4.0)), 2, 1));
  list.items.push_back(item(square(0.4f), Eigen::Affine3d(Eigen::Translation3d(-0.5, 0.5, -4.0)), 3, 1));
  GroundTruthRequest request;
  request.coverage = true;
  const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 1}, request);
  ASSERT_EQ(gt.coverage.size(), 3u);
  for (const InstanceCoverage& c : gt.coverage) {
    long long shown = 0, differ = 0;
    for (std::size_t p = 0; p < gt.instance.size(); ++p) {
      shown += gt.instance[p] == c.id;
      differ += (gt.instance[p] == c.id) != (c.mask[p] == 1);
    }
    EXPECT_GT(shown, 20) << c.id;
    EXPECT_EQ(differ, 0) << c.id;
    EXPECT_EQ(c.box.pixels, shown) << c.id;
  }
  EXPECT_EQ(gt.coverage[1].box.u_max, kW - 1);  // cut by the image's edge
  EXPECT_GT(gt.coverage[0].box.v_max - gt.coverage[0].box.v_min, kH / 3);  // the floor, under the horizon
}

TEST(GroundTruth, FlowOfAPureCameraRotationIsTheHomography) {
  Renderer renderer(context());
  DrawList list = perspective_list();
  Eigen::Affine3d far_wall = Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, -20.0));
  list.items.push_back(item(square(200.0f), far_wall, 1, 1));
  DrawList next = list;
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1.0, 0.2).normalized())).toRotationMatrix();
  next.camera.world_from_camera.linear() = turn;
  GroundTruthRequest request;
  request.flow = true;
  const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 1}, request, &next);
  ASSERT_EQ(gt.flow.size(), 2u * kW * kH);
  const camera::Intrinsics& k = list.camera.intrinsics;
  Eigen::Matrix3d kk;
  kk << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  const Eigen::Matrix3d flip = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  // next_cv_from_cv = F turn^T F (both cameras at the origin), H = K R K^-1.
  const Eigen::Matrix3d h = kk * (flip * turn.transpose() * flip) * kk.inverse();
  double worst = 0.0;
  for (int v = 0; v < kH; ++v) {
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d x = h * Eigen::Vector3d(u, v, 1.0);
      const std::size_t p = 2 * (static_cast<std::size_t>(v) * kW + static_cast<std::size_t>(u));
      worst = std::max(worst, std::hypot(gt.flow[p] - (x.x() / x.z() - u), gt.flow[p + 1] - (x.y() / x.z() - v)));
    }
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(std::abs(gt.flow[0]), 1.0);  // it does move
}

TEST(GroundTruth, FlowOfAMovingObjectIsTheProjectionOfItsMotionAndBackgroundIsUnknown) {
  Renderer renderer(context());
  DrawList list = perspective_list();
  list.items.push_back(item(square(0.5f), Eigen::Affine3d(Eigen::Translation3d(0.0, 0.0, -4.0)), 1, 1));
  DrawList next = list;
  next.items[0].world_from_object = Eigen::Translation3d(0.2, 0.1, -4.0);
  GroundTruthRequest request;
  request.flow = true;
  const GroundTruthImage gt = renderer.render_ground_truth(list, {kW, kH, 1}, request, &next);
  const camera::Intrinsics& k = list.camera.intrinsics;
  const std::size_t centre = 2 * (static_cast<std::size_t>(kH / 2) * kW + kW / 2);
  EXPECT_NEAR(gt.flow[centre], k.fx * 0.2 / 4.0, 1e-3);
  EXPECT_NEAR(gt.flow[centre + 1], -k.fy * 0.1 / 4.0, 1e-3);  // up in the world is -v
  EXPECT_EQ(gt.flow[0], GroundTruthImage::kUnknownFlow);
}

TEST(GroundTruth, FlowWithoutTheNextDrawListIsAPrecondition) {
  Renderer renderer(context());
  GroundTruthRequest request;
  request.flow = true;
  EXPECT_THROW((void)renderer.render_ground_truth(perspective_list(), {kW, kH, 1}, request), PreconditionError);
}

}  // namespace
}  // namespace quatcam::render
