#version 330 core
// Transforms a mesh vertex to clip space and passes world-space position, normal and vertex
// colour on to mesh.frag.

layout(location = 0) in vec3 a_position;  // object frame
layout(location = 1) in vec3 a_normal;    // object frame
layout(location = 2) in vec4 a_color;     // linear RGBA; (1,1,1,1) when the mesh has none

uniform mat4 u_clip_from_object;
uniform mat4 u_world_from_object;
uniform mat3 u_normal_world_from_object;  // inverse transpose of the upper 3x3

out vec3 v_position_world;
out vec3 v_normal_world;
out vec4 v_color;

void main() {
  v_position_world = (u_world_from_object * vec4(a_position, 1.0)).xyz;
  v_normal_world = u_normal_world_from_object * a_normal;
  v_color = a_color;
  gl_Position = u_clip_from_object * vec4(a_position, 1.0);
}
