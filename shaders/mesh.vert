#version 330 core
// Transforms a mesh vertex to clip space and passes world-space position, normal and tangent,
// vertex colour and texture coordinates on to mesh.frag.

layout(location = 0) in vec3 a_position;  // object frame
layout(location = 1) in vec3 a_normal;    // object frame
layout(location = 2) in vec4 a_color;     // linear RGBA; (1,1,1,1) when the mesh has none
layout(location = 3) in vec2 a_uv0;       // texture coordinates, v = 0 at the image's bottom
layout(location = 4) in vec2 a_uv1;
layout(location = 5) in vec4 a_tangent;   // object frame, handedness in w; 0 when none

uniform mat4 u_clip_from_object;
uniform mat4 u_world_from_object;
uniform mat3 u_normal_world_from_object;  // inverse transpose of the upper 3x3

out vec3 v_position_world;
out vec3 v_normal_world;
out vec4 v_tangent_world;
out vec4 v_color;
out vec2 v_uv0;
out vec2 v_uv1;

void main() {
  v_position_world = (u_world_from_object * vec4(a_position, 1.0)).xyz;
  v_normal_world = u_normal_world_from_object * a_normal;
  // Tangents are surface directions: they map with the model matrix itself.
  v_tangent_world = vec4(mat3(u_world_from_object) * a_tangent.xyz, a_tangent.w);
  v_color = a_color;
  v_uv0 = a_uv0;
  v_uv1 = a_uv1;
  gl_Position = u_clip_from_object * vec4(a_position, 1.0);
}
