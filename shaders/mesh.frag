#version 330 core
// Lights a surface in linear RGB: Lambert diffuse plus normalised Blinn-Phong specular with a
// Schlick Fresnel term, metallic workflow (F0 = 0.04 for dielectrics, the base colour for metals).
// Output stays linear; the renderer encodes sRGB when it reads the pixels back. The output is
// premultiplied by u_opacity (1 for opaque items), blended as ONE, ONE_MINUS_SRC_ALPHA.

const int kMaxLights = 16;  // keep equal to Renderer::kMaxLights
const int kDirectional = 0;
const int kPoint = 1;
const int kAmbient = 2;
const float kPi = 3.14159265358979;

in vec3 v_position_world;
in vec3 v_normal_world;
in vec4 v_color;

uniform vec3 u_camera_position_world;
uniform vec3 u_base_color;
uniform float u_roughness;
uniform float u_metallic;
uniform bool u_unlit;
uniform float u_opacity;  // Material::opacity; the output is premultiplied by it
uniform int u_light_count;
uniform int u_light_type[kMaxLights];
uniform vec3 u_light_vector[kMaxLights];  // directional: direction of travel; point: position
uniform vec3 u_light_radiance[kMaxLights];  // colour times intensity

out vec4 o_color;

void main() {
  vec3 base = u_base_color * v_color.rgb;
  if (u_unlit) {
    o_color = vec4(base * u_opacity, u_opacity);
    return;
  }
  vec3 n = normalize(v_normal_world);
  if (!gl_FrontFacing) n = -n;  // two-sided: models with open or flipped faces still read well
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
    vec3 irradiance = u_light_radiance[i];
    if (u_light_type[i] == kDirectional) {
      to_light = normalize(-u_light_vector[i]);
    } else {
      vec3 d = u_light_vector[i] - v_position_world;
      float d2 = max(dot(d, d), 1e-8);
      to_light = d * inversesqrt(d2);
      irradiance /= d2;
    }
    float n_dot_l = max(dot(n, to_light), 0.0);
    if (n_dot_l <= 0.0) continue;
    vec3 h = normalize(to_light + to_eye);
    float n_dot_h = max(dot(n, h), 0.0);
    float h_dot_v = max(dot(h, to_eye), 0.0);
    vec3 fresnel = f0 + (1.0 - f0) * pow(1.0 - h_dot_v, 5.0);
    float normalisation = (shininess + 8.0) / (8.0 * kPi);
    vec3 specular = fresnel * normalisation * pow(n_dot_h, shininess);
    radiance += (diffuse_color / kPi + specular) * irradiance * n_dot_l;
  }
  o_color = vec4(radiance * u_opacity, u_opacity);
}
