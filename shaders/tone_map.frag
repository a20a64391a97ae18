#version 330 core
// Exposure and a tone curve on the frame (render::ToneMapping, render/draw_list.h), in linear
// light: the frame's premultiplied colour is divided by its alpha, multiplied by 2^exposure,
// mapped, and premultiplied again. The output stays linear; the renderer encodes sRGB on readback.

uniform sampler2D u_frame;  // the resolved frame, RGBA16F
uniform float u_exposure_scale;  // 2^exposure_ev
uniform int u_curve;  // 0 none, 1 aces, 2 khronos_pbr_neutral

out vec4 o_color;

// Narkowicz 2015, the ACES RRT + ODT fit.
vec3 aces(vec3 x) {
  return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Khronos PBR Neutral, from its specification (KhronosGroup/ToneMapping, PBR_Neutral): F90 =
// 0.04, Ks = 0.8 - F90, Kd = 0.15.
vec3 pbr_neutral(vec3 c) {
  const float f90 = 0.04;
  const float ks = 0.8 - f90;
  const float kd = 0.15;
  float x = min(c.r, min(c.g, c.b));
  float f = x <= 2.0 * f90 ? x - x * x / (4.0 * f90) : f90;
  vec3 shifted = c - f;
  float p = max(shifted.r, max(shifted.g, shifted.b));
  if (p <= ks) return shifted;
  float pn = 1.0 - (1.0 - ks) * (1.0 - ks) / (p + 1.0 - 2.0 * ks);
  float g = 1.0 / (kd * (p - pn) + 1.0);
  return shifted * (pn / p) * g + vec3(pn) * (1.0 - g);
}

void main() {
  vec4 c = texelFetch(u_frame, ivec2(gl_FragCoord.xy), 0);
  float a = clamp(c.a, 0.0, 1.0);
  vec3 rgb = a > 0.0 ? max(c.rgb / a, vec3(0.0)) * u_exposure_scale : vec3(0.0);
  if (u_curve == 1) rgb = aces(rgb);
  else if (u_curve == 2) rgb = pbr_neutral(rgb);
  o_color = vec4(rgb * a, a);
}
