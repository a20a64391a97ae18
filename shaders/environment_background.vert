#version 330 core
// One triangle that covers the viewport at the far plane (depth 1, which the depth test LEQUAL
// passes only where nothing was drawn), for the environment behind the scene
// (environment_background.frag); vertices 0, 1, 2 of an empty vertex array.

out vec2 v_ndc;

void main() {
  v_ndc = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(v_ndc, 1.0, 1.0);
}
