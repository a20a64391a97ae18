#version 330 core
// The depth-only pass of a shadow map (render/detail/shadow_pass.h): a caster's vertex in the
// light's clip space, and what an alpha-masked caster needs to cut its holes.

layout(location = 0) in vec3 a_position;  // object frame
layout(location = 2) in vec4 a_color;     // linear RGBA; (1,1,1,1) when the mesh has none
layout(location = 3) in vec2 a_uv0;
layout(location = 4) in vec2 a_uv1;

uniform mat4 u_clip_from_object;  // the light's clip space
uniform int u_uv_set;
uniform mat3 u_uv_transform;  // mesh (u, v) to image (s, t), as mesh.frag's

out vec2 v_st;
out float v_alpha;

void main() {
  v_st = (u_uv_transform * vec3(u_uv_set == 1 ? a_uv1 : a_uv0, 1.0)).xy;
  v_alpha = a_color.a;
  gl_Position = u_clip_from_object * vec4(a_position, 1.0);
}
