#include "scene/scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <numbers>
#include <fstream>
#include <set>

#include "diagram/primitives.h"
#include "document/values.h"
#include "document/yaml_reader.h"
#include "image/color.h"
#include "math/rotation.h"
#include "scene/detail/diagram_elements.h"
#include "scene/detail/diagram_parse.h"
#include "scene/detail/ground_truth_keys.h"
#include "scene/detail/imu_parse.h"
#include "scene/detail/lights.h"
#include "scene/detail/model_keys.h"
#include "scene/detail/motion.h"
#include "scene/detail/rig_parse.h"

namespace quatcam::scene {
namespace {

using document::Map;
using document::Value;
using document::positive;

/// The most frames a scene may have (anim::make_timeline refuses more).
constexpr double kMaxFrames = 1e7;

int parse_size(const Value& v, std::string_view what) { return detail::parse_image_side(v, what); }

/// A positive, finite size in `what`'s unit.
float positive_size(const Value& v, std::string_view what) {
  const double x = v.as_double(what);
  if (!(x > 0.0) || !std::isfinite(x) || x > 1e6) v.fail(fmt::format("{} must be a positive size, got {}", what, v.node().Scalar()));
  return static_cast<float>(x);
}

/// The keys of how an object is drawn, on an object or (as defaults) under render:
/// `shading`, `point_size` (pixels) or `point_size_m` (metres), `line_width` (pixels).
void parse_draw_keys(const Map& map, MaterialOverride& out) {
  if (auto v = map.find("shading")) {
    constexpr std::array<std::string_view, 6> kNames{"smooth", "flat", "unlit", "normals", "wireframe", "edges"};
    constexpr render::Shading kModes[] = {render::Shading::smooth, render::Shading::flat, render::Shading::unlit,
                                          render::Shading::normals, render::Shading::wireframe, render::Shading::edges};
    const std::string name = v->as_string("shading");
    const auto it = std::find(kNames.begin(), kNames.end(), name);
    if (it == kNames.end()) {
      v->fail(fmt::format("unknown shading '{}'; expected flat, smooth, unlit, normals, wireframe or edges{}",
                          document::quote_excerpt(name),
                          document::suggestion(name, {"flat", "smooth", "unlit", "normals", "wireframe", "edges"})));
    }
    out.shading = kModes[it - kNames.begin()];
  }
  if (map.has("point_size") && map.has("point_size_m")) {
    map.get("point_size_m").fail("point_size (pixels) and point_size_m (metres) are both given; expected one of them");
  }
  if (auto v = map.find("point_size")) out.point_size_px = positive_size(*v, "point_size (pixels)");
  if (auto v = map.find("point_size_m")) out.point_size_m = positive_size(*v, "point_size_m (metres)");
  if (auto v = map.find("line_width")) out.line_width_px = positive_size(*v, "line_width (pixels)");
}

void parse_render(const Value& value, RenderSettings& out) {
  const Map map(value, "render", {"width", "height", "samples", "background", "fps", "duration",
                                  "scale", "dpi", "png", "shading", "point_size", "point_size_m",
                                  "line_width", "exposure", "tone_mapping", "outputs", "depth_scale",
                                  "ground_truth", "shadows", "shadow_map_size", "shadow_cascades"});
  parse_draw_keys(map, out.draw_defaults);
  detail::parse_shadow_render(map, out.shadows);
  detail::parse_ground_truth_render(map, out.ground_truth);
  if (auto v = map.find("exposure")) {
    const double ev = v->as_double("exposure");
    if (!std::isfinite(ev) || std::abs(ev) > 64.0) v->fail(fmt::format("exposure must be a number of stops within -64…64, got {}", v->node().Scalar()));
    out.exposure_ev = static_cast<float>(ev);
  }
  if (auto v = map.find("tone_mapping")) {
    const std::string name = v->as_string("tone_mapping");
    if (name == "none") {
      out.tone_mapping = render::ToneMapping::none;
    } else if (name == "aces") {
      out.tone_mapping = render::ToneMapping::aces;
    } else if (name == "khronos_pbr_neutral") {
      out.tone_mapping = render::ToneMapping::khronos_pbr_neutral;
    } else {
      v->fail(fmt::format("unknown tone_mapping '{}'; expected none, aces or khronos_pbr_neutral{}",
                          document::quote_excerpt(name), document::suggestion(name, {"none", "aces", "khronos_pbr_neutral"})));
    }
  }
  if (auto v = map.find("width")) {
    out.width = parse_size(*v, "width");
    out.width_loc = v->loc();
  }
  if (auto v = map.find("height")) {
    out.height = parse_size(*v, "height");
    out.height_loc = v->loc();
  }
  if (auto v = map.find("samples")) {
    out.samples = v->as_int("samples");
    out.samples_loc = v->loc();
    if (out.samples < 1) v->fail(fmt::format("samples must be at least 1, got {}", out.samples));
  }
  if (auto v = map.find("background")) {
    if (v->is_scalar() && v->node().Scalar() == "transparent") {
      out.transparent = true;
    } else {
      out.background = document::parse_color(*v, "background");
    }
  }
  if (auto v = map.find("fps")) out.fps = positive(*v, "fps");
  if (auto v = map.find("duration")) {
    out.duration_s = positive(*v, "duration");
    // anim::make_timeline's limit, reported here where the user can see which value to change.
    if (*out.duration_s * out.fps > kMaxFrames) {
      v->fail(fmt::format("duration {} s at {} fps gives more than {} frames", *out.duration_s,
                          out.fps, kMaxFrames));
    }
  }
  if (auto v = map.find("png")) {
    const Map png(*v, "png", {"compression"});
    if (auto c = png.find("compression")) {
      const std::string name = c->as_string("compression");
      const std::optional<image::PngCompression> compression = image::parse_png_compression(name);
      if (!compression) c->fail(fmt::format("png compression '{}' is unknown; expected fast, default or small", name));
      out.png_compression = *compression;
    }
  }
  if (map.has("scale") && map.has("dpi")) {
    map.get("dpi").fail("render has both scale and dpi; expected one of them");
  }
  std::optional<Value> scale_value;
  if (auto v = map.find("scale")) {
    const int scale = v->as_int("scale");
    if (scale < 1 || scale > kMaxScale) v->fail(fmt::format("scale must be an integer within 1…{}, got {}", kMaxScale, scale));
    out.scale = scale;
    out.dpi = kNominalDpi * scale;
    scale_value = *v;
  }
  if (auto v = map.find("dpi")) {
    const double dpi = positive(*v, "dpi");
    if (dpi > kNominalDpi * kMaxScale) {
      v->fail(fmt::format("dpi {} exceeds {} ({} x the nominal {} dpi of width and height)", dpi,
                          kNominalDpi * kMaxScale, kMaxScale, kNominalDpi));
    }
    out.scale = dpi / kNominalDpi;
    out.dpi = dpi;
    scale_value = *v;
  }
  if (scale_value) {
    out.scale_loc = scale_value->loc();
    const int w = scaled_side(out.width, out.scale);
    const int h = scaled_side(out.height, out.scale);
    if (w > render::kMaxImageSide || h > render::kMaxImageSide) {
      scale_value->fail(fmt::format("{}x{} at scale {} gives {}x{}, beyond the limit of {} pixels per side",
                                    out.width, out.height, out.scale, w, h, render::kMaxImageSide));
    }
  }
}

math::Pose parse_placement(const Map& map) {
  math::Pose pose;
  if (auto v = map.find("position")) pose.translation = v->as_vec3("position");
  if (auto v = map.find("orientation")) pose.rotation = document::parse_orientation(*v, pose.translation);
  return pose;
}

/// Names given by objects and targets, resolved once every object is known.
struct PendingNames {
  std::optional<detail::TargetName> camera_target;
  std::vector<std::optional<detail::TargetName>> object_targets;
  std::vector<std::optional<detail::TargetName>> parents;
  std::vector<std::optional<detail::PendingAnimation>> animations;  ///< one per object
  std::optional<detail::PendingModelCamera> model_camera;
};

/// `camera:`, or with `body` the `rig:` of a camera rig: the keys that place and move the body
/// (and its imu), no lens.
void parse_camera(const Value& value, const RenderSettings& render, CameraSpec& out,
                  PendingNames& pending, std::vector<RigCamera>& rig, bool body = false) {
  const Map map = body ? Map(value, "rig",
                             {"position", "orientation", "keyframes", "interpolation", "euler_order",
                              "constant_speed", "target", "up", "orbit", "trajectory", "imu"})
                       : Map(value, "camera",
                             {"fov_y_deg", "intrinsics", "near", "far", "position", "orientation", "keyframes",
                              "interpolation", "euler_order", "constant_speed", "target", "up", "orbit",
                              "trajectory", "from_model", "name", "projection", "ortho_height", "imu", "stereo"});
  pending.model_camera = detail::parse_model_camera_key(map);
  detail::parse_lens(map, out.fov_y_deg, out.intrinsics);
  if (auto v = map.find("projection")) {
    const std::string name = v->as_string("projection");
    if (name == "orthographic") {
      out.projection = camera::Projection::orthographic;
    } else if (name != "perspective") {
      v->fail(fmt::format("projection must be perspective or orthographic, got '{}'", document::quote_excerpt(name)));
    }
  }
  if (out.projection == camera::Projection::orthographic) {
    for (const char* key : {"fov_y_deg", "intrinsics"}) {
      if (map.has(key)) map.get(key).fail(fmt::format("an orthographic camera takes ortho_height, not {}", key));
    }
    out.ortho_height_m = positive(map.require("ortho_height"), "ortho_height");
  } else if (auto v = map.find("ortho_height")) {
    v->fail("ortho_height needs projection: orthographic");
  }
  if (!out.fov_y_deg && !out.intrinsics) out.fov_y_deg = kDefaultFovYDeg;
  detail::parse_clip(map, out.near_m, out.far_m);
  out.world_from_camera = parse_placement(map);
  out.motion = detail::parse_motion(map, out.world_from_camera, render.duration_s, pending.camera_target,
                                    poses::TrajectoryRole::camera);
  out.imu = detail::parse_imu_key(map, detail::ImuCarrier::camera);
  if (body && out.imu && out.imu->frame == sensor::ImuFrame::body) {
    map.get("imu").fail("a rig's imu rides on the rig body (its axes and origin); T_body_camera belongs to each camera of "
                        "cameras:, not to the imu");
  }
  if (auto v = map.find("stereo")) {
    if (pending.model_camera) v->fail("stereo builds its cameras from the camera's lens; not with from_model");
    if (out.imu && out.imu->frame == sensor::ImuFrame::body) {
      map.get("imu").fail("with stereo the imu rides on the rig body, cam0's frame; expected an imu without T_body_camera");
    }
    rig = detail::parse_stereo(*v, out, render);
  }
}

std::optional<Primitive> primitive_named(std::string_view name) {
  if (name == "cube") return Primitive::cube;
  if (name == "sphere") return Primitive::sphere;
  if (name == "cylinder") return Primitive::cylinder;
  if (name == "cone") return Primitive::cone;
  if (name == "plane") return Primitive::plane;
  return std::nullopt;
}

float unit_interval(const Value& v, std::string_view what) {
  const double x = v.as_double(what);
  if (x < 0.0 || x > 1.0) v.fail(fmt::format("{} must be within 0…1, got {}", what, x));
  return static_cast<float>(x);
}

/// `text` as one of `names` (their index), or fails at `v` listing them.
template <std::size_t N>
std::size_t one_of(const Value& v, std::string_view what, const std::array<std::string_view, N>& names) {
  const std::string text = v.as_string(what);
  for (std::size_t i = 0; i < N; ++i) {
    if (text == names[i]) return i;
  }
  std::string list;
  for (std::size_t i = 0; i < N; ++i) list += fmt::format("{}{}", i == 0 ? "" : i + 1 == N ? " or " : ", ", names[i]);
  v.fail(fmt::format("{} must be {}, got '{}'", what, list, text));
}

MaterialOverride parse_material(const Value& value) {
  const Map map(value, "material", {"color", "roughness", "metallic", "unlit", "opacity", "brdf",
                                    "emissive", "alpha_mode", "alpha_cutoff", "double_sided"});
  MaterialOverride m;
  if (auto v = map.find("color")) m.base_color = document::parse_color(*v, "color");
  if (auto v = map.find("roughness")) m.roughness = unit_interval(*v, "roughness");
  if (auto v = map.find("metallic")) m.metallic = unit_interval(*v, "metallic");
  if (auto v = map.find("unlit")) m.unlit = v->as_bool("unlit");
  if (auto v = map.find("opacity")) m.opacity = unit_interval(*v, "opacity");
  if (auto v = map.find("brdf")) {
    m.brdf = one_of(*v, "brdf", std::array<std::string_view, 2>{"classic", "gltf"}) == 0 ? render::Brdf::classic
                                                                                          : render::Brdf::gltf;
  }
  if (auto v = map.find("emissive")) m.emissive = document::parse_color(*v, "emissive");
  if (auto v = map.find("alpha_mode")) {
    constexpr render::AlphaMode kModes[] = {render::AlphaMode::opaque, render::AlphaMode::mask, render::AlphaMode::blend};
    m.alpha_mode = kModes[one_of(*v, "alpha_mode", std::array<std::string_view, 3>{"opaque", "mask", "blend"})];
  }
  if (auto v = map.find("alpha_cutoff")) m.alpha_cutoff = unit_interval(*v, "alpha_cutoff");
  if (auto v = map.find("double_sided")) m.double_sided = v->as_bool("double_sided");
  return m;
}

ObjectSpec parse_object(const Value& value, std::size_t index, const std::filesystem::path& dir,
                        const RenderSettings& render, PendingNames& pending) {
  const Map map(value, "object",
                {"name", "model", "primitive", "position", "orientation", "scale", "material",
                 "parent", "keyframes", "interpolation", "euler_order", "constant_speed", "target",
                 "up", "orbit", "trajectory", "label", "ghost", "animation", "imu", "shading", "lights",
                 "point_size", "point_size_m", "line_width",
                 // ground truth (docs/ground-truth.md)
                 "id", "class", "ground_truth", "instances",
                 // diagram shapes (diagram/shapes.h)
                 "arrow", "arc", "torus", "sphere", "cylinder", "cone", "plane", "grid", "tube",
                 "polyline", "points", "frustum", "triad", "trace"});
  ObjectSpec object;
  object.loc = value.loc();
  const std::optional<std::string> shape_key = detail::diagram_key(map);
  if (shape_key && (map.has("model") || map.has("primitive"))) {
    map.get(*shape_key).fail(fmt::format("object has both {} and {}; expected one of them",
                                         map.has("model") ? "model" : "primitive", *shape_key));
  }
  if (!shape_key && map.has("model") == map.has("primitive")) {
    value.fail(map.has("model") ? "object has both model and primitive; expected one of them"
                                : "object needs a model (a file), a primitive (cube, sphere, "
                                  "cylinder, cone, plane) or a diagram shape (arrow, arc, torus, "
                                  "sphere, cylinder, cone, plane, grid, tube, polyline, points, "
                                  "frustum, triad, trace)");
  }
  if (shape_key) {
    object.source = detail::parse_diagram(map.get(*shape_key), *shape_key, render);
    if (*shape_key == "trace") {
      // A trace is drawn in world coordinates: a placement of its own would move the path.
      for (const char* key : {"position", "orientation", "scale", "parent", "keyframes", "target", "orbit", "trajectory"}) {
        if (map.has(key)) map.get(key).fail(fmt::format("a trace is drawn in world coordinates; it takes no {}", key));
      }
    }
  } else if (auto v = map.find("model")) {
    const std::string path = v->as_string("model");
    if (path.empty()) v->fail("model path is empty");
    object.source = dir / path;
    object.model_loc = v->loc();
    object.lights_loc = v->loc();
  } else {
    const Value primitive_value = map.get("primitive");
    const std::string name = primitive_value.as_string("primitive");
    const auto primitive = primitive_named(name);
    if (!primitive) {
      primitive_value.fail(fmt::format("unknown primitive '{}'{}", document::quote_excerpt(name),
                         document::suggestion(name, {"cube", "sphere", "cylinder", "cone", "plane"})));
    }
    object.source = *primitive;
  }
  if (auto v = map.find("lights")) {
    if (!std::holds_alternative<std::filesystem::path>(object.source)) v->fail("lights: says whether a model's own lights are used; this object has no model");
    object.model_lights = v->as_bool("lights");
    object.lights_loc = v->loc();
  }
  object.name = map.has("name") ? map.get("name").as_string("name") : fmt::format("object_{}", index);
  object.parent_from_object = parse_placement(map);
  if (auto v = map.find("scale")) {
    if (v->is_sequence()) {
      object.scale = v->as_vec3("scale");
    } else {
      object.scale = Eigen::Vector3d::Constant(v->as_double("scale"));
    }
    for (int i = 0; i < 3; ++i) {
      if (object.scale[i] == 0.0) v->fail("scale must not be zero (a flat object has no volume to draw; use a plane)");
    }
  }
  if (auto v = map.find("material")) object.material = parse_material(*v);
  parse_draw_keys(map, object.material);
  if (auto v = map.find("label")) {
    object.labels = detail::parse_object_labels(*v);
    const auto* diagram = std::get_if<diagram::DiagramSource>(&object.source);
    // A trace's tube exists only once the scene is read; it has a start, middle and end.
    if (!(diagram && diagram->trace)) detail::check_label_anchors(object.labels, diagram ? &diagram->shape : nullptr);
  }
  if (auto v = map.find("ghost")) object.ghost = detail::parse_ghost(*v);
  object.imu = detail::parse_imu_key(map, detail::ImuCarrier::object);
  pending.object_targets.emplace_back();
  object.motion = detail::parse_motion(map, object.parent_from_object, render.duration_s,
                                       pending.object_targets.back(), poses::TrajectoryRole::object);
  pending.parents.emplace_back();
  if (auto v = map.find("parent")) pending.parents.back() = detail::TargetName{v->as_string("parent"), *v};
  pending.animations.push_back(detail::parse_animation_key(map));
  object.ground_truth = detail::parse_object_ground_truth(map, std::holds_alternative<std::filesystem::path>(object.source));
  return object;
}

std::shared_ptr<const render::Mesh> primitive_mesh(Primitive p) {
  // Built once per process: the meshes are immutable and shared by every scene.
  static const auto cube = diagram::make_cube();
  static const auto sphere = diagram::make_sphere();
  static const auto cylinder = diagram::make_cylinder();
  static const auto cone = diagram::make_cone();
  static const auto plane = diagram::make_plane();
  switch (p) {
    case Primitive::cube: return cube;
    case Primitive::sphere: return sphere;
    case Primitive::cylinder: return cylinder;
    case Primitive::cone: return cone;
    case Primitive::plane: return plane;
  }
  throw PreconditionError("primitive_mesh", "unknown primitive");
}

/// The material of a diagram shape before the object's `material:`: white for a triad (its
/// colours are vertex colours), else the primitives' grey.
render::Material diagram_material(const diagram::DiagramSource& d) {
  render::Material m;
  if (std::holds_alternative<diagram::Triad>(d.shape)) m.base_color = Eigen::Vector3f::Ones();
  return m;
}

render::Material apply(const MaterialOverride& o, render::Material m) {
  if (o.base_color) m.base_color = *o.base_color;
  if (o.roughness) m.roughness = *o.roughness;
  if (o.metallic) m.metallic = *o.metallic;
  if (o.unlit) m.unlit = *o.unlit;
  if (o.opacity) m.opacity = *o.opacity;
  if (o.brdf) m.brdf = *o.brdf;
  if (o.emissive) m.emissive = *o.emissive;
  if (o.alpha_mode) m.alpha_mode = *o.alpha_mode;
  if (o.alpha_cutoff) m.alpha_cutoff = *o.alpha_cutoff;
  if (o.double_sided) m.double_sided = *o.double_sided;
  if (o.shading) m.shading = *o.shading;
  if (o.point_size_px) {
    m.point_size_px = *o.point_size_px;
    m.point_size_m = 0.0f;
  }
  if (o.point_size_m) m.point_size_m = *o.point_size_m;
  if (o.line_width_px) m.line_width_px = *o.line_width_px;
  return m;
}

std::size_t object_index(const Scene& scene, const detail::TargetName& name, std::string_view what) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == name.name) return i;
  }
  std::string names;
  for (const ObjectSpec& o : scene.objects) names += (names.empty() ? "" : ", ") + o.name;
  name.where.fail(fmt::format("{} '{}' names no object (objects: {})", what, name.name,
                              names.empty() ? "none" : names));
}

void resolve_names(Scene& scene, const PendingNames& pending) {
  if (pending.camera_target) {
    scene.camera.motion.target->object = object_index(scene, *pending.camera_target, "target");
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (const auto& t = pending.object_targets[i]) {
      const std::size_t target = object_index(scene, *t, "target");
      if (target == i) t->where.fail(fmt::format("object '{}' cannot look at itself", t->name));
      scene.objects[i].motion.target->object = target;
    }
    if (const auto& p = pending.parents[i]) {
      const std::size_t parent = object_index(scene, *p, "parent");
      scene.objects[i].parent = parent;
    }
  }
  // An object's pose depends on its parent's and on its target's: those chains must end.
  // Depth-first search; 0 unvisited, 1 on the current path, 2 done.
  std::vector<int> state(scene.objects.size(), 0);
  auto visit = [&](std::size_t i, auto&& self) -> void {
    state[i] = 1;
    const ObjectSpec& object = scene.objects[i];
    const std::pair<std::optional<std::size_t>, const std::optional<detail::TargetName>*> edges[] = {
        {object.parent, &pending.parents[i]},
        {object.motion.target ? object.motion.target->object : std::nullopt, &pending.object_targets[i]}};
    for (const auto& [next, name] : edges) {
      if (!next) continue;
      if (state[*next] == 1) {
        (*name)->where.fail(fmt::format("'{}' depends on itself through its chain of parents and "
                                        "targets (via '{}'); expected a chain that ends",
                                        object.name, scene.objects[*next].name));
      }
      if (state[*next] == 0) self(*next, self);
    }
    state[i] = 2;
  };
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (state[i] == 0) visit(i, visit);
  }
}

/// Appends generated diagram objects after the scene's own (as if listed last; they name
/// nothing), then resolves every name and model key and finishes the diagrams (traces, ghosts).
void add_generated_objects(Scene& scene, std::vector<ObjectSpec> generated, std::set<std::string>& names,
                           PendingNames& pending) {
  for (ObjectSpec& object : generated) {
    detail::build_diagram_mesh(object);
    if (!names.insert(object.name).second) {
      throw InputError(object.loc, fmt::format("duplicate object name '{}'; names must be unique", object.name));
    }
    pending.object_targets.emplace_back();
    pending.parents.emplace_back();
    pending.animations.emplace_back();
    scene.objects.push_back(std::move(object));
  }
  resolve_names(scene, pending);
  detail::resolve_model_keys(scene, pending.animations, pending.model_camera);
  detail::finish_diagrams(scene);
}

}  // namespace

Scene parse_scene(const std::string& text, const std::filesystem::path& file) {
  return detail::parse_scene_node(document::load_document(text, file.string(), "malformed YAML/JSON"),
                                  file);
}

Scene parse_scene_value(const document::Value& value, const std::filesystem::path& file) {
  return detail::parse_scene_node(document::with_merges(value.node()), file);
}

Scene card_scene(const CardSceneSpec& spec) {
  Scene scene;
  scene.file = spec.file;
  scene.render.width = spec.width;
  scene.render.height = spec.height;
  scene.render.background = image::srgb_to_linear(Eigen::Vector3f(1.0f, 1.0f, 1.0f));
  scene.render.shadows.enabled = false;  // a teaching figure keeps its look
  scene.camera.fov_y_deg = spec.fov_y_deg;
  scene.camera.near_m = spec.near_m;
  scene.camera.world_from_camera = spec.viewer;
  detail::ExpandedDiagrams card = detail::expand_camera_card(spec.card, spec.viewer, spec.file.string());
  std::set<std::string> names;
  PendingNames pending;
  add_generated_objects(scene, std::move(card.objects), names, pending);
  scene.labels = std::move(card.labels);
  return scene;
}

Scene detail::parse_scene_node(YAML::Node root, const std::filesystem::path& file) {
  const std::string file_name = file.string();
  Scene scene;
  // Every value of the document notes the orientations it normalises in the scene's report.
  // Figure-level `diagrams:` become ordinary objects and labels (scene/detail/diagram_elements.h).
  detail::ExpandedDiagrams diagrams = detail::expand_diagrams(root, file_name, &scene.normalisations);
  const Value doc(root, &file_name, &scene.normalisations);
  if (doc.is_null()) throw InputError(SourceLoc{file_name, 1, 1}, "scene file is empty; expected a mapping with render, camera, objects, lights");
  // A figure file (figure.h) is YAML too: say so rather than "unknown key 'figure'".
  if (doc.is_map() && (root["views"] || root["figure"])) {
    throw InputError(SourceLoc{file_name, 1, 1},
                     fmt::format("this is a figure file (it has {}:), not a scene; render it with "
                                 "`quatcam figure {} -o OUT.png`",
                                 root["views"] ? "views" : "figure", file_name));
  }
  // `diagrams` was expanded (and removed) above; it stays in the list that a typo is shown.
  const Map map(doc, "the scene", {"render", "camera", "objects", "lights", "environment", "labels", "diagrams", "rig", "cameras"});

  scene.file = file;
  scene.render.background = image::srgb_to_linear(Eigen::Vector3f(0x1a, 0x1a, 0x20) / 255.0f);
  if (auto v = map.find("render")) parse_render(*v, scene.render);
  PendingNames pending;
  if (map.has("camera") && map.has("cameras")) {
    map.get("cameras").fail("the scene has both camera: and cameras:; expected camera: for one camera, or rig: and "
                            "cameras: for a rig (docs/rigs.md)");
  }
  if (map.has("rig") && !map.has("cameras")) {
    map.get("rig").fail("rig: is the body of a camera rig and needs cameras: beside it (docs/rigs.md)");
  }
  if (auto list = map.find("cameras")) {
    // The rig body moves as a camera would; at the origin, unturned, without rig:.
    if (auto r = map.find("rig")) parse_camera(*r, scene.render, scene.camera, pending, scene.rig, true);
    scene.rig = detail::parse_rig_cameras(*list, scene.render);
  } else if (auto one = map.find("camera")) {
    parse_camera(*one, scene.render, scene.camera, pending, scene.rig);
  } else {
    scene.camera.fov_y_deg = kDefaultFovYDeg;
    scene.camera.world_from_camera.translation = Eigen::Vector3d(0.0, 0.0, 5.0);
  }
  const std::filesystem::path dir = file.parent_path();
  std::set<std::string> names;
  if (auto v = map.find("objects")) {
    std::size_t index = 0;
    for (const Value& item : v->as_sequence("objects")) {
      ObjectSpec object = parse_object(item, index++, dir, scene.render, pending);
      if (!names.insert(object.name).second) {
        item.fail(fmt::format("duplicate object name '{}'; names must be unique", object.name));
      }
      if (const auto* path = std::get_if<std::filesystem::path>(&object.source)) {
        if (!scene.models.contains(*path)) scene.models.emplace(*path, model::load_model(*path, object.model_loc));
      }
      scene.objects.push_back(std::move(object));
    }
  }
  add_generated_objects(scene, std::move(diagrams.objects), names, pending);
  if (auto v = map.find("labels")) scene.labels = detail::parse_world_labels(*v);
  scene.labels.insert(scene.labels.end(), diagrams.labels.begin(), diagrams.labels.end());
  detail::check_label_texts(scene);
  if (auto v = map.find("lights")) {
    const std::vector<Value> items = v->as_sequence("lights");
    if (items.size() > static_cast<std::size_t>(render::kMaxLights)) {
      v->fail(fmt::format("{} lights given; at most {} are supported", items.size(), render::kMaxLights));
    }
    for (const Value& item : items) scene.lights.push_back(detail::parse_light(item));
  }
  detail::check_light_count(scene);
  if (auto v = map.find("environment")) scene.environment = detail::parse_environment(*v, dir, scene.render.transparent);
  detail::assign_instances(scene);
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  const std::string file_name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(SourceLoc{file_name, 0, 0}, "cannot read scene file: no such file");
  if (std::filesystem::is_directory(file, ec)) throw InputError(SourceLoc{file_name, 0, 0}, "cannot read scene file: it is a directory");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{file_name, 0, 0}, fmt::format("cannot read scene file: {}", std::strerror(errno)));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_scene(text, file);
}

namespace {

/// Position and orientation of a motion at t (before any target and parent).
math::Pose local_pose(const Motion& motion, const math::Pose& rest, double t_s) {
  if (motion.screw) return motion.screw->at(t_s);
  math::Pose pose = rest;
  if (motion.orbit) {
    pose.translation = motion.orbit->at(t_s);
  } else if (motion.position) {
    pose.translation = motion.position->at(t_s);
  }
  if (motion.orientation) pose.rotation = motion.orientation->at(t_s);
  return pose;
}

/// A pose with its rates (zero rates of order 2 where none are asked for or nothing moves).
struct BodyState {
  math::Pose pose;
  math::PoseRates rates;
};

/// local_pose with its derivatives when `rates`: the same values, from the tracks' motion_at.
BodyState local_state(const Motion& motion, const math::Pose& rest, double t_s, bool rates) {
  if (!rates) return {local_pose(motion, rest, t_s), {}};
  if (motion.screw) {
    const anim::ScrewTrack::Motion m = motion.screw->motion_at(t_s);
    return {m.value, m.rates};
  }
  BodyState state{rest, {}};
  if (motion.position || motion.orbit) {
    const anim::VectorMotion m = motion.orbit ? motion.orbit->motion_at(t_s) : motion.position->motion_at(t_s);
    state.pose.translation = m.value;
    state.rates.velocity = m.velocity;
    state.rates.acceleration = m.acceleration;
    state.rates.linear_order = m.order;
  }
  if (motion.orientation) {
    const anim::RotationMotion m = motion.orientation->motion_at(t_s);
    state.pose.rotation = m.value;
    state.rates.angular_velocity_world = m.rates.velocity_world;
    state.rates.angular_acceleration_world = m.rates.acceleration_world;
    state.rates.angular_order = m.order;
  }
  return state;
}

/// The rates of world_from_local = world_from_parent * parent_from_local (math::composed_rates).
math::PoseRates composed_rates(const BodyState& parent, const BodyState& local) {
  return math::composed_rates(parent.pose, parent.rates, local.pose, local.rates);
}

math::Vector3Jet position_jet(const BodyState& state) {
  return {state.pose.translation, state.rates.velocity, state.rates.acceleration};
}

/// The angular rates of math::look_at(eye, point, up) as eye and point move: its columns
/// x = (f × up)/|…|, y = x × f, z = −f with f = (point − eye)/|…|, differentiated.
math::AngularRates look_at_rates(const math::Vector3Jet& eye, const math::Vector3Jet& point,
                                 const Eigen::Vector3d& up) {
  const math::Vector3Jet f = math::normalized(point - eye);
  const math::Vector3Jet x = math::normalized(math::cross(f, math::constant_jet<3>(up)));
  const math::Vector3Jet y = math::cross(x, f);
  return math::angular_rates(x, y, math::constant_jet<3>(Eigen::Vector3d::Zero()) - f);
}

Eigen::Quaterniond look_at_target(const Motion::Target& target, const Eigen::Vector3d& eye,
                                  const Eigen::Vector3d& point, double t_s) {
  if (!math::look_at_defined(eye, point, target.up)) {
    throw InputError(target.loc,
                     fmt::format("at t = {} s the look-at target [{}, {}, {}] coincides with the "
                                 "position [{}, {}, {}] or lies along up; expected a target apart "
                                 "from the path and off the up axis",
                                 t_s, point.x(), point.y(), point.z(), eye.x(), eye.y(), eye.z()));
  }
  return math::look_at(eye, point, target.up);
}

/// Turns `state` to look at the target (a fixed point, or `target_state`'s origin).
void aim(BodyState& state, const Motion::Target& target, const BodyState* target_state, double t_s,
         bool rates) {
  const BodyState fixed{math::Pose{Eigen::Quaterniond::Identity(), target.point.value_or(Eigen::Vector3d::Zero())}, {}};
  const BodyState& aimed_at = target_state ? *target_state : fixed;
  state.pose.rotation = look_at_target(target, state.pose.translation, aimed_at.pose.translation, t_s);
  if (!rates) return;
  const math::AngularRates turn = look_at_rates(position_jet(state), position_jet(aimed_at), target.up);
  state.rates.angular_velocity_world = turn.velocity_world;
  state.rates.angular_acceleration_world = turn.acceleration_world;
  state.rates.angular_order = std::min(state.rates.linear_order, aimed_at.rates.linear_order);
  state.rates = math::truncated_rates(state.rates);
}

}  // namespace

ScenePoses poses_at(const Scene& scene, double t_s, Derivatives derivatives) {
  const bool rates = derivatives == Derivatives::yes;
  ScenePoses poses;
  poses.t_s = t_s;
  const std::size_t n = scene.objects.size();
  std::vector<BodyState> local(n);
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectSpec& object = scene.objects[i];
    local[i] = local_state(object.motion, object.parent_from_object, t_s, rates);
    poses.scale.push_back(object.motion.scale ? object.motion.scale->at(t_s) : object.scale);
    poses.animation_t_s.push_back(detail::object_animation_time(scene, i, t_s));
  }
  // Final world poses in dependency order: a parent's final pose (after its own target) places
  // its children, and a target is the final position of the object it names. The scene was
  // checked when read to have no cycle through parents and targets.
  std::vector<std::optional<BodyState>> world(n);
  auto final_state = [&](std::size_t i, auto&& self) -> const BodyState& {
    if (!world[i]) {
      const ObjectSpec& object = scene.objects[i];
      BodyState state = local[i];
      if (object.parent) {
        const BodyState& parent = self(*object.parent, self);
        state.pose = parent.pose * local[i].pose;
        if (rates) state.rates = composed_rates(parent, local[i]);
      }
      if (const auto& target = object.motion.target) {
        aim(state, *target, target->point ? nullptr : &self(*target->object, self), t_s, rates);
      }
      world[i] = state;
    }
    return *world[i];
  };
  poses.world_from_object.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const BodyState& state = final_state(i, final_state);
    poses.world_from_object.push_back(state.pose);
    if (rates) poses.object_rates.push_back(state.rates);
  }

  const Motion& cam = scene.camera.motion;
  BodyState camera;
  if (scene.camera.from_model) {
    camera.pose = detail::model_camera_pose(scene, poses);
    camera.rates.linear_order = camera.rates.angular_order = 0;  // not computed for model cameras
  } else {
    camera = local_state(cam, scene.camera.world_from_camera, t_s, rates);
  }
  if (cam.target) {
    aim(camera, *cam.target, cam.target->point ? nullptr : &*world[*cam.target->object], t_s, rates);
  }
  if (!scene.camera.body_from_camera.isometry().isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
    // One camera of a rig: rigidly placed in the body that the motion moves.
    const math::PoseRates fixed;  // zero rates of order 2: a rigid attachment
    if (rates) camera.rates = math::composed_rates(camera.pose, camera.rates, scene.camera.body_from_camera, fixed);
    camera.pose = camera.pose * scene.camera.body_from_camera;
  }
  poses.world_from_camera = camera.pose;
  if (rates) poses.camera_rates = camera.rates;
  return poses;
}

bool is_animated(const Scene& scene) {
  auto moves = [](const Motion& m) { return m.position || m.orientation || m.scale || m.screw; };
  if (moves(scene.camera.motion)) return true;
  for (const ObjectSpec& o : scene.objects) {
    if (moves(o.motion)) return true;
  }
  if (detail::last_animation_s(scene).value_or(0.0) > 0.0) return true;  // a model animation plays
  return false;
}

anim::Timeline timeline(const Scene& scene) {
  std::optional<double> duration = scene.render.duration_s;
  if (!duration) {
    double last = 0.0;
    bool any = false;
    auto consider = [&](const Motion& m) {
      if (m.last_key_s) {
        last = any ? std::max(last, *m.last_key_s) : *m.last_key_s;
        any = true;
      }
    };
    consider(scene.camera.motion);
    for (const ObjectSpec& o : scene.objects) consider(o.motion);
    // Model animations count with their length in scene time, duration / speed (once, looped or not).
    if (const auto a = detail::last_animation_s(scene)) {
      last = any ? std::max(last, *a) : *a;
      any = true;
    }
    if (any && last > 0.0) duration = last;
  }
  return anim::make_timeline(scene.render.fps, duration);
}

int scaled_side(int side, double scale) {
  return std::max(1, static_cast<int>(std::lround(side * scale)));
}

camera::Intrinsics camera_intrinsics(const Scene& scene, int width, int height) {
  if (scene.camera.intrinsics) {
    const camera::Intrinsics& k = *scene.camera.intrinsics;
    const double sx = static_cast<double>(width) / scene.render.width;
    const double sy = static_cast<double>(height) / scene.render.height;
    return camera::Intrinsics{k.fx * sx, k.fy * sy, (k.cx + 0.5) * sx - 0.5, (k.cy + 0.5) * sy - 0.5};
  }
  const double fov_y_deg = scene.camera.fov_y_deg.value_or(kDefaultFovYDeg);
  return camera::intrinsics_from_fov_y(fov_y_deg * std::numbers::pi / 180.0, width, height);
}

std::vector<std::string> model_warnings(const Scene& scene) {
  std::vector<std::string> out;
  for (const auto& [path, model] : scene.models) out.insert(out.end(), model->warnings.begin(), model->warnings.end());
  return out;
}

std::vector<render::Light> default_light_rig(const math::Pose& world_from_camera) {
  // Directions of travel in the OpenGL camera frame (the camera looks along -Z).
  struct RigLight {
    Eigen::Vector3d direction_camera;
    float intensity;
  };
  const RigLight rig[] = {
      {{0.55, -0.75, -0.45}, 2.8f},  // key: from above left, in front of the subject
      {{-0.8, -0.1, -0.5}, 0.6f},    // fill: from the right, low
      {{-0.1, -0.5, 1.0}, 0.9f},     // rim: from behind the subject, above
  };
  std::vector<render::Light> lights;
  for (const RigLight& r : rig) {
    render::Light light;
    light.type = render::Light::Type::directional;
    light.direction_world = world_from_camera.rotation * r.direction_camera.normalized();
    light.intensity = r.intensity;
    light.casts_shadow = false;  // fixed to the camera: its shadows would swim with every move
    lights.push_back(light);
  }
  render::Light ambient;
  ambient.type = render::Light::Type::ambient;
  ambient.intensity = 0.06f;
  ambient.casts_shadow = false;
  lights.push_back(ambient);
  return lights;
}

std::vector<math::Pose> instance_poses(const Scene& scene, const ScenePoses& poses) {
  std::vector<math::Pose> out;
  out.reserve(scene.instances.size());
  for (const Instance& inst : scene.instances) {
    const math::Pose& object = poses.world_from_object[inst.object];
    if (!inst.node) {
      out.push_back(object);
      continue;
    }
    const model::Model& model = *scene.models.at(std::get<std::filesystem::path>(scene.objects[inst.object].source));
    std::size_t part = 0;
    if (inst.part) {
      part = *inst.part;
    } else {
      while (model.parts[part].node != *inst.node) ++part;
    }
    const Eigen::Affine3d world = object.isometry() * Eigen::Scaling(poses.scale[inst.object]) *
                                  detail::object_part_transforms(scene, inst.object, poses)[part];
    Eigen::Matrix3d rotation;
    Eigen::Matrix3d scaling;
    world.computeRotationScaling(&rotation, &scaling);
    out.push_back(math::Pose{Eigen::Quaterniond(rotation).normalized(), world.translation()});
  }
  return out;
}

render::DrawList build_draw_list(const Scene& scene, const ScenePoses& poses, int width, int height) {
  render::DrawList list;
  list.camera.world_from_camera = poses.world_from_camera.isometry();
  list.camera.intrinsics = camera_intrinsics(scene, width, height);
  list.camera.near_m = scene.camera.near_m;
  list.camera.far_m = scene.camera.far_m;
  list.camera.projection = scene.camera.projection;
  list.camera.ortho_height_m = scene.camera.ortho_height_m;
  list.pixel_scale = static_cast<float>(scene.render.scale);
  list.background = scene.render.background;
  list.transparent_background = scene.render.transparent;
  list.exposure_ev = scene.render.exposure_ev;
  list.tone_mapping = scene.render.tone_mapping;
  list.lights = detail::scene_lights(scene, poses);
  list.environment = scene.environment;
  list.shadows = scene.render.shadows;
  if (list.lights.empty() && !scene.environment.enabled) list.lights = default_light_rig(poses.world_from_camera);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& object = scene.objects[i];
    const Eigen::Affine3d world_from_object = poses.world_from_object[i].isometry() * Eigen::Scaling(poses.scale[i]);
    // An object with a ghost is drawn at its ghost poses only (diagram/shapes.h, Ghost).
    const std::vector<diagram::GhostPose> placements =
        object.ghost ? object.ghost_poses : std::vector<diagram::GhostPose>{diagram::GhostPose{world_from_object, 1.0f}};
    // The ground truth's ids of part p (render::DrawItem): the instance's, or none (excluded).
    const auto item = [&](std::shared_ptr<const render::Mesh> mesh, const Eigen::Affine3d& at, render::Material m,
                          std::size_t part) {
      render::DrawItem out{std::move(mesh), at, std::move(m)};
      const std::optional<std::size_t> k = detail::instance_of(scene, i, part);
      out.ground_truth = k.has_value();
      if (k) {
        out.instance_id = static_cast<std::uint32_t>(scene.instances[*k].id);
        out.class_id = static_cast<std::uint32_t>(scene.instances[*k].class_id);
      }
      return out;
    };
    for (const diagram::GhostPose& at : placements) {
      auto faded = [&](render::Material m) {
        m.opacity *= at.opacity;
        return m;
      };
      // render:'s draw keys first, then the object's own (material: and its draw keys).
      const auto apply = [&](const MaterialOverride& o, const render::Material& m) {
        return scene::apply(o, scene::apply(scene.render.draw_defaults, m));
      };
      if (const auto* primitive = std::get_if<Primitive>(&object.source)) {
        list.items.push_back(item(primitive_mesh(*primitive), at.world_from_object, faded(apply(object.material, render::Material{})), 0));
      } else if (const auto* diagram = std::get_if<diagram::DiagramSource>(&object.source)) {
        list.items.push_back(item(diagram->mesh, at.world_from_object, faded(apply(object.material, diagram_material(*diagram))), 0));
      } else {
        const model::Model& model = *scene.models.at(std::get<std::filesystem::path>(object.source));
        // The parts placed by the model's nodes at the object's animation time (rest without one).
        const std::vector<Eigen::Affine3d> model_from_mesh = detail::object_part_transforms(scene, i, poses);
        for (std::size_t p = 0; p < model.parts.size(); ++p) {
          const model::ModelPart& part = model.parts[p];
          list.items.push_back(item(part.mesh, at.world_from_object * model_from_mesh[p], faded(apply(object.material, part.material)), p));
        }
      }
    }
    detail::append_object_labels(object, placements.back().world_from_object, list.labels);
  }
  for (const diagram::LabelSpec& label : scene.labels) {
    list.labels.push_back(detail::to_render_label(label, std::get<Eigen::Vector3d>(label.at)));
  }
  return list;
}

}  // namespace quatcam::scene
