#include "model/model.h"

#include <assimp/DefaultLogger.hpp>
#include <assimp/GltfMaterial.h>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <span>
#include <vector>
#include <new>

#include "image/texture_decode.h"
#include "math/quaternion.h"
#include "math/rotation.h"
#include "model/detail/import_settings.h"
#include "model/gltf_fixups.h"

namespace quatcam::model {
namespace {

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  // aiMatrix4x4 is row-major: a1..a4 is the first row.
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return Eigen::Affine3d(out);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void check_readable(const std::filesystem::path& file, const SourceLoc& loc) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    throw InputError(loc, fmt::format("cannot read model file '{}': no such file", file.string()));
  }
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError(loc, fmt::format("cannot read model file '{}': it is a directory", file.string()));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(loc, fmt::format("cannot read model file '{}': {}", file.string(),
                                      std::strerror(errno)));
  }
}

/// assimp's messages while it reads a file: its logger's warnings and errors, and whatever its
/// importers print themselves on stdout or stderr (openddl-parser, used by the OpenGEX
/// importer, prints there), captured so that nothing foreign reaches the terminal. The capture
/// lasts as long as the object; quatcam reads one file at a time, on one thread.
/// The sink set_import_log sets.
ImportLog& import_log() {
  static ImportLog log;
  return log;
}

class AssimpCapture {
 public:
  explicit AssimpCapture(const std::filesystem::path& file) : file_(file) {
    Assimp::DefaultLogger::create("", Assimp::Logger::NORMAL, 0);  // no default streams
    stream_ = new Stream(*this);  // the logger owns and deletes attached streams
    Assimp::DefaultLogger::get()->attachStream(stream_, Assimp::Logger::Warn | Assimp::Logger::Err);
    std::fflush(stdout);
    std::fflush(stderr);
    std::cout.flush();
    std::cerr.flush();
    sink_ = std::tmpfile();
    if (sink_) {
      saved_stdout_ = dup(STDOUT_FILENO);
      saved_stderr_ = dup(STDERR_FILENO);
      dup2(fileno(sink_), STDOUT_FILENO);
      dup2(fileno(sink_), STDERR_FILENO);
    }
  }
  AssimpCapture(const AssimpCapture&) = delete;
  AssimpCapture& operator=(const AssimpCapture&) = delete;
  ~AssimpCapture() {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(stdout);
    std::fflush(stderr);
    if (sink_) {
      dup2(saved_stdout_, STDOUT_FILENO);
      dup2(saved_stderr_, STDERR_FILENO);
      close(saved_stdout_);
      close(saved_stderr_);
      std::rewind(sink_);
      std::string line;
      for (int ch = std::fgetc(sink_); ch != EOF; ch = std::fgetc(sink_)) {
        if (ch == '\n') {
          add(line);
          line.clear();
        } else {
          line.push_back(static_cast<char>(ch));
        }
      }
      add(line);
      std::fclose(sink_);
    }
    Assimp::DefaultLogger::kill();
    if (import_log()) {
      for (const std::string& message : lines_) import_log()(file_, message);
    }
  }

 private:
  struct Stream : Assimp::LogStream {
    explicit Stream(AssimpCapture& capture) : owner(capture) {}
    void write(const char* message) override {
      std::string text = message;
      while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
      owner.add(text);
    }
    AssimpCapture& owner;
  };
  void add(const std::string& line) {
    if (!line.empty()) lines_.push_back(line);
  }
  std::filesystem::path file_;
  std::vector<std::string> lines_;  // delivered once stdout and stderr are back
  Stream* stream_ = nullptr;
  std::FILE* sink_ = nullptr;
  int saved_stdout_ = -1;
  int saved_stderr_ = -1;
};

ImportLimits& limits_in_force() {
  static ImportLimits limits;
  return limits;
}

/// "4 GiB", "512 MiB": a byte count for messages.
std::string bytes_text(unsigned long long bytes) {
  if (bytes >= (1ull << 30) && bytes % (1ull << 30) == 0) return fmt::format("{} GiB", bytes >> 30);
  return fmt::format("{} MiB", bytes >> 20);
}

/// The process's address space now (VmSize, /proc/self/statm's first field, in pages); 0 when
/// it cannot be read.
unsigned long long address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  if (!(statm >> pages)) return 0;
  return pages * static_cast<unsigned long long>(sysconf(_SC_PAGESIZE));
}

/// While it lives, the address space may grow by at most `budget` bytes (RLIMIT_AS lowered, never
/// above the hard limit), so that an allocation for more data than memory holds throws
/// std::bad_alloc in assimp instead of the process being killed for memory. assimp reads on
/// the calling thread; the soft limit is put back on destruction.
class AddressSpaceCap {
 public:
  explicit AddressSpaceCap(unsigned long long budget) {
    const unsigned long long now = address_space_bytes();
    if (now == 0 || getrlimit(RLIMIT_AS, &saved_) != 0) return;
    const unsigned long long wanted = now + budget;
    const unsigned long long hard = saved_.rlim_max == RLIM_INFINITY ? wanted : saved_.rlim_max;
    rlimit capped = saved_;
    capped.rlim_cur = std::min(wanted, hard);
    capped.rlim_cur = std::min<unsigned long long>(capped.rlim_cur, saved_.rlim_cur);
    available_ = capped.rlim_cur > now ? capped.rlim_cur - now : 0;
    active_ = setrlimit(RLIMIT_AS, &capped) == 0;
  }
  AddressSpaceCap(const AddressSpaceCap&) = delete;
  AddressSpaceCap& operator=(const AddressSpaceCap&) = delete;
  ~AddressSpaceCap() {
    if (active_) setrlimit(RLIMIT_AS, &saved_);
  }
  /// What the import could take (the budget, or less under a lower `ulimit -v`).
  unsigned long long available() const { return available_; }

 private:
  rlimit saved_{};
  unsigned long long available_ = 0;
  bool active_ = false;
};

/// The error for an import that ran out of the memory it may use.
InputError out_of_memory(const SourceLoc& loc, const std::filesystem::path& file, unsigned long long available) {
  return InputError(loc, fmt::format("cannot import '{}': it needs more than the {} of memory a model import may "
                                     "use (the file declares more data than fits; docs/reliability.md)",
                                     file.string(), bytes_text(available)));
}

/// Refuses a scene whose summed geometry exceeds the limits, before anything is copied.
void check_geometry(const aiScene& scene, const std::filesystem::path& file, const SourceLoc& loc) {
  unsigned long long vertices = 0;
  unsigned long long faces = 0;
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    vertices += scene.mMeshes[i]->mNumVertices;
    faces += scene.mMeshes[i]->mNumFaces;
  }
  const ImportLimits& limits = limits_in_force();
  if (vertices > limits.vertices || faces > limits.triangles) {
    throw InputError(loc, fmt::format("model file '{}' exceeds the model limit: {} vertices and {} faces, at most {} "
                                      "and {} (docs/reliability.md)",
                                      file.string(), vertices, faces, limits.vertices, limits.triangles));
  }
}

/// What import() read: the scene (owned by the importer) and whether the glTF 2 importer read
/// it (the fix-ups apply to glTF 2 only; other versions stay assimp's).
struct Imported {
  const aiScene* scene = nullptr;
  bool gltf2 = false;
};

/// The description of the importer that read the file; empty when assimp does not say.
std::string importer_name(const Assimp::Importer& importer) {
  if (const int index = importer.GetPropertyInteger("importerIndex", -1); index >= 0) {
    if (const aiImporterDesc* desc = importer.GetImporterInfo(static_cast<std::size_t>(index)))
      return desc->mName;
  }
  return {};
}

/// Gives each mesh that has vertices and no faces (what assimp makes of a PLY of vertices only:
/// a scan, a lidar map) one point face per vertex with a finite position, so that it is a point
/// mesh rather than one that assimp's validation refuses ("Mesh contains no faces"). Vertices
/// with NaN or infinite coordinates (scanners write them for missing returns) are left out:
/// unreferenced, FindInvalidData ignores them instead of deleting the whole mesh.
void add_point_faces(aiScene& scene) {
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    aiMesh& mesh = *scene.mMeshes[i];
    if (mesh.mNumFaces != 0 || mesh.mNumVertices == 0 || mesh.mFaces || !mesh.mVertices) continue;
    std::vector<unsigned> finite;
    finite.reserve(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite.push_back(v);
    }
    if (finite.empty()) continue;
    mesh.mFaces = new aiFace[finite.size()];
    for (std::size_t f = 0; f < finite.size(); ++f) {
      mesh.mFaces[f].mNumIndices = 1;
      mesh.mFaces[f].mIndices = new unsigned[1]{finite[f]};
    }
    mesh.mNumFaces = static_cast<unsigned>(finite.size());
    mesh.mPrimitiveTypes = aiPrimitiveType_POINT;
  }
}

/// Imports with `flags`; the importer owns the scene. assimp picks the reader by the extension
/// and, failing that, by the content (an extension-less STL or 3DS file reads). A file without
/// meshes (cameras or lights only, which assimp flags incomplete) is accepted; load_model then
/// says whether it holds anything to draw or look through. Throws InputError as documented.
Imported import(Assimp::Importer& importer, const std::filesystem::path& file, unsigned flags,
                const SourceLoc& loc) {
  check_readable(file, loc);
  Imported out;
  unsigned long long available = 0;
  bool out_of_memory_thrown = false;
  {
    const AssimpCapture capture(file);
    const AddressSpaceCap cap(limits_in_force().import_bytes);
    available = cap.available();
    try {
      // Read, then post-process (validation first, as ReadFile with the flags would), with the
      // faces of point clouds added between the two.
      out.scene = importer.ReadFile(file.string(), 0);
      if (out.scene) {
        add_point_faces(*const_cast<aiScene*>(out.scene));  // the importer's own scene, before its steps
        out.scene = importer.ApplyPostProcessing(flags);
      }
    } catch (const std::bad_alloc&) {  // post-processing steps do not catch it themselves
      out_of_memory_thrown = true;
    }
  }
  if (out_of_memory_thrown || (!out.scene && std::string_view(importer.GetErrorString()).find("bad_alloc") != std::string_view::npos)) {
    throw out_of_memory(loc, file, available);
  }
  const aiScene* scene = out.scene;
  // AI_SCENE_FLAGS_INCOMPLETE marks a scene without (complete) meshes, such as a file of
  // cameras or lights only: read on, load_model decides whether anything is drawable.
  if (!scene || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.find("No suitable reader found") != std::string::npos) {
      const std::string ext = lower(file.extension().string());
      throw InputError(loc, fmt::format("unsupported model format: assimp {} has no reader for '{}' "
                                        "(neither its extension '{}' nor its content is one it "
                                        "reads; see `assimp listext`)",
                                        "5.2", file.string(), ext.empty() ? "(none)" : ext));
    }
    if (why == "No meshes remaining") {
      // FindInvalidData removed the invalid meshes that were all the file held (info lists them).
      throw InputError(loc, fmt::format("model file '{}' holds nothing to draw (only invalid meshes; `quatcam info` "
                                        "lists them)",
                                        file.string()));
    }
    if (why.empty()) why = "the file holds no complete scene";
    throw InputError(loc, fmt::format("assimp cannot load '{}': {}", file.string(), why));
  }
  check_geometry(*scene, file, loc);
  out.gltf2 = importer_name(importer) == "glTF2 Importer";
  return out;
}

Eigen::Vector3f color_of(const aiColor4D& c) { return {c.r, c.g, c.b}; }

std::string material_name(const aiMaterial& m) {
  const std::string name = m.GetName().C_Str();
  return name.empty() ? "(unnamed)" : name;
}

/// The texture drawn in place of one that is missing or cannot be decoded: a magenta and black
/// checker of 8 x 8 squares, which no one takes for a real surface.
std::shared_ptr<const image::Image> fallback_texture() {
  static const std::shared_ptr<const image::Image> checker = [] {
    constexpr int kSide = 64;
    constexpr int kSquare = 8;
    auto out = std::make_shared<image::Image>(kSide, kSide, 4);
    for (int y = 0; y < kSide; ++y) {
      std::uint8_t* row = out->row(y);
      for (int x = 0; x < kSide; ++x) {
        const bool magenta = ((x / kSquare) + (y / kSquare)) % 2 == 0;
        row[4 * x + 0] = magenta ? 255 : 0;
        row[4 * x + 1] = 0;
        row[4 * x + 2] = magenta ? 255 : 0;
        row[4 * x + 3] = 255;
      }
    }
    return out;
  }();
  return checker;
}

/// glTF's texture transform (KHR_texture_transform) from assimp's aiUVTransform. assimp's glTF 2
/// importer turns the file's offset o, rotation r and scale s into mScaling = s, mRotation = -r
/// and mTranslation = (s_u / 2 (1 - cos r + sin r) + o_u, s_v / 2 (cos r + sin r - 1) + 1 - s_v
/// - o_v) (glTF2Importer.cpp, assimp 5.2.5); this undoes it and composes glTF's
/// T(o) R(r) S(s) with the flip of v that takes Mesh::uvs (v up) to glTF's image coordinates.
Eigen::Matrix3f uv_transform_of(const aiUVTransform& t) {
  const float sx = t.mScaling.x;
  const float sy = t.mScaling.y;
  const float r = -t.mRotation;
  const float c = std::cos(r);
  const float s = std::sin(r);
  const float ox = t.mTranslation.x - 0.5f * sx * (1.0f - c + s);
  const float oy = -(t.mTranslation.y - 0.5f * sy * (c + s - 1.0f) - 1.0f + sy);
  Eigen::Matrix3f translation = Eigen::Matrix3f::Identity();
  translation(0, 2) = ox;
  translation(1, 2) = oy;
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // glTF's: [cos sin; -sin cos]
  rotation(0, 0) = c;
  rotation(0, 1) = s;
  rotation(1, 0) = -s;
  rotation(1, 1) = c;
  const Eigen::Matrix3f scale = Eigen::Vector3f(sx, sy, 1.0f).asDiagonal();
  return translation * rotation * scale * render::TextureRef{}.uv_transform;
}

render::TextureWrap wrap_of(int mode) {
  switch (mode) {
    case aiTextureMapMode_Clamp:
    case aiTextureMapMode_Decal: return render::TextureWrap::clamp_to_edge;
    case aiTextureMapMode_Mirror: return render::TextureWrap::mirrored_repeat;
    default: return render::TextureWrap::repeat;
  }
}

/// The textures of one import, decoded once per file or embedded image and shared by the
/// materials that use them. A texture that cannot be read, decoded or used becomes
/// fallback_texture() and one warning per material and texture.
class TextureLoader {
 public:
  TextureLoader(const aiScene& ai, const std::filesystem::path& model_file, std::vector<std::string>& warnings)
      : ai_(ai), model_file_(model_file), warnings_(warnings) {}

  /// The first texture of `type` in `m`, or an empty reference when it has none; `failed` is
  /// set when it had one that could not be loaded (then the reference holds the fallback).
  render::TextureRef load(const aiMaterial& m, aiTextureType type, bool& failed) {
    render::TextureRef ref;
    aiString path;
    if (m.GetTextureCount(type) == 0 || m.Get(AI_MATKEY_TEXTURE(type, 0), path) != AI_SUCCESS) return ref;
    int uv_source = 0;
    if (m.Get(AI_MATKEY_UVWSRC(type, 0), uv_source) == AI_SUCCESS) ref.uv_set = uv_source;
    if (ref.uv_set < 0 || ref.uv_set >= render::kMaxUvSets) {
      warn(m, fmt::format("texture '{}' uses texture-coordinate set {}; quatcam reads sets 0 and 1",
                          path.C_Str(), ref.uv_set));
      failed = true;
      ref.uv_set = 0;
      ref.image = fallback_texture();
      return ref;
    }
    int mode = aiTextureMapMode_Wrap;
    if (m.Get(AI_MATKEY_MAPPINGMODE_U(type, 0), mode) == AI_SUCCESS) ref.wrap_u = wrap_of(mode);
    mode = aiTextureMapMode_Wrap;
    if (m.Get(AI_MATKEY_MAPPINGMODE_V(type, 0), mode) == AI_SUCCESS) ref.wrap_v = wrap_of(mode);
    aiUVTransform transform;
    if (m.Get(AI_MATKEY_UVTRANSFORM(type, 0), transform) == AI_SUCCESS) ref.uv_transform = uv_transform_of(transform);
    const std::string key = path.C_Str();
    auto it = cache_.find(key);
    if (it == cache_.end()) it = cache_.emplace(key, decode(key)).first;
    if (it->second.image) {
      ref.image = it->second.image;
    } else {
      failed = true;
      ref.image = fallback_texture();
      warn(m, it->second.error);
    }
    return ref;
  }

 private:
  struct Decoded {
    std::shared_ptr<const image::Image> image;  // null: failed, see error
    std::string error;
  };

  Decoded decode(const std::string& path) {
    try {
      if (const aiTexture* embedded = ai_.GetEmbeddedTexture(path.c_str())) return {decode_embedded(*embedded, path), {}};
      if (!path.empty() && path[0] == '*') {
        return {nullptr, fmt::format("embedded texture '{}' is not in the file ({} embedded)", path, ai_.mNumTextures)};
      }
      // Paths are relative to the model file; OBJ and 3DS files written on Windows use '\'.
      std::string relative = path;
      for (char& c : relative) c = c == '\\' ? '/' : c;
      const std::filesystem::path file = model_file_.parent_path() / std::filesystem::path(relative);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(file, ec)) {
        return {nullptr, fmt::format("texture '{}' cannot be read: no such file", file.string())};
      }
      return {std::make_shared<const image::Image>(image::decode_texture_file(file)), {}};
    } catch (const InputError& e) {
      return {nullptr, e.what()};
    }
  }

  std::shared_ptr<const image::Image> decode_embedded(const aiTexture& t, const std::string& path) {
    if (t.mHeight == 0) {  // compressed: mWidth bytes of a PNG, JPEG, … file
      const auto* bytes = reinterpret_cast<const std::uint8_t*>(t.pcData);
      return std::make_shared<const image::Image>(image::decode_texture(
          std::span<const std::uint8_t>(bytes, t.mWidth), fmt::format("'{}' embedded in '{}'", path, model_file_.string())));
    }
    // Uncompressed: mWidth x mHeight aiTexels (b, g, r, a), rows top first.
    auto out = std::make_shared<image::Image>(static_cast<int>(t.mWidth), static_cast<int>(t.mHeight), 4);
    for (std::size_t i = 0; i < static_cast<std::size_t>(t.mWidth) * t.mHeight; ++i) {
      const aiTexel& texel = t.pcData[i];
      std::uint8_t* dst = out->pixels.data() + 4 * i;
      dst[0] = texel.r;
      dst[1] = texel.g;
      dst[2] = texel.b;
      dst[3] = texel.a;
    }
    return out;
  }

  void warn(const aiMaterial& m, const std::string& what) {
    std::string line = fmt::format("model '{}', material '{}': {}", model_file_.string(), material_name(m), what);
    if (std::find(warnings_.begin(), warnings_.end(), line) == warnings_.end()) warnings_.push_back(std::move(line));
  }

  const aiScene& ai_;
  std::filesystem::path model_file_;
  std::vector<std::string>& warnings_;
  std::map<std::string, Decoded> cache_;
};

/// An assimp material as render::Material, drawn with the glTF BRDF. glTF 2's metallic-roughness
/// fields map one to one; the classic materials of OBJ, FBX, Collada and 3DS map as
/// docs/materials.md tabulates (diffuse colour and map to the base colour, shininess to
/// roughness, opacity, normal maps). Without `textures` (inspect_model) no texture is read.
render::Material material_of(const aiMaterial& m, TextureLoader* textures) {
  render::Material out;
  out.brdf = render::Brdf::gltf;
  aiColor4D color;
  aiString alpha_mode;
  const bool gltf = m.Get(AI_MATKEY_GLTF_ALPHAMODE, alpha_mode) == AI_SUCCESS;
  // glTF's base colour factor first, then the classic diffuse colour. Both are linear factors.
  if (m.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS) {
    out.base_color = color_of(color);
    if (gltf) out.base_alpha = color.a;
  } else if (m.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
    out.base_color = color_of(color);
  }
  float value = 0.0f;
  if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, value) == AI_SUCCESS) {
    out.roughness = value;
  } else if (m.Get(AI_MATKEY_SHININESS, value) == AI_SUCCESS && value > 0.0f) {
    // Blinn-Phong exponent n to roughness r: GGX alpha = r^2 = sqrt(2 / (n + 2)) (Walter et al.
    // 2007's Beckmann equivalence), also the inverse of n = 2 / r^4 - 2 of the classic BRDF.
    out.roughness = std::pow(2.0f / (value + 2.0f), 0.25f);
  }
  if (m.Get(AI_MATKEY_METALLIC_FACTOR, value) == AI_SUCCESS) out.metallic = value;
  // KHR_materials_unlit: assimp 5.2.5's glTF 2 importer sets the unlit shading model.
  int shading = 0;
  if (m.Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_Unlit) {
    out.unlit = true;
  }
  if (m.Get(AI_MATKEY_COLOR_EMISSIVE, color) == AI_SUCCESS) out.emissive = color_of(color);
  if (m.Get(AI_MATKEY_EMISSIVE_INTENSITY, value) == AI_SUCCESS) out.emissive *= value;
  if (gltf) {
    const std::string mode = alpha_mode.C_Str();
    out.alpha_mode = mode == "MASK" ? render::AlphaMode::mask : mode == "BLEND" ? render::AlphaMode::blend : render::AlphaMode::opaque;
    if (m.Get(AI_MATKEY_GLTF_ALPHACUTOFF, value) == AI_SUCCESS) out.alpha_cutoff = value;
    int two_sided = 0;
    out.double_sided = m.Get(AI_MATKEY_TWOSIDED, two_sided) == AI_SUCCESS && two_sided != 0;
  } else if (m.Get(AI_MATKEY_OPACITY, value) == AI_SUCCESS && value >= 0.0f && value < 1.0f) {
    // Classic formats: a whole-material opacity (OBJ d, 3DS transparency), drawn translucent.
    out.opacity = value;
  }
  if (!textures) return out;
  bool failed = false;
  out.base_color_texture = textures->load(m, aiTextureType_BASE_COLOR, failed);
  if (!out.base_color_texture) out.base_color_texture = textures->load(m, aiTextureType_DIFFUSE, failed);
  if (gltf) {
    out.metallic_roughness_texture = textures->load(m, aiTextureType_UNKNOWN, failed);  // glTF metallicRoughnessTexture (GltfMaterial.h)
    out.occlusion_texture = textures->load(m, aiTextureType_LIGHTMAP, failed);
    if (m.Get(AI_MATKEY_GLTF_TEXTURE_STRENGTH(aiTextureType_LIGHTMAP, 0), value) == AI_SUCCESS) out.occlusion_strength = value;
    if (m.Get(AI_MATKEY_GLTF_TEXTURE_SCALE(aiTextureType_NORMALS, 0), value) == AI_SUCCESS) out.normal_scale = value;
  }
  out.normal_texture = textures->load(m, aiTextureType_NORMALS, failed);
  out.emissive_texture = textures->load(m, aiTextureType_EMISSIVE, failed);
  if (failed) {
    // The loud fallback: the checker as the base colour, nothing else that could hide it.
    render::Material loud;
    loud.brdf = render::Brdf::gltf;
    loud.base_color = Eigen::Vector3f::Ones();
    loud.roughness = 1.0f;
    loud.base_color_texture.image = fallback_texture();
    loud.base_color_texture.uv_set = out.base_color_texture.uv_set;
    loud.double_sided = out.double_sided;
    return loud;
  }
  return out;
}

/// The topology of a mesh that SortByPType left of one primitive type.
render::Topology topology_of(const aiMesh& m) {
  if (m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) return render::Topology::triangles;
  if (m.mPrimitiveTypes & aiPrimitiveType_LINE) return render::Topology::lines;
  return render::Topology::points;
}

std::shared_ptr<render::Mesh> mesh_of(const aiMesh& m) {
  auto mesh = std::make_shared<render::Mesh>();
  mesh->name = m.mName.C_Str();
  mesh->topology = topology_of(m);
  const bool triangles = mesh->topology == render::Topology::triangles;
  mesh->positions.reserve(m.mNumVertices);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    mesh->positions.emplace_back(m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z);
  }
  // Lines and points are drawn unlit: no normals (nor tangents).
  if (triangles) mesh->normals.reserve(m.mNumVertices);
  for (unsigned i = 0; triangles && i < m.mNumVertices; ++i) {
    // An incomplete scene may skip the normals step: any unit vector then.
    const Eigen::Vector3f n = m.HasNormals() ? Eigen::Vector3f(m.mNormals[i].x, m.mNormals[i].y, m.mNormals[i].z)
                                             : Eigen::Vector3f::Zero();
    // A degenerate face gives a zero or NaN normal; any unit vector shades it harmlessly.
    const float length = n.norm();
    mesh->normals.push_back(std::isfinite(length) && length > 0.0f ? Eigen::Vector3f(n / length)
                                                                   : Eigen::Vector3f::UnitZ());
  }
  if (m.HasVertexColors(0)) {
    mesh->colors.reserve(m.mNumVertices);
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
      const aiColor4D& c = m.mColors[0][i];
      mesh->colors.emplace_back(c.r, c.g, c.b, c.a);
    }
  }
  for (unsigned set = 0; set < static_cast<unsigned>(render::kMaxUvSets); ++set) {
    if (!m.HasTextureCoords(set)) continue;
    std::vector<Eigen::Vector2f>& uvs = mesh->uvs[set];
    uvs.reserve(m.mNumVertices);
    for (unsigned i = 0; i < m.mNumVertices; ++i) uvs.emplace_back(m.mTextureCoords[set][i].x, m.mTextureCoords[set][i].y);
  }
  if (triangles && m.HasTangentsAndBitangents()) {
    // aiProcess_CalcTangentSpace: tangent along +u, bitangent along +v (of assimp's v-up
    // coordinates). The handedness w tells a mirrored mapping; a degenerate tangent (no UV
    // gradient: assimp writes NaN or zero) becomes zero, which mesh.frag replaces per pixel.
    mesh->tangents.reserve(m.mNumVertices);
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
      const Eigen::Vector3f n = mesh->normals[i];
      const Eigen::Vector3f t(m.mTangents[i].x, m.mTangents[i].y, m.mTangents[i].z);
      const Eigen::Vector3f b(m.mBitangents[i].x, m.mBitangents[i].y, m.mBitangents[i].z);
      const Eigen::Vector3f ortho = t - n * n.dot(t);
      const float length = ortho.norm();
      if (!(std::isfinite(length) && length > 1e-12f) || !b.allFinite()) {
        mesh->tangents.emplace_back(Eigen::Vector4f::Zero());
        continue;
      }
      const float w = n.cross(ortho).dot(b) < 0.0f ? -1.0f : 1.0f;
      const Eigen::Vector3f unit = ortho / length;
      mesh->tangents.emplace_back(unit.x(), unit.y(), unit.z(), w);
    }
  }
  const unsigned per_face = triangles ? 3u : mesh->topology == render::Topology::lines ? 2u : 1u;
  mesh->indices.reserve(std::size_t{per_face} * m.mNumFaces);
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != per_face) continue;  // SortByPType left one primitive type per mesh
    for (unsigned k = 0; k < per_face; ++k) mesh->indices.push_back(face.mIndices[k]);
  }
  return mesh;
}

template <typename Visit>
void walk(const aiNode& node, const Eigen::Affine3d& model_from_parent, Visit&& visit) {
  const Eigen::Affine3d model_from_node = model_from_parent * to_eigen(node.mTransformation);
  visit(node, model_from_node);
  for (unsigned i = 0; i < node.mNumChildren; ++i) walk(*node.mChildren[i], model_from_node, visit);
}

void extend(Eigen::AlignedBox3d& box, const aiMesh& mesh, const Eigen::Affine3d& model_from_mesh) {
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    const aiVector3D& v = mesh.mVertices[i];
    // Non-finite vertices (a scan's missing returns, which add_point_faces leaves out) bound nothing.
    if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))) continue;
    box.extend(model_from_mesh * Eigen::Vector3d(v.x, v.y, v.z));
  }
}

/// The rest TRS of a node transform (assimp's Decompose); the rotation normalised.
void decompose(const aiMatrix4x4& m, ModelNode& node) {
  aiVector3D scaling, position;
  aiQuaternion rotation;
  m.Decompose(scaling, rotation, position);
  node.rest_translation = Eigen::Vector3d(position.x, position.y, position.z);
  node.rest_scale = Eigen::Vector3d(scaling.x, scaling.y, scaling.z);
  const Eigen::Quaterniond q = math::from_wxyz(rotation.w, rotation.x, rotation.y, rotation.z);
  const double n = q.norm();
  node.rest_rotation = std::isfinite(n) && n > 0.0 ? Eigen::Quaterniond(q.coeffs() / n) : Eigen::Quaterniond::Identity();
}

/// Model::nodes in depth-first order; node_index maps assimp's nodes to it.
void collect_nodes(const aiNode& node, std::optional<std::size_t> parent, Model& model,
                   std::map<const aiNode*, std::size_t>& node_index) {
  const std::size_t index = model.nodes.size();
  node_index[&node] = index;
  ModelNode out;
  out.name = node.mName.C_Str();
  out.parent = parent;
  out.parent_from_node = to_eigen(node.mTransformation);
  decompose(node.mTransformation, out);
  model.nodes.push_back(std::move(out));
  for (unsigned i = 0; i < node.mNumChildren; ++i) collect_nodes(*node.mChildren[i], index, model, node_index);
}

/// assimp 0 ticks per second means "unspecified", which assimp's own viewer and most importers
/// take as 25.
double ticks_per_second(const aiAnimation& a) { return a.mTicksPerSecond > 0.0 ? a.mTicksPerSecond : 25.0; }

/// Keys of assimp (any format): linear, times in seconds. Equal times are kept as given (a
/// jump). A key earlier than the one before it is skipped, as assimp's own evaluator never
/// reaches it either (none of assimp-testmodels' animated files has one).
template <typename Key, typename Convert>
auto keys_of(const Key* keys, unsigned count, double tps, Convert&& convert) {
  anim::KeyChannel<decltype(convert(keys[0].mValue))> channel;
  channel.interpolation = anim::KeyInterpolation::linear;
  for (unsigned k = 0; k < count; ++k) {
    const double t = keys[k].mTime / tps;
    if (!channel.times_s.empty() && t < channel.times_s.back()) continue;  // out of order: dropped by assimp's own evaluator too
    channel.times_s.push_back(t);
    channel.values.push_back(convert(keys[k].mValue));
  }
  return channel;
}

void collect_animations(const aiScene& ai, const std::map<std::string, std::size_t>& node_by_name,
                        const std::filesystem::path& file, Model& model) {
  for (unsigned i = 0; i < ai.mNumAnimations; ++i) {
    const aiAnimation& a = *ai.mAnimations[i];
    ModelAnimation animation;
    animation.name = a.mName.C_Str();
    const double tps = ticks_per_second(a);
    animation.duration_s = a.mDuration / tps;
    animation.mesh_channels = a.mNumMeshChannels;
    animation.morph_channels = a.mNumMorphMeshChannels;
    for (unsigned c = 0; c < a.mNumChannels; ++c) {
      const aiNodeAnim& ch = *a.mChannels[c];
      const auto it = node_by_name.find(ch.mNodeName.C_Str());
      if (it == node_by_name.end()) {
        ++animation.unmatched_channels;
        continue;
      }
      NodeChannel channel;
      channel.node = it->second;
      auto vec = [](const aiVector3D& v) { return Eigen::Vector3d(v.x, v.y, v.z); };
      auto quat = [&](const aiQuaternion& q) {
        return math::normalized_within(math::from_wxyz(q.w, q.x, q.y, q.z), kModelUnitTolerance,
                                       SourceLoc{file.string(), 0, 0});
      };
      if (ch.mNumPositionKeys > 0) channel.translation = keys_of(ch.mPositionKeys, ch.mNumPositionKeys, tps, vec);
      if (ch.mNumRotationKeys > 0) channel.rotation = keys_of(ch.mRotationKeys, ch.mNumRotationKeys, tps, quat);
      if (ch.mNumScalingKeys > 0) channel.scale = keys_of(ch.mScalingKeys, ch.mNumScalingKeys, tps, vec);
      animation.channels.push_back(std::move(channel));
    }
    model.animations.push_back(std::move(animation));
  }
}

void collect_cameras(const aiScene& ai, const std::map<std::string, std::size_t>& node_by_name, Model& model) {
  for (unsigned i = 0; i < ai.mNumCameras; ++i) {
    const aiCamera& c = *ai.mCameras[i];
    ModelCamera camera;
    camera.name = c.mName.C_Str();
    const auto it = node_by_name.find(camera.name);
    camera.node = it == node_by_name.end() ? 0 : it->second;  // assimp: a camera without its node sits at the root
    camera.node_name = model.nodes[camera.node].name;
    // aiCamera: at mPosition, looking along mLookAt with mUp, in its node's frame.
    const Eigen::Vector3d look(c.mLookAt.x, c.mLookAt.y, c.mLookAt.z);
    const Eigen::Vector3d up(c.mUp.x, c.mUp.y, c.mUp.z);
    const Eigen::Vector3d position(c.mPosition.x, c.mPosition.y, c.mPosition.z);
    Eigen::Matrix3d node_from_camera_rotation = Eigen::Matrix3d::Identity();
    if (look.norm() > 0.0 && up.cross(look).norm() > 1e-9 * look.norm() * up.norm()) {
      // Camera-local axes: -Z along look, +Y towards up, +X = Y x Z.
      const Eigen::Vector3d z = -look.normalized();
      const Eigen::Vector3d x = up.cross(z).normalized();
      node_from_camera_rotation.col(0) = x;
      node_from_camera_rotation.col(1) = z.cross(x);
      node_from_camera_rotation.col(2) = z;
    }
    camera.node_from_camera.linear() = node_from_camera_rotation;
    camera.node_from_camera.translation() = position;
    // assimp documents mHorizontalFOV as HALF the horizontal angle, but assimp 5.2.5's glTF 2,
    // Collada and FBX importers store the FULL angle (tests/model/model_test.cpp checks glTF's
    // and Collada's); taken as the full angle. fov_y = 2 atan(tan(hfov / 2) / aspect); without an
    // aspect (0) the horizontal angle is taken as the vertical one.
    camera.aspect = c.mAspect;
    camera.fov_y_rad = c.mAspect > 0.0f ? 2.0 * std::atan(std::tan(0.5 * c.mHorizontalFOV) / c.mAspect) : c.mHorizontalFOV;
    camera.near_m = c.mClipPlaneNear;
    camera.far_m = c.mClipPlaneFar;
    camera.orthographic = c.mOrthographicWidth > 0.0f;
    model.cameras.push_back(std::move(camera));
  }
}

/// The lights assimp imported, at their nodes (ModelLight). Colour and intensity: assimp folds
/// the intensity into the colour; it is split again as intensity = the largest component, so the
/// colour keeps 1 there. Point and spot lights fall off as 1/d^2 (glTF's model): the constant,
/// linear and quadratic attenuation of Collada and FBX are not used. A spot's cones are clamped
/// to 0 <= inner < outer <= 90 degrees (assimp's Collada reader makes the outer cone up to 135
/// degrees). Area lights and lights of undefined type are skipped.
void collect_lights(const aiScene& ai, const std::map<std::string, std::size_t>& node_by_name, Model& model) {
  for (unsigned i = 0; i < ai.mNumLights; ++i) {
    const aiLight& l = *ai.mLights[i];
    ModelLight out;
    out.name = l.mName.C_Str();
    const auto it = node_by_name.find(out.name);
    out.node = it == node_by_name.end() ? 0 : it->second;
    render::Light& light = out.light;
    switch (l.mType) {
      case aiLightSource_DIRECTIONAL: light.type = render::Light::Type::directional; break;
      case aiLightSource_POINT: light.type = render::Light::Type::point; break;
      case aiLightSource_SPOT: light.type = render::Light::Type::spot; break;
      case aiLightSource_AMBIENT: light.type = render::Light::Type::ambient; break;
      default: continue;
    }
    light.position_world = Eigen::Vector3d(l.mPosition.x, l.mPosition.y, l.mPosition.z);
    const Eigen::Vector3d direction(l.mDirection.x, l.mDirection.y, l.mDirection.z);
    light.direction_world = direction.norm() > 0.0 ? direction.normalized() : Eigen::Vector3d(0.0, 0.0, -1.0);
    const aiColor3D& c = light.type == render::Light::Type::ambient ? l.mColorAmbient : l.mColorDiffuse;
    const float peak = std::max({c.r, c.g, c.b});
    if (peak > 0.0f && std::isfinite(peak)) {
      light.intensity = peak;
      light.color = Eigen::Vector3f(c.r, c.g, c.b) / peak;
    } else {
      light.intensity = 0.0f;
    }
    if (light.type == render::Light::Type::spot) {
      constexpr float kRightAngle = static_cast<float>(M_PI / 2.0);
      light.outer_cone_rad = std::clamp(std::isfinite(l.mAngleOuterCone) ? l.mAngleOuterCone : kRightAngle, 1e-3f, kRightAngle);
      light.inner_cone_rad = std::clamp(std::isfinite(l.mAngleInnerCone) ? l.mAngleInnerCone : 0.0f, 0.0f,
                                        light.outer_cone_rad * 0.999f);
    }
    model.lights.push_back(std::move(out));
  }
}

/// Nodes, animations, cameras (and, for glTF 2, the corrections) of an imported scene.
std::map<const aiNode*, std::size_t> build_structure(const aiScene& ai, bool gltf2, Model& model, const SourceLoc& loc) {
  std::map<const aiNode*, std::size_t> node_index;
  collect_nodes(*ai.mRootNode, std::nullopt, model, node_index);
  // Channels and cameras name their node. Names may repeat in a hierarchy; the first node in
  // depth-first order wins, as in assimp's own aiNode::FindNode.
  std::map<std::string, std::size_t> node_by_name;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) node_by_name.emplace(model.nodes[i].name, i);
  collect_animations(ai, node_by_name, model.file, model);
  collect_cameras(ai, node_by_name, model);
  collect_lights(ai, node_by_name, model);
  if (gltf2) apply_gltf_fixups(model, loc);
  return node_index;
}

// ---- inspect_model's steps ---------------------------------------------------------------------

/// info.meshes, one per assimp mesh, and the vertex and triangle totals.
void add_mesh_infos(const aiScene& ai, ModelInfo& info) {
  for (unsigned i = 0; i < ai.mNumMeshes; ++i) {
    const aiMesh& m = *ai.mMeshes[i];
    ModelInfo::MeshInfo mesh;
    mesh.name = m.mName.C_Str();
    mesh.vertices = m.mNumVertices;
    for (unsigned f = 0; f < m.mNumFaces; ++f) mesh.triangles += m.mFaces[f].mNumIndices == 3 ? 1u : 0u;
    mesh.material_index = m.mMaterialIndex;
    mesh.has_normals = m.HasNormals();
    mesh.has_vertex_colors = m.HasVertexColors(0);
    mesh.uv_channels = m.GetNumUVChannels();
    info.total_vertices += mesh.vertices;
    info.total_triangles += mesh.triangles;
    info.meshes.push_back(std::move(mesh));
  }
}

/// Names, base colours and texture paths of the materials, in assimp's order.
std::vector<ModelInfo::MaterialInfo> material_infos(const aiScene& ai) {
  std::vector<ModelInfo::MaterialInfo> out;
  for (unsigned i = 0; i < ai.mNumMaterials; ++i) {
    const aiMaterial& m = *ai.mMaterials[i];
    ModelInfo::MaterialInfo material;
    material.name = m.GetName().C_Str();
    material.base_color = material_of(m, nullptr).base_color;
    for (int type = aiTextureType_NONE; type <= AI_TEXTURE_TYPE_MAX; ++type) {
      const auto t = static_cast<aiTextureType>(type);
      for (unsigned k = 0; k < m.GetTextureCount(t); ++k) {
        aiString path;
        if (m.GetTexture(t, k, &path) == AI_SUCCESS) material.textures.emplace_back(path.C_Str());
      }
    }
    out.push_back(std::move(material));
  }
  return out;
}

/// The cameras as assimp reports them (glTF's are corrected by add_structure_infos).
std::vector<ModelInfo::CameraInfo> camera_infos(const aiScene& ai) {
  std::vector<ModelInfo::CameraInfo> out;
  for (unsigned i = 0; i < ai.mNumCameras; ++i) {
    const aiCamera& c = *ai.mCameras[i];
    ModelInfo::CameraInfo camera;
    camera.name = c.mName.C_Str();
    // assimp documents mHorizontalFOV as HALF the horizontal angle, but assimp 5.2.5's glTF 2
    // and Collada importers store the FULL angle (tests/model/model_test.cpp checks both files'
    // own yfov). Taken as the full angle here; glTF's fields are read from the file afterwards.
    camera.horizontal_fov_deg = c.mHorizontalFOV * 180.0 / M_PI;
    camera.aspect = c.mAspect;
    if (c.mAspect > 0.0f) {
      camera.fov_y_deg = 2.0 * std::atan(std::tan(0.5 * c.mHorizontalFOV) / c.mAspect) * 180.0 / M_PI;
    }
    camera.near_m = c.mClipPlaneNear;
    camera.far_m = c.mClipPlaneFar;
    out.push_back(std::move(camera));
  }
  return out;
}

/// directional, point, spot, ambient, area, unknown.
std::string light_type(aiLightSourceType type) {
  switch (type) {
    case aiLightSource_DIRECTIONAL: return "directional";
    case aiLightSource_POINT: return "point";
    case aiLightSource_SPOT: return "spot";
    case aiLightSource_AMBIENT: return "ambient";
    case aiLightSource_AREA: return "area";
    default: return "unknown";
  }
}

std::vector<ModelInfo::LightInfo> light_infos(const aiScene& ai) {
  std::vector<ModelInfo::LightInfo> out;
  for (unsigned i = 0; i < ai.mNumLights; ++i) {
    const aiLight& l = *ai.mLights[i];
    ModelInfo::LightInfo light;
    light.name = l.mName.C_Str();
    light.type = light_type(l.mType);
    out.push_back(std::move(light));
  }
  return out;
}

/// The animations as assimp counts them; their modes are filled in by add_structure_infos.
std::vector<ModelInfo::AnimationInfo> animation_infos(const aiScene& ai) {
  std::vector<ModelInfo::AnimationInfo> out;
  for (unsigned i = 0; i < ai.mNumAnimations; ++i) {
    const aiAnimation& a = *ai.mAnimations[i];
    ModelInfo::AnimationInfo animation;
    animation.name = a.mName.C_Str();
    animation.ticks_per_second = a.mTicksPerSecond;
    // assimp measures in ticks; 0 ticks per second means "unspecified", which assimp's own
    // viewer and most importers take as 25.
    const double tps = a.mTicksPerSecond > 0.0 ? a.mTicksPerSecond : 25.0;
    animation.duration_s = a.mDuration / tps;
    animation.channels = a.mNumChannels;
    animation.mesh_channels = a.mNumMeshChannels;
    animation.morph_channels = a.mNumMorphMeshChannels;
    out.push_back(std::move(animation));
  }
  return out;
}

/// "linear 5, step 1": the node channel properties of `animation` counted by mode, modes in
/// alphabetical order.
std::string interpolation_summary(const ModelAnimation& animation) {
  std::map<std::string_view, int> modes;
  for (const NodeChannel& c : animation.channels) {
    if (c.translation) ++modes[anim::to_string(c.translation->interpolation)];
    if (c.rotation) ++modes[anim::to_string(c.rotation->interpolation)];
    if (c.scale) ++modes[anim::to_string(c.scale->interpolation)];
  }
  std::string out;
  for (const auto& [mode, count] : modes) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", mode, count);
  return out;
}

/// The structure as load_model builds it (glTF cameras and sampler modes from the file itself):
/// the corrections, glTF's camera fields and every animation's interpolation modes.
void add_structure_infos(const aiScene& ai, bool gltf2, const SourceLoc& loc, ModelInfo& info) {
  Model structure;
  structure.file = info.file;
  build_structure(ai, gltf2, structure, loc);
  info.corrections = structure.corrections;
  if (gltf2) {
    for (std::size_t i = 0; i < info.cameras.size() && i < structure.cameras.size(); ++i) {
      ModelInfo::CameraInfo& camera = info.cameras[i];
      const ModelCamera& fixed = structure.cameras[i];
      camera.name = fixed.name;
      camera.aspect = fixed.aspect;
      camera.fov_y_deg = fixed.fov_y_rad * 180.0 / M_PI;
      camera.horizontal_fov_deg = fixed.aspect > 0.0 ? 2.0 * std::atan(std::tan(0.5 * fixed.fov_y_rad) * fixed.aspect) * 180.0 / M_PI : 0.0;
      camera.near_m = fixed.near_m;
      camera.far_m = fixed.far_m;
    }
  }
  if (gltf2) {
    // The lights as the file names them (assimp names them after their nodes).
    info.lights.clear();
    for (const ModelLight& l : structure.lights) {
      const render::Light::Type t = l.light.type;
      info.lights.push_back({l.name, t == render::Light::Type::directional ? "directional"
                                     : t == render::Light::Type::point     ? "point"
                                                                           : "spot"});
    }
  }
  for (std::size_t i = 0; i < info.animations.size() && i < structure.animations.size(); ++i) {
    info.animations[i].interpolation = interpolation_summary(structure.animations[i]);
  }
}

}  // namespace

void set_import_log(ImportLog log) { import_log() = std::move(log); }

void set_import_limits(const ImportLimits& limits) { limits_in_force() = limits; }
const ImportLimits& import_limits() { return limits_in_force(); }

bool has_model_extension(const std::filesystem::path& file) {
  const std::string ext = lower(file.extension().string());
  return !ext.empty() && Assimp::Importer().IsExtensionSupported(ext);
}

std::optional<std::size_t> find_animation(const Model& model, std::string_view name) {
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    if (model.animations[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> find_camera(const Model& model, std::string_view name) {
  for (std::size_t i = 0; i < model.cameras.size(); ++i) {
    if (model.cameras[i].name == name) return i;
  }
  for (std::size_t i = 0; i < model.cameras.size(); ++i) {
    if (model.cameras[i].node_name == name) return i;
  }
  return std::nullopt;
}

std::shared_ptr<const Model> load_model_structure(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const SourceLoc loc{file.string(), 0, 0};
  const Imported imported = import(importer, file, flags, loc);
  auto model = std::make_shared<Model>();
  model->file = file;
  build_structure(*imported.scene, imported.gltf2, *model, loc);
  return model;
}

std::shared_ptr<const Model> load_model(const std::filesystem::path& file, const SourceLoc& loc) {
  Assimp::Importer importer;
  detail::configure_draw_import(importer);
  const Imported imported = import(importer, file, detail::kDrawImportFlags, loc);
  const aiScene* ai = imported.scene;

  auto model = std::make_shared<Model>();
  model->file = file;
  const std::map<const aiNode*, std::size_t> node_index = build_structure(*ai, imported.gltf2, *model, loc);
  std::vector<std::shared_ptr<const render::Mesh>> meshes(ai->mNumMeshes);
  std::vector<render::Material> materials(ai->mNumMaterials);
  TextureLoader textures(*ai, file, model->warnings);
  for (unsigned i = 0; i < ai->mNumMaterials; ++i) materials[i] = material_of(*ai->mMaterials[i], &textures);
  for (unsigned i = 0; i < ai->mNumMeshes; ++i) {
    constexpr unsigned kDrawn = aiPrimitiveType_TRIANGLE | aiPrimitiveType_LINE | aiPrimitiveType_POINT;
    if (ai->mMeshes[i]->mPrimitiveTypes & kDrawn) meshes[i] = mesh_of(*ai->mMeshes[i]);
  }
  walk(*ai->mRootNode, Eigen::Affine3d::Identity(),
       [&](const aiNode& node, const Eigen::Affine3d& model_from_node) {
         for (unsigned k = 0; k < node.mNumMeshes; ++k) {
           const unsigned index = node.mMeshes[k];
           if (index >= meshes.size() || !meshes[index] || meshes[index]->indices.empty()) continue;
           const aiMesh& source = *ai->mMeshes[index];
           ModelPart part;
           part.mesh = meshes[index];
           part.model_from_mesh = model_from_node;
           part.node = node_index.at(&node);
           if (source.mMaterialIndex < materials.size()) part.material = materials[source.mMaterialIndex];
           extend(model->bounds, source, model_from_node);
           model->parts.push_back(std::move(part));
         }
       });
  if (model->parts.empty() && model->cameras.empty()) {
    throw InputError(loc, fmt::format("model file '{}' holds nothing to draw (no triangles, lines or points)", file.string()));
  }
  return model;
}

ModelInfo inspect_model(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const SourceLoc loc{file.string(), 0, 0};
  const Imported imported = import(importer, file, flags, loc);
  const aiScene* ai = imported.scene;

  ModelInfo info;
  info.file = file;
  info.format = importer_name(importer);
  add_mesh_infos(*ai, info);
  info.materials = material_infos(*ai);
  info.embedded_textures = ai->mNumTextures;
  info.cameras = camera_infos(*ai);
  info.lights = light_infos(*ai);
  info.animations = animation_infos(*ai);
  add_structure_infos(*ai, imported.gltf2, loc, info);
  walk(*ai->mRootNode, Eigen::Affine3d::Identity(),
       [&](const aiNode& node, const Eigen::Affine3d& model_from_node) {
         ++info.nodes;
         for (unsigned k = 0; k < node.mNumMeshes; ++k) {
           if (node.mMeshes[k] < ai->mNumMeshes) extend(info.bounds, *ai->mMeshes[node.mMeshes[k]], model_from_node);
         }
       });
  return info;
}

}  // namespace quatcam::model
