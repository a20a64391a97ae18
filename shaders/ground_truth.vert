#version 330 core
// The ground-truth pass (render/ground_truth.h): per vertex, its position and normal in the
// OpenCV camera frame of this frame, its world normal, and its clip position in the NEXT frame
// (the object's and the camera's poses at t_{i+1}), from which ground_truth.frag takes the flow.
// The image is drawn upside down (y of the clip position negated), so that GL's rows, counted
// from the bottom, come back top first as OpenCV's: read back without a flip.
//
// Compiled per request (Renderer's ground-truth programs) with QC_GT_NORMALS, QC_GT_FLOW and
// QC_GT_IDS_ONLY defined to 0 or 1: llvmpipe runs what a shader computes whether or not an
// attachment takes it, so a pass without flow or normals does not interpolate them, and the
// coverage passes (QC_GT_IDS_ONLY) only place the vertices.
#if !defined(QC_GT_NORMALS) || !defined(QC_GT_FLOW) || !defined(QC_GT_IDS_ONLY)
#error "ground_truth.vert is compiled with QC_GT_NORMALS, QC_GT_FLOW and QC_GT_IDS_ONLY defined"
#endif

layout(location = 0) in vec3 a_position;  // object frame
layout(location = 1) in vec3 a_normal;    // object frame

uniform mat4 u_clip_from_object;
uniform mat4 u_cv_from_object;         // OpenCV camera frame of this frame
uniform mat3 u_cv_normal_from_object;  // inverse transpose of its upper 3x3
uniform mat3 u_world_normal_from_object;
uniform mat4 u_next_clip_from_object;  // the next frame's camera and object pose
uniform bool u_world_normals;

#if !QC_GT_IDS_ONLY
out vec3 v_position_cv;
#endif
#if QC_GT_NORMALS
out vec3 v_normal;  // in the OpenCV camera frame, or the world (u_world_normals)
#endif
#if QC_GT_FLOW
out vec4 v_clip;
out vec4 v_next_clip;
#endif

void main() {
  vec4 clip = u_clip_from_object * vec4(a_position, 1.0);
#if !QC_GT_IDS_ONLY
  v_position_cv = (u_cv_from_object * vec4(a_position, 1.0)).xyz;
#endif
#if QC_GT_NORMALS
  v_normal = u_world_normals ? u_world_normal_from_object * a_normal : u_cv_normal_from_object * a_normal;
#endif
#if QC_GT_FLOW
  v_clip = clip;
  v_next_clip = u_next_clip_from_object * vec4(a_position, 1.0);
#endif
  gl_Position = vec4(clip.x, -clip.y, clip.z, clip.w);
}
