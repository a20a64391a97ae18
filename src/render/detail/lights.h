#pragma once
// Renderer internals (no other module includes this): the light uniforms of the mesh program
// (shaders/mesh.frag's u_light_* arrays) from a frame's lights. Needs a current Context.

#include <vector>

#include "render/draw_list.h"
#include "render/program.h"

namespace quatcam::render::detail {

/// Sets u_light_count and the u_light_* arrays of `program` (current) from `lights`
/// (at most kMaxLights; the caller checks).
void set_light_uniforms(Program& program, const std::vector<Light>& lights);

/// Sets u_env_sh and u_env_from_world of `program` (current) from `environment`.
void set_environment_uniforms(Program& program, const Environment& environment);

}  // namespace quatcam::render::detail
