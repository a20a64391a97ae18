#version 330 core
// Lights a surface in linear RGB with one of two BRDFs (render::Brdf, render/draw_list.h):
//  - classic (QC_GLTF 0): Lambert diffuse plus normalised Blinn-Phong specular with a Schlick
//    Fresnel term, metallic workflow (F0 = 0.04 for dielectrics, the base colour for metals);
//    quatcam's own look, for figures and primitives;
//  - gltf (QC_GLTF 1): the glTF 2.0 metallic-roughness BRDF of the specification's Appendix B
//    (Lambert + GGX with the height-correlated Smith visibility + Schlick Fresnel, dielectric and
//    metal mixed by metallic), with base colour, metallic-roughness, normal, occlusion and
//    emissive textures, alpha modes and vertex colours.
// Output stays linear; the renderer encodes sRGB when it reads the pixels back. The output is
// premultiplied by its alpha (u_opacity, times the base alpha under glTF blending), blended as
// ONE, ONE_MINUS_SRC_ALPHA.
//
// The renderer compiles this file once per feature set (render/mesh_variant.h): it defines
// QC_GLTF, QC_TEXTURES, QC_ENVIRONMENT, QC_UNLIT, QC_NORMALS, QC_POSITIONAL_LIGHTS,
// QC_ALPHA_TEST, QC_SHADOWS and QC_ENV_SPECULAR as 0 or 1 after the #version
// line, and the constants below fold them away, so a pixel never runs code its variant lacks.
#ifndef QC_GLTF
#error "mesh.frag is compiled through render::mesh_fragment_source (render/mesh_variant.h)"
#endif
const bool kGltf = QC_GLTF != 0;
const bool kTextures = QC_TEXTURES != 0;
const bool kEnvironment = QC_ENVIRONMENT != 0;
const bool kUnlit = QC_UNLIT != 0;
const bool kNormalsView = QC_NORMALS != 0;
const bool kPositionalLights = QC_POSITIONAL_LIGHTS != 0;  // a point or spot light is among them
const bool kAlphaTest = QC_ALPHA_TEST != 0;  // glTF MASK or BLEND, or opacity < 1: may discard
const bool kShadows = QC_SHADOWS != 0;  // a light of the frame has a shadow map

const int kMaxLights = 16;  // keep equal to Renderer::kMaxLights
const int kDirectional = 0;
const int kPoint = 1;
const int kAmbient = 2;
const int kSpot = 3;
const float kPi = 3.14159265358979;
// Texture slots, also the texture units they are bound to (renderer.cpp kTextureSlots).
const int kBaseColor = 0;
const int kMetallicRoughness = 1;
const int kNormal = 2;
const int kOcclusion = 3;
const int kEmissive = 4;
const int kSlots = 5;
const int kAlphaOpaque = 0;
const int kAlphaMask = 1;
const int kAlphaBlend = 2;
// u_shading (render::Shading; unlit and normals are variants, wireframe draws no faces).
const int kShadingSmooth = 0;
const int kShadingFlat = 1;

in vec3 v_position_world;
in vec3 v_normal_world;
in vec4 v_tangent_world;
in vec4 v_color;
in vec2 v_uv0;
in vec2 v_uv1;

uniform vec3 u_camera_position_world;
uniform vec3 u_base_color;
uniform float u_roughness;
uniform float u_metallic;
uniform float u_opacity;  // Material::opacity; the output is premultiplied by it
uniform int u_light_count;
uniform int u_light_type[kMaxLights];
uniform vec3 u_light_vector[kMaxLights];  // directional: direction of travel; point, spot: position
uniform vec3 u_light_axis[kMaxLights];  // spot: unit direction of travel along the cone's axis
uniform vec3 u_light_radiance[kMaxLights];  // colour times intensity
uniform float u_light_range[kMaxLights];  // point, spot: > 0 windows the falloff; 0 unlimited
uniform vec2 u_light_cone[kMaxLights];  // spot: t = clamp(cos * x + y, 0, 1); others (0, 1)

// Environment light (docs/lighting.md; kEnvironment): irradiance as 9 spherical-harmonic
// coefficients in the environment's frame (times its intensity); u_env_from_world turns world
// directions into it.
uniform vec3 u_env_sh[9];
uniform mat3 u_env_from_world;
#if QC_ENV_SPECULAR
// The prefiltered specular radiance (image::prefilter_specular), equirectangular, t = 0 the
// zenith: mipmap level k is roughness k / u_env_max_lod. Texture unit 5.
uniform sampler2D u_env_specular;
uniform float u_env_max_lod;  // levels - 1
#endif

uniform float u_base_alpha;
uniform vec3 u_emissive;
uniform float u_normal_scale;
uniform float u_occlusion_strength;
uniform int u_alpha_mode;
uniform float u_alpha_cutoff;
uniform bool u_has_tangents;
uniform int u_shading;  // kShadingSmooth or kShadingFlat (normals and unlit are variants)
uniform sampler2D u_texture[kSlots];
uniform bool u_has_texture[kSlots];  // read only when kTextures
uniform int u_uv_set[kSlots];
uniform mat3 u_uv_transform[kSlots];  // mesh (u, v) to image (s, t), t = 0 at the top row

out vec4 o_color;

vec2 mesh_uv(int slot) { return u_uv_set[slot] == 1 ? v_uv1 : v_uv0; }

// A texture's value at this fragment (all five are sampled with the same code: GLSL 3.30 needs
// constant indices into sampler arrays, so each slot is spelt out).
vec4 sample_slot(int slot) {
  vec2 st = (u_uv_transform[slot] * vec3(mesh_uv(slot), 1.0)).xy;
  if (slot == kBaseColor) return texture(u_texture[kBaseColor], st);
  if (slot == kMetallicRoughness) return texture(u_texture[kMetallicRoughness], st);
  if (slot == kNormal) return texture(u_texture[kNormal], st);
  if (slot == kOcclusion) return texture(u_texture[kOcclusion], st);
  return texture(u_texture[kEmissive], st);
}

// x^5 by multiplication: llvmpipe's pow is an exp2(log2) polynomial per lane, three times the
// work of these three multiplies (Schlick's Fresnel, once per light per pixel).
float pow5(float x) {
  float x2 = x * x;
  return x2 * x2 * x;
}

// Direct light i (directional, point or spot) at this fragment: the unit direction towards the
// light and the irradiance it brings. Point and spot lights fall off as 1/d^2, windowed by their
// range as KHR_lights_punctual recommends (clamp(1 - (d / range)^4, 0, 1)); a spot light's cone
// multiplies that by t^2, t = clamp((cos - cos outer) / (cos inner - cos outer), 0, 1).
void direct_light(int i, out vec3 to_light, out vec3 irradiance) {
  irradiance = u_light_radiance[i];
  if (!kPositionalLights || u_light_type[i] == kDirectional) {
    to_light = normalize(-u_light_vector[i]);
  } else {
    vec3 d = u_light_vector[i] - v_position_world;
    float d2 = max(dot(d, d), 1e-8);
    to_light = d * inversesqrt(d2);
    float attenuation = 1.0 / d2;
    float range = u_light_range[i];
    if (range > 0.0) {
      float r2 = d2 / (range * range);
      attenuation *= clamp(1.0 - r2 * r2, 0.0, 1.0);
    }
    float t = clamp(dot(u_light_axis[i], -to_light) * u_light_cone[i].x + u_light_cone[i].y, 0.0, 1.0);
    irradiance *= attenuation * t * t;
  }
}

// The surface normal, facing the side drawn: the interpolated vertex normal flipped on back faces
// (two-sided: models with open or flipped faces still read well), or under flat shading the
// triangle's own normal from the screen-space derivatives of the position (towards the camera).
vec3 surface_normal() {
  if (u_shading == kShadingFlat) {
    vec3 f = cross(dFdx(v_position_world), dFdy(v_position_world));
    if (dot(f, f) > 0.0) return normalize(f);
  }
  vec3 n = normalize(v_normal_world);
  return gl_FrontFacing ? n : -n;
}

// The environment's irradiance at a surface of unit normal n (Ramamoorthi & Hanrahan 2001), zero
// without an environment.
vec3 env_irradiance(vec3 n) {
  if (!kEnvironment) return vec3(0.0);
  vec3 d = u_env_from_world * n;
  vec3 e = u_env_sh[0] * 0.282095
         + u_env_sh[1] * (0.488603 * d.y) + u_env_sh[2] * (0.488603 * d.z) + u_env_sh[3] * (0.488603 * d.x)
         + u_env_sh[4] * (1.092548 * d.x * d.y) + u_env_sh[5] * (1.092548 * d.y * d.z)
         + u_env_sh[6] * (0.315392 * (3.0 * d.z * d.z - 1.0)) + u_env_sh[7] * (1.092548 * d.x * d.z)
         + u_env_sh[8] * (0.546274 * (d.x * d.x - d.y * d.y));
  return max(e, vec3(0.0));
}

// Shadow maps (docs/lighting.md "Shadows", render/detail/shadow_pass.h; kShadows): one layer of
// u_shadow_map per shadowed light, depth compared in hardware (2x2 bilinear), four such lookups
// half a texel off the point (PCF over 3x3 texels: weights 1 2 1 / 2 4 2 / 1 2 1, over 16).
#if QC_SHADOWS
const int kMaxShadowedLights = 4;  // keep equal to render::kMaxShadowedLights
const float kShadowNormalOffset = 1.5;  // texels along the normal, against acne
uniform sampler2DArrayShadow u_shadow_map;  // texture unit 6
uniform int u_light_shadow[kMaxLights];  // the light's (first) layer, or -1: unshadowed
uniform int u_light_cascades[kMaxLights];  // its layers: 1, or cascades of the view's depth
uniform float u_shadow_far[kMaxShadowedLights];  // a cascade's far end, camera depth (m)
uniform vec3 u_camera_forward;  // the camera's view axis, world frame
uniform mat4 u_shadow_from_world[kMaxShadowedLights];  // to (s, t, depth) in 0…1, times w
uniform vec2 u_shadow_texel[kMaxShadowedLights];  // x: texel (m; spot: m per m of depth); y: 1 spot
#endif

// The share of light i's direct light that reaches this fragment past the casters (1 lit, 0 in
// shadow), n the surface normal on the side drawn (not normal-mapped).
float shadow(int i, vec3 n) {
#if QC_SHADOWS
  int layer = u_light_shadow[i];
  if (layer < 0) return 1.0;
  // A cascaded light: the first cascade whose slice reaches this fragment's camera depth.
  int cascades = u_light_cascades[i];
  if (cascades > 1) {
    float z = dot(v_position_world - u_camera_position_world, u_camera_forward);
    int first = layer;
    for (int k = 1; k < kMaxShadowedLights; ++k) {
      if (k < cascades && z > u_shadow_far[first + k - 1]) layer = first + k;
    }
  }
  float texel = u_shadow_texel[layer].x;
  if (u_shadow_texel[layer].y > 0.5) texel *= max(dot(v_position_world - u_light_vector[i], u_light_axis[i]), 0.0);
  vec4 p = u_shadow_from_world[layer] * vec4(v_position_world + n * (kShadowNormalOffset * texel), 1.0);
  if (p.w <= 0.0) return 1.0;
  vec3 s = p.xyz / p.w;
  float depth = min(s.z, 1.0);
  vec2 step = 1.0 / vec2(textureSize(u_shadow_map, 0).xy);
  // Four bilinear lookups half a texel off the centre: weights over 3x3 texels.
  float lit = texture(u_shadow_map, vec4(s.xy + vec2(-0.5, -0.5) * step, float(layer), depth)) +
              texture(u_shadow_map, vec4(s.xy + vec2(0.5, -0.5) * step, float(layer), depth)) +
              texture(u_shadow_map, vec4(s.xy + vec2(-0.5, 0.5) * step, float(layer), depth)) +
              texture(u_shadow_map, vec4(s.xy + vec2(0.5, 0.5) * step, float(layer), depth));
  return 0.25 * lit;
#else
  return 1.0;
#endif
}

// The split sum's prefiltered radiance around the mirror direction r at `roughness`: the chain's
// level roughness x (levels - 1), trilinear; without a chain (QC_ENV_SPECULAR 0) the irradiance
// there over pi, the cosine-blurred environment (exact for a uniform one).
vec3 env_specular(vec3 r, float roughness) {
#if QC_ENV_SPECULAR
  vec3 d = normalize(u_env_from_world * r);
  vec2 uv = vec2(atan(d.z, d.x) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
  return textureLod(u_env_specular, uv, roughness * u_env_max_lod).rgb;
#else
  return env_irradiance(r) / kPi;
#endif
}

vec4 classic() {
  vec3 base = u_base_color * v_color.rgb;
  if (kUnlit) return vec4(base * u_opacity, u_opacity);
  vec3 n = surface_normal();
  vec3 to_eye = normalize(u_camera_position_world - v_position_world);

  // Roughness r maps to a Blinn-Phong exponent 2 / r^4 - 2 (the Beckmann-equivalent mapping).
  float r = clamp(u_roughness, 0.03, 1.0);
  float shininess = max(2.0 / (r * r * r * r) - 2.0, 1.0);
  vec3 f0 = mix(vec3(0.04), base, u_metallic);
  vec3 diffuse_color = base * (1.0 - u_metallic);

  vec3 radiance = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    if (u_light_type[i] == kAmbient) {
      radiance += diffuse_color * u_light_radiance[i] + f0 * u_light_radiance[i] * u_metallic;
      continue;
    }
    vec3 to_light;
    vec3 irradiance;
    direct_light(i, to_light, irradiance);
    float n_dot_l = max(dot(n, to_light), 0.0);
    if (n_dot_l <= 0.0) continue;
    if (kShadows) irradiance *= shadow(i, n);
    vec3 h = normalize(to_light + to_eye);
    float n_dot_h = max(dot(n, h), 0.0);
    float h_dot_v = clamp(dot(h, to_eye), 0.0, 1.0);  // pow of a negative base is undefined
    vec3 fresnel = f0 + (1.0 - f0) * pow5(1.0 - h_dot_v);
    float normalisation = (shininess + 8.0) / (8.0 * kPi);
    vec3 specular = fresnel * normalisation * pow(n_dot_h, shininess);
    radiance += (diffuse_color / kPi + specular) * irradiance * n_dot_l;
  }
  // The environment lights the classic BRDF's diffuse term only.
  radiance += diffuse_color / kPi * env_irradiance(n);
  return vec4(radiance * u_opacity, u_opacity);
}

// The shading normal: the interpolated one (flipped on back faces), perturbed by the normal map
// in the frame (T, B, N) of the vertex tangents, or, without them, of the cotangent frame of the
// screen-space derivatives (Schueler, "Followup: Normal Mapping Without Precomputed Tangents",
// 2013). B points along +v of Mesh::uvs, the image's up, where a normal map's +Y points.
vec3 shading_normal() {
  vec3 n = surface_normal();
  if (!kTextures || !u_has_texture[kNormal]) return n;
  vec3 t;
  vec3 b;
  if (u_has_tangents && dot(v_tangent_world.xyz, v_tangent_world.xyz) > 0.0) {
    t = normalize(v_tangent_world.xyz - n * dot(n, v_tangent_world.xyz));
    b = cross(n, t) * (v_tangent_world.w < 0.0 ? -1.0 : 1.0);
    if (!gl_FrontFacing) b = -b;
  } else {
    vec2 uv = mesh_uv(kNormal);
    vec3 dp1 = dFdx(v_position_world);
    vec3 dp2 = dFdy(v_position_world);
    vec2 duv1 = dFdx(uv);
    vec2 duv2 = dFdy(uv);
    vec3 dp2perp = cross(dp2, n);
    vec3 dp1perp = cross(n, dp1);
    t = dp2perp * duv1.x + dp1perp * duv2.x;
    b = dp2perp * duv1.y + dp1perp * duv2.y;
    float scale = max(dot(t, t), dot(b, b));
    if (!(scale > 0.0)) return n;  // no texture-coordinate gradient: nothing to perturb along
    scale = inversesqrt(scale);
    t *= scale;
    b *= scale;
  }
  vec3 m = sample_slot(kNormal).xyz * 2.0 - 1.0;
  m.xy *= u_normal_scale;
  vec3 perturbed = t * m.x + b * m.y + n * m.z;
  return dot(perturbed, perturbed) > 0.0 ? normalize(perturbed) : n;
}

// Karis' analytic fit of the split-sum environment BRDF ("Physically Based Shading on Mobile",
// 2014): the share of a uniform surround that the specular lobe reflects, for the ambient lights.
vec3 ambient_specular(vec3 f0, float roughness, float n_dot_v) {
  const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = roughness * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * n_dot_v)) * r.x + r.y;
  vec2 ab = vec2(-1.04, 1.04) * a004 + r.zw;
  return f0 * ab.x + ab.y;
}

vec4 gltf() {
  vec4 base = vec4(u_base_color, u_base_alpha) * v_color;
  if (kTextures && u_has_texture[kBaseColor]) base *= sample_slot(kBaseColor);
  float alpha = 1.0;
  // Only the kAlphaTest variant can discard: a shader without discard keeps llvmpipe's early
  // depth test, so hidden fragments of opaque surfaces are never shaded.
  if (kAlphaTest) {
    if (u_alpha_mode == kAlphaMask) {
      if (base.a < u_alpha_cutoff) discard;
    } else if (u_alpha_mode == kAlphaBlend) {
      alpha = base.a;
    }
    alpha *= u_opacity;
    if (alpha <= 0.5 / 255.0) discard;  // nothing visible; keeps the depth pass out of holes
  }
  vec3 emitted = u_emissive;
  if (kTextures && u_has_texture[kEmissive]) emitted *= sample_slot(kEmissive).rgb;
  if (kUnlit) return vec4(base.rgb * alpha, alpha);

  float roughness = u_roughness;
  float metallic = u_metallic;
  if (kTextures && u_has_texture[kMetallicRoughness]) {
    vec4 mr = sample_slot(kMetallicRoughness);
    roughness *= mr.g;
    metallic *= mr.b;
  }
  roughness = clamp(roughness, 0.0, 1.0);
  metallic = clamp(metallic, 0.0, 1.0);
  float occlusion = 1.0;
  if (kTextures && u_has_texture[kOcclusion]) occlusion = 1.0 + u_occlusion_strength * (sample_slot(kOcclusion).r - 1.0);

  vec3 n = shading_normal();
  vec3 n_surface = kShadows ? surface_normal() : n;  // the shadow's normal offset: not normal-mapped
  vec3 v = normalize(u_camera_position_world - v_position_world);
  float n_dot_v = max(dot(n, v), 1e-4);
  vec3 c_diff = mix(base.rgb, vec3(0.0), metallic);
  vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  // alpha = roughness^2 (glTF), kept above 0 so that a mirror's highlight stays finite.
  float a = max(roughness * roughness, 1e-3);
  float a2 = a * a;

  vec3 radiance = vec3(0.0);
  for (int i = 0; i < u_light_count; ++i) {
    if (u_light_type[i] == kAmbient) {
      radiance += (c_diff + ambient_specular(f0, roughness, n_dot_v)) * u_light_radiance[i] * occlusion;
      continue;
    }
    vec3 l;
    vec3 irradiance;
    direct_light(i, l, irradiance);
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) continue;
    if (kShadows) irradiance *= shadow(i, n_surface);
    vec3 h = normalize(l + v);
    float n_dot_h = max(dot(n, h), 0.0);
    float v_dot_h = clamp(dot(v, h), 0.0, 1.0);  // pow of a negative base is undefined
    vec3 f = f0 + (1.0 - f0) * pow5(1.0 - v_dot_h);
    float dd = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    float d_ggx = a2 / (kPi * dd * dd);
    float vis = 0.5 / (n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2) +
                       n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2));
    vec3 f_diffuse = (1.0 - f) * c_diff / kPi;
    vec3 f_specular = f * d_ggx * vis;
    radiance += (f_diffuse + f_specular) * irradiance * n_dot_l;
  }
  if (kEnvironment) {
    // Diffuse: the irradiance at n. Specular: split sum, the environment BRDF of Karis' fit times
    // the prefiltered radiance around the mirror direction (env_specular).
    vec3 r = reflect(-v, n);
    radiance += (c_diff / kPi * env_irradiance(n) +
                 ambient_specular(f0, roughness, n_dot_v) * env_specular(r, roughness)) * occlusion;
  }
  radiance += emitted;
  return vec4(radiance * alpha, alpha);
}

// The inverse of the sRGB encoding, so that an encoded value c reaches the 8-bit image as round(255 c).
vec3 srgb_to_linear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

void main() {
  if (kNormalsView) {
    vec3 n = kGltf ? shading_normal() : surface_normal();
    o_color = vec4(srgb_to_linear(n * 0.5 + 0.5) * u_opacity, u_opacity);
  } else if (kGltf) {
    o_color = gltf();
  } else {
    o_color = classic();
  }
}
