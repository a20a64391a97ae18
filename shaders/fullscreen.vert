#version 330 core
// One triangle that covers the viewport (vertices 0, 1, 2 of an empty vertex array), for
// passes over the whole frame such as tone_map.frag.

void main() {
  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
