#pragma once
// One entry of the scene's `lights:` (docs/lighting.md).

#include <filesystem>
#include <vector>

#include "document/yaml_reader.h"
#include "render/draw_list.h"
#include "scene/scene.h"

namespace quatcam::scene::detail {

/// Reads `{type: directional | point | spot | ambient, direction, position, target, color,
/// intensity, range, inner_cone_deg, outer_cone_deg, shadows}`. Throws InputError at the value: an
/// unknown key or type (with a suggestion), a key the type does not take, a zero direction, a
/// spot light without (or with both) direction and target, cones outside 0 <= inner < outer
/// <= 90 degrees, a range that is not positive, a negative intensity, `shadows: true` on a point
/// or ambient light (only directional and spot lights cast shadows; they do by default).
render::Light parse_light(const document::Value& value);

/// Reads `render.shadows: true | false` and `render.shadow_map_size` (a power of two,
/// kMinShadowMapSize…kMaxShadowMapSize) of the render map into `out`. Throws InputError at the
/// value.
void parse_shadow_render(const document::Map& render_map, render::Shadows& out);
inline constexpr int kMinShadowMapSize = 64;
inline constexpr int kMaxShadowMapSize = 8192;

/// Reads the scene's `environment: {file | color, intensity, rotation_deg, background,
/// background_blur}` (docs/lighting.md "Environment light"); `file` is relative to `dir`.
/// Prefilters the map for the specular term (image::prefilter_specular). Throws InputError at
/// the value: neither or both of file and color, a file that cannot be read or decoded or is
/// not 2:1, a negative colour or intensity, background not a bool, background_blur outside
/// [0, 1], background: true with a transparent render background (`transparent_background`).
render::Environment parse_environment(const document::Value& value, const std::filesystem::path& dir,
                                      bool transparent_background);

/// The lights of the scene at the time of `poses`: the scene file's, then those of each model
/// object with `lights` (model_lights) true, in object order, each placed by its node's
/// transform at the object's animation time and by the object's pose and scale (positions
/// scaled, directions turned and renormalised, ranges and cones as in the file). Empty when
/// there are neither (the caller then uses the default rig).
std::vector<render::Light> scene_lights(const Scene& scene, const ScenePoses& poses);

/// Throws InputError at the object's lights_loc when the scene's and the models' lights together
/// are more than render::kMaxLights, naming the counts and the remedy (`lights: false`).
void check_light_count(const Scene& scene);

}  // namespace quatcam::scene::detail
