#version 330 core
// The ground-truth pass (render/ground_truth.h): per vertex, its position and normal in the
// OpenCV camera frame of this frame, its world normal, and its clip position in the NEXT frame
// (the object's and the camera's poses at t_{i+1}), from which ground_truth.frag takes the flow.

layout(location = 0) in vec3 a_position;  // object frame
layout(location = 1) in vec3 a_normal;    // object frame

uniform mat4 u_clip_from_object;
uniform mat4 u_cv_from_object;         // OpenCV camera frame of this frame
uniform mat3 u_cv_normal_from_object;  // inverse transpose of its upper 3x3
uniform mat3 u_world_normal_from_object;
uniform mat4 u_next_clip_from_object;  // the next frame's camera and object pose

out vec3 v_position_cv;
out vec3 v_normal_cv;
out vec3 v_normal_world;
out vec4 v_clip;
out vec4 v_next_clip;

void main() {
  v_position_cv = (u_cv_from_object * vec4(a_position, 1.0)).xyz;
  v_normal_cv = u_cv_normal_from_object * a_normal;
  v_normal_world = u_world_normal_from_object * a_normal;
  v_clip = u_clip_from_object * vec4(a_position, 1.0);
  v_next_clip = u_next_clip_from_object * vec4(a_position, 1.0);
  gl_Position = v_clip;
}
