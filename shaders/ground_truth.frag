#version 330 core
// The ground-truth pass: single-sample, no blending, no lighting. Attachments (each written only
// when the request asks for it: the others are GL_NONE draw buffers):
//  0 R32F:    depth, metres: z of the surface point in the OpenCV camera frame, or (u_ray_depth)
//             its distance from the camera centre;
//  1 RGBA32F: the unit normal, in the OpenCV camera frame or the world (u_world_normals),
//             turned towards the camera on back faces (w = 1);
//  2 R16UI:   instance id;
//  3 R16UI:   class id;
//  4 RG32F:   forward flow (du, dv) in pixels, OpenCV pixel convention.
// Pixels are computed from the interpolated clip positions with one formula for both frames, so
// the flow of a still scene is exactly 0. QC_GT_NORMALS, QC_GT_FLOW, QC_GT_IDS_ONLY: as in
// ground_truth.vert (ids only: just the instance id, for the coverage passes).
#if !defined(QC_GT_NORMALS) || !defined(QC_GT_FLOW) || !defined(QC_GT_IDS_ONLY)
#error "ground_truth.frag is compiled with QC_GT_NORMALS, QC_GT_FLOW and QC_GT_IDS_ONLY defined"
#endif

#if !QC_GT_IDS_ONLY
in vec3 v_position_cv;
#endif
#if QC_GT_NORMALS
in vec3 v_normal;
#endif
#if QC_GT_FLOW
in vec4 v_clip;
in vec4 v_next_clip;
#endif

uniform uvec2 u_ids;
uniform bool u_ray_depth;
uniform vec2 u_size;  // width, height in pixels

layout(location = 0) out float o_depth;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out uint o_instance;
layout(location = 3) out uint o_class;
layout(location = 4) out vec2 o_flow;

#if QC_GT_FLOW
// OpenCV pixel (u right, v down, the top-left pixel's centre at (0, 0)) of a clip position.
vec2 pixel(vec4 clip) {
  vec2 ndc = clip.xy / clip.w;
  return vec2((ndc.x + 1.0) * 0.5 * u_size.x - 0.5, (1.0 - ndc.y) * 0.5 * u_size.y - 0.5);
}
#endif

void main() {
  o_instance = u_ids.x;
#if !QC_GT_IDS_ONLY
  o_depth = u_ray_depth ? length(v_position_cv) : v_position_cv.z;
  o_class = u_ids.y;
#endif
#if QC_GT_NORMALS
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  o_normal = vec4(n, 1.0);
#endif
#if QC_GT_FLOW
  o_flow = pixel(v_next_clip) - pixel(v_clip);
#endif
}
