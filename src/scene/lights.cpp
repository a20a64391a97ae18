#include "scene/detail/lights.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <numbers>

#include "document/values.h"
#include "model/node_animation.h"
#include "scene/detail/model_keys.h"

namespace quatcam::scene::detail {
namespace {

using document::Map;
using document::Value;

/// A spot light's axis: `direction` (of travel) or `target` (a point on the axis), one of them.
Eigen::Vector3d parse_spot_axis(const Map& map, const Value& light, const Eigen::Vector3d& position) {
  if (map.has("direction") && map.has("target")) map.get("target").fail("a spot light has a direction or a target, not both");
  if (auto d = map.find("direction")) {
    const Eigen::Vector3d direction = d->as_vec3("direction");
    if (direction.norm() < 1e-12) d->fail("direction must not be zero");
    return direction.normalized();
  }
  if (auto t = map.find("target")) {
    const Eigen::Vector3d direction = t->as_vec3("target") - position;
    if (direction.norm() < 1e-12) t->fail("target must differ from the light's position");
    return direction.normalized();
  }
  light.fail("a spot light needs a direction (of travel) or a target (a point it shines at)");
  return {};
}

/// A spot light's `inner_cone_deg` and `outer_cone_deg` (half-angles from the axis, degrees):
/// 0 <= inner < outer <= 90.
void parse_spot_cones(const Map& map, render::Light& light) {
  double outer = 45.0;
  double inner = 0.0;
  if (auto v = map.find("outer_cone_deg")) {
    outer = v->as_double("outer_cone_deg");
    if (!(outer > 0.0 && outer <= 90.0)) {
      v->fail(fmt::format("outer_cone_deg must be more than 0 and at most 90 (a half-angle from the axis), got {}", outer));
    }
  }
  if (auto v = map.find("inner_cone_deg")) {
    inner = v->as_double("inner_cone_deg");
    if (!(inner >= 0.0 && inner < outer)) {
      v->fail(fmt::format("inner_cone_deg must be at least 0 and less than outer_cone_deg ({}), got {}", outer, inner));
    }
  }
  light.inner_cone_rad = static_cast<float>(inner * std::numbers::pi / 180.0);
  light.outer_cone_rad = static_cast<float>(outer * std::numbers::pi / 180.0);
}

}  // namespace

render::Light parse_light(const Value& value) {
  const Map map(value, "light", {"type", "direction", "position", "target", "color", "intensity", "range",
                                 "inner_cone_deg", "outer_cone_deg", "shadows"});
  render::Light light;
  const Value type_value = map.require("type");
  const std::string type = type_value.as_string("type");
  if (type == "directional") {
    light.type = render::Light::Type::directional;
    const Value d = map.require("direction");
    light.direction_world = d.as_vec3("direction");
    if (light.direction_world.norm() < 1e-12) d.fail("direction must not be zero");
    light.direction_world.normalize();
    if (map.has("position")) map.get("position").fail("a directional light has a direction, not a position");
  } else if (type == "point") {
    light.type = render::Light::Type::point;
    light.position_world = map.require("position").as_vec3("position");
    if (map.has("direction")) map.get("direction").fail("a point light has a position, not a direction");
  } else if (type == "spot") {
    light.type = render::Light::Type::spot;
    light.position_world = map.require("position").as_vec3("position");
    light.direction_world = parse_spot_axis(map, value, light.position_world);
    parse_spot_cones(map, light);
  } else if (type == "ambient") {
    light.type = render::Light::Type::ambient;
    if (map.has("direction")) map.get("direction").fail("an ambient light has no direction");
    if (map.has("position")) map.get("position").fail("an ambient light has no position");
  } else {
    type_value.fail(fmt::format("unknown light type '{}'{}", document::quote_excerpt(type),
                                document::suggestion(type, {"directional", "point", "spot", "ambient"})));
  }
  if (light.type != render::Light::Type::spot) {
    for (const char* key : {"target", "inner_cone_deg", "outer_cone_deg"}) {
      if (map.has(key)) map.get(key).fail(fmt::format("{} is a spot light's key; this light is {}", key, type));
    }
  }
  if (auto v = map.find("range")) {
    if (light.type != render::Light::Type::point && light.type != render::Light::Type::spot) {
      v->fail(fmt::format("range is a point or spot light's key; this light is {}", type));
    }
    const double range = v->as_double("range");
    if (!(range > 0.0) || !std::isfinite(range)) v->fail(fmt::format("range must be a positive distance in metres, got {}", range));
    light.range_m = static_cast<float>(range);
  }
  // Shadow maps are drawn for directional and spot lights (docs/lighting.md "Shadows").
  const bool can_shadow = light.type == render::Light::Type::directional || light.type == render::Light::Type::spot;
  light.casts_shadow = can_shadow;
  if (auto v = map.find("shadows")) {
    const bool shadows = v->as_bool("shadows");
    if (shadows && !can_shadow) {
      v->fail(fmt::format("{} {} light casts no shadow (shadow maps are drawn for directional and spot lights); "
                          "expected shadows: false or no shadows key",
                          type == "ambient" ? "an" : "a", type));
    }
    light.casts_shadow = shadows;
  }
  if (auto v = map.find("color")) light.color = document::parse_color(*v, "color");
  if (auto v = map.find("intensity")) {
    const double intensity = v->as_double("intensity");
    if (intensity < 0.0) v->fail(fmt::format("intensity must not be negative, got {}", intensity));
    light.intensity = static_cast<float>(intensity);
  }
  return light;
}

void parse_shadow_render(const Map& map, render::Shadows& out) {
  if (auto v = map.find("shadows")) out.enabled = v->as_bool("shadows");
  if (auto v = map.find("shadow_map_size")) {
    const int size = v->as_int("shadow_map_size");
    if (size < kMinShadowMapSize || size > kMaxShadowMapSize || (size & (size - 1)) != 0) {
      v->fail(fmt::format("shadow_map_size must be a power of two from {} to {} (texels per side), got {}",
                          kMinShadowMapSize, kMaxShadowMapSize, size));
    }
    out.map_size = size;
  }
  if (auto v = map.find("shadow_cascades")) {
    const std::string text = v->is_scalar() ? v->as_string("shadow_cascades") : std::string();
    int cascades = -1;
    if (text == "auto") {
      cascades = 0;
    } else {
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), cascades);
      if (ec != std::errc() || end != text.data() + text.size() || cascades < 1 ||
          cascades > render::kMaxShadowedLights) {
        cascades = -1;
      }
    }
    if (cascades < 0) {
      v->fail(fmt::format("shadow_cascades must be auto or an integer from 1 to {} (maps per directional light), got {}",
                          render::kMaxShadowedLights, v->is_scalar() ? "'" + text + "'" : v->describe()));
    }
    out.cascades = cascades;
  }
}

namespace {

/// The model of object `object` when its own lights are used, else null.
const model::Model* lit_model(const Scene& scene, const ObjectSpec& object) {
  const auto* path = std::get_if<std::filesystem::path>(&object.source);
  if (!path || !object.model_lights) return nullptr;
  const auto it = scene.models.find(*path);
  return it == scene.models.end() || it->second->lights.empty() ? nullptr : it->second.get();
}

}  // namespace

std::vector<render::Light> scene_lights(const Scene& scene, const ScenePoses& poses) {
  std::vector<render::Light> lights = scene.lights;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& object = scene.objects[i];
    const model::Model* model = lit_model(scene, object);
    if (!model) continue;
    const std::optional<double> a_s = i < poses.animation_t_s.size() ? poses.animation_t_s[i] : std::nullopt;
    const model::ModelAnimation* animation = object.animation && a_s ? &model->animations.at(object.animation->index) : nullptr;
    const std::vector<Eigen::Affine3d> model_from_node = model::model_from_nodes(*model, animation, a_s.value_or(0.0));
    const Eigen::Affine3d world_from_model = poses.world_from_object.at(i).isometry() * Eigen::Scaling(poses.scale.at(i));
    for (const model::ModelLight& ml : model->lights) {
      const Eigen::Affine3d world_from_node = world_from_model * model_from_node.at(ml.node);
      render::Light light = ml.light;
      light.position_world = world_from_node * ml.light.position_world;
      const Eigen::Vector3d direction = world_from_node.linear() * ml.light.direction_world;
      // A node that flattens the light's axis leaves it as the file gives it, in world axes.
      if (direction.norm() > 1e-12) light.direction_world = direction.normalized();
      lights.push_back(light);
    }
  }
  return lights;
}

void check_light_count(const Scene& scene) {
  std::size_t count = scene.lights.size();
  for (const ObjectSpec& object : scene.objects) {
    const model::Model* model = lit_model(scene, object);
    if (!model) continue;
    count += model->lights.size();
    if (count > static_cast<std::size_t>(render::kMaxLights)) {
      throw InputError(object.lights_loc,
                       fmt::format("the scene's {} lights and the models' lights up to object '{}' ({} of its own) make {}; at "
                                   "most {} are supported (`lights: false` on a model object leaves its lights out)",
                                   scene.lights.size(), object.name, model->lights.size(), count, render::kMaxLights));
    }
  }
}

}  // namespace quatcam::scene::detail
