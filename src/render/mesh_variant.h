#pragma once
// The compile-time features of one mesh.frag program. llvmpipe runs a fragment shader in SIMD
// lanes and executes both sides of a branch under a mask, so an uber-shader that decides on
// uniforms pays for the glTF BRDF, five texture fetches and the environment on every pixel of a
// classic, untextured bunny (a 1080p frame cost 3x a trivial shader's fragment work). Instead the
// renderer compiles mesh.frag once per feature set that a frame draws, each flag a #define of 0
// or 1 that the shader folds into constants (`const bool kGltf = QC_GLTF != 0;`), and caches
// the programs by key().
//
// Adding a feature: a flag here (its bit in key(), its line in defines()), the condition that
// sets it in mesh_variant(), and `if (kFlag)` / `#if QC_FLAG` blocks in mesh.frag. A scene
// without the feature then pays nothing for it.

#include <string>

#include "render/draw_list.h"
#include "render/program.h"

namespace quatcam::render {

struct MeshVariant {
  bool gltf = false;         ///< QC_GLTF: the glTF metallic-roughness BRDF, else the classic one
  bool textures = false;     ///< QC_TEXTURES: a glTF material with at least one texture
  bool environment = false;  ///< QC_ENVIRONMENT: the draw list's environment light is on
  bool unlit = false;        ///< QC_UNLIT: Material::unlit or Shading::unlit
  bool normals = false;      ///< QC_NORMALS: Shading::normals (the normal as a colour)
  bool positional_lights = false;  ///< QC_POSITIONAL_LIGHTS: a point or spot light is on
  /// QC_ALPHA_TEST: a glTF material that may discard fragments (alpha mode MASK or BLEND, or
  /// opacity < 1); without it the shader has no discard and keeps the early depth test.
  bool alpha_test = false;
  /// QC_SHADOWS: the list asks for shadows and one of its lights casts them (casts_shadows).
  bool shadows = false;
  /// QC_ENV_SPECULAR: a glTF material under an environment with its prefiltered chain
  /// (Environment::specular, texture unit 5); without it the specular reads the irradiance.
  bool environment_specular = false;

  /// A small integer unique to the flags, for caching programs.
  unsigned key() const noexcept;
  /// "#define QC_GLTF 1\n…", one line per flag.
  std::string defines() const;
  friend bool operator==(const MeshVariant&, const MeshVariant&) = default;
};

/// Whether `list` draws shadow maps: DrawList::shadows.enabled and a directional or spot light
/// with Light::casts_shadow (docs/lighting.md "Shadows").
bool casts_shadows(const DrawList& list);

/// The variant that draws `material`'s faces in the frame of `list` (its lights and environment).
MeshVariant mesh_variant(const Material& material, const DrawList& list);

/// shaders/mesh.frag with the variant's defines inserted after its #version line.
std::string mesh_fragment_source(const MeshVariant& variant);

/// mesh.vert + the variant's mesh.frag, compiled and linked. Needs a current Context; throws
/// quatcam::Error with the driver's log when GL refuses them.
Program mesh_program(const MeshVariant& variant);

}  // namespace quatcam::render
