#version 330 core
// Points and lines (render::Topology, and the edges of Shading::wireframe / edges): the vertex
// to clip space with its colour. Points get their diameter here (gl_PointSize); lines go on to
// lines.geom, which widens each segment into a quad.

layout(location = 0) in vec3 a_position;  // object frame
layout(location = 2) in vec4 a_color;     // linear RGBA; (1,1,1,1) when the mesh has none

uniform mat4 u_clip_from_object;
uniform float u_point_size_px;   // diameter in pixels, used when u_point_size_m is 0
uniform float u_point_size_m;    // > 0: diameter in metres
uniform float u_px_per_m;        // pixels per metre at clip w = 1: fy, or height / ortho_height
uniform float u_max_point_size;  // GL_POINT_SIZE_RANGE's upper end

out Primitive { vec4 color; } vs_out;

void main() {
  gl_Position = u_clip_from_object * vec4(a_position, 1.0);
  vs_out.color = a_color;
  // Perspective: clip w is the camera depth z, so size_px = fy size_m / z.
  float size = u_point_size_m > 0.0 ? u_point_size_m * u_px_per_m / max(gl_Position.w, 1e-6)
                                    : u_point_size_px;
  gl_PointSize = clamp(size, 1.0, u_max_point_size);
}
