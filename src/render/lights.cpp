#include "render/detail/lights.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/detail/environment_pass.h"
#include "render/detail/gl.h"

namespace quatcam::render::detail {

namespace {

// shaders/mesh.frag's light types.
int shader_type(Light::Type type) {
  switch (type) {
    case Light::Type::directional: return 0;
    case Light::Type::point: return 1;
    case Light::Type::ambient: return 2;
    case Light::Type::spot: return 3;
  }
  return 2;
}

}  // namespace

void set_light_uniforms(Program& program, const std::vector<Light>& lights) {
  glUniform1i(program.uniform("u_light_count"), static_cast<int>(lights.size()));
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    const bool positioned = light.type == Light::Type::point || light.type == Light::Type::spot;
    const Eigen::Vector3f vec = (positioned ? light.position_world : light.direction_world).cast<float>();
    const Eigen::Vector3f axis = light.direction_world.normalized().cast<float>();
    const Eigen::Vector3f radiance = light.color * light.intensity;
    // glTF's spot falloff as t = clamp(c * scale + offset, 0, 1) for the cosine c to the axis.
    const float cos_outer = std::cos(light.outer_cone_rad);
    const float scale = 1.0f / std::max(std::cos(light.inner_cone_rad) - cos_outer, 1e-3f);
    const float cone[2] = {light.type == Light::Type::spot ? scale : 0.0f,
                           light.type == Light::Type::spot ? -cos_outer * scale : 1.0f};
    const std::string index = fmt::format("[{}]", i);
    glUniform1i(program.uniform("u_light_type" + index), shader_type(light.type));
    glUniform3fv(program.uniform("u_light_vector" + index), 1, vec.data());
    glUniform3fv(program.uniform("u_light_axis" + index), 1, axis.data());
    glUniform3fv(program.uniform("u_light_radiance" + index), 1, radiance.data());
    glUniform1f(program.uniform("u_light_range" + index), positioned ? light.range_m : 0.0f);
    glUniform2fv(program.uniform("u_light_cone" + index), 1, cone);
  }
}

void set_environment_uniforms(Program& program, const Environment& environment) {
  for (std::size_t k = 0; k < environment.irradiance_sh.size(); ++k) {
    glUniform3fv(program.uniform(fmt::format("u_env_sh[{}]", k)), 1, environment.irradiance_sh[k].data());
  }
  // The environment turned by rotation_rad about +Y: world directions turn back by it.
  const Eigen::Matrix3f rotation = env_from_world(environment);
  glUniformMatrix3fv(program.uniform("u_env_from_world"), 1, GL_FALSE, rotation.data());
}

}  // namespace quatcam::render::detail
