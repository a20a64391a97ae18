// The floor of `quatcam render`: the plainest loop that draws the same triangles with the same
// shader (shaders/mesh.vert, mesh.frag) in the same OSMesa context, reads each frame back as
// 8-bit RGB and, with --png, writes it with libpng at zlib 6, single-threaded, one frame after
// the other. No sRGB table, no worker threads, no atomic writes: what any program must at least
// pay for these frames. bench/run.sh runs it beside quatcam on the same job.
//
//   render_floor SCENE|MODEL [--turntable N] [--width W] [--height H] [--samples S] [--png DIR]
//                [--color rgba8|srgb8|rgba16f]
//
// --color picks the framebuffer's colour format, to measure what a format costs llvmpipe:
// rgba8 (the default, read back as 8-bit RGB), srgb8 (GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB,
// read back as 8-bit RGB) or rgba16f (read back as RGBA halfs, as quatcam's exact path does;
// --png then writes the halfs' high bytes, only for timing).
// The scene is read with quatcam's own loader (outside the timed loop); prints one line, the
// seconds of the loop by the clock and in CPU time of the whole process (every llvmpipe thread):
//   floor: 120 frames of 640x480 (1 samples), 69666 triangles, 4.71 s, 25.5 fps, cpu 6.02 s, png 28712345 bytes

#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "libpng_plain.h"
#include "render/mesh_variant.h"
#include "pipeline/scene_input.h"
#include "render/context.h"
#include "render/detail/gl.h"
#include "render/program.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"

using namespace quatcam;

namespace {

struct Vertex {
  float position[3];
  float normal[3];
  float color[4];
};

struct Gpu {
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLsizei count = 0;
};

Gpu upload(const render::Mesh& mesh) {
  std::vector<Vertex> v(mesh.positions.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      v[i].position[k] = mesh.positions[i][k];
      v[i].normal[k] = mesh.normals[i][k];
    }
    for (int k = 0; k < 4; ++k) v[i].color[k] = mesh.colors.empty() ? 1.0f : mesh.colors[i][k];
  }
  Gpu g;
  g.count = static_cast<GLsizei>(mesh.indices.size());
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * 4), mesh.indices.data(),
               GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, color)));
  glBindVertexArray(0);
  return g;
}

std::size_t write_png_plain(const std::string& path, const std::vector<unsigned char>& rgb, int w, int h) {
  // GL rows run bottom to top.
  const std::string png = bench::libpng_zlib6(w, h, [&](int y) {
    return rgb.data() + static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) * 3;
  });
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(png.data(), 1, png.size(), f) != png.size()) {
    std::perror(path.c_str());
    std::exit(2);
  }
  std::fclose(f);
  return png.size();
}

}  // namespace

int main(int argc, char** argv) {
  pipeline::InputOptions options;
  std::string png_dir;
  std::string color_format = "rgba8";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (arg == "--turntable") options.turntable = std::stoi(next());
    else if (arg == "--width") options.width = std::stoi(next());
    else if (arg == "--height") options.height = std::stoi(next());
    else if (arg == "--samples") options.samples = std::stoi(next());
    else if (arg == "--png") png_dir = next();
    else if (arg == "--color") color_format = next();
    else options.input = arg;
  }
  try {
    const pipeline::PreparedScene prepared = pipeline::prepare_scene(options);
    const scene::Scene& sc = prepared.scene;
    const render::RenderSize size = prepared.out.size;
    const anim::Timeline timeline = scene::timeline(sc);
    const anim::FrameRange range{0, timeline.frame_count};
    const std::vector<scene::ScenePoses> poses = scene::frame_poses(sc, timeline, range);
    std::vector<render::DrawList> lists;
    for (const scene::ScenePoses& p : poses) lists.push_back(scene::build_draw_list(sc, p, size.width, size.height));

    const GLenum internal_format = color_format == "srgb8" ? GL_SRGB8_ALPHA8 : color_format == "rgba16f" ? GL_RGBA16F
                                   : GL_RGBA8;
    if (color_format != "rgba8" && color_format != "srgb8" && color_format != "rgba16f") {
      fmt::print(stderr, "render_floor: error: --color {} is not rgba8, srgb8 or rgba16f\n", color_format);
      return 2;
    }
    const bool halfs = internal_format == GL_RGBA16F;
    const auto cpu_seconds = [] {
      timespec t{};
      clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
      return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
    };
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = cpu_seconds();
    render::Context context;
    // mesh.frag as quatcam compiles it for these items (render/mesh_variant.h): the variant of
    // the first item's material, which is every item's in the bench's scenes.
    render::MeshVariant variant;
    if (!lists.empty() && !lists.front().items.empty()) {
      variant = render::mesh_variant(lists.front().items.front().material, lists.front());
    }
    render::Program program = render::mesh_program(variant);
    const int samples = size.samples > 1 ? size.samples : 0;
    GLuint fbo = 0, color = 0, depth = 0, resolve_fbo = 0, resolve_color = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, internal_format, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    if (samples) {
      glGenFramebuffers(1, &resolve_fbo);
      glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      glGenRenderbuffers(1, &resolve_color);
      glBindRenderbuffer(GL_RENDERBUFFER, resolve_color);
      glRenderbufferStorage(GL_RENDERBUFFER, internal_format, size.width, size.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color);
    }
    std::map<const render::Mesh*, Gpu> gpus;
    std::size_t triangles = 0;
    std::size_t png_bytes = 0;
    std::vector<unsigned char> rgb(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height) * 3);
    std::vector<std::uint16_t> rgba_halfs(halfs ? rgb.size() / 3 * 4 : 0);
    if (internal_format == GL_SRGB8_ALPHA8) glEnable(GL_FRAMEBUFFER_SRGB);
    for (std::size_t f = 0; f < lists.size(); ++f) {
      const render::DrawList& list = lists[f];
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glViewport(0, 0, size.width, size.height);
      glEnable(GL_DEPTH_TEST);
      glClearColor(list.background.x(), list.background.y(), list.background.z(), 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glUseProgram(program.id());
      const Eigen::Matrix4d clip_from_camera = camera::clip_from_camera(list.camera, size.width, size.height);
      const Eigen::Matrix4d camera_from_world = list.camera.world_from_camera.inverse().matrix();
      const Eigen::Vector3f eye = list.camera.world_from_camera.translation().cast<float>();
      glUniform3fv(program.uniform("u_camera_position_world"), 1, eye.data());
      glUniform1i(program.uniform("u_light_count"), static_cast<int>(list.lights.size()));
      for (std::size_t l = 0; l < list.lights.size(); ++l) {
        const render::Light& light = list.lights[l];
        const int type = light.type == render::Light::Type::directional ? 0 : light.type == render::Light::Type::point ? 1 : 2;
        const Eigen::Vector3f vec =
            (light.type == render::Light::Type::point ? light.position_world : light.direction_world).cast<float>();
        const Eigen::Vector3f radiance = light.color * light.intensity;
        const std::string index = fmt::format("[{}]", l);
        glUniform1i(program.uniform("u_light_type" + index), type);
        glUniform3fv(program.uniform("u_light_vector" + index), 1, vec.data());
        glUniform3fv(program.uniform("u_light_radiance" + index), 1, radiance.data());
      }
      for (const render::DrawItem& item : list.items) {
        if (!item.mesh || item.mesh->indices.empty()) continue;
        auto it = gpus.find(item.mesh.get());
        if (it == gpus.end()) it = gpus.emplace(item.mesh.get(), upload(*item.mesh)).first;
        if (f == 0) triangles += item.mesh->indices.size() / 3;
        const Eigen::Matrix4f clip_from_object =
            (clip_from_camera * camera_from_world * item.world_from_object.matrix()).cast<float>();
        const Eigen::Matrix4f world_from_object = item.world_from_object.matrix().cast<float>();
        const Eigen::Matrix3f normal = item.world_from_object.linear().inverse().transpose().cast<float>();
        glUniformMatrix4fv(program.uniform("u_clip_from_object"), 1, GL_FALSE, clip_from_object.data());
        glUniformMatrix4fv(program.uniform("u_world_from_object"), 1, GL_FALSE, world_from_object.data());
        glUniformMatrix3fv(program.uniform("u_normal_world_from_object"), 1, GL_FALSE, normal.data());
        glUniform3fv(program.uniform("u_base_color"), 1, item.material.base_color.data());
        glUniform1f(program.uniform("u_roughness"), item.material.roughness);
        glUniform1f(program.uniform("u_metallic"), item.material.metallic);
        glUniform1i(program.uniform("u_unlit"), item.material.unlit ? 1 : 0);
        glUniform1f(program.uniform("u_opacity"), item.material.opacity);
        glBindVertexArray(it->second.vao);
        glDrawElements(GL_TRIANGLES, it->second.count, GL_UNSIGNED_INT, nullptr);
      }
      if (samples) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
        glBlitFramebuffer(0, 0, size.width, size.height, 0, 0, size.width, size.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
      } else {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
      }
      glPixelStorei(GL_PACK_ALIGNMENT, 1);
      if (halfs) {
        glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_HALF_FLOAT, rgba_halfs.data());
        for (std::size_t p = 0; p < rgb.size() / 3; ++p)
          for (std::size_t c = 0; c < 3; ++c) rgb[3 * p + c] = static_cast<unsigned char>(rgba_halfs[4 * p + c] >> 8);
      } else {
        glReadPixels(0, 0, size.width, size.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
      }
      if (!png_dir.empty()) {
        png_bytes += write_png_plain(fmt::format("{}/frame_{:04}.png", png_dir, f), rgb, size.width, size.height);
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpu_seconds() - cpu_start;
    fmt::print("floor: {} frames of {}x{} ({} samples), {} triangles, {:.3f} s, {:.2f} fps, cpu {:.3f} s, png {} bytes\n",
               lists.size(), size.width, size.height, size.samples, triangles, seconds,
               static_cast<double>(lists.size()) / seconds, cpu, png_bytes);
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "render_floor: error: {}\n", e.what());
    return 2;
  }
}
