#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <utility>

#include "anim/bspline_through.h"
#include "document/values.h"
#include "math/rotation.h"
#include "scene/detail/motion.h"

namespace quatcam::scene::detail {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
/// An orbit is expanded into position keys this far apart, a cubic through them. Catmull-Rom's
/// one-sided tangents in the first and last segment dominate the error, which falls with the
/// square of the step: 0.5° keeps the path within 5e-6 of the radius there (1e-10 inside).
constexpr double kOrbitKeyStepDeg = 0.5;

struct ParsedKey {
  double t_s = 0.0;
  document::Value item;
  std::optional<Eigen::Vector3d> position;
  std::optional<document::Value> orientation;  // parsed once positions are known (look_at needs them)
  std::optional<Eigen::Vector3d> scale;
  anim::Easing ease = anim::Easing::none;
  bool long_way = false;
  std::optional<document::Value> long_way_value;  // where long_way is given, for errors
};

anim::Easing parse_easing(const document::Value& v) {
  const std::string name = v.as_string("ease");
  if (name == "none") return anim::Easing::none;
  if (name == "in") return anim::Easing::in;
  if (name == "out") return anim::Easing::out;
  if (name == "in_out") return anim::Easing::in_out;
  v.fail(fmt::format("unknown easing '{}'{}", document::quote_excerpt(name), document::suggestion(name, {"none", "in", "out", "in_out"})));
}

Eigen::Vector3d parse_scale(const document::Value& v) {
  Eigen::Vector3d s = v.is_sequence() ? v.as_vec3("scale") : Eigen::Vector3d::Constant(v.as_double("scale"));
  for (int i = 0; i < 3; ++i) {
    if (s[i] == 0.0) v.fail("scale must not be zero");
  }
  return s;
}

std::vector<ParsedKey> parse_keys(const document::Value& keyframes) {
  std::vector<ParsedKey> keys;
  for (const document::Value& item : keyframes.as_sequence("keyframes")) {
    const document::Map key(item, "keyframe", {"t", "position", "orientation", "scale", "ease", "long_way"});
    ParsedKey k{0.0, item, {}, {}, {}, anim::Easing::none, false, {}};
    const document::Value t = key.require("t");
    k.t_s = t.as_double("t");
    if (!keys.empty() && k.t_s <= keys.back().t_s) {
      t.fail(k.t_s == keys.back().t_s
                 ? fmt::format("duplicate keyframe time t = {} (also at line {})", k.t_s, keys.back().item.loc().line)
                 : fmt::format("keyframes out of order: t = {} after t = {} (line {}); expected increasing times",
                               k.t_s, keys.back().t_s, keys.back().item.loc().line));
    }
    if (auto v = key.find("position")) k.position = v->as_vec3("position");
    if (auto v = key.find("orientation")) k.orientation = *v;
    if (auto v = key.find("scale")) k.scale = parse_scale(*v);
    if (!k.position && !k.orientation && !k.scale) {
      item.fail(fmt::format("keyframe at t = {} has no position, orientation or scale", k.t_s));
    }
    if (auto v = key.find("ease")) k.ease = parse_easing(*v);
    if (auto v = key.find("long_way")) {
      k.long_way = v->as_bool("long_way");
      k.long_way_value = *v;
      if (!k.orientation) v->fail("long_way applies to the orientation arriving at this key, and this key has none");
    }
    keys.push_back(std::move(k));
  }
  if (keys.empty()) keyframes.fail("keyframes is empty; expected at least one key");
  return keys;
}

struct Interpolation {
  anim::VectorInterpolation position = anim::VectorInterpolation::linear;
  bool position_given = false;  // an orbit's default is cubic
  anim::OrientationInterpolation orientation = anim::OrientationInterpolation::slerp;
  anim::VectorInterpolation scale = anim::VectorInterpolation::linear;
  bool screw = false;
  /// `bspline_through`: the B-spline passes through the keys (anim/bspline_through.h).
  bool position_through = false;
  bool orientation_through = false;
  /// Where an orientation-only interpolation was given (`interpolation: squad`, or the
  /// `orientation:` of its mapping): a target, which sets the orientation, refuses it there.
  std::optional<SourceLoc> orientation_given_at;
  std::string orientation_name;
};

std::optional<anim::OrientationInterpolation> orientation_named(std::string_view n) {
  using O = anim::OrientationInterpolation;
  if (n == "slerp") return O::slerp;
  if (n == "squad") return O::squad;
  if (n == "nlerp") return O::nlerp;
  if (n == "step") return O::step;
  if (n == "componentwise") return O::componentwise;
  if (n == "euler") return O::euler;
  if (n == "bspline") return O::bspline;
  return std::nullopt;
}

std::optional<anim::VectorInterpolation> vector_named(std::string_view n) {
  using V = anim::VectorInterpolation;
  if (n == "linear") return V::linear;
  if (n == "cubic") return V::cubic;
  if (n == "step") return V::step;
  if (n == "bspline") return V::bspline;
  return std::nullopt;
}

Interpolation parse_interpolation(const document::Value& v) {
  Interpolation out;
  if (v.is_scalar()) {
    const std::string name = v.as_string("interpolation");
    if (name == "screw") {
      out.screw = true;
    } else if (name == "step") {
      out.position = out.scale = anim::VectorInterpolation::step;
      out.position_given = true;
      out.orientation = anim::OrientationInterpolation::step;
    } else if (name == "bspline" || name == "bspline_through") {
      // Position and orientation both (scale stays linear): the C² path of docs/motion.md.
      out.position = anim::VectorInterpolation::bspline;
      out.position_given = true;
      out.orientation = anim::OrientationInterpolation::bspline;
      out.position_through = out.orientation_through = name == "bspline_through";
    } else if (auto o = orientation_named(name)) {
      out.orientation = *o;
      out.orientation_given_at = v.loc();
      out.orientation_name = name;
    } else {
      v.fail(fmt::format("unknown interpolation '{}'{}", document::quote_excerpt(name),
                         document::suggestion(name, {"slerp", "squad", "nlerp", "step", "screw", "componentwise", "euler", "bspline", "bspline_through"})));
    }
    return out;
  }
  const document::Map map(v, "interpolation", {"position", "orientation", "scale"});
  for (const char* channel : {"position", "scale"}) {
    if (auto c = map.find(channel)) {
      const std::string name = c->as_string(channel);
      const bool through = name == "bspline_through" && std::string_view(channel) == "position";
      const auto interp = through ? std::optional(anim::VectorInterpolation::bspline) : vector_named(name);
      if (!interp) {
        c->fail(fmt::format("unknown {} interpolation '{}'{}", channel, document::quote_excerpt(name),
                            std::string_view(channel) == "position"
                                ? document::suggestion(name, {"linear", "cubic", "step", "bspline", "bspline_through"})
                                : document::suggestion(name, {"linear", "cubic", "step", "bspline"})));
      }
      if (through) out.position_through = true;
      (std::string_view(channel) == "position" ? out.position : out.scale) = *interp;
      if (std::string_view(channel) == "position") out.position_given = true;
    }
  }
  if (auto c = map.find("orientation")) {
    const std::string name = c->as_string("orientation");
    out.orientation_through = name == "bspline_through";
    const auto interp = out.orientation_through ? std::optional(anim::OrientationInterpolation::bspline) : orientation_named(name);
    if (!interp) {
      c->fail(fmt::format("unknown orientation interpolation '{}'{}", document::quote_excerpt(name),
                          document::suggestion(name, {"slerp", "squad", "nlerp", "step", "componentwise", "euler", "bspline", "bspline_through"})));
    }
    out.orientation = *interp;
    out.orientation_given_at = c->loc();
    out.orientation_name = name;
  }
  return out;
}

/// Position keys on a circle about +Y: p(θ) = centre + (r sin θ, height, r cos θ), θ from
/// start_deg turning counter-clockwise seen from above by 360° × turns between start and end.
std::vector<anim::VectorKey> orbit_keys(const document::Value& v, std::optional<double> duration_s,
                                        Eigen::Vector3d& centre, anim::Orbit& orbit) {
  const document::Map map(v, "orbit", {"center", "radius", "height", "turns", "start_deg", "start", "end"});
  centre = map.has("center") ? map.get("center").as_vec3("center") : Eigen::Vector3d::Zero();
  const document::Value radius_value = map.require("radius");
  const double radius = radius_value.as_double("radius");
  if (!(radius > 0.0)) radius_value.fail(fmt::format("radius must be positive, got {}", radius));
  const double height = map.has("height") ? map.get("height").as_double("height") : 0.0;
  const double turns = map.has("turns") ? map.get("turns").as_double("turns") : 1.0;
  if (turns == 0.0) map.get("turns").fail("turns must not be zero");
  const double start_deg = map.has("start_deg") ? map.get("start_deg").as_double("start_deg") : 0.0;
  const double start_s = map.has("start") ? map.get("start").as_double("start") : 0.0;
  double end_s = 0.0;
  if (auto e = map.find("end")) {
    end_s = e->as_double("end");
  } else if (duration_s) {
    end_s = *duration_s;  // the orbit ends with the render
  } else {
    v.fail("orbit needs an end time (end: SECONDS) or render.duration");
  }
  if (!(end_s > start_s)) {
    (map.has("end") ? map.get("end") : v).fail(fmt::format("orbit end ({} s) must come after its start ({} s)", end_s, start_s));
  }
  orbit = anim::Orbit{centre, radius, height, turns, start_deg, start_s, end_s};
  const int steps = std::max(4, static_cast<int>(std::ceil(std::abs(turns) * 360.0 / kOrbitKeyStepDeg)));
  std::vector<anim::VectorKey> keys;
  keys.reserve(static_cast<std::size_t>(steps) + 1);
  for (int i = 0; i <= steps; ++i) {
    const double u = static_cast<double>(i) / steps;
    const double theta = (start_deg + 360.0 * turns * u) * kDegToRad;
    keys.push_back({start_s + u * (end_s - start_s),
                    centre + Eigen::Vector3d(radius * std::sin(theta), height, radius * std::cos(theta)),
                    anim::Easing::none});
  }
  return keys;
}

template <typename E>
E named(const document::Value& v, std::string_view what, std::initializer_list<std::pair<std::string_view, E>> names,
        std::initializer_list<std::string_view> known) {
  const std::string name = v.as_string(what);
  for (const auto& [n, e] : names) {
    if (n == name) return e;
  }
  v.fail(fmt::format("unknown {} '{}'{}", what, document::quote_excerpt(name), document::suggestion(name, known)));
}

/// `trajectory: {file, format, time_offset, time_scale, ...}` (see trajectory.h): the file's
/// path relative to the scene file, and the conventions that the format leaves open. A key the
/// format fixes is an error at that key, saying what the format fixes.
poses::TrajectoryOptions parse_trajectory_options(const document::Value& v, poses::TrajectoryRole role, std::filesystem::path& path) {
  const document::Map map(v, "trajectory",
                {"file", "format", "time_offset", "time_scale", "camera_axes", "direction", "quaternion_order",
                 "time_unit", "rate", "times", "columns"});
  poses::TrajectoryOptions options;
  options.role = role;
  options.given_at = v.loc();
  const std::filesystem::path dir = std::filesystem::path(v.file()).parent_path();
  const document::Value file = map.require("file");
  const std::string file_name = file.as_string("file");
  if (file_name.empty()) file.fail("trajectory file path is empty");
  path = dir / file_name;
  options.given_at = file.loc();
  const document::Value format_value = map.require("format");
  const std::string format_name = format_value.as_string("format");
  const auto format = poses::trajectory_format_named(format_name);
  if (!format) {
    format_value.fail(fmt::format("unknown trajectory format '{}'{}", document::quote_excerpt(format_name),
                                  document::suggestion(format_name, {"tum", "kitti", "colmap", "nerfstudio", "csv"})));
  }
  options.format = *format;
  for (const std::string& key : map.keys()) {
    const std::string why = poses::fixed_by_format(options.format, key, role);
    if (!why.empty()) map.get(key).fail(fmt::format("{}; remove {}", why, key));
  }
  if (auto t = map.find("time_offset")) options.time_offset_s = t->as_double("time_offset");
  if (auto t = map.find("time_scale")) {
    options.time_scale = t->as_double("time_scale");
    if (!(options.time_scale > 0.0)) t->fail(fmt::format("time_scale must be positive, got {}", options.time_scale));
  }
  if (auto a = map.find("camera_axes")) {
    options.camera_axes = named<poses::CameraAxes>(*a, "camera_axes", {{"opencv", poses::CameraAxes::opencv}, {"opengl", poses::CameraAxes::opengl}},
                                            {"opencv", "opengl"});
  }
  if (auto d = map.find("direction")) {
    options.direction = named<poses::PoseDirection>(
        *d, "direction", {{"camera_to_world", poses::PoseDirection::camera_to_world}, {"world_to_camera", poses::PoseDirection::world_to_camera}},
        {"camera_to_world", "world_to_camera"});
  }
  if (auto u = map.find("time_unit")) {
    options.time_unit = named<poses::TimeUnit>(
        *u, "time_unit", {{"s", poses::TimeUnit::s}, {"ms", poses::TimeUnit::ms}, {"us", poses::TimeUnit::us}, {"ns", poses::TimeUnit::ns}},
        {"s", "ms", "us", "ns"});
  }
  if (auto r = map.find("rate")) {
    options.rate_hz = r->as_double("rate");
    if (!(*options.rate_hz > 0.0)) r->fail(fmt::format("rate must be positive (samples per second), got {}", *options.rate_hz));
  }
  if (auto t = map.find("times")) {
    const std::string times = t->as_string("times");
    if (times.empty()) t->fail("times file path is empty");
    options.times_file = dir / times;
    options.times_given_at = t->loc();
  }
  if (auto c = map.find("columns")) {
    const document::Map columns(*c, "columns", {"t", "x", "y", "z", "qw", "qx", "qy", "qz"});
    poses::CsvColumns& out = options.columns;
    for (auto [key, field] : {std::pair{"t", &out.t}, {"x", &out.x}, {"y", &out.y}, {"z", &out.z},
                              {"qw", &out.qw}, {"qx", &out.qx}, {"qy", &out.qy}, {"qz", &out.qz}}) {
      if (auto name = columns.find(key)) {
        *field = name->as_string(key);
        if (field->empty()) name->fail(fmt::format("columns.{} is empty; expected a header name", key));
      }
    }
  }
  // What the format needs and the scene must give is checked by the reader, at `file`.
  if (options.format == poses::TrajectoryFormat::kitti && map.has("rate") && map.has("times")) {
    map.get("times").fail("a KITTI trajectory takes its times from a times file or a rate, not both");
  }
  return options;
}

/// A trajectory's samples as a linear position track and a slerp orientation track: between
/// samples the pose moves at constant speed along the chord and turns at constant angular speed
/// along the shorter arc; before the first sample and after the last the end pose is held.
void trajectory_motion(const poses::Trajectory& trajectory, Motion& motion) {
  std::vector<anim::VectorKey> positions;
  std::vector<anim::RotationKey> rotations;
  positions.reserve(trajectory.samples.size());
  rotations.reserve(trajectory.samples.size());
  for (const poses::TrajectorySample& s : trajectory.samples) {
    positions.push_back({s.t_s, s.pose.translation, anim::Easing::none});
    rotations.push_back({s.t_s, s.pose.rotation, anim::Easing::none, false});
  }
  motion.position.emplace(std::move(positions), anim::VectorInterpolation::linear);
  motion.orientation.emplace(std::move(rotations), anim::OrientationInterpolation::slerp);
  motion.last_key_s = trajectory.samples.back().t_s;
}

/// The motion of `trajectory:`, which gives the whole pose at every time: any other key that
/// moves or places the pose beside it is an error.
Motion motion_from_trajectory(const document::Map& map, const document::Value& trajectory, poses::TrajectoryRole role) {
  for (const char* key : {"keyframes", "orbit", "position", "orientation", "target", "up", "interpolation",
                          "constant_speed", "euler_order"}) {
    if (map.has(key)) {
      map.get(key).fail(fmt::format("{} and trajectory both set the pose; a trajectory gives position and "
                                    "orientation at every time, give one",
                                    key));
    }
  }
  Motion motion;
  std::filesystem::path path;
  const poses::TrajectoryOptions options = parse_trajectory_options(trajectory, role, path);
  const poses::Trajectory read = poses::read_trajectory(path, options);
  if (math::NormalisationReport* report = trajectory.normalisations()) report->merge(read.normalisations);
  trajectory_motion(read, motion);
  return motion;
}

/// `euler_order:`, which only interpolation euler takes and which it needs.
std::optional<math::EulerSequence> euler_order_of(const document::Map& map, const Interpolation& interp) {
  std::optional<math::EulerSequence> euler_order;
  if (auto v = map.find("euler_order")) {
    const std::string name = v->as_string("euler_order");
    euler_order = math::parse_euler_sequence(name);
    if (!euler_order) v->fail(fmt::format("Euler order '{}' is not a sequence; expected e.g. ZYX (intrinsic) or xyz (extrinsic)", name));
    if (interp.orientation != anim::OrientationInterpolation::euler) v->fail("euler_order applies only to interpolation: euler");
  }
  if (interp.orientation == anim::OrientationInterpolation::euler && !euler_order) {
    map.get("interpolation").fail("interpolation euler needs euler_order (e.g. euler_order: ZYX)");
  }
  return euler_order;
}

/// The position keys, from keyframes or from an orbit (never both, nor beside `position:`).
/// An orbit sets `orbit_centre` and, unless a position interpolation is given (which then
/// interpolates the orbit's keys), `orbit`: the circle in closed form.
std::vector<anim::VectorKey> position_keys_of(const document::Map& map, const std::vector<ParsedKey>& keys,
                                              std::optional<double> duration_s, Interpolation& interp,
                                              Eigen::Vector3d& orbit_centre, std::optional<anim::Orbit>& orbit) {
  std::vector<anim::VectorKey> position_keys;
  for (const ParsedKey& k : keys) {
    if (k.position) position_keys.push_back({k.t_s, *k.position, k.ease});
  }
  if (!position_keys.empty() && map.has("position")) {
    map.get("position").fail("position is also given by keyframes; give it in one place");
  }
  if (auto v = map.find("orbit")) {
    if (!position_keys.empty()) v->fail("orbit and keyframes with positions both move the position; give one");
    if (map.has("position")) map.get("position").fail("position is also given by the orbit; give one");
    anim::Orbit circle;
    position_keys = orbit_keys(*v, duration_s, orbit_centre, circle);
    if (!interp.position_given && !interp.screw) orbit = circle;
    if (!interp.position_given) interp.position = anim::VectorInterpolation::cubic;
  }
  return position_keys;
}

/// A uniform B-spline's keys are evenly spaced in time (anim::kEvenSpacing); else an error at
/// `interpolation:` naming the first interval that differs.
template <typename Key>
void require_even_key_times(const document::Map& map, const std::vector<Key>& keys) {
  for (std::size_t i = 2; i < keys.size(); ++i) {
    const double first = keys[1].t_s - keys[0].t_s, here = keys[i].t_s - keys[i - 1].t_s;
    if (std::abs(here - first) > anim::kEvenSpacing * first) {
      map.get("interpolation").fail(fmt::format(
          "bspline is a uniform B-spline: expected evenly spaced key times, but the key at t = {} comes {} s after "
          "the one before and the second key {} s after the first",
          keys[i].t_s, here, first));
    }
  }
}

/// The position track of `position_keys` (none without keys), re-timed by `constant_speed:`
/// where the path allows it.
void set_position_track(const document::Map& map, const std::vector<anim::VectorKey>& position_keys,
                        const Interpolation& interp, Motion& motion) {
  const bool constant_speed = map.has("constant_speed") && map.get("constant_speed").as_bool("constant_speed");
  if (constant_speed && position_keys.size() < 2) {
    map.get("constant_speed").fail("constant_speed needs a path: at least two keys with positions");
  }
  if (constant_speed && interp.screw) {
    map.get("constant_speed").fail("constant_speed re-times a position path; with interpolation screw the pose moves along its screw at the keys' own times");
  }
  if (constant_speed && interp.position == anim::VectorInterpolation::step) {
    map.get("constant_speed").fail("constant_speed needs a continuous path; position interpolation step jumps");
  }
  if (constant_speed && interp.position == anim::VectorInterpolation::bspline) {
    map.get("constant_speed").fail("constant_speed re-times Catmull-Rom and linear paths; a bspline keeps the keys' times");
  }
  if (interp.position == anim::VectorInterpolation::bspline) require_even_key_times(map, position_keys);
  if (!position_keys.empty()) {
    motion.position.emplace(interp.position_through ? anim::bspline_controls_through(position_keys) : position_keys,
                            interp.position, constant_speed);
  }
}

/// The keyframes' orientations as rotation keys (a look_at from the key's position, else the
/// position track's, else the rest position), with the parsed key of each in `sources`.
std::vector<anim::RotationKey> rotation_keys_of(const document::Map& map, const std::vector<ParsedKey>& keys,
                                                const Motion& motion, const math::Pose& rest,
                                                std::vector<const ParsedKey*>& sources) {
  std::vector<anim::RotationKey> rotation_keys;
  for (const ParsedKey& k : keys) {
    if (!k.orientation) continue;
    const Eigen::Vector3d at = k.position ? *k.position
                               : motion.position ? motion.position->at(k.t_s)
                                                 : rest.translation;
    rotation_keys.push_back({k.t_s, document::parse_orientation(*k.orientation, at), k.ease, k.long_way});
    sources.push_back(&k);
  }
  if (!rotation_keys.empty() && map.has("orientation")) {
    map.get("orientation").fail("orientation is also given by keyframes; give it in one place");
  }
  return rotation_keys;
}

/// `target:` (a point, or an object's name left in `target_name`) or an orbit's centre, and
/// `up:`, which only a target takes.
void set_target(const document::Map& map, bool has_rotation_keys, const Eigen::Vector3d& orbit_centre,
                std::optional<TargetName>& target_name, Motion& motion) {
  if (auto v = map.find("target")) {
    if (has_rotation_keys) v->fail("target and keyframes with orientations both set the orientation; give one");
    if (map.has("orientation")) v->fail("target and orientation both set the orientation; give one");
    Motion::Target target;
    target.loc = v->loc();
    if (v->is_scalar()) {
      target_name = TargetName{v->as_string("target"), *v};
    } else {
      target.point = v->as_vec3("target");
    }
    motion.target = target;
  } else if (map.has("orbit") && !has_rotation_keys && !map.has("orientation")) {
    // An orbit looks at its centre unless told otherwise.
    motion.target = Motion::Target{orbit_centre, std::nullopt, Eigen::Vector3d::UnitY(), map.get("orbit").loc()};
  }
  if (auto v = map.find("up")) {
    if (!motion.target) v->fail("up applies to target (orientation look_at has its own up)");
    motion.target->up = v->as_vec3("up");
    if (motion.target->up.norm() < 1e-12) v->fail("up must not be zero");
  }
}

/// interpolation screw: every key has position and orientation; the screw track replaces the
/// position track.
void set_screw(const document::Map& map, const std::vector<ParsedKey>& keys,
               const std::vector<anim::RotationKey>& rotation_keys,
               const std::vector<anim::VectorKey>& position_keys, Motion& motion) {
  for (const ParsedKey& k : keys) {
    if (!k.position || !k.orientation) {
      k.item.fail(fmt::format("interpolation screw moves the whole pose: the key at t = {} needs both position and orientation", k.t_s));
    }
  }
  if (keys.empty()) map.get("interpolation").fail("interpolation screw needs keyframes");
  std::vector<anim::PoseKey> pose_keys;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    pose_keys.push_back({keys[i].t_s, math::Pose{rotation_keys[i].value, position_keys[i].value}, keys[i].ease});
  }
  motion.screw.emplace(std::move(pose_keys));
  motion.position.reset();
}

/// The orientation track, after the checks of long_way and of componentwise interpolation
/// between consecutive keys.
void set_orientation_track(const std::vector<ParsedKey>& keys,
                           const std::vector<anim::RotationKey>& rotation_keys,
                           const std::vector<const ParsedKey*>& rotation_sources,
                           const Interpolation& interp,
                           const std::optional<math::EulerSequence>& euler_order, Motion& motion) {
  using O = anim::OrientationInterpolation;
  const bool arcs = interp.orientation == O::slerp || interp.orientation == O::squad || interp.orientation == O::nlerp;
  for (const ParsedKey& k : keys) {
    if (k.long_way && !arcs) k.long_way_value->fail("long_way needs an interpolation along arcs (slerp, squad or nlerp)");
  }
  for (std::size_t i = 1; i < rotation_keys.size(); ++i) {
    const anim::RotationKey& a = rotation_keys[i - 1];
    const anim::RotationKey& b = rotation_keys[i];
    const document::Value& b_item = rotation_sources[i]->item;
    // |<a|b>| = 1: the same rotation, so no longer arc exists to take.
    if (b.long_way && std::abs(a.value.dot(b.value)) > 1.0 - 1e-12) {
      b_item.fail(fmt::format("long_way: the key at t = {} has the same orientation as the one before; there is no longer arc", b.t_s));
    }
    // Componentwise lerp of q and -q passes through zero: no rotation is defined midway.
    // (coeffs() is Eigen's x, y, z, w order; the norm of the sum does not depend on it.)
    // The chord's closest approach to zero is |a + b| / 2 for unit keys: refuse within 1e-6,
    // the keys' own unit tolerance, as the track does.
    if (interp.orientation == O::componentwise && (a.value.coeffs() + b.value.coeffs()).norm() / 2.0 < 1e-6) {
      b_item.fail(fmt::format("componentwise interpolation from the key before to the key at t = {} passes through the zero quaternion (the keys are q and -q); flip the sign of one", b.t_s));
    }
  }
  if (!interp.orientation_through) {
    motion.orientation.emplace(rotation_keys, interp.orientation, euler_order);
    return;
  }
  std::vector<anim::RotationKey> controls;
  try {
    controls = anim::bspline_controls_through(rotation_keys);
  } catch (const PreconditionError&) {
    throw InputError(rotation_sources.front()->item.loc(),
                     "bspline_through found no control rotations that pass through these orientation keys (a step "
                     "between keys close to 180°?); expected keys that turn less between neighbours, or bspline");
  }
  motion.orientation.emplace(controls, interp.orientation, euler_order);
}

/// The scale track of the keyframes' scales (never beside `scale:`).
void set_scale_track(const document::Map& map, const std::vector<ParsedKey>& keys, const Interpolation& interp,
                     Motion& motion) {
  std::vector<anim::VectorKey> scale_keys;
  for (const ParsedKey& k : keys) {
    if (k.scale) scale_keys.push_back({k.t_s, *k.scale, k.ease});
  }
  if (!scale_keys.empty()) {
    if (map.has("scale")) map.get("scale").fail("scale is also given by keyframes; give it in one place");
    motion.scale.emplace(scale_keys, interp.scale);
  }
}

}  // namespace

Motion parse_motion(const document::Map& map, const math::Pose& rest, std::optional<double> duration_s,
                    std::optional<TargetName>& target_name, poses::TrajectoryRole role) {
  if (auto v = map.find("trajectory")) return motion_from_trajectory(map, *v, role);
  Motion motion;
  Interpolation interp;
  if (auto v = map.find("interpolation")) interp = parse_interpolation(*v);
  const std::optional<math::EulerSequence> euler_order = euler_order_of(map, interp);

  std::vector<ParsedKey> keys;
  if (auto v = map.find("keyframes")) keys = parse_keys(*v);
  Eigen::Vector3d orbit_centre = Eigen::Vector3d::Zero();
  const std::vector<anim::VectorKey> position_keys =
      position_keys_of(map, keys, duration_s, interp, orbit_centre, motion.orbit);
  set_position_track(map, position_keys, interp, motion);

  std::vector<const ParsedKey*> rotation_sources;  // the parsed key of each rotation key
  const std::vector<anim::RotationKey> rotation_keys =
      rotation_keys_of(map, keys, motion, rest, rotation_sources);
  set_target(map, !rotation_keys.empty(), orbit_centre, target_name, motion);
  if (motion.target && interp.orientation_given_at) {
    // A target sets the orientation at every time: nothing is left to interpolate.
    throw InputError(*interp.orientation_given_at,
                     fmt::format("interpolation {} turns between orientation keys, but {} sets the "
                                 "orientation at every time; remove one",
                                 interp.orientation_name,
                                 map.has("target") ? "target" : "the orbit looks at its centre and"));
  }

  if (interp.screw) {
    set_screw(map, keys, rotation_keys, position_keys, motion);
  } else if (!rotation_keys.empty()) {
    if (interp.orientation == anim::OrientationInterpolation::bspline) require_even_key_times(map, rotation_keys);
    set_orientation_track(keys, rotation_keys, rotation_sources, interp, euler_order, motion);
  }
  set_scale_track(map, keys, interp, motion);
  // The last key of any channel (an orbit's position keys may end after the keyframes).
  if (!keys.empty()) motion.last_key_s = keys.back().t_s;
  if (!position_keys.empty()) {
    motion.last_key_s = std::max(motion.last_key_s.value_or(position_keys.back().t_s), position_keys.back().t_s);
  }
  return motion;
}

}  // namespace quatcam::scene::detail
