// `quatcam info MODEL [--json]`: what assimp found in a model file. `quatcam info --gl
// [--backend B] [--device N] [--json]`: the GL context quatcam gets here (backend, vendor,
// renderer, version, limits) and the EGL devices, for bug reports.

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "cli/backend_options.h"
#include "cli/commands.h"
#include "model/model.h"
#include "quatcam_version.h"
#include "render/context.h"

namespace quatcam::cli {
namespace {

struct InfoOptions {
  std::string model_file;
  bool json = false;
  bool gl = false;
  BackendFlags backend;
};

/// The backends built into this quatcam, "osmesa, egl".
std::string built_backends_text() {
  std::string out;
  for (const render::Backend b : render::built_backends()) {
    out += (out.empty() ? "" : ", ") + std::string(render::backend_name(b));
  }
  return out;
}

/// `info --gl`: makes the context the options ask for and reports it, with the EGL devices
/// (or why there are none to list).
void print_gl(const InfoOptions& options) {
  const render::Context context(context_options(options.backend));
  const render::ContextInfo& gl = context.info();
  nlohmann::ordered_json devices = nlohmann::ordered_json::array();
  std::string devices_error;
  try {
    for (const render::EglDevice& d : render::egl_devices()) {
      devices.push_back({{"index", d.index}, {"drm_node", d.drm_node}, {"extensions", d.extensions}});
    }
  } catch (const Error& e) {
    devices_error = e.what();
  }
  if (options.json) {
    nlohmann::ordered_json out;
    out["quatcam"] = QUATCAM_VERSION;
    out["backend"] = gl.backend;
    out["built_backends"] = built_backends_text();
    out["gl_vendor"] = gl.gl_vendor;
    out["gl_renderer"] = gl.gl_renderer;
    out["gl_version"] = gl.gl_version;
    out["core_profile"] = std::to_string(gl.major) + "." + std::to_string(gl.minor);
    out["max_samples"] = gl.max_samples;
    out["max_renderbuffer_size"] = gl.max_renderbuffer_size;
    out["egl_devices"] = devices;
    if (!devices_error.empty()) out["egl_devices_error"] = devices_error;
    fmt::print("{}\n", out.dump(2));
    return;
  }
  fmt::print("quatcam {}\n", QUATCAM_VERSION);
  fmt::print("  backend: {} (built: {})\n", gl.backend, built_backends_text());
  fmt::print("  GL_VENDOR: {}\n  GL_RENDERER: {}\n  GL_VERSION: {}\n", gl.gl_vendor, gl.gl_renderer,
             gl.gl_version);
  fmt::print("  core profile: {}.{}, GL_MAX_SAMPLES {}, GL_MAX_RENDERBUFFER_SIZE {}\n", gl.major, gl.minor,
             gl.max_samples, gl.max_renderbuffer_size);
  if (!devices_error.empty()) {
    fmt::print("  EGL devices: none listed ({})\n", devices_error);
    return;
  }
  fmt::print("  EGL devices: {}\n", devices.size());
  for (const auto& d : devices) {
    const std::string node = d["drm_node"].get<std::string>();
    fmt::print("    {}: {}{}\n", d["index"].get<int>(), node.empty() ? "" : node + " ",
               d["extensions"].get<std::string>());
  }
}

nlohmann::ordered_json vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json to_json(const model::ModelInfo& info) {
  nlohmann::ordered_json out;
  out["file"] = info.file.string();
  out["format"] = info.format;
  out["nodes"] = info.nodes;
  out["vertices"] = info.total_vertices;
  out["triangles"] = info.total_triangles;
  out["meshes"] = nlohmann::ordered_json::array();
  for (const auto& m : info.meshes) {
    out["meshes"].push_back({{"name", m.name}, {"vertices", m.vertices}, {"triangles", m.triangles},
                             {"material", m.material_index}, {"normals", m.has_normals},
                             {"vertex_colors", m.has_vertex_colors}, {"uv_channels", m.uv_channels}});
  }
  out["materials"] = nlohmann::ordered_json::array();
  for (const auto& m : info.materials) {
    out["materials"].push_back({{"name", m.name},
                                {"base_color_linear", {m.base_color.x(), m.base_color.y(), m.base_color.z()}},
                                {"textures", m.textures}});
  }
  out["embedded_textures"] = info.embedded_textures;
  out["cameras"] = nlohmann::ordered_json::array();
  for (const auto& c : info.cameras) {
    out["cameras"].push_back({{"name", c.name}, {"fov_y_deg", c.fov_y_deg},
                              {"horizontal_fov_deg", c.horizontal_fov_deg}, {"aspect", c.aspect},
                              {"near", c.near_m},
                              {"far", c.far_m ? nlohmann::ordered_json(*c.far_m) : nlohmann::ordered_json()}});
  }
  out["lights"] = nlohmann::ordered_json::array();
  for (const auto& l : info.lights) out["lights"].push_back({{"name", l.name}, {"type", l.type}});
  out["animations"] = nlohmann::ordered_json::array();
  for (const auto& a : info.animations) {
    out["animations"].push_back({{"name", a.name}, {"duration_s", a.duration_s},
                                 {"ticks_per_second", a.ticks_per_second}, {"channels", a.channels},
                                 {"mesh_channels", a.mesh_channels}, {"morph_channels", a.morph_channels},
                                 {"interpolation", a.interpolation}});
  }
  // Fields quatcam reads from the file itself because assimp 5.2.5 gets them wrong.
  out["corrections"] = nlohmann::ordered_json::array();
  for (const auto& c : info.corrections) {
    out["corrections"].push_back({{"field", c.what}, {"assimp", c.assimp}, {"file", c.corrected}});
  }
  if (info.bounds.isEmpty()) {
    out["bounds"] = nullptr;
  } else {
    out["bounds"] = {{"min", vec3(info.bounds.min())}, {"max", vec3(info.bounds.max())},
                     {"size", vec3(info.bounds.sizes())}};
  }
  return out;
}

void print_text(const model::ModelInfo& info) {
  fmt::print("{}: {}\n", info.file.string(), info.format.empty() ? "model" : info.format);
  fmt::print("  nodes: {}\n", info.nodes);
  fmt::print("  meshes: {} ({} vertices, {} triangles)\n", info.meshes.size(), info.total_vertices,
             info.total_triangles);
  for (const auto& m : info.meshes) {
    fmt::print("    '{}': {} vertices, {} triangles, material {}{}{}\n", m.name, m.vertices,
               m.triangles, m.material_index, m.has_normals ? "" : ", no normals",
               m.has_vertex_colors ? ", vertex colours" : "");
  }
  fmt::print("  materials: {}\n", info.materials.size());
  for (const auto& m : info.materials) {
    fmt::print("    '{}': base colour (linear) [{:.4g}, {:.4g}, {:.4g}]{}\n", m.name, m.base_color.x(),
               m.base_color.y(), m.base_color.z(),
               m.textures.empty() ? "" : fmt::format(", textures: {}", fmt::join(m.textures, ", ")));
  }
  fmt::print("  embedded textures: {}\n", info.embedded_textures);
  fmt::print("  cameras: {}\n", info.cameras.size());
  for (const auto& c : info.cameras) {
    fmt::print("    '{}': fov_y {:.4g} deg, aspect {:.4g}, near {:.4g}, far {}\n", c.name,
               c.fov_y_deg, c.aspect, c.near_m,
               c.far_m ? fmt::format("{:.4g}", *c.far_m) : std::string("none (infinite)"));
  }
  fmt::print("  lights: {}\n", info.lights.size());
  for (const auto& l : info.lights) fmt::print("    '{}': {}\n", l.name, l.type);
  fmt::print("  animations: {}\n", info.animations.size());
  for (const auto& a : info.animations) {
    fmt::print("    '{}': {:.4g} s, {} channels{}\n", a.name, a.duration_s,
               a.channels + a.mesh_channels + a.morph_channels,
               a.interpolation.empty() ? "" : fmt::format(" ({})", a.interpolation));
  }
  if (!info.corrections.empty()) {
    fmt::print("  corrected (read from the file; assimp 5.2.5 differs): {}\n", info.corrections.size());
    for (const auto& c : info.corrections) fmt::print("    {}: {} (assimp: {})\n", c.what, c.corrected, c.assimp);
  }
  if (info.bounds.isEmpty()) {
    fmt::print("  bounds: none\n");
  } else {
    const auto& lo = info.bounds.min();
    const auto& hi = info.bounds.max();
    fmt::print("  bounds: min [{:.6g}, {:.6g}, {:.6g}], max [{:.6g}, {:.6g}, {:.6g}]\n", lo.x(),
               lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
  }
}

/// The JSON text of `info`. Names in model files are bytes, not always UTF-8 (OBJ files from
/// Windows tools hold Latin-1): invalid sequences become U+FFFD, and a warning says so.
std::string json_text(const model::ModelInfo& info) {
  const nlohmann::ordered_json json = to_json(info);
  try {
    return json.dump(2);
  } catch (const nlohmann::json::type_error&) {
    fmt::print(stderr, "quatcam: warning: {}: some names are not valid UTF-8; their invalid bytes "
                       "are replaced by U+FFFD in the JSON\n",
               info.file.string());
    return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  }
}

}  // namespace

void add_info_command(CLI::App& app, const GlobalFlags& /*flags*/, int& exit_code) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "info",
      "Print what assimp finds in a model file: meshes, vertex and triangle counts, materials, "
      "textures, cameras, lights, animations and the bounding box. With --gl instead: the GL "
      "context quatcam gets here (docs/backends.md).");
  CLI::Option* model = cmd->add_option("model", options->model_file, "Model file (any format assimp reads)");
  cmd->add_flag("--json", options->json, "Print one JSON object instead of text");
  cmd->add_flag("--gl", options->gl,
                "Instead of a model: the GL context quatcam gets here (backend, GL_VENDOR, "
                "GL_RENDERER, GL_VERSION, limits) and the EGL devices; paste it into bug reports")
      ->excludes(model);
  add_backend_options(*cmd, options->backend);
  cmd->callback([options, &exit_code] {
    if (options->gl) {
      print_gl(*options);
      exit_code = 0;
      return;
    }
    if (options->model_file.empty()) {
      throw InputError("info: a model file is required (or --gl for the GL context)");
    }
    const model::ModelInfo info = model::inspect_model(options->model_file);
    if (options->json) {
      fmt::print("{}\n", json_text(info));
    } else {
      print_text(info);
    }
    exit_code = 0;
  });
}

}  // namespace quatcam::cli
