#include "render/detail/primitive_pass.h"

#include <algorithm>
#include <unordered_set>

namespace quatcam::render::detail {

std::vector<std::uint32_t> triangle_edges(const std::vector<std::uint32_t>& indices) {
  std::vector<std::uint32_t> edges;
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(indices.size());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = indices[t + static_cast<std::size_t>(k)];
      const std::uint32_t b = indices[t + static_cast<std::size_t>((k + 1) % 3)];
      if (a == b) continue;
      const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      if (!seen.insert(key).second) continue;
      edges.push_back(a);
      edges.push_back(b);
    }
  }
  return edges;
}

Program& PrimitivePass::points() {
  if (!points_) {
    points_.emplace("primitive.vert", "primitive.frag");
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_POINT_SIZE_RANGE, range);
    max_point_size_ = std::max(1.0f, range[1]);
  }
  return *points_;
}

Program& PrimitivePass::lines() {
  if (!lines_) lines_.emplace("primitive.vert", "lines.geom", "primitive.frag");
  return *lines_;
}

void PrimitivePass::set_common(Program& program, const Eigen::Matrix4f& clip_from_object, const Eigen::Vector3f& color,
                               float opacity, bool round) {
  glUseProgram(program.id());
  glDisable(GL_CULL_FACE);  // a line's quad faces either way; a single-sided face before may have enabled culling
  glUniformMatrix4fv(program.uniform("u_clip_from_object"), 1, GL_FALSE, clip_from_object.data());
  glUniform3fv(program.uniform("u_color"), 1, color.data());
  glUniform1f(program.uniform("u_opacity"), opacity);
  glUniform1i(program.uniform("u_round"), round ? 1 : 0);
}

void PrimitivePass::draw_points(GLuint vao, GLsizei count, const Eigen::Matrix4f& clip_from_object, const Material& m,
                                const PrimitiveView& view) {
  Program& program = points();
  set_common(program, clip_from_object, m.base_color, m.opacity, true);
  glUniform1f(program.uniform("u_point_size_px"), m.point_size_px * view.pixel_scale);
  glUniform1f(program.uniform("u_point_size_m"), m.point_size_m);
  glUniform1f(program.uniform("u_px_per_m"), view.px_per_m);
  glUniform1f(program.uniform("u_max_point_size"), max_point_size_);
  glBindVertexArray(vao);
  glDrawElements(GL_POINTS, count, GL_UNSIGNED_INT, nullptr);
}

void PrimitivePass::draw_lines(GLuint vao, GLuint ibo, GLuint restore_ibo, GLsizei count,
                               const Eigen::Matrix4f& clip_from_object, const Material& m, const Eigen::Vector3f& color,
                               const PrimitiveView& view) {
  Program& program = lines();
  set_common(program, clip_from_object, color, m.opacity, false);
  glUniform1f(program.uniform("u_point_size_m"), 0.0f);
  glUniform1f(program.uniform("u_point_size_px"), 1.0f);
  glUniform2f(program.uniform("u_viewport_px"), view.viewport_px.x(), view.viewport_px.y());
  glUniform1f(program.uniform("u_line_width_px"), m.line_width_px * view.pixel_scale);
  glBindVertexArray(vao);
  if (ibo != restore_ibo) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glDrawElements(GL_LINES, count, GL_UNSIGNED_INT, nullptr);
  if (ibo != restore_ibo) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, restore_ibo);
}

}  // namespace quatcam::render::detail
