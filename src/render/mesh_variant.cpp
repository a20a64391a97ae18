#include "render/mesh_variant.h"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>

#include "base/error.h"
#include "render/detail/gl.h"
#include "render/shader_sources.h"

namespace quatcam::render {

unsigned MeshVariant::key() const noexcept {
  return (gltf ? 1u : 0u) | (textures ? 2u : 0u) | (environment ? 4u : 0u) | (unlit ? 8u : 0u) |
         (normals ? 16u : 0u) | (positional_lights ? 32u : 0u) |
         (alpha_test ? 64u : 0u) | (shadows ? 128u : 0u) | (environment_specular ? 256u : 0u);
}

std::string MeshVariant::defines() const {
  return fmt::format("#define QC_GLTF {}\n#define QC_TEXTURES {}\n#define QC_ENVIRONMENT {}\n"
                     "#define QC_UNLIT {}\n#define QC_NORMALS {}\n#define QC_POSITIONAL_LIGHTS {}\n"
                     "#define QC_ALPHA_TEST {}\n#define QC_SHADOWS {}\n#define QC_ENV_SPECULAR {}\n",
                     int{gltf}, int{textures}, int{environment}, int{unlit}, int{normals},
                     int{positional_lights}, int{alpha_test}, int{shadows}, int{environment_specular});
}

bool casts_shadows(const DrawList& list) {
  return list.shadows.enabled && std::any_of(list.lights.begin(), list.lights.end(), [](const Light& l) {
           return l.casts_shadow && (l.type == Light::Type::directional || l.type == Light::Type::spot);
         });
}

MeshVariant mesh_variant(const Material& material, const DrawList& list) {
  MeshVariant v;
  v.gltf = material.brdf == Brdf::gltf;
  v.textures = v.gltf && (material.base_color_texture || material.metallic_roughness_texture ||
                          material.normal_texture || material.occlusion_texture ||
                          material.emissive_texture);
  v.normals = material.shading == Shading::normals;
  v.alpha_test = v.gltf && (material.alpha_mode != AlphaMode::opaque || material.opacity < 1.0f);
  v.unlit = !v.normals && (material.unlit || material.shading == Shading::unlit);
  const bool lit = !v.unlit && !v.normals;
  v.environment = list.environment.enabled && lit;
  v.environment_specular = v.environment && v.gltf && list.environment.specular && !list.environment.specular->empty();
  v.positional_lights = lit && std::any_of(list.lights.begin(), list.lights.end(), [](const Light& l) {
                          return l.type == Light::Type::point || l.type == Light::Type::spot;
                        });
  v.shadows = lit && casts_shadows(list);
  return v;
}

std::string mesh_fragment_source(const MeshVariant& variant) { return shader_with_defines("mesh.frag", variant.defines()); }

Program mesh_program(const MeshVariant& variant) {
  const std::string fragment = mesh_fragment_source(variant);
  return Program({{GL_VERTEX_SHADER, "mesh.vert", find_shader("mesh.vert").source},
                  {GL_FRAGMENT_SHADER, "mesh.frag", fragment}});
}

}  // namespace quatcam::render
