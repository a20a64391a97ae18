#version 330 core
// The depth-only pass of a shadow map: writes depth only; an alpha-masked caster (glTF MASK)
// casts no shadow where its base alpha (factor x vertex colour x texture) is below the cutoff,
// the same test as mesh.frag's.

in vec2 v_st;
in float v_alpha;

uniform bool u_mask;
uniform float u_base_alpha;
uniform float u_alpha_cutoff;
uniform bool u_has_texture;
uniform sampler2D u_base_color;

void main() {
  if (u_mask) {
    float alpha = u_base_alpha * v_alpha;
    if (u_has_texture) alpha *= texture(u_base_color, v_st).a;
    if (alpha < u_alpha_cutoff) discard;
  }
}
