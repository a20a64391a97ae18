#version 330 core
// Points and lines, unlit: the colour times the vertex colour, premultiplied by the opacity (as
// mesh.frag's output). Points are round: fragments outside the splat's disc are discarded.

in Primitive { vec4 color; } fs_in;

uniform vec3 u_color;  // linear RGB
uniform float u_opacity;
uniform bool u_round;  // points

out vec4 o_color;

void main() {
  if (u_round) {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    if (dot(d, d) > 1.0) discard;
  }
  o_color = vec4(u_color * fs_in.color.rgb * u_opacity, u_opacity);
}
