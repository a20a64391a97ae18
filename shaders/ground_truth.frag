#version 330 core
// The ground-truth pass: single-sample, no blending, no lighting. Attachments:
//  0 RGBA32F: the surface point in the OpenCV camera frame (metres), w = 1 where a surface is;
//  1 RGBA32F: the unit normal, in the OpenCV camera frame (u_world_normals false) or the world,
//             turned towards the camera on back faces;
//  2 RG32UI:  instance id, class id;
//  3 RG32F:   forward flow (du, dv) in pixels, OpenCV pixel convention.
// Pixels are computed from the interpolated clip positions with one formula for both frames, so
// the flow of a still scene is exactly 0.

in vec3 v_position_cv;
in vec3 v_normal_cv;
in vec3 v_normal_world;
in vec4 v_clip;
in vec4 v_next_clip;

uniform uvec2 u_ids;
uniform bool u_world_normals;
uniform vec2 u_size;  // width, height in pixels

layout(location = 0) out vec4 o_position;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out uvec2 o_ids;
layout(location = 3) out vec2 o_flow;

// OpenCV pixel (u right, v down, the top-left pixel's centre at (0, 0)) of a clip position.
vec2 pixel(vec4 clip) {
  vec2 ndc = clip.xy / clip.w;
  return vec2((ndc.x + 1.0) * 0.5 * u_size.x - 0.5, (1.0 - ndc.y) * 0.5 * u_size.y - 0.5);
}

void main() {
  o_position = vec4(v_position_cv, 1.0);
  vec3 n = normalize(u_world_normals ? v_normal_world : v_normal_cv);
  if (!gl_FrontFacing) n = -n;
  o_normal = vec4(n, 1.0);
  o_ids = u_ids;
  o_flow = pixel(v_next_clip) - pixel(v_clip);
}
