#pragma once
// Renderer internals (no other module includes this): points and lines, and the edges of
// triangle meshes for Shading::wireframe and Shading::edges. Points are round splats of
// gl_PointSize (shaders/primitive.vert, primitive.frag); lines are widened into quads by
// shaders/lines.geom, since the core profile draws no wide lines. Needs a current Context.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "render/detail/gl.h"
#include "render/draw_list.h"
#include "render/program.h"

namespace quatcam::render::detail {

/// What the pass needs to know of the frame.
struct PrimitiveView {
  Eigen::Vector2f viewport_px{1.0f, 1.0f};
  /// Pixels per metre at clip w = 1: fy for a perspective camera (clip w = depth), height /
  /// ortho_height for an orthographic one (clip w = 1).
  float px_per_m = 1.0f;
  float pixel_scale = 1.0f;  ///< DrawList::pixel_scale: multiplies the pixel sizes
};

/// The unique undirected edges of a triangle list (three indices per triangle), two indices per
/// edge, in the order first met.
std::vector<std::uint32_t> triangle_edges(const std::vector<std::uint32_t>& indices);

class PrimitivePass {
 public:
  /// Draws `count` indices of the element buffer bound to `vao` as round points of the
  /// material's point size (Material::point_size_px or point_size_m) in base_color times the
  /// vertex colour.
  void draw_points(GLuint vao, GLsizei count, const Eigen::Matrix4f& clip_from_object, const Material& m,
                   const PrimitiveView& view);
  /// Draws `count` indices of `ibo` (two per segment) with the vertices of `vao` as lines of
  /// m.line_width_px in `color` times the vertex colour; leaves `restore_ibo` bound to the vao.
  void draw_lines(GLuint vao, GLuint ibo, GLuint restore_ibo, GLsizei count, const Eigen::Matrix4f& clip_from_object,
                  const Material& m, const Eigen::Vector3f& color, const PrimitiveView& view);

 private:
  Program& points();
  Program& lines();
  void set_common(Program& program, const Eigen::Matrix4f& clip_from_object, const Eigen::Vector3f& color,
                  float opacity, bool round);

  std::optional<Program> points_;  // made on first use: most frames draw neither
  std::optional<Program> lines_;
  float max_point_size_ = 1.0f;
};

}  // namespace quatcam::render::detail
