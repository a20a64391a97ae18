#include "poses/pose_formats.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "base/error.h"
#include "document/yaml_reader.h"
#include "math/pose.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace quatcam::poses {
namespace {

using Json = nlohmann::ordered_json;  // keys stay in the order written, as documented

// The shortest decimal that reads back as the same double (fmt's default, Dragonbox): at most
// 17 significant digits, so text round-trips exactly. nlohmann::json writes doubles the same
// way (shortest round-trip), so every format agrees.
// −0 is written as 0: x + 0.0 is +0 for x = −0 and x otherwise, the same value either way.
double tidy(double value) { return value + 0.0; }
std::string number(double value) { return fmt::format("{}", tidy(value)); }

[[noreturn]] void fail(std::string_view function, const std::string& detail) {
  throw PreconditionError(function, detail);
}

void require_finite(std::string_view function, std::string_view name, double value) {
  if (!std::isfinite(value)) fail(function, fmt::format("{} = {} is not finite", name, value));
}

void require_finite(std::string_view function, std::string_view name,
                    const Eigen::Vector3d& v) {
  if (!v.allFinite())
    fail(function, fmt::format("{} = [{}, {}, {}] is not finite", name, v.x(), v.y(), v.z()));
}

enum class Names { any, file_required, colmap };

// Every precondition of the header, checked once before anything is written.
void check_sequence(const PoseSequence& sequence, std::string_view function, Names names) {
  if (sequence.width <= 0 || sequence.height <= 0)
    fail(function, fmt::format("image size {}x{} must be positive", sequence.width,
                               sequence.height));
  if (!std::isfinite(sequence.fps) || sequence.fps <= 0.0)
    fail(function, fmt::format("fps = {} must be positive and finite", sequence.fps));
  const camera::Intrinsics& k = sequence.intrinsics;
  // An orthographic camera has no focal length (and quatcam's json read back gives none).
  const bool pinhole = sequence.projection == camera::Projection::perspective;
  if (pinhole && !(std::isfinite(k.fx) && k.fx > 0.0 && std::isfinite(k.fy) && k.fy > 0.0))
    fail(function, fmt::format("focal lengths fx = {}, fy = {} must be positive and finite",
                               k.fx, k.fy));
  require_finite(function, "intrinsics.cx", k.cx);
  require_finite(function, "intrinsics.cy", k.cy);

  std::set<int> frame_indices;
  for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
    const FrameRecord& frame = sequence.frames[i];
    const std::string at = fmt::format("frames[{}]", i);
    if (frame.frame < 0) fail(function, fmt::format("{}.frame = {} is negative", at, frame.frame));
    if (!frame_indices.insert(frame.frame).second)
      fail(function, fmt::format("{}.frame = {} appears twice", at, frame.frame));
    require_finite(function, at + ".t_s", frame.t_s);
    if (names != Names::any && frame.file.empty())
      fail(function, fmt::format("{}.file is empty", at));
    if (names == Names::colmap && frame.file.find_first_of(" \t\r\n") != std::string::npos)
      fail(function, fmt::format("{}.file = '{}' contains white space, which COLMAP's "
                                 "images.txt cannot hold",
                                 at, frame.file));
    math::require_unit(frame.world_from_camera.rotation, function,
                       at + ".world_from_camera.rotation");
    require_finite(function, at + ".world_from_camera.translation",
                   frame.world_from_camera.translation);

    std::set<std::string_view> object_names;
    for (std::size_t j = 0; j < frame.objects.size(); ++j) {
      const ObjectPose& object = frame.objects[j];
      const std::string object_at = fmt::format("{}.objects[{}]", at, j);
      if (!object_names.insert(object.name).second)
        fail(function, fmt::format("{}.name = '{}' appears twice in the frame", object_at,
                                   object.name));
      math::require_unit(object.world_from_object.rotation, function,
                         object_at + ".world_from_object.rotation");
      require_finite(function, object_at + ".world_from_object.translation",
                     object.world_from_object.translation);
      require_finite(function, object_at + ".scale", object.scale);
    }
  }
}

Json vector_json(const Eigen::Vector3d& v) {
  return Json::array({tidy(v.x()), tidy(v.y()), tidy(v.z())});
}

// Named parts, so the order is never implied (CONVENTIONS).
Json quaternion_json(const Eigen::Quaterniond& q) {
  Json out = Json::object();
  out["w"] = tidy(q.w());
  out["x"] = tidy(q.x());
  out["y"] = tidy(q.y());
  out["z"] = tidy(q.z());
  return out;
}

void add_rates_json(const math::PoseRates& rates, const Eigen::Quaterniond& unit_q, Json& out) {
  const Eigen::Quaterniond q_bar = math::conjugate(unit_q);
  const auto entry = [](bool exists, const Eigen::Vector3d& v) { return exists ? vector_json(v) : Json(nullptr); };
  out["velocity"] = entry(rates.linear_order >= 1, rates.velocity);
  out["acceleration"] = entry(rates.linear_order >= 2, rates.acceleration);
  out["angular_velocity_world"] = entry(rates.angular_order >= 1, rates.angular_velocity_world);
  out["angular_velocity_body"] = entry(rates.angular_order >= 1, math::rotate(q_bar, rates.angular_velocity_world));
  out["angular_acceleration_world"] = entry(rates.angular_order >= 2, rates.angular_acceleration_world);
  out["angular_acceleration_body"] =
      entry(rates.angular_order >= 2, math::rotate(q_bar, rates.angular_acceleration_world));
}

Json rows_json(const Eigen::Matrix4d& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back(Json::array({tidy(m(r, 0)), tidy(m(r, 1)), tidy(m(r, 2)), tidy(m(r, 3))}));
  return rows;
}

// One scalar or key as nlohmann writes it: numbers shortest round-trip, strings escaped; invalid
// UTF-8 throws type_error (strict), caught in dump().
std::string scalar_text(const Json& scalar) {
  return scalar.dump(-1, ' ', false, Json::error_handler_t::strict);
}

// nlohmann's dump(2) with one change of layout: an array of numbers stays on one line
// ("position": [1.0, 2.0, 3.0], each row of a matrix), so a frame reads as a few lines.
void write_json(const Json& json, int indent, std::string& out) {
  const bool is_object = json.is_object();
  if (!is_object && !json.is_array()) {
    out += scalar_text(json);
    return;
  }
  if (json.empty()) {
    out += is_object ? "{}" : "[]";
    return;
  }
  const bool numbers_only =
      !is_object && std::all_of(json.begin(), json.end(),
                                [](const Json& element) { return element.is_number(); });
  if (numbers_only) {
    out += '[';
    for (auto it = json.begin(); it != json.end(); ++it) {
      if (it != json.begin()) out += ", ";
      out += scalar_text(*it);
    }
    out += ']';
    return;
  }
  out += is_object ? "{\n" : "[\n";
  const std::size_t inner = static_cast<std::size_t>(indent) + 2;
  for (auto it = json.begin(); it != json.end(); ++it) {
    if (it != json.begin()) out += ",\n";
    out.append(inner, ' ');
    if (is_object) out += scalar_text(Json(it.key())) + ": ";
    write_json(*it, indent + 2, out);
  }
  out += '\n';
  out.append(static_cast<std::size_t>(indent), ' ');
  out += is_object ? '}' : ']';
}

// Two-space indentation and a final newline. Names and file names come from the scene file as
// UTF-8; invalid UTF-8 is a broken precondition rather than something to patch over.
std::string dump(const Json& json, std::string_view function) {
  try {
    std::string out;
    write_json(json, 0, out);
    return out + "\n";
  } catch (const Json::type_error& e) {
    fail(function, fmt::format("a name or file name is not valid UTF-8 ({})", e.what()));
  }
}

// world_from_cv = world_from_gl * gl_from_cv: q_cv = q_gl ⊗ (0, 1, 0, 0) = (−x, w, z, −y), the
// same position. Every product in it is with 0 or 1, so the parts are exact.
math::Pose world_from_cv(const math::Pose& world_from_gl) {
  return math::Pose{math::multiply(world_from_gl.rotation, math::gl_from_cv()),
                    world_from_gl.translation};
}

// A header line saying which frame each data line holds: "frames 0 to 23" when the indices run
// up by one from the first, else the indices in order.
std::string frame_list(const PoseSequence& sequence) {
  const auto& frames = sequence.frames;
  if (frames.empty()) return "no frames";
  bool consecutive = true;
  for (std::size_t i = 1; i < frames.size(); ++i)
    consecutive = consecutive && frames[i].frame == std::int64_t{frames[i - 1].frame} + 1;
  if (consecutive)
    return fmt::format("frames {} to {}", frames.front().frame, frames.back().frame);
  std::string out = "frames";
  for (const FrameRecord& frame : frames) out += fmt::format(" {}", frame.frame);
  return out;
}

/// nerf and colmap describe pinhole cameras only: an orthographic one is refused, not written
/// with intrinsics it does not have.
void refuse_orthographic(const PoseSequence& sequence, std::string_view format) {
  if (sequence.projection == camera::Projection::orthographic) {
    throw InputError(fmt::format("the camera is orthographic, and the {} format describes "
                                 "pinhole cameras only; expected --format json, tum or kitti",
                                 format));
  }
}

// ---- reading quatcam's json back -----------------------------------------------------------

// The document module reads JSON (as YAML) with file:line:column; its number conversion is
// correctly rounded, so the shortest round-trip decimals written above read back bit for bit.
using document::Map;
using document::Value;

Eigen::Quaterniond quaternion_of(const Value& value, std::string_view what) {
  const Map q(value, what, {"w", "x", "y", "z"});
  const Eigen::Quaterniond out = math::from_wxyz(q.require("w").as_double("w"), q.require("x").as_double("x"),
                                                 q.require("y").as_double("y"), q.require("z").as_double("z"));
  // Checked as the writer requires, and kept as written: normalising would change the bits.
  const double norm = out.norm();
  if (!(std::abs(norm - 1.0) <= math::kUnitTolerance)) {
    value.fail(fmt::format("{} wxyz({}, {}, {}, {}) has norm {}; expected a unit quaternion (within {} of 1)", what,
                           out.w(), out.x(), out.y(), out.z(), number(norm), math::kUnitTolerance));
  }
  return out;
}

// The rate keys of a pose, when it has them (all six, or none): the world values and orders;
// the body values follow from them.
std::optional<math::PoseRates> rates_of(const Map& pose, const std::string& what) {
  if (!pose.has("velocity")) return std::nullopt;  // the six keys of add_rates_json, or none
  math::PoseRates rates;
  const auto read = [&](const char* key, Eigen::Vector3d& out) {
    const Value v = pose.require(key);
    if (v.is_null()) return false;
    out = v.as_vec3(what + "." + key);
    return true;
  };
  Eigen::Vector3d body;
  const bool velocity = read("velocity", rates.velocity), acceleration = read("acceleration", rates.acceleration);
  const bool angular_velocity = read("angular_velocity_world", rates.angular_velocity_world);
  (void)read("angular_velocity_body", body);
  const bool angular_acceleration = read("angular_acceleration_world", rates.angular_acceleration_world);
  (void)read("angular_acceleration_body", body);
  rates.linear_order = velocity ? (acceleration ? 2 : 1) : 0;
  rates.angular_order = angular_velocity ? (angular_acceleration ? 2 : 1) : 0;
  return rates;
}

// Frame `index` of "frames"; `indices` collects the frame numbers seen, each once.
FrameRecord frame_of(const Value& value, std::size_t index, std::set<int>& indices) {
  const std::string what = fmt::format("frames[{}]", index);
  const Map f(value, what, {"frame", "time", "file", "camera", "objects", "ground_truth"});
  FrameRecord frame;
  const Value number_value = f.require("frame");
  frame.frame = number_value.as_int(what + ".frame");
  if (frame.frame < 0) number_value.fail(fmt::format("{}.frame = {} is negative", what, frame.frame));
  if (!indices.insert(frame.frame).second) {
    number_value.fail(fmt::format("{}.frame = {} appears twice in frames", what, frame.frame));
  }
  frame.t_s = f.require("time").as_double(what + ".time");
  if (f.has("file")) frame.file = f.get("file").as_string(what + ".file");
  const Map camera(f.require("camera"), what + ".camera", {"position", "orientation", "camera_to_world", "velocity", "acceleration", "angular_velocity_world", "angular_velocity_body",
                    "angular_acceleration_world", "angular_acceleration_body"});
  (void)camera.require("camera_to_world");
  frame.world_from_camera = math::Pose{quaternion_of(camera.require("orientation"), what + ".camera.orientation"),
                                       camera.require("position").as_vec3(what + ".camera.position")};
  frame.camera_rates = rates_of(camera, what + ".camera");
  const Value objects = f.require("objects");
  if (!objects.is_map()) objects.fail(fmt::format("expected a mapping of object names for {}.objects, got {}", what, objects.describe()));
  std::set<std::string> names;
  for (const auto& entry : objects.node()) {
    const Value key(entry.first, &value.file());
    const std::string name = key.as_string(what + ".objects key");
    if (!names.insert(name).second) key.fail(fmt::format("object '{}' appears twice in {}.objects", name, what));
    const std::string at = fmt::format("{}.objects.{}", what, name);
    const Map o(Value(entry.second, &value.file()), at, {"position", "orientation", "scale", "velocity", "acceleration", "angular_velocity_world", "angular_velocity_body",
                    "angular_acceleration_world", "angular_acceleration_body"});
    frame.objects.push_back(ObjectPose{name,
                                       math::Pose{quaternion_of(o.require("orientation"), at + ".orientation"),
                                                  o.require("position").as_vec3(at + ".position")},
                                       o.require("scale").as_vec3(at + ".scale"), rates_of(o, at)});
  }
  return frame;
}

}  // namespace

PoseSequence parse_quatcam_json(std::string_view text, const std::string& file) {
  const Value root(document::load_document(std::string(text), file, "not quatcam's poses json"), &file);
  const Map doc(root, "quatcam's poses json",
                {"scene", "width", "height", "fps", "projection", "ortho_height_m", "intrinsics", "conventions", "frames",
                 "ground_truth"});
  PoseSequence sequence;
  if (const auto scene = doc.find("scene")) sequence.scene = scene->as_string("scene");
  const auto positive_int = [&](const char* key) {
    const Value v = doc.require(key);
    const int out = v.as_int(key);
    if (out <= 0) v.fail(fmt::format("{} must be positive, got {}", key, out));
    return out;
  };
  sequence.width = positive_int("width");
  sequence.height = positive_int("height");
  sequence.fps = document::positive(doc.require("fps"), "fps");
  const bool orthographic = doc.has("projection");
  if (orthographic) {
    const Value projection = doc.get("projection");
    if (projection.as_string("projection") != "orthographic") {
      projection.fail(fmt::format("expected \"orthographic\" for projection (a perspective camera has none), got {}",
                                  projection.describe()));
    }
    sequence.projection = camera::Projection::orthographic;
    sequence.ortho_height_m = document::positive(doc.require("ortho_height_m"), "ortho_height_m");
    const Map k(doc.require("intrinsics"), "intrinsics", {"cx", "cy"});
    sequence.intrinsics.cx = k.require("cx").as_double("cx");
    sequence.intrinsics.cy = k.require("cy").as_double("cy");
  } else {
    if (doc.has("ortho_height_m")) doc.get("ortho_height_m").fail("ortho_height_m belongs to \"projection\": \"orthographic\"");
    const Map k(doc.require("intrinsics"), "intrinsics", {"fx", "fy", "cx", "cy"});
    sequence.intrinsics.fx = document::positive(k.require("fx"), "fx");
    sequence.intrinsics.fy = document::positive(k.require("fy"), "fy");
    sequence.intrinsics.cx = k.require("cx").as_double("cx");
    sequence.intrinsics.cy = k.require("cy").as_double("cy");
  }
  (void)doc.require("conventions");
  std::set<int> indices;
  const std::vector<Value> frames = doc.require("frames").as_sequence("frames");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    sequence.frames.push_back(frame_of(frames[i], i, indices));
  }
  // The ground-truth sections pass through as JSON: read with the JSON parser, kept as text.
  if (doc.has("ground_truth") || std::any_of(frames.begin(), frames.end(), [](const Value& f) { return f.is_map() && f.node()["ground_truth"]; })) {
    const Json json = Json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (json.is_discarded()) root.fail("a poses file with ground_truth sections must be JSON");
    if (json.contains("ground_truth")) sequence.ground_truth = json["ground_truth"].dump();
    for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
      const Json& f = json["frames"][i];
      if (f.contains("ground_truth")) sequence.frames[i].ground_truth = f["ground_truth"].dump();
    }
  }
  return sequence;
}

PoseSequence read_quatcam_json(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw InputError(SourceLoc{path.string()}, "cannot read the pose file");
  return parse_quatcam_json(text.str(), path.string());
}

std::string sequence_mismatch(const PoseSequence& existing, const PoseSequence& run) {
  const auto differs = [](std::string_view what, const auto& there, const auto& now) {
    return fmt::format("{} {} there, {} now", what, there, now);
  };
  if (existing.scene != run.scene) return differs("scene", fmt::format("'{}'", existing.scene), fmt::format("'{}'", run.scene));
  if (existing.width != run.width || existing.height != run.height) {
    return differs("image size", fmt::format("{}x{}", existing.width, existing.height),
                   fmt::format("{}x{}", run.width, run.height));
  }
  if (existing.fps != run.fps) return differs("fps", number(existing.fps), number(run.fps));
  const auto projection_name = [](camera::Projection p) {
    return p == camera::Projection::orthographic ? "orthographic" : "perspective";
  };
  if (existing.projection != run.projection) {
    return differs("projection", projection_name(existing.projection), projection_name(run.projection));
  }
  // ortho_height_m and (below) fx, fy are written, and so compared, only where they apply.
  const bool orthographic = run.projection == camera::Projection::orthographic;
  if (orthographic && existing.ortho_height_m != run.ortho_height_m) {
    return differs("ortho_height_m", number(existing.ortho_height_m), number(run.ortho_height_m));
  }
  const camera::Intrinsics& a = existing.intrinsics;
  const camera::Intrinsics& b = run.intrinsics;
  if ((!orthographic && (a.fx != b.fx || a.fy != b.fy)) || a.cx != b.cx || a.cy != b.cy) {
    const auto text = [&](const camera::Intrinsics& k) {
      return orthographic ? fmt::format("cx {} cy {}", number(k.cx), number(k.cy))
                          : fmt::format("fx {} fy {} cx {} cy {}", number(k.fx), number(k.fy), number(k.cx), number(k.cy));
    };
    return differs("intrinsics", text(a), text(b));
  }
  // The ground-truth settings (render.outputs, depth_scale, the instances' legend, …): frames of
  // other outputs would sit in one folder under one poses.json that describes only some of them.
  if (existing.ground_truth != run.ground_truth) {
    const auto parsed = [](const std::string& text) { return text.empty() ? Json(nullptr) : Json::parse(text); };
    const Json there = parsed(existing.ground_truth);
    const Json now = parsed(run.ground_truth);
    if (there != now) {
      const auto outputs = [](const Json& gt) {
        return gt.is_object() && gt.contains("outputs") ? gt["outputs"].dump() : std::string("[\"color\"]");
      };
      if (outputs(there) != outputs(now)) return differs("ground-truth outputs", outputs(there), outputs(now));
      return "the ground-truth settings (depth_scale, render.ground_truth, the instances) differ";
    }
  }
  if (run.frames.empty()) return "";
  const auto names = [](const FrameRecord& frame) {
    std::string out;
    for (const ObjectPose& object : frame.objects) out += (out.empty() ? "'" : ", '") + object.name + "'";
    return out.empty() ? std::string("none") : out;
  };
  const std::string now = names(run.frames.front());
  for (const FrameRecord& frame : existing.frames) {
    if (const std::string there = names(frame); there != now) {
      return differs(fmt::format("objects (frame {})", frame.frame), there, now);
    }
  }
  return "";
}

PoseSequence merged_sequence(const PoseSequence& existing, const PoseSequence& run) {
  std::set<int> in_run;
  for (const FrameRecord& frame : run.frames) in_run.insert(frame.frame);
  PoseSequence out = run;
  for (const FrameRecord& frame : existing.frames) {
    if (!in_run.count(frame.frame)) out.frames.push_back(frame);
  }
  std::stable_sort(out.frames.begin(), out.frames.end(),
                   [](const FrameRecord& x, const FrameRecord& y) { return x.frame < y.frame; });
  return out;
}

std::string to_quatcam_json(const PoseSequence& sequence) {
  constexpr std::string_view kFunction = "to_quatcam_json";
  check_sequence(sequence, kFunction, Names::any);

  Json out = Json::object();
  if (!sequence.scene.empty()) out["scene"] = sequence.scene;
  out["width"] = sequence.width;
  out["height"] = sequence.height;
  out["fps"] = sequence.fps;
  const camera::Intrinsics& k = sequence.intrinsics;
  const bool orthographic = sequence.projection == camera::Projection::orthographic;
  if (orthographic) {
    out["projection"] = "orthographic";
    out["ortho_height_m"] = tidy(sequence.ortho_height_m);
    out["intrinsics"] = Json::object({{"cx", tidy(k.cx)}, {"cy", tidy(k.cy)}});
  } else {
    out["intrinsics"] = Json::object(
        {{"fx", tidy(k.fx)}, {"fy", tidy(k.fy)}, {"cx", tidy(k.cx)}, {"cy", tidy(k.cy)}});
  }
  out["conventions"] = Json::object({
      {"quaternion",
       "Hamilton (i^2 = j^2 = k^2 = ijk = -1), active rotation p' = q p conj(q), written as "
       "named parts w, x, y, z (w the scalar part)"},
      {"orientation",
       "camera_to_world (object_to_world): turns the camera's (object's) local axes into world "
       "axes; position is the camera's (object's) origin in world coordinates"},
      {"camera_axes",
       "OpenGL camera frame: the camera looks along its local -Z, +Y is up in the image, +X is "
       "right. The OpenCV optical frame (x right, y down, z forward) is this frame turned 180 "
       "degrees about X"},
      {"camera_to_world",
       "4x4 homogeneous matrix as rows, [[R, t], [0, 0, 0, 1]]: the columns of R are the "
       "camera's X, Y, Z axes in world coordinates (OpenGL camera frame), t is its position"},
      {"intrinsics",
       orthographic
           ? "orthographic: pixels, OpenCV pixel convention: u right, v down, the centre of the "
             "top-left pixel at (0, 0); a point (X, Y, Z) of the OpenCV optical frame lands at "
             "u = s X + cx, v = s Y + cy with s = height / ortho_height_m pixels per metre"
           : "pixels, OpenCV pixel convention: u right, v down, the centre of the top-left pixel "
             "at (0, 0); a point (X, Y, Z) of the OpenCV optical frame lands at u = fx X / Z + "
             "cx, v = fy Y / Z + cy"},
      {"objects",
       "world_from_object = translate(position) rotate(orientation) scale(scale): scale is "
       "applied first, along the object's own axes"},
      {"world", "right-handed, metres; the scene's world frame (+Y up by default)"},
      {"time", "seconds; frame is the frame index, file the image beside this file"},
  });

  Json frames = Json::array();
  for (const FrameRecord& frame : sequence.frames) {
    Json camera = Json::object();
    camera["position"] = vector_json(frame.world_from_camera.translation);
    camera["orientation"] = quaternion_json(frame.world_from_camera.rotation);
    camera["camera_to_world"] = rows_json(frame.world_from_camera.matrix());
    if (frame.camera_rates) add_rates_json(*frame.camera_rates, frame.world_from_camera.rotation, camera);

    Json objects = Json::object();
    for (const ObjectPose& object : frame.objects) {
      Json o = Json::object();
      o["position"] = vector_json(object.world_from_object.translation);
      o["orientation"] = quaternion_json(object.world_from_object.rotation);
      o["scale"] = vector_json(object.scale);
      if (object.rates) add_rates_json(*object.rates, object.world_from_object.rotation, o);
      objects[object.name] = std::move(o);
    }

    Json f = Json::object();
    f["frame"] = frame.frame;
    f["time"] = tidy(frame.t_s);
    if (!frame.file.empty()) f["file"] = frame.file;  // none: a render that writes no colour frames
    f["camera"] = std::move(camera);
    f["objects"] = std::move(objects);
    if (!frame.ground_truth.empty()) f["ground_truth"] = Json::parse(frame.ground_truth);
    frames.push_back(std::move(f));
  }
  out["frames"] = std::move(frames);
  if (!sequence.ground_truth.empty()) out["ground_truth"] = Json::parse(sequence.ground_truth);
  return dump(out, kFunction);
}

std::string to_tum(const PoseSequence& sequence) {
  check_sequence(sequence, "to_tum", Names::any);
  std::string out;
  out += "# quatcam camera trajectory, TUM RGB-D format\n";
  out += "# pose: camera-to-world of the OpenCV optical frame (x right, y down, z forward),\n";
  out += "#   i.e. the OpenGL camera frame turned 180 degrees about X; world: right-handed, metres\n";
  out += "# t: position of the optical centre in world; q: Hamilton unit quaternion, xyzw order\n";
  out += fmt::format("# one line per frame, in order: {}; timestamp in seconds, fps {}\n",
                     frame_list(sequence), number(sequence.fps));
  out += "# timestamp tx ty tz qx qy qz qw\n";
  for (const FrameRecord& frame : sequence.frames) {
    const math::Pose pose = world_from_cv(frame.world_from_camera);
    const Eigen::Vector3d& t = pose.translation;
    const Eigen::Quaterniond& q = pose.rotation;
    out += fmt::format("{} {} {} {} {} {} {} {}\n", number(frame.t_s), number(t.x()),
                       number(t.y()), number(t.z()), number(q.x()), number(q.y()), number(q.z()),
                       number(q.w()));
  }
  return out;
}

KittiPoses to_kitti(const PoseSequence& sequence) {
  check_sequence(sequence, "to_kitti", Names::any);
  KittiPoses out;
  for (const FrameRecord& frame : sequence.frames) {
    const math::Pose pose = world_from_cv(frame.world_from_camera);
    const Eigen::Matrix3d r = math::to_rotation_matrix(pose.rotation);
    const Eigen::Vector3d& t = pose.translation;
    for (int row = 0; row < 3; ++row)
      out.poses_txt += fmt::format("{} {} {} {}{}", number(r(row, 0)), number(r(row, 1)),
                                   number(r(row, 2)), number(t[row]), row < 2 ? " " : "\n");
    out.times_txt += number(frame.t_s) + "\n";
  }
  return out;
}

std::string to_nerf_transforms(const PoseSequence& sequence) { return to_nerf_transforms(sequence, NerfExtras{}); }

std::string to_nerf_transforms(const PoseSequence& sequence, const NerfExtras& extras) {
  constexpr std::string_view kFunction = "to_nerf_transforms";
  check_sequence(sequence, kFunction, Names::file_required);
  if (!extras.frame_keys.empty() && extras.frame_keys.size() != sequence.frames.size()) {
    fail(kFunction, fmt::format("extras.frame_keys has {} entries for {} frames", extras.frame_keys.size(),
                                sequence.frames.size()));
  }
  refuse_orthographic(sequence, "nerf");
  const camera::Intrinsics& k = sequence.intrinsics;
  const double w = sequence.width;
  const double h = sequence.height;

  Json out = Json::object();
  // Full angles of view in radians, as instant-ngp's scripts/colmap2nerf.py writes them:
  // angle_x = atan(w / (fl_x * 2)) * 2.
  out["camera_angle_x"] = 2.0 * std::atan(w / (2.0 * k.fx));
  out["camera_angle_y"] = 2.0 * std::atan(h / (2.0 * k.fy));
  out["fl_x"] = k.fx;
  out["fl_y"] = k.fy;
  // instant-ngp and nerfstudio put the centre of the top-left pixel at (0.5, 0.5), quatcam (as
  // OpenCV) at (0, 0): the same principal point is half a pixel further right and down.
  out["cx"] = tidy(k.cx + 0.5);
  out["cy"] = tidy(k.cy + 0.5);
  out["w"] = sequence.width;
  out["h"] = sequence.height;
  if (extras.camera_model) {
    out["camera_model"] = *extras.camera_model;
    for (const char* coefficient : {"k1", "k2", "p1", "p2"}) out[coefficient] = 0.0;
  }

  Json frames = Json::array();
  for (std::size_t i = 0; i < sequence.frames.size(); ++i) {
    const FrameRecord& frame = sequence.frames[i];
    Json f = Json::object();
    f["file_path"] = frame.file;
    if (!extras.frame_keys.empty()) {
      for (const auto& [key, value] : extras.frame_keys[i]) f[key] = value;
    }
    // Camera-to-world in the OpenGL camera frame, which is nerfstudio's (and the original
    // NeRF's) camera convention: no axis flip.
    f["transform_matrix"] = rows_json(frame.world_from_camera.matrix());
    f["frame"] = frame.frame;
    f["time"] = tidy(frame.t_s);
    frames.push_back(std::move(f));
  }
  out["frames"] = std::move(frames);
  return dump(out, kFunction);
}

ColmapModel to_colmap(const PoseSequence& sequence) {
  check_sequence(sequence, "to_colmap", Names::colmap);
  refuse_orthographic(sequence, "colmap");
  const camera::Intrinsics& k = sequence.intrinsics;
  ColmapModel model;

  // Header lines as COLMAP's own writer (src/colmap/scene/reconstruction_io_text.cc) puts them.
  model.cameras_txt = "# Camera list with one line of data per camera:\n";
  model.cameras_txt += "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n";
  model.cameras_txt += "# Number of cameras: 1\n";
  // PINHOLE's PARAMS are fx, fy, cx, cy; COLMAP's pixel centres sit at +0.5 (models.h).
  model.cameras_txt += fmt::format("1 PINHOLE {} {} {} {} {} {}\n", sequence.width,
                                   sequence.height, number(k.fx), number(k.fy),
                                   number(k.cx + 0.5), number(k.cy + 0.5));

  std::string& images = model.images_txt;
  images = "# Image list with two lines of data per image:\n";
  images += "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n";
  images += "#   POINTS2D[] as (X, Y, POINT3D_ID)\n";
  images += fmt::format("# Number of images: {}, mean observations per image: 0\n",
                        sequence.frames.size());
  images += "# quatcam: pose world-to-camera of the OpenCV camera frame (x right, y down, z\n";
  images += "#   forward); camera centre = -R^T t; IMAGE_ID = quatcam frame index + 1\n";
  for (const FrameRecord& frame : sequence.frames)
    images += fmt::format("# quatcam: IMAGE_ID {} is frame {} at time {} s\n",
                          std::int64_t{frame.frame} + 1, frame.frame, number(frame.t_s));
  for (const FrameRecord& frame : sequence.frames) {
    // cv_from_world = inverse(world_from_cv): q = conj(q_cv), t = −R_cvᵀ c = −(q̄ c q).
    const math::Pose cv_from_world = world_from_cv(frame.world_from_camera).inverse();
    const Eigen::Quaterniond& q = cv_from_world.rotation;
    const Eigen::Vector3d& t = cv_from_world.translation;
    images += fmt::format("{} {} {} {} {} {} {} {} 1 {}\n\n", std::int64_t{frame.frame} + 1,
                          number(q.w()), number(q.x()), number(q.y()), number(q.z()),
                          number(t.x()), number(t.y()), number(t.z()), frame.file);
  }

  model.points3d_txt = "# 3D point list with one line of data per point:\n";
  model.points3d_txt +=
      "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n";
  model.points3d_txt += "# Number of points: 0, mean track length: 0\n";
  return model;
}

}  // namespace quatcam::poses
