#version 330 core
// The environment behind the scene (render::Environment::background): the radiance along each
// pixel's view ray, read from the prefiltered chain at a fixed level (background_blur). Linear
// light, alpha 1; exposure and the tone curve apply later, as to the rest of the frame.

const float kPi = 3.14159265358979;

in vec2 v_ndc;

uniform sampler2D u_environment;  // the specular chain, equirectangular, t = 0 the zenith
uniform mat4 u_camera_from_clip;  // inverse projection (perspective or orthographic)
uniform mat3 u_env_from_camera;   // GL camera frame to the environment's
uniform float u_lod;

out vec4 o_color;

// Equirectangular coordinates of unit direction d (docs/lighting.md): u = phi / 2 pi with
// d = (sin theta cos phi, cos theta, sin theta sin phi), v = theta / pi.
vec2 equirect_uv(vec3 d) {
  return vec2(atan(d.z, d.x) / (2.0 * kPi), acos(clamp(d.y, -1.0, 1.0)) / kPi);
}

void main() {
  // The ray through this pixel: from its point on the near plane to its point on the far one.
  vec4 near = u_camera_from_clip * vec4(v_ndc, -1.0, 1.0);
  vec4 far = u_camera_from_clip * vec4(v_ndc, 1.0, 1.0);
  vec3 ray = far.xyz / far.w - near.xyz / near.w;
  vec3 d = normalize(u_env_from_camera * ray);
  o_color = vec4(textureLod(u_environment, equirect_uv(d), u_lod).rgb, 1.0);
}
