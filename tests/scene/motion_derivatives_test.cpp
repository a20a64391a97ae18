// poses_at(t, Derivatives::yes): the velocities, accelerations and angular rates of every path
// type against central finite differences of poses_at itself, on seeded random paths; the
// orders (null in the json) where a path has no derivative; and the same poses as without.

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "math/math_test_support.h"
#include "math/rotation.h"
#include "scene/scene.h"

namespace quatcam::scene::test {
namespace {

using math::test::Random;

// The finite differences below are Richardson-extrapolated central differences with steps h and
// h/2: truncation O(h⁴) (1e-12 at h = 1e-3) and rounding of about 1e-16 |p| / h² (1e-9 for the
// second derivative), both far below the 1e-6 asked for.
constexpr double kStep = 1e-3;
// Agreement asked for by the issue: 1e-6 relative, of max(1, |finite difference|) (a rate of
// zero, the rest of a held key, has no scale of its own).
constexpr double kRelative = 1e-6;
// Sample times keep this far from every key, so that no difference stencil straddles a key.
constexpr double kKeyMargin = 4.0 * kStep;

// Key times, uneven on purpose (Catmull-Rom's and squad's time scaling is then exercised).
const std::vector<double> kKeyTimes = {0.0, 0.7, 1.9, 3.0};

std::string vec(const Eigen::Vector3d& v) { return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z()); }
std::string quat(const Eigen::Quaterniond& q) {
  return fmt::format("{{wxyz: [{:.17g}, {:.17g}, {:.17g}, {:.17g}]}}", q.w(), q.x(), q.y(), q.z());
}

// Evenly spaced key times, as a uniform B-spline needs.
const std::vector<double> kEvenKeyTimes = {0.0, 0.6, 1.2, 1.8, 2.4, 3.0};

// Keyframes at `times` with random positions and orientations (a random walk of turns under
// 90° a key, so that every path type has a well-defined arc), optional easing per key.
std::string keyframes(Random& random, bool positions, bool orientations, bool easing = false,
                      const std::vector<double>& times = kKeyTimes) {
  std::string out = "    keyframes:\n";
  Eigen::Quaterniond q = random.unit_quaternion();
  const char* eases[] = {"in", "out", "in_out", "none"};
  for (std::size_t i = 0; i < times.size(); ++i) {
    out += fmt::format("      - {{t: {}", times[i]);
    if (positions) out += ", position: " + vec(random.vector(2.0));
    if (orientations) out += ", orientation: " + quat(q);
    if (easing && i > 0) out += fmt::format(", ease: {}", eases[i % 4]);
    out += "}\n";
    q = math::normalized(math::multiply(q, math::from_axis_angle(random.unit_vector(), random.uniform(0.2, 1.4))));
  }
  return out;
}

// A scene whose camera looks at the origin from a fixed pose, with the given objects.
std::string with_objects(const std::string& objects) {
  return "render: {fps: 10, duration: 3}\ncamera: {position: [0, 1, 8], orientation: {look_at: [0, 0, 0]}}\n"
         "objects:\n" + objects;
}

std::string object(const std::string& name, const std::string& body) {
  return fmt::format("  - name: {}\n    primitive: cube\n{}", name, body);
}

struct Case {
  std::string name;
  std::function<std::string(Random&)> scene;
  double step = kStep;
  // Times where differences may be taken: all but kKeyMargin around kKeyTimes by default.
  std::function<double(Random&)> time;
  // The scene as tested (e.g. one camera of its rig); the parsed scene when unset.
  std::function<Scene(Scene)> view = {};
};

Case make_case(std::string name, std::function<std::string(Random&)> scene) {
  Case c;
  c.name = std::move(name);
  c.scene = std::move(scene);
  return c;
}

double time_between_keys(Random& random) {
  for (;;) {
    const double t = random.uniform(0.0, kKeyTimes.back());
    bool near_key = false;
    for (double key : kKeyTimes) near_key = near_key || std::abs(t - key) < kKeyMargin;
    if (!near_key) return t;
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  const auto keyed = [&](std::string name, std::string interpolation, bool easing = false) {
    out.push_back(make_case(name, [=](Random& r) {
                     return with_objects(object("a", keyframes(r, true, true, easing) +
                                                         "    interpolation: " + interpolation + "\n"));
                   }));
  };
  keyed("linear_slerp", "{position: linear, orientation: slerp}");
  keyed("cubic_squad", "{position: cubic, orientation: squad}");
  keyed("cubic_nlerp_eased", "{position: cubic, orientation: nlerp}", true);
  keyed("linear_componentwise_eased", "{position: linear, orientation: componentwise}", true);
  keyed("squad_eased", "{position: cubic, orientation: squad}", true);
  keyed("step", "{position: step, orientation: step}");
  keyed("screw", "screw");
  keyed("screw_eased", "screw", true);
  out.push_back(make_case("bspline", [](Random& r) {
                   return with_objects(object("a", keyframes(r, true, true, false, kEvenKeyTimes) +
                                                       "    interpolation: bspline\n") +
                                       object("b", keyframes(r, true, true, true, kEvenKeyTimes) +
                                                       "    interpolation: {position: bspline, orientation: bspline}\n"));
                 }));
  // Through the keys (anim/bspline_through.h): control points solved, rotations iterated.
  out.push_back(make_case("bspline_through", [](Random& r) {
                   return with_objects(object("a", keyframes(r, true, true, false, kEvenKeyTimes) +
                                                       "    interpolation: bspline_through\n") +
                                       object("b", keyframes(r, true, true, false, kEvenKeyTimes) +
                                                       "    interpolation: {position: bspline_through, orientation: bspline}\n"));
                 }));
  out.push_back(make_case("euler_intrinsic_and_extrinsic", [](Random& r) {
                   return with_objects(
                       object("a", keyframes(r, false, true) + "    interpolation: euler\n    euler_order: ZYX\n") +
                       object("b", keyframes(r, false, true) + "    interpolation: euler\n    euler_order: zxz\n"));
                 }));
  out.push_back(make_case("constant_speed_linear", [](Random& r) {
                   return with_objects(object("a", keyframes(r, true, false, true) +
                                                       "    interpolation: {position: linear}\n    constant_speed: true\n"));
                 }));
  // A chain of parents, each moving and turning: the child's rates need the parent's α and ω².
  out.push_back(make_case("parents", [](Random& r) {
                   return with_objects(
                       object("base", keyframes(r, true, true) + "    interpolation: {position: cubic, orientation: squad}\n") +
                       object("arm", "    parent: base\n" + keyframes(r, true, true) +
                                         "    interpolation: {position: cubic, orientation: slerp}\n") +
                       object("tip", "    parent: arm\n    position: [0.5, 0.2, -0.3]\n"));
                 }));
  // Look-at: an object looking at another moving object, the camera moving and looking at it.
  out.push_back(make_case("targets", [](Random& r) {
                   const std::string objects =
                       object("goal", keyframes(r, true, false) + "    interpolation: {position: cubic}\n") +
                       object("watcher", keyframes(r, true, false) + "    interpolation: {position: cubic}\n    target: goal\n");
                   return "render: {fps: 10, duration: 3}\ncamera:\n" + keyframes(r, true, false) +
                          "    interpolation: {position: cubic}\n    target: watcher\nobjects:\n" + objects;
                 }));
  // An orbit is evaluated in closed form (anim/orbit.h): differences anywhere inside it, the
  // times of its former 0.5° keys included; an object orbits too, looking along its path.
  out.push_back({"orbit",
                 [](Random&) {
                   return std::string("render: {fps: 10, duration: 3}\ncamera:\n  orbit: {center: [0, 0.5, 0], radius: 4, "
                                      "height: 1, turns: 1}\nobjects:\n") +
                          object("a", "    orbit: {center: [1, 0, 0], radius: 2, turns: -1.5, start_deg: 30, start: 0.2, "
                                      "end: 2.9}\n    target: [0, 3, 0]\n");
                 },
                 kStep,
                 [](Random& r) { return r.uniform(0.2 + kKeyMargin, 2.9 - kKeyMargin); }});
  // One camera of a moving rig: the body's rates carried to the camera T_body_camera away.
  Case rig = make_case("rig_camera", [](Random& r) {
    return "render: {fps: 10, duration: 3}\nrig:\n" + keyframes(r, true, true) +
           "    interpolation: {position: cubic, orientation: squad}\ncameras:\n  - {name: a}\n"
           "  - {name: b, T_body_camera: {position: [0.3, -0.2, 0.5], orientation: {axis: [1, 2, 3], angle_deg: 40}}}\n";
  });
  rig.view = [](Scene s) { return rig_camera_scene(s, 1); };
  out.push_back(rig);
  return out;
}

// The camera's and objects' poses at t, as world poses, in one list (camera first).
std::vector<math::Pose> bodies(const ScenePoses& poses) {
  std::vector<math::Pose> out{poses.world_from_camera};
  out.insert(out.end(), poses.world_from_object.begin(), poses.world_from_object.end());
  return out;
}

std::vector<math::PoseRates> rates(const ScenePoses& poses) {
  std::vector<math::PoseRates> out{*poses.camera_rates};
  out.insert(out.end(), poses.object_rates.begin(), poses.object_rates.end());
  return out;
}

// First and second derivative of a vector function by Richardson-extrapolated central differences.
template <typename F>
std::pair<Eigen::Vector4d, Eigen::Vector4d> differences(F f, double t, double h) {
  const auto d1 = [&](double s) { return Eigen::Vector4d((f(t + s) - f(t - s)) / (2.0 * s)); };
  const auto d2 = [&](double s) { return Eigen::Vector4d((f(t + s) - 2.0 * f(t) + f(t - s)) / (s * s)); };
  return {(4.0 * d1(h / 2.0) - d1(h)) / 3.0, (4.0 * d2(h / 2.0) - d2(h)) / 3.0};
}

::testing::AssertionResult agree(const Eigen::Vector3d& analytic, const Eigen::Vector3d& difference) {
  const double error = (analytic - difference).norm();
  if (error <= kRelative * std::max(1.0, difference.norm())) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "analytic " << vec(analytic) << " vs finite difference " << vec(difference)
                                       << ", apart by " << error;
}

TEST(MotionDerivatives, MatchFiniteDifferencesOfPosesAtForEveryPathType) {
  for (const Case& c : cases()) {
    for (std::uint64_t seed = math::test::kSeed; seed < math::test::kSeed + 5; ++seed) {
      Random random(seed);
      const Scene parsed = parse_scene(c.scene(random), "scene.yaml");
      const Scene scene = c.view ? c.view(parsed) : parsed;
      for (int sample = 0; sample < 20; ++sample) {
        const double t = c.time ? c.time(random) : time_between_keys(random);
        SCOPED_TRACE(fmt::format("case {}, seed {}, t = {:.17g}", c.name, seed, t));
        const ScenePoses at = poses_at(scene, t, Derivatives::yes);
        const std::vector<math::Pose> pose = bodies(at);
        const std::vector<math::PoseRates> rate = rates(at);
        for (std::size_t b = 0; b < pose.size(); ++b) {
          SCOPED_TRACE(b == 0 ? std::string("camera") : scene.objects[b - 1].name);
          ASSERT_EQ(rate[b].linear_order, 2);
          ASSERT_EQ(rate[b].angular_order, 2);
          const auto position = [&](double s) {
            const Eigen::Vector3d p = bodies(poses_at(scene, s))[b].translation;
            return Eigen::Vector4d(p.x(), p.y(), p.z(), 0.0);
          };
          // q(s) on the side of S³ of q(t), so that the differences see one smooth path.
          const Eigen::Quaterniond q = pose[b].rotation;
          const auto rotation = [&](double s) {
            const Eigen::Quaterniond r = bodies(poses_at(scene, s))[b].rotation;
            return Eigen::Vector4d(math::dot(r, q) < 0.0 ? Eigen::Vector4d(-r.coeffs()) : Eigen::Vector4d(r.coeffs()));
          };
          const auto [v, a] = differences(position, t, c.step);
          EXPECT_TRUE(agree(rate[b].velocity, v.head<3>()));
          EXPECT_TRUE(agree(rate[b].acceleration, a.head<3>()));
          // ω_world = 2 vec(q̇ q̄), α_world = 2 vec(q̈ q̄) (coeffs() order in the 4-vectors).
          const auto [dq, ddq] = differences(rotation, t, c.step);
          const Eigen::Quaterniond q_bar = math::conjugate(q);
          EXPECT_TRUE(agree(rate[b].angular_velocity_world, 2.0 * math::multiply(Eigen::Quaterniond(dq), q_bar).vec()));
          EXPECT_TRUE(agree(rate[b].angular_acceleration_world, 2.0 * math::multiply(Eigen::Quaterniond(ddq), q_bar).vec()));
        }
      }
    }
  }
}

TEST(MotionDerivatives, GiveTheSamePosesAsWithout) {
  for (const Case& c : cases()) {
    Random random(math::test::kSeed);
    const Scene parsed = parse_scene(c.scene(random), "scene.yaml");
    const Scene scene = c.view ? c.view(parsed) : parsed;
    for (double t : {0.0, 0.35, 0.7, 1.0, 1.9, 2.5, 3.0, 4.0}) {
      const ScenePoses with = poses_at(scene, t, Derivatives::yes), without = poses_at(scene, t);
      EXPECT_FALSE(without.camera_rates.has_value());
      const std::vector<math::Pose> a = bodies(with), b = bodies(without);
      for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].translation, b[i].translation) << c.name << " at " << t;  // the same bits
        EXPECT_EQ(a[i].rotation.coeffs(), b[i].rotation.coeffs()) << c.name << " at " << t;
      }
    }
  }
}

// The orders at and around keys of the scene of a case (seed kSeed), for the object "a".
math::PoseRates object_rates_at(const std::string& interpolation, double t, bool easing = false) {
  Random random(math::test::kSeed);
  const Scene scene = parse_scene(
      with_objects(object("a", keyframes(random, true, true, easing) + "    interpolation: " + interpolation + "\n")),
      "scene.yaml");
  return poses_at(scene, t, Derivatives::yes).object_rates[0];
}

TEST(MotionDerivatives, SayWhereAPathHasNoDerivative) {
  // A key of a C⁰ path (linear, slerp): a corner, no velocity.
  EXPECT_EQ(object_rates_at("{position: linear, orientation: slerp}", 0.7).linear_order, 0);
  EXPECT_EQ(object_rates_at("{position: linear, orientation: slerp}", 0.7).angular_order, 0);
  // A key of Catmull-Rom and squad (C¹): velocity yes, acceleration no.
  const math::PoseRates c1 = object_rates_at("{position: cubic, orientation: squad}", 1.9);
  EXPECT_EQ(c1.linear_order, 1);
  EXPECT_EQ(c1.angular_order, 1);
  EXPECT_EQ(c1.acceleration, Eigen::Vector3d::Zero());  // nothing beyond the order
  // A step's key: a jump.
  EXPECT_EQ(object_rates_at("{position: step, orientation: step}", 1.9).linear_order, 0);
  // The first key, leaving a held value with speed: a corner; before it and after the last key
  // the pose holds (order 2, rates 0).
  EXPECT_EQ(object_rates_at("{position: cubic, orientation: squad}", 0.0).linear_order, 0);
  const math::PoseRates held = object_rates_at("{position: cubic, orientation: squad}", 3.5);
  EXPECT_EQ(held.linear_order, 2);
  EXPECT_EQ(held.velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(held.angular_velocity_world, Eigen::Vector3d::Zero());
  // Easing `out` arrives at rest (u' = 0 at u = 1) and `in_out` leaves from rest: key 1, reached
  // `out` and left by a segment eased `in_out`, has velocity 0 from both sides, but the
  // acceleration jumps.
  const math::PoseRates eased = object_rates_at("{position: linear, orientation: slerp}", 0.7, true);
  EXPECT_EQ(eased.linear_order, 1);
  EXPECT_EQ(eased.angular_order, 1);
}

// The jump of acceleration and angular acceleration across each inner key of object "a", from
// rates a hair before and after the key: the largest over the keys, relative to max(1, |rate|).
struct Jumps {
  double linear = 0.0;
  double angular = 0.0;
};
Jumps acceleration_jumps(const std::string& interpolation) {
  Random random(math::test::kSeed);
  const Scene scene = parse_scene(
      with_objects(object("a", keyframes(random, true, true, false, kEvenKeyTimes) + "    interpolation: " +
                                   interpolation + "\n")),
      "scene.yaml");
  constexpr double kHair = 1e-9;  // s; the rates change by about |jerk| · 1e-9 over it
  Jumps jumps;
  for (std::size_t k = 1; k + 1 < kEvenKeyTimes.size(); ++k) {
    const math::PoseRates before = poses_at(scene, kEvenKeyTimes[k] - kHair, Derivatives::yes).object_rates[0];
    const math::PoseRates after = poses_at(scene, kEvenKeyTimes[k] + kHair, Derivatives::yes).object_rates[0];
    const auto jump = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return (a - b).norm() / std::max({1.0, a.norm(), b.norm()});
    };
    jumps.linear = std::max(jumps.linear, jump(before.acceleration, after.acceleration));
    jumps.angular = std::max(jumps.angular, jump(before.angular_acceleration_world, after.angular_acceleration_world));
  }
  return jumps;
}

TEST(MotionDerivatives, BsplinesAreC2AcrossKeysWhileCatmullRomAndSquadJump) {
  constexpr double kContinuous = 1e-6;  // the bound; the hair above moves rates by ~1e-8
  const Jumps bspline = acceleration_jumps("bspline");
  EXPECT_LE(bspline.linear, kContinuous);
  EXPECT_LE(bspline.angular, kContinuous);
  // The interpolating variant too: its control points are solved, the curve is the same kind.
  const Jumps through = acceleration_jumps("bspline_through");
  EXPECT_LE(through.linear, kContinuous);
  EXPECT_LE(through.angular, kContinuous);
  // The same keys through Catmull-Rom and squad: C¹, the accelerations jump at the keys.
  const Jumps c1 = acceleration_jumps("{position: cubic, orientation: squad}");
  EXPECT_GT(c1.linear, 1e-2);
  EXPECT_GT(c1.angular, 1e-2);
  // And at the key itself, a B-spline has both derivatives (order 2), Catmull-Rom only one.
  Random random(math::test::kSeed);
  const Scene scene = parse_scene(
      with_objects(object("a", keyframes(random, true, true, false, kEvenKeyTimes) + "    interpolation: bspline\n")),
      "scene.yaml");
  const math::PoseRates at_key = poses_at(scene, kEvenKeyTimes[2], Derivatives::yes).object_rates[0];
  EXPECT_EQ(at_key.linear_order, 2);
  EXPECT_EQ(at_key.angular_order, 2);
}

TEST(MotionDerivatives, BsplinesStartAtTheFirstKeyAndEndAtTheLast) {
  Random random(math::test::kSeed);
  const std::string text =
      with_objects(object("a", keyframes(random, true, true, false, kEvenKeyTimes) + "    interpolation: bspline\n"));
  const Scene scene = parse_scene(text, "scene.yaml");
  const anim::VectorTrack& track = *scene.objects[0].motion.position;
  const anim::RotationTrack& turn = *scene.objects[0].motion.orientation;
  // 1e-12 s inside the path: the curve has moved |v| 1e-12 (|v| < 10 m/s, 10 rad/s) from the key.
  constexpr double kInside = 1e-12, kEnds = 1e-10;
  EXPECT_LE((track.at(kInside) - track.keys().front().value).norm(), kEnds);
  EXPECT_LE((track.at(3.0 - kInside) - track.keys().back().value).norm(), kEnds);
  const Eigen::Vector4d last = turn.keys().back().value.coeffs(), end = turn.at(3.0 - kInside).coeffs();
  EXPECT_LE(std::min((end - last).norm(), (end + last).norm()), kEnds);
  // Inner keys are control points: the curve passes near, not through, them.
  EXPECT_GT((track.at(1.2) - track.keys()[2].value).norm(), 1e-3);
}

TEST(MotionDerivatives, BsplineThroughPassesThroughEveryKey) {
  Random random(math::test::kSeed);
  const std::string keys = keyframes(random, true, true, false, kEvenKeyTimes);
  const Scene through = parse_scene(with_objects(object("a", keys + "    interpolation: bspline_through\n")), "s.yaml");
  const Scene control = parse_scene(with_objects(object("a", keys + "    interpolation: bspline\n")), "s.yaml");
  // The keys as written: those of the control-point spline (which keeps them as they are).
  const std::vector<anim::VectorKey>& p = control.objects[0].motion.position->keys();
  const std::vector<anim::RotationKey>& q = control.objects[0].motion.orientation->keys();
  double position_error = 0.0, angle_error = 0.0, miss = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const math::Pose at = poses_at(through, p[k].t_s).world_from_object[0];
    position_error = std::max(position_error, (at.translation - p[k].value).norm());
    angle_error = std::max(angle_error, math::angular_distance(at.rotation, q[k].value));
    miss = std::max(miss, (poses_at(control, p[k].t_s).world_from_object[0].translation - p[k].value).norm());
  }
  EXPECT_LE(position_error, 1e-12);  // a direct solve: rounding only
  EXPECT_LE(angle_error, 1e-10);     // iterated to 1e-12 rad a key
  EXPECT_GT(miss, 1e-2);             // the plain bspline passes by its inner keys
}

TEST(MotionDerivatives, AStaticSceneHasZeroRates) {
  const Scene scene = parse_scene(with_objects(object("a", "    position: [1, 2, 3]\n")), "scene.yaml");
  const ScenePoses at = poses_at(scene, 1.0, Derivatives::yes);
  EXPECT_EQ(at.camera_rates->linear_order, 2);
  EXPECT_EQ(at.object_rates[0].velocity, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace quatcam::scene::test
