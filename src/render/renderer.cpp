#include "render/renderer.h"

#include <Eigen/SVD>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "base/error.h"
#include "image/color.h"
#include "image/srgb_encoder.h"
#include "render/detail/environment_pass.h"
#include "render/detail/gl.h"
#include "render/detail/lights.h"
#include "render/detail/primitive_pass.h"
#include "render/detail/shadow_pass.h"
#include "render/detail/tone_map.h"
#include "render/ground_truth.h"
#include "render/mesh_variant.h"
#include "render/program.h"
#include "render/shader_sources.h"
#include "text/font.h"

namespace quatcam::render {
namespace {

// Interleaved vertex layout of the mesh buffers: position, normal, colour, two texture-
// coordinate sets and the tangent (zero when the mesh has none).
struct Vertex {
  float position[3];
  float normal[3];
  float color[4];
  float uv[kMaxUvSets][2];
  float tangent[4];
};

struct GpuMesh {
  std::weak_ptr<const Mesh> source;  // expired -> the mesh is gone, re-upload
  GLuint vao = 0;
  GLuint vbo = 0;
  GLuint ibo = 0;
  GLsizei index_count = 0;
  Eigen::Vector3d centre_object = Eigen::Vector3d::Zero();  // of the positions' bounding box
  double radius_object = 0.0;  // the largest distance of a position from centre_object
  bool has_tangents = false;
  Topology topology = Topology::triangles;
  GLuint edge_ibo = 0;  // triangles: their unique edges, made when a shading first needs them
  GLsizei edge_count = 0;
};

void release(GpuMesh& gpu) {
  if (gpu.edge_ibo) glDeleteBuffers(1, &gpu.edge_ibo);
  if (gpu.ibo) glDeleteBuffers(1, &gpu.ibo);
  if (gpu.vbo) glDeleteBuffers(1, &gpu.vbo);
  if (gpu.vao) glDeleteVertexArrays(1, &gpu.vao);
  gpu = GpuMesh{};
}

/// Indices per primitive of a topology.
std::size_t indices_per_primitive(Topology topology) {
  switch (topology) {
    case Topology::lines: return 2;
    case Topology::points: return 1;
    case Topology::triangles: break;
  }
  return 3;
}

void check_mesh(const Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  const auto optional_ok = [n](std::size_t size) { return size == 0 || size == n; };
  // Lines and points are unlit: their normals may be missing.
  const bool normals_ok = mesh.topology == Topology::triangles ? mesh.normals.size() == n : optional_ok(mesh.normals.size());
  if (!normals_ok || !optional_ok(mesh.colors.size()) ||
      !optional_ok(mesh.uvs[0].size()) || !optional_ok(mesh.uvs[1].size()) ||
      !optional_ok(mesh.tangents.size()) || mesh.indices.size() % indices_per_primitive(mesh.topology) != 0) {
    throw PreconditionError(
        "Renderer::render",
        fmt::format("mesh '{}': {} positions, {} normals, {} colours, {} and {} texture "
                    "coordinates, {} tangents, {} indices",
                    mesh.name, n, mesh.normals.size(), mesh.colors.size(), mesh.uvs[0].size(),
                    mesh.uvs[1].size(), mesh.tangents.size(), mesh.indices.size()));
  }
  for (std::uint32_t index : mesh.indices) {
    if (index >= n) {
      throw PreconditionError("Renderer::render",
                              fmt::format("mesh '{}': index {} >= {} vertices", mesh.name, index, n));
    }
  }
}

GpuMesh upload(const std::shared_ptr<const Mesh>& mesh) {
  check_mesh(*mesh);
  std::vector<Vertex> vertices(mesh->positions.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    Vertex& v = vertices[i];
    for (int k = 0; k < 3; ++k) {
      v.position[k] = mesh->positions[i][k];
      v.normal[k] = mesh->normals.empty() ? 0.0f : mesh->normals[i][k];
    }
    for (int k = 0; k < 4; ++k) v.color[k] = mesh->colors.empty() ? 1.0f : mesh->colors[i][k];
    for (int set = 0; set < kMaxUvSets; ++set) {
      const std::vector<Eigen::Vector2f>& uvs = mesh->uvs[set];
      for (int k = 0; k < 2; ++k) v.uv[set][k] = uvs.empty() ? 0.0f : uvs[i][k];
    }
    for (int k = 0; k < 4; ++k) v.tangent[k] = mesh->tangents.empty() ? 0.0f : mesh->tangents[i][k];
  }
  GpuMesh gpu;
  gpu.source = mesh;
  gpu.has_tangents = !mesh->tangents.empty();
  gpu.topology = mesh->topology;
  if (!mesh->positions.empty()) {
    Eigen::Vector3f lo = mesh->positions.front();
    Eigen::Vector3f hi = lo;
    for (const Eigen::Vector3f& p : mesh->positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    gpu.centre_object = (0.5f * (lo + hi)).cast<double>();
    for (const Eigen::Vector3f& p : mesh->positions) {
      gpu.radius_object = std::max(gpu.radius_object, (p.cast<double>() - gpu.centre_object).norm());
    }
  }
  gpu.index_count = static_cast<GLsizei>(mesh->indices.size());
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  glGenBuffers(1, &gpu.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
               vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &gpu.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
               mesh->indices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, color)));
  for (int set = 0; set < kMaxUvSets; ++set) {
    const auto location = static_cast<GLuint>(3 + set);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, uv) + sizeof(float[2]) * static_cast<std::size_t>(set)));
  }
  glEnableVertexAttribArray(5);
  glVertexAttribPointer(5, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(Vertex, tangent)));
  glBindVertexArray(0);
  return gpu;
}

// ---- textures ----------------------------------------------------------------------------------

/// The texture slots of a Material, in the order of mesh.frag's kBaseColor … kEmissive, which
/// are also the texture units they are bound to; colour slots are sampled as sRGB.
struct TextureSlot {
  const TextureRef Material::*texture;
  bool srgb;
};
constexpr TextureSlot kTextureSlots[] = {
    {&Material::base_color_texture, true},  {&Material::metallic_roughness_texture, false},
    {&Material::normal_texture, false},     {&Material::occlusion_texture, false},
    {&Material::emissive_texture, true},
};
constexpr int kTextureSlotCount = static_cast<int>(std::size(kTextureSlots));

/// An image on the GPU: decoded as sRGB or linear, with its full mipmap chain.
struct GpuTexture {
  std::weak_ptr<const image::Image> source;  // expired -> the image is gone, re-upload
  GLuint id = 0;
};

void release(GpuTexture& gpu) {
  if (gpu.id) glDeleteTextures(1, &gpu.id);
  gpu = GpuTexture{};
}

GpuTexture upload(const std::shared_ptr<const image::Image>& image, bool srgb) {
  if (image->channels != 4 || image->pixels.size() != image->row_samples() * static_cast<std::size_t>(image->height)) {
    throw PreconditionError("Renderer::render",
                            fmt::format("texture of {}x{} pixels has {} channels; 4 (RGBA) are required",
                                        image->width, image->height, image->channels));
  }
  GpuTexture gpu;
  gpu.source = image;
  glGenTextures(1, &gpu.id);
  glBindTexture(GL_TEXTURE_2D, gpu.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Rows top first, as image::Image holds them: t = 0 is the top row (TextureRef::uv_transform).
  glTexImage2D(GL_TEXTURE_2D, 0, srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, image->width, image->height,
               0, GL_RGBA, GL_UNSIGNED_BYTE, image->pixels.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);  // trilinear
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  return gpu;
}

GLint gl_wrap(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case TextureWrap::mirrored_repeat: return GL_MIRRORED_REPEAT;
    case TextureWrap::repeat: break;
  }
  return GL_REPEAT;
}

/// Framebuffers for one size: a multisampled one to draw in (when samples > 1) and a
/// single-sample one to resolve into and read back. RGBA16F keeps linear light precise enough
/// for 8-bit sRGB output (10-bit mantissa against sRGB's finest linear step near 0).
struct Framebuffers {
  RenderSize size{0, 0, 0};
  GLuint draw_fbo = 0, draw_color = 0, draw_depth = 0;
  GLuint resolve_fbo = 0, resolve_color = 0;
};

void release(Framebuffers& fb) {
  const GLuint fbos[] = {fb.draw_fbo, fb.resolve_fbo};
  const GLuint rbos[] = {fb.draw_color, fb.draw_depth, fb.resolve_color};
  for (GLuint id : fbos)
    if (id) glDeleteFramebuffers(1, &id);
  for (GLuint id : rbos)
    if (id) glDeleteRenderbuffers(1, &id);
  fb = Framebuffers{};
}

void check_framebuffer(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(fmt::format("cannot set up the {} framebuffer: status 0x{:04x}", what, status));
  }
}

Framebuffers make_framebuffers(const RenderSize& size) {
  Framebuffers fb;
  fb.size = size;
  const int samples = size.samples > 1 ? size.samples : 0;
  glGenFramebuffers(1, &fb.draw_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.draw_fbo);
  glGenRenderbuffers(1, &fb.draw_color);
  glBindRenderbuffer(GL_RENDERBUFFER, fb.draw_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA16F, size.width, size.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.draw_color);
  glGenRenderbuffers(1, &fb.draw_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, fb.draw_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, size.width,
                                   size.height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fb.draw_depth);
  check_framebuffer("multisampled drawing");
  if (samples > 0) {
    glGenFramebuffers(1, &fb.resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fb.resolve_fbo);
    glGenRenderbuffers(1, &fb.resolve_color);
    glBindRenderbuffer(GL_RENDERBUFFER, fb.resolve_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA16F, size.width, size.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              fb.resolve_color);
    check_framebuffer("resolve");
  }
  return fb;
}

/// The single-sample framebuffer of the ground-truth pass: shaders/ground_truth.frag's five
/// outputs, a sixth attachment for the instance ids of the coverage passes, and a 32-bit float
/// depth buffer.
struct GroundTruthBuffers {
  static constexpr int kOutputs = 5;
  static constexpr int kAttachments = 6;
  int width = 0, height = 0;
  GLuint fbo = 0, depth = 0;
  GLuint color[kAttachments] = {0, 0, 0, 0, 0, 0};
};

void release(GroundTruthBuffers& fb) {
  if (fb.fbo) glDeleteFramebuffers(1, &fb.fbo);
  for (GLuint id : fb.color)
    if (id) glDeleteRenderbuffers(1, &id);
  if (fb.depth) glDeleteRenderbuffers(1, &fb.depth);
  fb = GroundTruthBuffers{};
}

GroundTruthBuffers make_ground_truth_buffers(int width, int height) {
  GroundTruthBuffers fb;
  fb.width = width;
  fb.height = height;
  glGenFramebuffers(1, &fb.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
  // depth, normal, instance, class, flow; the coverage passes' instance ids
  const GLenum formats[GroundTruthBuffers::kAttachments] = {GL_R32F, GL_RGBA32F, GL_R16UI, GL_R16UI, GL_RG32F, GL_R16UI};
  glGenRenderbuffers(GroundTruthBuffers::kAttachments, fb.color);
  for (int i = 0; i < GroundTruthBuffers::kAttachments; ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, fb.color[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i), GL_RENDERBUFFER,
                              fb.color[i]);
  }
  glGenRenderbuffers(1, &fb.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, fb.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fb.depth);
  check_framebuffer("ground-truth");
  return fb;
}

/// A pixel rectangle of the ground-truth image: x, y from its top-left corner (the pass draws
/// upside down, so these are also GL's window coordinates there).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// The pixels that items may cover: the bounds of the projected corners of the cube around each
/// one's bounding sphere (a convex hull of the mesh, whose projection holds the mesh's), one
/// pixel wider each side; the whole image when a corner is near or behind the camera plane (a
/// perspective projection of such a box is unbounded). `clip_from_object` per item.
PixelRect covered_rect(const std::vector<std::pair<const GpuMesh*, Eigen::Matrix4d>>& items, int width, int height) {
  const PixelRect whole{0, 0, width, height};
  double u_min = std::numeric_limits<double>::infinity(), v_min = u_min;
  double u_max = -u_min, v_max = -u_min;
  for (const auto& [gpu, clip_from_object] : items) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d offset((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0, (corner & 4) ? 1.0 : -1.0);
      const Eigen::Vector4d clip = clip_from_object * (gpu->centre_object + gpu->radius_object * offset).homogeneous();
      if (!(clip.w() > 1e-9)) return whole;
      // OpenCV pixels (the top-left pixel's centre at (0, 0)), as ground_truth.frag's pixel().
      const double u = (clip.x() / clip.w() + 1.0) * 0.5 * width - 0.5;
      const double v = (1.0 - clip.y() / clip.w()) * 0.5 * height - 0.5;
      if (!std::isfinite(u) || !std::isfinite(v)) return whole;
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
  }
  if (items.empty()) return PixelRect{};
  // A pixel is covered when its centre is inside: pixel k's centre is at k.
  const auto clamp = [](double value, int hi) { return static_cast<int>(std::clamp(value, 0.0, static_cast<double>(hi))); };
  const int x0 = clamp(std::floor(u_min) - 1.0, width), x1 = clamp(std::ceil(u_max) + 2.0, width);
  const int y0 = clamp(std::floor(v_min) - 1.0, height), y1 = clamp(std::ceil(v_max) + 2.0, height);
  return PixelRect{x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
}

/// Preconditions of the draw list that GL would not catch: opacities, labels, pixel scale.
void check_draw_list(const DrawList& list) {
  const auto fail = [](const std::string& detail) { throw PreconditionError("Renderer::render", detail); };
  for (const DrawItem& item : list.items) {
    const Material& m = item.material;
    const std::string name = item.mesh ? item.mesh->name : "";
    if (!(m.opacity >= 0.0f && m.opacity <= 1.0f)) {
      fail(fmt::format("mesh '{}': opacity {} is outside [0, 1]", name, m.opacity));
    }
    if (!(m.point_size_px > 0.0f) || !std::isfinite(m.point_size_px) || !(m.point_size_m >= 0.0f) ||
        !std::isfinite(m.point_size_m) || !(m.line_width_px > 0.0f) || !std::isfinite(m.line_width_px)) {
      fail(fmt::format("mesh '{}': point_size_px {} and line_width_px {} must be > 0, point_size_m {} >= 0", name,
                       m.point_size_px, m.line_width_px, m.point_size_m));
    }
  }
  if (!std::isfinite(list.exposure_ev)) fail(fmt::format("exposure_ev {} must be finite", list.exposure_ev));
  if (!(list.pixel_scale > 0.0f) || !std::isfinite(list.pixel_scale)) {
    fail(fmt::format("pixel_scale {} must be positive", list.pixel_scale));
  }
  for (const Label& label : list.labels) {
    if (!(label.size_px > 0.0f) || !std::isfinite(label.size_px) || !(label.outline_px >= 0.0f) ||
        !std::isfinite(label.outline_px) || !(label.opacity >= 0.0f && label.opacity <= 1.0f) ||
        !label.offset_px.allFinite() || !label.anchor_world.allFinite()) {
      fail(fmt::format("label '{}': size_px {} must be > 0, outline_px {} >= 0, opacity {} within "
                       "[0, 1], offset and anchor finite",
                       label.text, label.size_px, label.outline_px, label.opacity));
    }
  }
  if (list.environment.enabled && list.environment.background &&
      (list.transparent_background || !list.environment.specular || !(list.environment.background_blur >= 0.0f) ||
       !(list.environment.background_blur <= 1.0f))) {
    fail(fmt::format("environment background: needs the specular chain, background_blur {} within [0, 1] and an "
                     "opaque background",
                     list.environment.background_blur));
  }
  if (list.camera.projection == camera::Projection::orthographic && !(list.camera.ortho_height_m > 0.0)) {
    fail(fmt::format("orthographic camera: ortho_height_m {} must be positive", list.camera.ortho_height_m));
  }
}

/// The pen origin (left end of the baseline) that puts `box`'s `align` point at `reference`
/// (OpenCV pixels, y down).
Eigen::Vector2d label_origin(const text::TextBox& box, Label::Align align,
                             const Eigen::Vector2d& reference) {
  double x = reference.x();
  double y = reference.y() + 0.5 * (box.ascent_px - box.descent_px);  // vertical middle
  switch (align) {
    case Label::Align::left:
    case Label::Align::top_left:
    case Label::Align::bottom_left: break;
    case Label::Align::right:
    case Label::Align::top_right:
    case Label::Align::bottom_right: x -= box.width_px; break;
    case Label::Align::center:
    case Label::Align::top:
    case Label::Align::bottom: x -= 0.5 * box.width_px; break;
  }
  switch (align) {
    case Label::Align::top:
    case Label::Align::top_left:
    case Label::Align::top_right: y = reference.y() + box.ascent_px; break;
    case Label::Align::bottom:
    case Label::Align::bottom_left:
    case Label::Align::bottom_right: y = reference.y() - box.descent_px; break;
    default: break;
  }
  return {x, y};
}

void check_gl(const char* what) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) throw Error(fmt::format("OpenGL error 0x{:04x} while {}", error, what));
}

/// The camera's matrices of one frame, shared by every item drawn in it.
struct FrameTransforms {
  Eigen::Matrix4d clip_from_camera_m;
  Eigen::Matrix4d camera_from_world;
  detail::PrimitiveView view;  // for points and lines
};

/// Whether a triangle item draws its edges (Shading::wireframe, edges).
bool draws_edges(const Material& m) { return m.shading == Shading::wireframe || m.shading == Shading::edges; }

/// mesh.frag's u_shading: 0 smooth, 1 flat (unlit and normals are MeshVariant flags;
/// wireframe draws no faces).
int shading_uniform(Shading shading) { return shading == Shading::flat ? 1 : 0; }

/// An item waiting to be drawn: its mesh on the GPU and the camera depth of its centre.
struct Pending {
  const DrawItem* item;
  const GpuMesh* gpu;
  double depth_m;
};

/// Opaque items in list order; translucent ones back to front (see Renderer::Impl::queue_items).
struct DrawQueues {
  std::vector<Pending> opaque;
  std::vector<Pending> translucent;
};

/// The read-back frame (RGBA halfs, binary16 bit patterns, linear light, rows bottom first) as
/// an 8-bit sRGB image, rows top first: RGB, or RGBA with straight alpha when `transparent` (the
/// colours, drawn premultiplied by coverage, are divided by alpha). Every sample is what
/// image::linear_to_srgb8 gives for the sample's float value (Srgb8Encoder: a table, exactly).
image::Image encode_frame(const std::vector<std::uint16_t>& readback, const RenderSize& size,
                          bool transparent) {
  const image::Srgb8Encoder& srgb = image::Srgb8Encoder::instance();
  const auto w = static_cast<std::size_t>(size.width);
  const auto h = static_cast<std::size_t>(size.height);
  const int channels = transparent ? 4 : 3;
  image::Image out(size.width, size.height, channels);
  for (std::size_t y = 0; y < h; ++y) {
    // GL rows run bottom to top; images top to bottom.
    const std::uint16_t* src = readback.data() + (h - 1 - y) * w * 4;
    std::uint8_t* dst = out.row(static_cast<int>(y));
    if (channels == 4) {
      for (std::size_t x = 0; x < w; ++x, src += 4, dst += 4) {
        const float alpha = std::clamp(image::half_to_float(src[3]), 0.0f, 1.0f);
        const float inv = alpha > 0.0f ? 1.0f / alpha : 0.0f;
        for (int c = 0; c < 3; ++c) dst[c] = srgb.encode(image::half_to_float(src[c]) * inv);
        dst[3] = static_cast<std::uint8_t>(std::lround(alpha * 255.0f));
      }
    } else {
      for (std::size_t x = 0; x < w; ++x, src += 4, dst += 3) {
        dst[0] = srgb.encode_half(src[0]);
        dst[1] = srgb.encode_half(src[1]);
        dst[2] = srgb.encode_half(src[2]);
      }
    }
  }
  return out;
}

}  // namespace

struct Renderer::Impl {
  Context* context = nullptr;
  /// mesh.frag per feature set (render/mesh_variant.h), compiled when a frame first draws one,
  /// with the frame serial whose per-frame uniforms (eye, lights, environment) it holds.
  struct MeshProgram {
    explicit MeshProgram(const MeshVariant& variant) : program(mesh_program(variant)) {}
    Program program;
    std::uint64_t frame = 0;
  };
  std::map<unsigned, std::unique_ptr<MeshProgram>> mesh_programs;  // by MeshVariant::key()
  std::uint64_t frame_serial = 0;
  const DrawList* frame_list = nullptr;  // the list being drawn, for the per-frame uniforms
  // ground_truth.vert/.frag by the key of their defines (ground_truth_program), compiled when a pass first needs one
  std::map<int, Program> ground_truth_programs;
  GroundTruthBuffers ground_truth_buffers;
  std::vector<std::uint16_t> ground_truth_ids;  // an instance's ids as read back, reused frame to frame
  std::unordered_map<const Mesh*, GpuMesh> meshes;
  /// By image and colour space (an image used as colour and as data is uploaded twice).
  std::map<std::pair<const image::Image*, bool>, GpuTexture> textures;
  Framebuffers framebuffers;
  std::vector<std::uint16_t> readback;  // RGBA halfs of the last frame (encode_frame)
  RenderTimes times;
  std::optional<text::Font> font;  // loaded with the first label, so scenes without need no font
  detail::PrimitivePass primitives;
  detail::ToneMapPass tone_map;
  detail::ShadowPass shadow_pass;
  detail::EnvironmentPass environment;  // the specular chain (unit 5) and the background

  ~Impl() {
    for (auto& [key, gpu] : meshes) release(gpu);
    for (auto& [key, gpu] : textures) release(gpu);
    release(framebuffers);
    release(ground_truth_buffers);
  }

  GLuint gpu_texture(const std::shared_ptr<const image::Image>& image, bool srgb) {
    const std::pair<const image::Image*, bool> key{image.get(), srgb};
    auto it = textures.find(key);
    if (it != textures.end() && it->second.source.lock() == image) return it->second.id;
    if (it != textures.end()) {
      release(it->second);
      textures.erase(it);
    }
    return textures.emplace(key, upload(image, srgb)).first->second.id;
  }

  /// Binds the material's textures to their units with their wrap modes and sets the slot
  /// uniforms (has, uv set, transform) of mesh.frag.
  void bind_textures(Program& program, const Material& m) {
    for (int slot = 0; slot < kTextureSlotCount; ++slot) {
      const TextureRef& ref = m.*kTextureSlots[slot].texture;
      const std::string index = fmt::format("[{}]", slot);
      const bool has = m.brdf == Brdf::gltf && static_cast<bool>(ref);
      glUniform1i(program.uniform("u_has_texture" + index), has ? 1 : 0);
      if (!has) continue;
      if (ref.uv_set < 0 || ref.uv_set >= kMaxUvSets) {
        throw PreconditionError("Renderer::render", fmt::format("texture uv_set {} is outside 0…{}", ref.uv_set, kMaxUvSets - 1));
      }
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + slot));
      glBindTexture(GL_TEXTURE_2D, gpu_texture(ref.image, kTextureSlots[slot].srgb));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(ref.wrap_u));
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(ref.wrap_v));
      glUniform1i(program.uniform("u_uv_set" + index), ref.uv_set);
      glUniformMatrix3fv(program.uniform("u_uv_transform" + index), 1, GL_FALSE, ref.uv_transform.data());
    }
    glActiveTexture(GL_TEXTURE0);
  }

  /// The shadow maps of the frame's shadowed lights (detail::ShadowPass, bound to its texture
  /// unit), then the drawing framebuffer back. The mesh programs of the shadow variant take
  /// their uniforms in use_mesh_program.
  void draw_shadow_maps(const DrawList& draw_list, const DrawQueues& queues, const FrameTransforms& frame,
                        const RenderSize& size) {
    // Without casters the pass only forgets the last frame's maps.
    const bool wanted = casts_shadows(draw_list);
    if (shadow_pass.render(draw_list, wanted ? shadow_casters(queues) : std::vector<detail::ShadowCaster>{},
                           frame.clip_from_camera_m)) {
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffers.draw_fbo);
      glViewport(0, 0, size.width, size.height);
    }
  }

  /// The opaque triangle items as the shadow pass draws them (docs/lighting.md "Shadows"):
  /// points, lines and wireframes cast no shadow, nor do translucent items.
  std::vector<detail::ShadowCaster> shadow_casters(const DrawQueues& queues) {
    std::vector<detail::ShadowCaster> out;
    for (const Pending& pending : queues.opaque) {
      const DrawItem& item = *pending.item;
      const GpuMesh& gpu = *pending.gpu;
      const Material& m = item.material;
      if (gpu.topology != Topology::triangles || m.shading == Shading::wireframe) continue;
      detail::ShadowCaster c;
      c.vao = gpu.vao;
      c.index_count = gpu.index_count;
      c.world_from_object = item.world_from_object.matrix();
      // The largest singular value bounds how far the transform stretches the radius.
      const double stretch = item.world_from_object.linear().jacobiSvd().singularValues()(0);
      c.bounds = Sphere{item.world_from_object * gpu.centre_object, gpu.radius_object * stretch};
      if (m.brdf == Brdf::gltf && m.alpha_mode == AlphaMode::mask) {
        c.mask = true;
        c.base_alpha = m.base_alpha;
        c.alpha_cutoff = m.alpha_cutoff;
        const TextureRef& ref = m.base_color_texture;
        if (ref && ref.uv_set >= 0 && ref.uv_set < kMaxUvSets) {
          c.mask_texture = gpu_texture(ref.image, true);
          c.wrap_s = gl_wrap(ref.wrap_u);
          c.wrap_t = gl_wrap(ref.wrap_v);
          c.uv_set = ref.uv_set;
          c.uv_transform = ref.uv_transform;
        }
      }
      out.push_back(c);
    }
    return out;
  }

  GpuMesh& gpu_mesh(const std::shared_ptr<const Mesh>& mesh) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end() && it->second.source.lock() == mesh) return it->second;
    if (it != meshes.end()) {
      release(it->second);
      meshes.erase(it);
    }
    return meshes.emplace(mesh.get(), upload(mesh)).first->second;
  }

  /// (Re)makes the framebuffers for `size`, binds the drawing one, sets the fixed GL state and
  /// clears to the background.
  void prepare_framebuffer(const DrawList& draw_list, const RenderSize& size) {
    Framebuffers& fb = framebuffers;
    if (fb.size.width != size.width || fb.size.height != size.height ||
        fb.size.samples != size.samples) {
      release(fb);
      fb = make_framebuffers(size);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fb.draw_fbo);
    glViewport(0, 0, size.width, size.height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // two-sided shading in mesh.frag
    glEnable(GL_PROGRAM_POINT_SIZE);  // points: primitive.vert sets gl_PointSize
    if (size.samples > 1) glEnable(GL_MULTISAMPLE);
    const Eigen::Vector3f& bg = draw_list.background;
    // Transparent: clear to (0,0,0,0) so resolved colours are premultiplied by coverage, then
    // divided by alpha on readback (PNG stores straight alpha).
    if (draw_list.transparent_background) {
      glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    } else {
      glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  /// Makes the mesh program of `variant` current, compiling it the first time, and sets its
  /// per-frame uniforms (the eye, the lights, the environment) once per frame.
  Program& use_mesh_program(const MeshVariant& variant) {
    std::unique_ptr<MeshProgram>& slot = mesh_programs[variant.key()];
    if (!slot) slot = std::make_unique<MeshProgram>(variant);
    Program& program = slot->program;
    glUseProgram(program.id());
    if (slot->frame != frame_serial) {
      slot->frame = frame_serial;
      for (int unit = 0; unit < kTextureSlotCount; ++unit) {
        glUniform1i(program.uniform(fmt::format("u_texture[{}]", unit)), unit);
      }
      const Eigen::Vector3f eye = frame_list->camera.world_from_camera.translation().cast<float>();
      glUniform3fv(program.uniform("u_camera_position_world"), 1, eye.data());
      detail::set_light_uniforms(program, frame_list->lights);
      if (variant.environment) detail::set_environment_uniforms(program, frame_list->environment);
      if (variant.shadows) shadow_pass.set_uniforms(program, frame_list->lights.size());
      if (variant.environment_specular) {
        const int levels = environment.bind_specular(frame_list->environment);
        glUniform1i(program.uniform("u_env_specular"), detail::kEnvironmentUnit);
        glUniform1f(program.uniform("u_env_max_lod"), static_cast<float>(levels - 1));
      }
    }
    return program;
  }

  /// Starts a frame of `draw_list`: the mesh programs' per-frame uniforms are set as each is
  /// first used (use_mesh_program). Returns the frame's transforms.
  FrameTransforms begin_frame(const DrawList& draw_list, const RenderSize& size) {
    ++frame_serial;
    frame_list = &draw_list;
    const camera::Camera& camera = draw_list.camera;
    FrameTransforms frame{camera::clip_from_camera(camera, size.width, size.height),
                          camera.world_from_camera.inverse().matrix(), {}};
    frame.view.viewport_px = Eigen::Vector2f(static_cast<float>(size.width), static_cast<float>(size.height));
    frame.view.px_per_m = static_cast<float>(camera.projection == camera::Projection::orthographic
                                                 ? size.height / camera.ortho_height_m
                                                 : camera.intrinsics.fy);
    frame.view.pixel_scale = draw_list.pixel_scale;
    return frame;
  }

  /// Opaque items first, in list order; then translucent ones back to front by the camera depth
  /// of their bounding-box centre (stable: ties keep list order). See Material::opacity.
  /// Uploads meshes not yet on the GPU.
  DrawQueues queue_items(const DrawList& draw_list, const Eigen::Matrix4d& camera_from_world) {
    DrawQueues queues;
    for (const DrawItem& item : draw_list.items) {
      if (!item.mesh || item.mesh->indices.empty()) continue;  // nothing to draw, by definition
      if (item.material.opacity <= 0.0f) continue;              // invisible, by definition
      GpuMesh& gpu = gpu_mesh(item.mesh);
      if (gpu.topology == Topology::triangles && draws_edges(item.material) && !gpu.edge_ibo) {
        const std::vector<std::uint32_t> edges = detail::triangle_edges(item.mesh->indices);
        glGenBuffers(1, &gpu.edge_ibo);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.edge_ibo);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(edges.size() * sizeof(std::uint32_t)),
                     edges.data(), GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        gpu.edge_count = static_cast<GLsizei>(edges.size());
      }
      // Camera depth along the view: the GL camera looks along -Z.
      const double depth_m = -(camera_from_world * (item.world_from_object * gpu.centre_object).homogeneous()).z();
      (item.material.translucent() ? queues.translucent : queues.opaque).push_back({&item, &gpu, depth_m});
    }
    std::stable_sort(queues.translucent.begin(), queues.translucent.end(),
                     [](const Pending& a, const Pending& b) { return a.depth_m > b.depth_m; });
    return queues;
  }

  /// One item with its transforms and material: points, lines, or triangles (with their edges
  /// for Shading::wireframe and edges).
  void draw(const Pending& pending, const FrameTransforms& frame) {
    const DrawItem& item = *pending.item;
    const GpuMesh& gpu = *pending.gpu;
    const Material& m = item.material;
    const Eigen::Matrix4f clip_from_object =
        (frame.clip_from_camera_m * frame.camera_from_world * item.world_from_object.matrix()).cast<float>();
    switch (gpu.topology) {
      case Topology::points:
        primitives.draw_points(gpu.vao, gpu.index_count, clip_from_object, m, frame.view);
        return;
      case Topology::lines:
        primitives.draw_lines(gpu.vao, gpu.ibo, gpu.ibo, gpu.index_count, clip_from_object, m, m.base_color, frame.view);
        return;
      case Topology::triangles: break;
    }
    if (m.shading == Shading::wireframe) {
      primitives.draw_lines(gpu.vao, gpu.edge_ibo, gpu.ibo, gpu.edge_count, clip_from_object, m, m.base_color, frame.view);
      return;
    }
    if (m.shading == Shading::edges) {
      // The faces pushed back a little so that their edges, drawn at the same depth, win.
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 1.0f);
      draw_faces(pending, clip_from_object);
      glDisable(GL_POLYGON_OFFSET_FILL);
      primitives.draw_lines(gpu.vao, gpu.edge_ibo, gpu.ibo, gpu.edge_count, clip_from_object, m, m.edge_color, frame.view);
      return;
    }
    draw_faces(pending, clip_from_object);
  }

  /// A triangle item's faces with mesh.frag.
  void draw_faces(const Pending& pending, const Eigen::Matrix4f& clip_from_object) {
    const DrawItem& item = *pending.item;
    Program& program = use_mesh_program(mesh_variant(item.material, *frame_list));
    const GpuMesh& gpu = *pending.gpu;
    const Eigen::Matrix4d world_from_object = item.world_from_object.matrix();
    const Eigen::Matrix3f normal_matrix =
        item.world_from_object.linear().inverse().transpose().cast<float>();
    const Eigen::Matrix4f world_from_object_f = world_from_object.cast<float>();
    // Eigen matrices are column-major, as GL expects: no transpose.
    glUniformMatrix4fv(program.uniform("u_clip_from_object"), 1, GL_FALSE, clip_from_object.data());
    glUniformMatrix4fv(program.uniform("u_world_from_object"), 1, GL_FALSE,
                       world_from_object_f.data());
    glUniformMatrix3fv(program.uniform("u_normal_world_from_object"), 1, GL_FALSE,
                       normal_matrix.data());
    const Material& m = item.material;
    glUniform3fv(program.uniform("u_base_color"), 1, m.base_color.data());
    glUniform1f(program.uniform("u_roughness"), m.roughness);
    glUniform1f(program.uniform("u_metallic"), m.metallic);
    glUniform1i(program.uniform("u_shading"), shading_uniform(m.shading));
    glUniform1f(program.uniform("u_opacity"), m.opacity);
    glUniform1f(program.uniform("u_base_alpha"), m.base_alpha);
    glUniform3fv(program.uniform("u_emissive"), 1, m.emissive.data());
    glUniform1f(program.uniform("u_normal_scale"), m.normal_scale);
    glUniform1f(program.uniform("u_occlusion_strength"), m.occlusion_strength);
    glUniform1i(program.uniform("u_alpha_mode"), m.alpha_mode == AlphaMode::mask    ? 1
                                                 : m.alpha_mode == AlphaMode::blend ? 2
                                                                                    : 0);
    glUniform1f(program.uniform("u_alpha_cutoff"), m.alpha_cutoff);
    glUniform1i(program.uniform("u_has_tangents"), gpu.has_tangents ? 1 : 0);
    bind_textures(program, m);
    // Single-sided: cull the faces turned away. A mirroring transform (negative determinant)
    // turns the winding round, so the front face is then the clockwise one.
    if (m.double_sided || m.brdf != Brdf::gltf) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glFrontFace(item.world_from_object.linear().determinant() < 0.0 ? GL_CW : GL_CCW);
    }
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  }

  /// The opaque queue without blending, the environment behind them (Environment::background),
  /// then the translucent pass: each item blended over what is drawn, one layer per item.
  /// Throws quatcam::Error when GL reports a failure.
  void draw_items(const DrawQueues& queues, const FrameTransforms& frame, const Environment& env) {
    glDisable(GL_BLEND);
    for (const Pending& pending : queues.opaque) draw(pending, frame);
    if (env.enabled && env.background) environment.draw_background(env, frame.clip_from_camera_m, frame.camera_from_world);
    if (!queues.translucent.empty()) {
      // Premultiplied "over": mesh.frag writes (opacity c, opacity).
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      for (const Pending& pending : queues.translucent) {
        // Depth only, then colour where the depth equals the nearest surface: one layer per item.
        glDisable(GL_BLEND);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glDepthMask(GL_TRUE);
        glDepthFunc(GL_LESS);
        draw(pending, frame);
        glEnable(GL_BLEND);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_FALSE);
        glDepthFunc(GL_LEQUAL);
        draw(pending, frame);
      }
      glDisable(GL_BLEND);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }
    glBindVertexArray(0);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    check_gl("drawing the frame");
  }

  /// Resolves the multisampled frame (when samples > 1), tone-maps it when the list asks
  /// (detail::ToneMapPass) and reads it into `readback` as RGBA halfs, rows bottom first: the
  /// RGBA16F samples as stored, half the bytes of floats and no conversion on the way. Throws
  /// quatcam::Error when GL reports a failure.
  void read_back(const RenderSize& size, const DrawList& draw_list) {
    const Framebuffers& fb = framebuffers;
    GLuint read_fbo = fb.draw_fbo;
    if (detail::needs_tone_mapping(draw_list)) {
      read_fbo = tone_map.apply(fb.draw_fbo, size.width, size.height, draw_list.exposure_ev, draw_list.tone_mapping);
    } else if (size.samples > 1) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.draw_fbo);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fb.resolve_fbo);
      glBlitFramebuffer(0, 0, size.width, size.height, 0, 0, size.width, size.height,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
      read_fbo = fb.resolve_fbo;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const auto w = static_cast<std::size_t>(size.width);
    const auto h = static_cast<std::size_t>(size.height);
    readback.resize(w * h * 4);
    glReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_HALF_FLOAT, readback.data());
    check_gl("reading the frame back");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  /// The ground-truth program computing what is asked (shaders/ground_truth.vert's defines).
  Program& ground_truth_program(bool normals, bool flow, bool ids_only) {
    const int key = (normals ? 1 : 0) | (flow ? 2 : 0) | (ids_only ? 4 : 0);
    auto found = ground_truth_programs.find(key);
    if (found == ground_truth_programs.end()) {
      const std::string defines = fmt::format("#define QC_GT_NORMALS {}\n#define QC_GT_FLOW {}\n#define QC_GT_IDS_ONLY {}\n",
                                              int{normals}, int{flow}, int{ids_only});
      const std::string vertex = shader_with_defines("ground_truth.vert", defines);
      const std::string fragment = shader_with_defines("ground_truth.frag", defines);
      found = ground_truth_programs
                  .try_emplace(key, std::initializer_list<Program::Stage>{{GL_VERTEX_SHADER, "ground_truth.vert", vertex},
                                                                           {GL_FRAGMENT_SHADER, "ground_truth.frag", fragment}})
                  .first;
    }
    return found->second;
  }

  /// The ground-truth pass (Renderer::render_ground_truth).
  void ground_truth(const DrawList& list, const RenderSize& size, const GroundTruthRequest& request,
                    const DrawList* next, GroundTruthImage& out) {
    Program* program = nullptr;
    const auto use = [&](Program& p) {
      program = &p;
      glUseProgram(p.id());
      glUniform2f(p.uniform("u_size"), static_cast<float>(size.width), static_cast<float>(size.height));
      glUniform1i(p.uniform("u_world_normals"), request.world_normals ? 1 : 0);
      glUniform1i(p.uniform("u_ray_depth"), request.ray_depth ? 1 : 0);
    };
    use(ground_truth_program(request.normals, request.flow, false));
    GroundTruthBuffers& fb = ground_truth_buffers;
    if (fb.width != size.width || fb.height != size.height) {
      release(fb);
      fb = make_ground_truth_buffers(size.width, size.height);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo);
    // Only the attachments asked for are drawn to (and cleared and read): GL_NONE elsewhere.
    // The shader's outputs, attachments 0 to 4; 5 holds the coverage passes' ids.
    enum Attachment { kDepth = 0, kNormal = 1, kInstance = 2, kClass = 3, kFlow = 4, kCoverage = 5 };
    constexpr int kOutputs = GroundTruthBuffers::kOutputs;
    GLenum buffers[kOutputs];
    const bool wanted[kOutputs] = {true, request.normals, true, request.classes, request.flow};
    for (int i = 0; i < kOutputs; ++i) buffers[i] = wanted[i] ? static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i) : GL_NONE;
    glDrawBuffers(kOutputs, buffers);
    glViewport(0, 0, size.width, size.height);
    glDisable(GL_BLEND);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    const camera::Camera& camera = list.camera;
    const Eigen::Matrix4d clip_from_camera = camera::clip_from_camera(camera, size.width, size.height);
    const Eigen::Matrix4d camera_from_world = camera.world_from_camera.inverse().matrix();
    Eigen::Matrix4d cv_from_gl = Eigen::Matrix4d::Identity();
    cv_from_gl(1, 1) = -1.0;
    cv_from_gl(2, 2) = -1.0;
    const camera::Camera& next_camera = next ? next->camera : camera;
    const Eigen::Matrix4d next_clip_from_world =
        camera::clip_from_camera(next_camera, size.width, size.height) * next_camera.world_from_camera.inverse().matrix();

    struct Item {
      const DrawItem* item;
      const GpuMesh* gpu;
      Eigen::Matrix4d clip_from_object;
      Eigen::Matrix4d next_world_from_object;
    };
    std::vector<Item> items;
    for (std::size_t i = 0; i < list.items.size(); ++i) {
      const DrawItem& item = list.items[i];
      if (!item.ground_truth || !item.mesh || item.mesh->indices.empty() || item.material.opacity <= 0.0f) continue;
      Eigen::Matrix4d next_world = item.world_from_object.matrix();
      if (next) next_world = next->items[i].world_from_object.matrix();
      items.push_back({&item, &gpu_mesh(item.mesh), clip_from_camera * camera_from_world * item.world_from_object.matrix(),
                       next_world});
    }
    const auto draw = [&](const Item& it) {
      const Eigen::Matrix4d world_from_object = it.item->world_from_object.matrix();
      const Eigen::Matrix4d cv_from_object = cv_from_gl * camera_from_world * world_from_object;
      const Eigen::Matrix4f clip = it.clip_from_object.cast<float>();
      const Eigen::Matrix4f cv = cv_from_object.cast<float>();
      const Eigen::Matrix3f cv_normal = cv_from_object.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
      const Eigen::Matrix3f world_normal = world_from_object.topLeftCorner<3, 3>().inverse().transpose().cast<float>();
      const Eigen::Matrix4f next_clip = (next_clip_from_world * it.next_world_from_object).cast<float>();
      glUniformMatrix4fv(program->uniform("u_clip_from_object"), 1, GL_FALSE, clip.data());
      glUniformMatrix4fv(program->uniform("u_cv_from_object"), 1, GL_FALSE, cv.data());
      glUniformMatrix3fv(program->uniform("u_cv_normal_from_object"), 1, GL_FALSE, cv_normal.data());
      glUniformMatrix3fv(program->uniform("u_world_normal_from_object"), 1, GL_FALSE, world_normal.data());
      glUniformMatrix4fv(program->uniform("u_next_clip_from_object"), 1, GL_FALSE, next_clip.data());
      glUniform2ui(program->uniform("u_ids"), std::min<std::uint32_t>(it.item->instance_id, 65535u),
                   std::min<std::uint32_t>(it.item->class_id, 65535u));
      // The image is drawn upside down (ground_truth.vert), which turns the winding round, as a
      // mirroring transform does: gl_FrontFacing then needs the other front face.
      glFrontFace(world_from_object.topLeftCorner<3, 3>().determinant() < 0.0 ? GL_CCW : GL_CW);
      glBindVertexArray(it.gpu->vao);
      glDrawElements(GL_TRIANGLES, it.gpu->index_count, GL_UNSIGNED_INT, nullptr);
    };
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLuint zero_ids[4] = {0, 0, 0, 0};
    const float unknown[4] = {GroundTruthImage::kUnknownFlow, GroundTruthImage::kUnknownFlow, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, kDepth, zero);
    if (request.normals) glClearBufferfv(GL_COLOR, kNormal, zero);
    glClearBufferuiv(GL_COLOR, kInstance, zero_ids);
    if (request.classes) glClearBufferuiv(GL_COLOR, kClass, zero_ids);
    if (request.flow) glClearBufferfv(GL_COLOR, kFlow, unknown);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    for (const Item& it : items) draw(it);
    check_gl("drawing the ground truth");

    out.width = size.width;
    out.height = size.height;
    const auto pixels = static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fb.fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // Rows come back top first (drawn upside down), each in the attachment's own format but for
    // the normals (x, y, z of RGBA32F, read as RGB: GL converts, no RGBA copy to go through).
    const auto read = [&](int attachment, GLenum format, GLenum type, auto& dst, std::size_t per_pixel) {
      glReadBuffer(static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + attachment));
      dst.resize(pixels * per_pixel);
      glReadPixels(0, 0, size.width, size.height, format, type, dst.data());
    };
    read(kDepth, GL_RED, GL_FLOAT, out.depth, 1);
    if (request.normals) read(kNormal, GL_RGB, GL_FLOAT, out.normal, 3);
    else out.normal.clear();
    read(kInstance, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out.instance, 1);
    if (request.classes) read(kClass, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out.klass, 1);
    else out.klass.clear();
    if (request.flow) {
      read(kFlow, GL_RG, GL_FLOAT, out.flow, 2);
      // A point at or behind the next camera has no pixel there: unknown.
      for (float& f : out.flow) if (!std::isfinite(f)) f = GroundTruthImage::kUnknownFlow;
    } else {
      out.flow.clear();
    }
    check_gl("reading the ground truth back");
    if (request.coverage) {
      std::map<std::uint32_t, std::vector<const Item*>> by_id;
      for (const Item& it : items)
        if (it.item->instance_id != 0) by_id[it.item->instance_id].push_back(&it);
      // The pixels an instance covers drawn alone are those its triangles rasterise to, whatever
      // their depth: each instance is drawn once more without the depth test, its id into the
      // kCoverage attachment, and the rectangle it can cover read back at once. That attachment is
      // cleared once a frame, not per instance: each id is drawn once, so a pixel holding the
      // id was written by its instance (a later one may overwrite it, after the read).
      const GLenum coverage_only[kOutputs] = {GL_NONE, GL_NONE, GL_COLOR_ATTACHMENT0 + kCoverage, GL_NONE, GL_NONE};
      glDrawBuffers(kOutputs, coverage_only);
      use(ground_truth_program(false, false, true));
      glClearBufferuiv(GL_COLOR, kInstance, zero_ids);  // draw buffer 2: the kCoverage attachment
      glDisable(GL_DEPTH_TEST);
      glReadBuffer(GL_COLOR_ATTACHMENT0 + kCoverage);
      // The records of the last frame are reused (their masks' memory), one per id.
      out.coverage.resize(by_id.size());
      std::vector<std::uint16_t>& covered = ground_truth_ids;
      std::vector<std::pair<const GpuMesh*, Eigen::Matrix4d>> bounds;
      std::size_t k = 0;
      for (const auto& [id, members] : by_id) {
        InstanceCoverage& c = out.coverage[k++];
        c.id = id;
        c.box = PixelBox{};
        c.mask.assign(pixels, 0);
        bounds.clear();
        for (const Item* it : members) bounds.emplace_back(it->gpu, it->clip_from_object);
        const PixelRect rect = covered_rect(bounds, size.width, size.height);
        if (rect.width == 0 || rect.height == 0) continue;
        for (const Item* it : members) draw(*it);
        covered.resize(static_cast<std::size_t>(rect.width) * static_cast<std::size_t>(rect.height));
        glReadPixels(rect.x, rect.y, rect.width, rect.height, GL_RED_INTEGER, GL_UNSIGNED_SHORT, covered.data());
        const auto written = static_cast<std::uint16_t>(std::min<std::uint32_t>(id, 65535u));
        for (int y = 0; y < rect.height; ++y) {
          const int v = rect.y + y;
          std::uint8_t* mask_row = c.mask.data() + out.index(rect.x, v);
          const std::uint16_t* covered_row = covered.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(rect.width);
          int count = 0;
          for (int x = 0; x < rect.width; ++x) {  // branch-free: the compiler vectorises it
            mask_row[x] = covered_row[x] == written ? 1 : 0;
            count += mask_row[x];
          }
          if (count == 0) continue;
          const auto first = static_cast<int>(std::find(mask_row, mask_row + rect.width, 1) - mask_row);
          int last = rect.width - 1;
          while (mask_row[last] == 0) --last;
          c.box.add_run(rect.x + first, rect.x + last, v);
          c.box.pixels += count - (last - first + 1);  // the gaps inside the run are not covered
        }
      }
      glEnable(GL_DEPTH_TEST);
      check_gl("drawing instances alone");
    }
    glFrontFace(GL_CCW);
    glBindVertexArray(0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
};

void check_render_size(const RenderSize& size, const ContextInfo& info) {
  if (size.width < 1 || size.height < 1) {
    throw InputError(fmt::format("image size {}x{} must be at least 1x1", size.width, size.height));
  }
  const int max_side = std::min(kMaxImageSide, info.max_renderbuffer_size > 0
                                                   ? info.max_renderbuffer_size
                                                   : kMaxImageSide);
  if (size.width > max_side || size.height > max_side) {
    throw InputError(fmt::format("image size {}x{} exceeds the limit of {} pixels per side",
                                 size.width, size.height, max_side));
  }
  if (size.samples < 1) {
    throw InputError(fmt::format("samples {} must be at least 1", size.samples));
  }
  if (size.samples > info.max_samples) {
    throw InputError(fmt::format("samples {} exceeds GL_MAX_SAMPLES {} of this OpenGL context ({})",
                                 size.samples, info.max_samples, info.gl_renderer));
  }
  const long long total = 1LL * size.width * size.height * size.samples;
  if (total > kMaxFramebufferSamples) {
    throw InputError(fmt::format(
        "framebuffer of {}x{} pixels x {} samples = {} samples exceeds the limit of {}", size.width,
        size.height, size.samples, total, kMaxFramebufferSamples));
  }
}

Renderer::Renderer(Context& context) : impl_(std::make_unique<Impl>()) {
  impl_->context = &context;
}

Renderer::~Renderer() = default;

image::Image Renderer::render(const DrawList& draw_list, const RenderSize& size) {
  check_render_size(size, impl_->context->info());
  check_draw_list(draw_list);
  if (static_cast<int>(draw_list.lights.size()) > kMaxLights) {
    throw InputError(fmt::format("{} lights given; at most {} are supported",
                                 draw_list.lights.size(), kMaxLights));
  }
  RenderTimes& times = impl_->times;
  auto lap = std::chrono::steady_clock::now();
  const auto add_lap = [&lap](double& seconds) {
    const auto now = std::chrono::steady_clock::now();
    seconds += std::chrono::duration<double>(now - lap).count();
    lap = now;
  };
  impl_->prepare_framebuffer(draw_list, size);
  const FrameTransforms frame = impl_->begin_frame(draw_list, size);
  const DrawQueues queues = impl_->queue_items(draw_list, frame.camera_from_world);
  impl_->draw_shadow_maps(draw_list, queues, frame, size);
  add_lap(times.upload_s);
  impl_->draw_items(queues, frame, draw_list.environment);
  add_lap(times.draw_s);
  impl_->read_back(size, draw_list);
  add_lap(times.readback_s);
  image::Image out = encode_frame(impl_->readback, size, draw_list.transparent_background);
  draw_labels(draw_list, out);
  add_lap(times.encode_s);
  ++times.frames;
  return out;
}

GroundTruthImage Renderer::render_ground_truth(const DrawList& draw_list, const RenderSize& size,
                                              const GroundTruthRequest& request, const DrawList* next) {
  GroundTruthImage out;
  render_ground_truth(draw_list, size, request, next, out);
  return out;
}

void Renderer::render_ground_truth(const DrawList& draw_list, const RenderSize& size, const GroundTruthRequest& request,
                                   const DrawList* next, GroundTruthImage& out) {
  check_render_size(RenderSize{size.width, size.height, 1}, impl_->context->info());
  check_draw_list(draw_list);
  if (request.flow && (!next || next->items.size() != draw_list.items.size())) {
    throw PreconditionError("Renderer::render_ground_truth",
                            fmt::format("flow needs the next draw list with the same {} items, got {}",
                                        draw_list.items.size(), next ? std::to_string(next->items.size()) : "none"));
  }
  RenderTimes& times = impl_->times;
  const auto started = std::chrono::steady_clock::now();
  if (!request.coverage) out.coverage.clear();
  impl_->ground_truth(draw_list, size, request, request.flow ? next : nullptr, out);
  times.ground_truth_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

const RenderTimes& Renderer::times() const noexcept { return impl_->times; }

void Renderer::draw_labels(const DrawList& draw_list, image::Image& out) {
  if (draw_list.labels.empty()) return;
  if (!impl_->font) impl_->font.emplace(text::kDefaultFontPath);
  const double scale = draw_list.pixel_scale;
  for (const Label& label : draw_list.labels) {
    if (label.text.empty()) continue;
    const camera::PixelProjection p = camera::project_to_pixel(draw_list.camera, out.width, out.height, label.anchor_world);
    if (!(p.depth_m > 0.0)) continue;  // at or behind the camera plane: skipped, as documented
    const Eigen::Vector2d reference(p.uv.x() + scale * label.offset_px.x(),
                                    p.uv.y() - scale * label.offset_px.y());  // offset +y is up
    text::TextStyle style;
    style.size_px = scale * label.size_px;
    style.outline_px = scale * label.outline_px;
    style.color = image::linear_to_srgb8(label.color);
    style.outline_color = image::linear_to_srgb8(label.outline_color);
    style.opacity = label.opacity;
    const text::TextBox box = text::measure_markup(*impl_->font, label.text, style.size_px);
    const Eigen::Vector2d origin = label_origin(box, label.align, reference);
    if (!origin.allFinite()) continue;  // a perspective anchor on the camera plane's edge
    text::draw_markup(out, *impl_->font, label.text, origin.x(), origin.y(), style);
  }
}

}  // namespace quatcam::render
