#version 330 core
// Widens each line segment into a screen-aligned quad u_line_width_px wide (the core profile
// has no wide lines), with square caps (half the width beyond each end) so that the segments of
// a polyline or a wireframe join without gaps. A segment crossing the near plane is cut there.

layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in Primitive { vec4 color; } gs_in[];
out Primitive { vec4 color; } gs_out;

uniform vec2 u_viewport_px;
uniform float u_line_width_px;

void main() {
  vec4 p0 = gl_in[0].gl_Position;
  vec4 p1 = gl_in[1].gl_Position;
  vec4 c0 = gs_in[0].color;
  vec4 c1 = gs_in[1].color;
  // The near plane in clip space: z + w = 0.
  float d0 = p0.z + p0.w;
  float d1 = p1.z + p1.w;
  if (d0 < 0.0 && d1 < 0.0) return;
  if (d0 < 0.0) {
    float t = d0 / (d0 - d1);
    p0 = mix(p0, p1, t);
    c0 = mix(c0, c1, t);
  } else if (d1 < 0.0) {
    float t = d1 / (d1 - d0);
    p1 = mix(p1, p0, t);
    c1 = mix(c1, c0, t);
  }
  vec2 half_viewport = 0.5 * u_viewport_px;
  vec2 s0 = p0.xy / p0.w * half_viewport;  // pixels from the centre
  vec2 s1 = p1.xy / p1.w * half_viewport;
  vec2 dir = s1 - s0;
  float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
  vec2 along = dir * (0.5 * u_line_width_px) / half_viewport;  // in NDC
  vec2 across = vec2(-dir.y, dir.x) * (0.5 * u_line_width_px) / half_viewport;
  gl_Position = vec4(p0.xy + (-along - across) * p0.w, p0.zw);
  gs_out.color = c0;
  EmitVertex();
  gl_Position = vec4(p0.xy + (-along + across) * p0.w, p0.zw);
  gs_out.color = c0;
  EmitVertex();
  gl_Position = vec4(p1.xy + (along - across) * p1.w, p1.zw);
  gs_out.color = c1;
  EmitVertex();
  gl_Position = vec4(p1.xy + (along + across) * p1.w, p1.zw);
  gs_out.color = c1;
  EmitVertex();
  EndPrimitive();
}
