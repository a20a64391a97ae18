#pragma once
// Where a shadow map looks from (docs/lighting.md "Shadows"): the light's view of the shadow
// casters' bounding sphere, as render/detail/shadow_pass.h draws it. Plain math, no GL.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "render/draw_list.h"

namespace quatcam::render {

/// A sphere in the world frame, metres.
struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = -1.0;  ///< < 0: empty
};

/// The smallest sphere around both (exact for two spheres); an empty one leaves the other.
Sphere merge(const Sphere& a, const Sphere& b);

/// How one light sees the shadow casters: world to its map's clip space (x, y, z in -1…1 over
/// the map and its depth range; w = 1 for a directional light, the depth along the axis for a
/// spot), and the size of a texel: metres for a directional light, metres per metre of depth
/// along the axis for a spot.
struct ShadowView {
  Eigen::Matrix4d clip_from_world = Eigen::Matrix4d::Identity();
  double texel = 0.0;
  bool perspective = false;
  /// A cascade: the camera depth (metres along its view axis) where its slice of the view ends;
  /// 0 for a map of all the casters.
  double far_m = 0.0;
};

/// The view of a directional or spot light over `casters` with maps of `map_size` texels.
/// Directional: orthographic along the light, fitted to the sphere (so it depends on the casters
/// only, not on the camera), its window's origin snapped to whole texels of a light frame that
/// turns with the light only. Spot: perspective from the light along its axis, a square frustum
/// of half-angle min(outer cone, kMaxSpotShadowHalfAngleDeg), depth range the sphere's (within
/// the light's range). Nothing (no shadow) for other types, an empty sphere, or a spot whose
/// casters all lie behind it.
std::optional<ShadowView> shadow_view(const Light& light, const Sphere& casters, int map_size);

/// Cascaded maps of a directional light (docs/lighting.md "Shadows"): the part of the camera's
/// view that holds casters — depths from max(near, the casters' nearest) to min(far, their
/// farthest) along the camera's axis — split into `count` slices at the practical split scheme
/// (λ = 0.75 between logarithmic and uniform), each an orthographic view of the sphere around
/// its slice's eight corners (its radius depends on the frustum's shape and the depths only, so
/// the window keeps its size when the camera turns), the origin snapped to whole texels, the
/// depth range over all the casters (so casters outside a slice still shade it). Slices in order
/// of depth, far_m set. Empty when the light is not directional, the sphere is empty, or no
/// caster lies in front of the camera. `clip_from_camera` is the frame's projection (both
/// projections; camera::clip_from_camera).
std::vector<ShadowView> cascade_views(const Light& light, const Sphere& casters, const Eigen::Isometry3d& world_from_camera,
                                      const Eigen::Matrix4d& clip_from_camera, int map_size, int count);

/// The number of cascades `shadow_cascades: auto` (0) gives a directional light: kAutoCascades
/// when the casters' sphere is more than kAutoCascadeRatio times the radius of the sphere
/// around the camera's view of them (one map would spend most texels where the camera does not
/// look), else 1.
int auto_cascades(const Sphere& casters, const Eigen::Isometry3d& world_from_camera, const Eigen::Matrix4d& clip_from_camera);
inline constexpr int kAutoCascades = 4;
inline constexpr double kAutoCascadeRatio = 4.0;

/// A spot light's shadow covers its cone up to this half-angle from the axis (beyond it, the
/// light is unshadowed).
inline constexpr double kMaxSpotShadowHalfAngleDeg = 80.0;

}  // namespace quatcam::render
