#pragma once
// Plain data that the renderer draws: meshes, materials, lights and a camera. It names no file
// format and includes neither GL nor assimp, so scene code builds it and any backend draws it.
//
// Colours here are LINEAR RGB (the scene converts sRGB input); the renderer lights in linear
// space and encodes sRGB on output.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "image/environment_map.h"
#include "image/image.h"

namespace quatcam::render {

/// Largest accepted image side in pixels (scene files and the renderer check it).
inline constexpr int kMaxImageSide = 16384;
/// Lights one frame takes (the uniform arrays of shaders/mesh.frag).
inline constexpr int kMaxLights = 16;
/// Most lights whose shadows are drawn in one frame (DrawList::shadows): the first ones in list
/// order with Light::casts_shadow; later ones light without a shadow (docs/lighting.md "Shadows").
inline constexpr int kMaxShadowedLights = 4;

/// Texture-coordinate sets a mesh may carry (glTF's TEXCOORD_0 and TEXCOORD_1).
inline constexpr int kMaxUvSets = 2;

/// What a mesh's indices join: triangles (three indices each), line segments (two) or points
/// (one). assimp's primitive types; glTF's LINE_LOOP and LINE_STRIP arrive as segments.
enum class Topology { triangles, lines, points };

/// Mesh of triangles, lines or points in its own (object) frame. Every per-vertex array has
/// positions.size() entries or is empty; indices hold three entries per triangle, two per
/// segment or one per point (Topology).
struct Mesh {
  std::string name;
  Topology topology = Topology::triangles;
  std::vector<Eigen::Vector3f> positions;
  /// Unit length; the renderer requires them for triangles. Lines and points are drawn unlit
  /// and need none (empty, or one per vertex).
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector4f> colors;   ///< linear RGBA vertex colours, or empty
  /// Texture coordinates (u, v) per set, as assimp gives them: v = 0 at the image's BOTTOM row
  /// (OpenGL's and OBJ's convention; assimp flips glTF's top-left origin on import).
  std::vector<Eigen::Vector2f> uvs[kMaxUvSets];
  /// Object-frame tangents along +u, unit, orthogonal to the normal, with the handedness in w
  /// (+1 or -1: bitangent = w * cross(normal, tangent)), or empty. Normal maps use them; a
  /// mesh without tangents gets them per pixel from the screen-space derivatives of its
  /// positions and texture coordinates.
  std::vector<Eigen::Vector4f> tangents;
  std::vector<std::uint32_t> indices;
};

/// The box of a mesh's positions in its own frame (empty for a mesh without vertices).
inline Eigen::AlignedBox3d mesh_bounds(const Mesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3f& p : mesh.positions) box.extend(p.cast<double>());
  return box;
}

/// How a texture is repeated outside [0, 1] along one axis (glTF's sampler wrap modes).
enum class TextureWrap { repeat, clamp_to_edge, mirrored_repeat };

/// One texture of a material: an 8-bit RGBA image (rows top first, straight alpha; shared, so
/// renderers upload it once and cache it by pointer, as they do meshes), the texture-coordinate
/// set it is sampled with, its wrap modes and its coordinate transform. Sampled with mipmaps and
/// trilinear filtering. Colour textures (base colour, emissive) hold sRGB values, the others
/// linear data; the renderer decodes each as its slot requires.
struct TextureRef {
  std::shared_ptr<const image::Image> image;  ///< 4 channels; null: no texture
  int uv_set = 0;                             ///< 0 … kMaxUvSets - 1
  TextureWrap wrap_u = TextureWrap::repeat;
  TextureWrap wrap_v = TextureWrap::repeat;
  /// Image coordinates (s, t) from the mesh's (u, v): (s, t, 1) = uv_transform (u, v, 1), with
  /// s = 0 at the left edge, t = 0 at the TOP row. The default flips v (Mesh::uvs has v = 0 at
  /// the bottom); KHR_texture_transform's offset, rotation and scale compose onto it.
  Eigen::Matrix3f uv_transform = (Eigen::Matrix3f() << 1, 0, 0, 0, -1, 1, 0, 0, 1).finished();
  explicit operator bool() const { return image != nullptr; }
};

/// Which lighting model draws a material.
///  - classic: quatcam's own look, kept for figures, primitives and diagrams: Lambert diffuse
///    plus normalised Blinn-Phong (exponent 2 / r^4 - 2) with Schlick Fresnel. Uses base_color,
///    roughness, metallic, unlit and opacity only.
///  - gltf: the glTF 2.0 specification's metallic-roughness BRDF (Appendix B): Lambert diffuse
///    plus GGX (Trowbridge-Reitz) distribution with alpha = roughness^2, the height-correlated
///    Smith visibility and Schlick Fresnel, mixed between dielectric (F0 = 0.04) and metal (F0 =
///    base colour) by metallic; with every texture, emission, alpha mode and side of Material.
enum class Brdf { classic, gltf };

/// How an item is drawn (the scene's `shading:` key), beside its Brdf:
///  - smooth: lit with the interpolated vertex normals (the default; what every figure shows);
///  - flat: lit with each triangle's own normal (from the screen-space derivatives of the
///    position), so facets show;
///  - unlit: the base colour (times texture and vertex colour), no lighting (as Material::unlit);
///  - normals: the world-frame shading normal n as a colour, n / 2 + 1/2 written to the 8-bit
///    image as is (encoded so that the PNG holds round(255 (n / 2 + 1/2)));
///  - wireframe: the triangles' edges only, as lines of line_width_px in the surface colour,
///    every edge (no hidden-line removal);
///  - edges: smooth shading with the visible edges drawn over it in edge_color.
/// Lines and points are drawn as they are whatever the shading (they have no faces).
enum class Shading { smooth, flat, unlit, normals, wireframe, edges };

/// glTF's alpha modes. opaque ignores alpha; mask draws where alpha >= alpha_cutoff and
/// discards the rest (no blending); blend draws the item as translucent (see opacity).
enum class AlphaMode { opaque, mask, blend };

/// Surface appearance. base_color is linear RGB.
struct Material {
  Eigen::Vector3f base_color{0.8f, 0.8f, 0.8f};
  float roughness = 0.5f;  ///< 0 mirror-like highlight … 1 fully diffuse
  float metallic = 0.0f;   ///< 0 dielectric … 1 metal (tints the highlight, removes diffuse)
  bool unlit = false;      ///< shows base_color (times vertex colour) without lighting
  /// Opacity in [0, 1]: 1 opaque (the default), 0 invisible. The renderer checks the range
  /// (PreconditionError outside [0, 1]). An item with opacity < 1 is TRANSLUCENT and drawn as
  /// follows, after every opaque item:
  ///  - translucent items are sorted back to front by the camera depth of their centre (the
  ///    centre of the mesh's object-frame bounding box, mapped by world_from_object; ties keep
  ///    list order);
  ///  - each one is drawn twice: a depth-only pass (depth test on, depth write on), then a
  ///    colour pass with depth test GL_LEQUAL and depth write off, blended "over" the
  ///    framebuffer: out = opacity * colour + (1 - opacity) * behind. So each translucent item
  ///    shows only its NEAREST surface, blended once, and its apparent opacity is exactly
  ///    `opacity` whatever its depth complexity (a ghost of a closed model looks like the solid
  ///    model faded, not like its overlapping back faces).
  /// Blending is in linear light on premultiplied colour (glBlendFunc(ONE, ONE_MINUS_SRC_ALPHA)
  /// on colour and alpha); with DrawList::transparent_background the readback divides by alpha,
  /// so the RGBA image holds straight alpha: alpha = 1 - prod(1 - opacity_i) over the layers.
  /// Limits (no order-independent transparency): the order is per item, not per triangle, so
  /// interpenetrating or interleaved translucent items can be ordered wrongly where they
  /// overlap, and a translucent item hides the parts of later (nearer-centred) translucent
  /// items that lie behind its surface. Vertex-colour alpha is ignored, as before (Brdf::classic;
  /// under Brdf::gltf it is part of the base colour's alpha, as glTF's COLOR_0 is).
  float opacity = 1.0f;

  // The rest is read by Brdf::gltf only.
  Brdf brdf = Brdf::classic;
  /// Base colour alpha: the factor's alpha times the texture's and the vertex colour's alpha
  /// is the surface's alpha, used by alpha_mode (opaque ignores it). opacity multiplies it.
  float base_alpha = 1.0f;
  TextureRef base_color_texture;  ///< sRGB RGB and linear alpha, times base_color and base_alpha
  /// Linear data: green holds roughness, blue metallic (glTF), times the factors above.
  TextureRef metallic_roughness_texture;
  /// Tangent-space normal map, linear: n = normalize(((2 rgb - 1) * (scale, scale, 1))).
  TextureRef normal_texture;
  float normal_scale = 1.0f;
  /// Ambient occlusion in the red channel, linear: 1 + strength (r - 1) darkens the ambient
  /// lights' contribution (not the direct lights', as glTF says).
  TextureRef occlusion_texture;
  float occlusion_strength = 1.0f;
  /// Emitted radiance, linear RGB (the factor times KHR_materials_emissive_strength), times the
  /// sRGB emissive_texture; added after lighting, also when unlit is false.
  Eigen::Vector3f emissive{0.0f, 0.0f, 0.0f};
  TextureRef emissive_texture;
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;  ///< AlphaMode::mask's threshold
  /// Both faces drawn (the back one with its normal flipped); false culls faces whose winding
  /// (counter-clockwise = front) turns away from the camera, as glTF's doubleSided false asks.
  bool double_sided = true;

  Shading shading = Shading::smooth;
  /// Points (Topology::points) are round splats of this diameter in pixels (times
  /// DrawList::pixel_scale), > 0 …
  float point_size_px = 3.0f;
  /// … unless this is > 0: a diameter in metres, drawn perspective-correct (size_px = fy ·
  /// size_m / z at camera depth z; orthographic: height / ortho_height · size_m). Either is
  /// limited by the GL implementation's largest point size (llvmpipe: 255 pixels).
  float point_size_m = 0.0f;
  /// Lines (Topology::lines, and the edges of Shading::wireframe and edges) are this wide in
  /// pixels (times DrawList::pixel_scale), > 0; drawn as screen-aligned quads.
  float line_width_px = 1.0f;
  /// The lines of Shading::edges, linear RGB.
  Eigen::Vector3f edge_color{0.02f, 0.02f, 0.02f};
  /// Points and lines show base_color times the vertex colour (and opacity), unlit: they have no
  /// surface to light.

  /// Whether the item is drawn in the translucent pass: opacity < 1, or alpha_mode blend under
  /// Brdf::gltf.
  bool translucent() const {
    return opacity < 1.0f || (brdf == Brdf::gltf && alpha_mode == AlphaMode::blend);
  }
};

/// One mesh placed in the world. The mesh is shared: renderers may cache GPU buffers per mesh.
struct DrawItem {
  std::shared_ptr<const Mesh> mesh;
  Eigen::Affine3d world_from_object = Eigen::Affine3d::Identity();  ///< may include scale
  Material material;
  /// Ground truth (render/ground_truth.h): the ids written for this item's pixels (0 is the
  /// background's), and whether it takes part at all (false: diagram helpers such as labels'
  /// leaders, axes and frustums, drawn in colour only).
  std::uint32_t instance_id = 0;
  std::uint32_t class_id = 0;
  bool ground_truth = true;
};

/// A light of the frame (docs/lighting.md). Point and spot lights fall off with the inverse
/// square of the distance d, windowed by their range as glTF's KHR_lights_punctual recommends:
/// irradiance = colour * intensity * clamp(1 - (d / range)^4, 0, 1) / d^2 (no window for range 0).
/// A spot light is a point light limited to a cone about its axis (direction_world), with glTF's
/// smooth falloff between the cones: for the cosine c of the angle between the axis and the
/// direction to the lit point, t = clamp((c - cos outer) / max(cos inner - cos outer, 1e-3),
/// 0, 1), and the irradiance is multiplied by t^2.
struct Light {
  enum class Type { directional, point, ambient, spot };
  Type type = Type::directional;
  Eigen::Vector3d direction_world{0.0, -1.0, 0.0};  ///< directional, spot: where the light travels (unit)
  Eigen::Vector3d position_world{0.0, 0.0, 0.0};    ///< point, spot
  Eigen::Vector3f color{1.0f, 1.0f, 1.0f};          ///< linear RGB
  /// directional: irradiance (glTF: lux); ambient: multiplier; point, spot: radiant intensity
  /// (glTF: candela), falling off as 1/d^2.
  float intensity = 1.0f;
  float range_m = 0.0f;  ///< point, spot: distance where the light ends, > 0; 0: unlimited
  /// spot: half-angles from the axis (glTF's innerConeAngle, outerConeAngle):
  /// 0 <= inner < outer <= pi / 2.
  float inner_cone_rad = 0.0f;
  float outer_cone_rad = 0.7853982f;
  /// directional, spot: whether the light casts shadows when DrawList::shadows.enabled (scene
  /// key `shadows`); point and ambient lights never do.
  bool casts_shadow = true;
};

/// A text label drawn at a 3D point, facing the screen at a fixed size in pixels. Labels are
/// drawn on top of everything (never occluded by geometry), in list order (a later label
/// covers an earlier one), after the frame is read back (so not multisampled; FreeType
/// anti-aliases them). A label whose anchor has camera depth Z <= 0 (OpenCV frame, i.e. at or
/// behind the camera plane) is skipped; otherwise it is drawn where it lands, clipped at the
/// image edges.
///
/// Placement: the anchor projects to pixel (u, v) as Camera describes; the label's reference
/// point is then (u + offset_px.x() * pixel_scale, v - offset_px.y() * pixel_scale) (offset +x
/// right, +y UP), and `align` says which point of the text's layout box sits there. The layout
/// box is the pen advance wide and from the font's ascender to its descender high (extended
/// to cover raised or lowered sub/superscripts); the baseline is inside it, so labels of
/// different letters line up.
///
/// Text: UTF-8, DejaVu Sans (Debian's fonts-dejavu-core); Greek letters, ×, ·, ° and the like
/// are in the font. A tiny markup (see text/font.h): `v_rot` or `v_{rot}` puts "rot" as a
/// subscript, `x^2` or `q^{-1}` a superscript; `\_`, `\^`, `\{`, `\}`, `\\` are literal.
struct Label {
  /// Which point of the layout box sits at the reference point: e.g. `left` puts the box's
  /// left edge (vertical middle) there, so the text runs to the right of the anchor;
  /// `bottom` puts the middle of its bottom edge there, so the text sits above it.
  enum class Align { center, left, right, top, bottom, top_left, top_right, bottom_left,
                     bottom_right };
  Eigen::Vector3d anchor_world{0.0, 0.0, 0.0};
  std::string text;  ///< UTF-8 with the markup above; empty draws nothing
  float size_px = 16.0f;  ///< font size (the em square) in pixels at pixel_scale 1, > 0
  Eigen::Vector3f color{0.0f, 0.0f, 0.0f};          ///< linear RGB, like every colour here
  Eigen::Vector3f outline_color{1.0f, 1.0f, 1.0f};  ///< linear RGB
  float outline_px = 2.0f;  ///< outline (halo) width in pixels at pixel_scale 1; 0 none; >= 0
  Eigen::Vector2f offset_px{0.0f, 0.0f};  ///< screen offset in pixels at pixel_scale 1: +x right, +y up
  Align align = Align::center;
  float opacity = 1.0f;  ///< in [0, 1]; multiplies the text's and the outline's coverage
};

/// The tone curve applied to linear light (times 2^exposure) before the sRGB encoding.
///  - none: values above 1 clip (the default; the output of every earlier release);
///  - aces: Narkowicz's fit of the ACES filmic curve (RRT + ODT; "ACES Filmic Tone Mapping
///    Curve", 2015): x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) per channel, clamped to
///    [0, 1], on the value as it is (no exposure bias of its own: exposure_ev sets one);
///  - khronos_pbr_neutral: the Khronos PBR Neutral tone mapper (Khronos, 2024): linear up to
///    0.76 (after a small black offset), then a hue-preserving roll-off towards white that keeps
///    base colours of glTF materials under white light of intensity 1 unchanged.
enum class ToneMapping { none, aces, khronos_pbr_neutral };

/// Everything one frame needs.
/// Image-based light around the scene (docs/lighting.md "Environment light"): its irradiance as
/// 9 spherical-harmonic coefficients (image/environment_map.h irradiance_sh9, already times the
/// intensity), in the environment's frame, which is the world's turned by rotation_rad about +Y.
struct Environment {
  bool enabled = false;
  std::array<Eigen::Vector3f, 9> irradiance_sh{};
  float rotation_rad = 0.0f;
  /// The prefiltered specular radiance (image::prefilter_specular, already times the
  /// intensity): level k for roughness k / (levels - 1), level 0 the map. Null: the glTF BRDF's
  /// specular reads the irradiance in the mirror direction over pi instead.
  std::shared_ptr<const std::vector<image::RadianceMap>> specular;
  /// Draw the environment behind the scene (needs `specular`; not with a transparent
  /// background), at roughness background_blur in [0, 1] of the chain (0: the map itself).
  bool background = false;
  float background_blur = 0.0f;
};

/// Shadow maps (docs/lighting.md "Shadows"): the directional and spot lights with
/// Light::casts_shadow (at most kMaxShadowedLights) are shadowed by the opaque triangle items.
struct Shadows {
  bool enabled = false;  ///< off unless asked: scenes turn it on (`render.shadows`, default true)
  int map_size = 2048;   ///< texels per side of each light's map; a power of two, 64…8192
  /// Directional lights: 0 (auto) cascades when the casters reach far beyond the view
  /// (render::auto_cascades), 1 one map of every caster, 2…kMaxShadowedLights cascaded maps of
  /// the view's depth slices (render::cascade_views). Each cascade takes a layer of the
  /// kMaxShadowedLights.
  int cascades = 0;
};

struct DrawList {
  std::vector<DrawItem> items;
  Shadows shadows;
  std::vector<Light> lights;
  Environment environment;  ///< lights the scene besides `lights` when enabled
  camera::Camera camera;
  Eigen::Vector3f background{0.0f, 0.0f, 0.0f};  ///< linear RGB
  bool transparent_background = false;            ///< RGBA output with alpha 0 where empty
  std::vector<Label> labels;  ///< drawn on top of the rendered frame, in order
  /// Multiplies every size given in pixels in this list (Label::size_px, outline_px,
  /// offset_px, and any later pixel-sized quantity) so that rendering at `pixel_scale` times
  /// the width and height, with intrinsics scaled to match (fx, fy times the scale, cx, cy as
  /// (c + 0.5) * scale - 0.5), gives the same picture at a higher resolution. > 0; 1 normally.
  /// Geometry is in metres and needs no scaling; the orthographic mapping follows the height.
  float pixel_scale = 1.0f;
  /// Exposure in stops: linear light is multiplied by 2^exposure_ev before the tone curve.
  float exposure_ev = 0.0f;
  ToneMapping tone_mapping = ToneMapping::none;
};

/// Size and anti-aliasing of the image to draw.
struct RenderSize {
  int width = 640;
  int height = 480;
  int samples = 4;  ///< multisample count; 1 disables multisampling
};

}  // namespace quatcam::render
