#pragma once
// Models imported with assimp: triangle meshes with their node transforms and materials, and a
// summary of everything assimp found in a file (for `quatcam info`).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/key_channel.h"
#include "base/error.h"
#include "render/draw_list.h"

namespace quatcam::model {

/// One mesh of a model placed by its node: model_from_mesh is the product of the node
/// transforms from the root down, at rest (no animation; see model/node_animation.h).
struct ModelPart {
  std::shared_ptr<const render::Mesh> mesh;
  Eigen::Affine3d model_from_mesh = Eigen::Affine3d::Identity();
  render::Material material;
  std::size_t node = 0;  ///< index into Model::nodes of the node that holds the mesh
};

/// A node of the model's hierarchy as assimp imported it. Model::nodes is in depth-first order
/// from the root (index 0), children in the file's order, so a parent comes before its children.
struct ModelNode {
  std::string name;
  std::optional<std::size_t> parent;  ///< index into Model::nodes; none for the root
  Eigen::Affine3d parent_from_node = Eigen::Affine3d::Identity();  ///< rest local transform
  /// parent_from_node split as T R S (assimp's Decompose), used for the channels an animation
  /// does not key. rest_rotation is unit (Eigen stores coeffs() as x, y, z, w).
  Eigen::Vector3d rest_translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rest_rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rest_scale = Eigen::Vector3d::Ones();
};

/// What one animation does to one node (key channels: anim/key_channel.h, sampled by
/// anim::sample). A property without keys keeps the node's rest value.
struct NodeChannel {
  std::size_t node = 0;  ///< index into Model::nodes
  std::optional<anim::KeyChannel<Eigen::Vector3d>> translation;
  std::optional<anim::KeyChannel<Eigen::Quaterniond>> rotation;
  std::optional<anim::KeyChannel<Eigen::Vector3d>> scale;
};

/// One animation of a model: node channels (rigid node motion, which children follow).
/// Vertex (mesh) and morph-target channels are counted but not played: an animation with no
/// node channel cannot be chosen (the scene reports it).
struct ModelAnimation {
  std::string name;     ///< may be empty (then chosen by index)
  double duration_s = 0.0;
  std::vector<NodeChannel> channels;
  unsigned mesh_channels = 0;
  unsigned morph_channels = 0;
  /// Node channels assimp saw but that name no node of the hierarchy (skipped; counted).
  unsigned unmatched_channels = 0;
};

/// A camera stored in a model. It sits at its node: model_from_camera = model_from_node *
/// node_from_camera, in the OpenGL camera frame (looks along -Z, +Y up).
struct ModelCamera {
  std::string name;       ///< glTF: the camera's own name, else assimp's (its node's) name
  std::string node_name;  ///< Model::nodes[node].name
  std::size_t node = 0;   ///< index into Model::nodes
  Eigen::Isometry3d node_from_camera = Eigen::Isometry3d::Identity();
  double fov_y_rad = 0.0;  ///< vertical field of view (full angle)
  double aspect = 0.0;     ///< width / height as stored; 0 when the file gives none
  double near_m = 0.1;
  std::optional<double> far_m;  ///< none: the file gives no far plane (glTF infinite projection)
  bool orthographic = false;    ///< orthographic cameras are listed but cannot be used
};

/// A light stored in a model (glTF's KHR_lights_punctual, Collada's <light>, FBX's lights, as
/// assimp imports them; docs/lighting.md). It sits at its node: `light` holds its position and
/// direction in the NODE's frame (position_world and direction_world name the node frame here),
/// which the scene maps to the world with the node's transform at each time. Colour and
/// intensity are the file's (glTF: candela for point and spot lights, lux for directional ones,
/// taken as quatcam's intensity as they are).
struct ModelLight {
  std::string name;      ///< glTF: the light's own name, else assimp's (its node's) name
  std::size_t node = 0;  ///< index into Model::nodes
  render::Light light;
};

/// A field that quatcam reads itself because assimp 5.2.5 gets it wrong, with both values.
struct ModelCorrection {
  std::string what;       ///< e.g. "camera 'main_cam' fov_y"
  std::string assimp;     ///< what assimp reported
  std::string corrected;  ///< what the file says
};

struct Model {
  std::filesystem::path file;
  std::vector<ModelPart> parts;
  Eigen::AlignedBox3d bounds;  ///< of all parts at rest, in the model frame
  std::vector<ModelNode> nodes;
  std::vector<ModelAnimation> animations;
  std::vector<ModelCamera> cameras;
  /// Directional, point, spot and ambient lights (area lights are not drawn and not listed).
  std::vector<ModelLight> lights;
  std::vector<ModelCorrection> corrections;  ///< empty for files assimp reads right
  /// The textures that load_model could not use, one line each without a prefix, e.g. "model
  /// 'a.obj', material 'skin': texture 'skin.png' cannot be read: no such file". Each such
  /// material is drawn as a magenta and black checker; callers print the lines (or, strict,
  /// refuse the model).
  std::vector<std::string> warnings;
};

/// The index of the animation called `name` in model.animations, or nullopt.
std::optional<std::size_t> find_animation(const Model& model, std::string_view name);
/// The index of the camera called `name` (ModelCamera::name, else its node's name), or nullopt.
std::optional<std::size_t> find_camera(const Model& model, std::string_view name);

/// Whether assimp has a reader for files with `file`'s extension (case-insensitive); false for
/// none. Tells a model file from a scene, figure or pose file where a command takes one kind only.
bool has_model_extension(const std::filesystem::path& file);

/// Receives assimp's messages while a model file is read, one line at a time: its logger's
/// warnings and errors, and whatever its importers print on stdout or stderr themselves (which
/// is captured, so nothing foreign reaches the terminal).
using ImportLog = std::function<void(const std::filesystem::path& file, const std::string& line)>;

/// Where assimp's messages go from now on; none by default (dropped). `quatcam --verbose` sets
/// one that prints them on stderr. Not thread-safe: set it before files are read.
void set_import_log(ImportLog log);

/// The limits on one imported model file (docs/reliability.md "Hostile models"), so that a file
/// declaring more data than memory holds is refused with an InputError, not killed for memory.
struct ImportLimits {
  /// Address space assimp may take while it reads one file, beyond what the process uses when
  /// the import starts (RLIMIT_AS is lowered to that for the import, never above the hard
  /// limit already set, e.g. by `ulimit -v`). Default 4 GiB.
  unsigned long long import_bytes = 4ull << 30;
  /// Summed over the file's meshes after import, checked before quatcam copies any of them:
  /// vertices (40 bytes each in a render::Mesh) and triangles. Defaults 50 and 100 million.
  unsigned long long vertices = 50'000'000;
  unsigned long long triangles = 100'000'000;
};

/// The limits every import from now on obeys (the defaults above until set). Not thread-safe:
/// set them before files are read.
void set_import_limits(const ImportLimits& limits);
/// The limits in force.
const ImportLimits& import_limits();

/// Imports a model file with assimp: triangulated, normals computed where the file has none
/// (smooth up to 80 degrees between faces), tangents computed where it has texture coordinates,
/// points and lines dropped. Materials use the glTF BRDF (docs/materials.md); their textures
/// are read (embedded, or files relative to `file`) and decoded once per file; one that is
/// missing or cannot be decoded is replaced by a magenta and black checker and named in
/// Model::warnings. assimp chooses its reader
/// by the extension, else by the content; the glTF fix-ups apply to what its glTF 2 reader read.
/// `loc` is where the scene names the file. Throws InputError for a missing or unreadable file,
/// one no reader of assimp takes, a file assimp rejects (its message passed on), one beyond the
/// import_limits (naming the limit) or one with neither triangles nor cameras (a cameras-only
/// file loads, with no parts).
std::shared_ptr<const Model> load_model(const std::filesystem::path& file, const SourceLoc& loc);

/// What assimp found in a model file.
struct ModelInfo {
  struct MeshInfo {
    std::string name;
    unsigned vertices = 0;
    unsigned triangles = 0;
    unsigned material_index = 0;
    bool has_normals = false;
    bool has_vertex_colors = false;
    unsigned uv_channels = 0;
  };
  struct MaterialInfo {
    std::string name;
    Eigen::Vector3f base_color{1.0f, 1.0f, 1.0f};  ///< linear RGB factor as stored
    std::vector<std::string> textures;              ///< paths of referenced textures
  };
  struct CameraInfo {
    std::string name;
    double fov_y_deg = 0.0;  ///< vertical field of view; 0 when the aspect is unknown
    double horizontal_fov_deg = 0.0;
    double aspect = 0.0;
    double near_m = 0.0;
    std::optional<double> far_m;  ///< none: the file gives no far plane (glTF infinite projection)
  };
  struct LightInfo {
    std::string name;
    std::string type;  ///< directional, point, spot, ambient, area, unknown
  };
  struct AnimationInfo {
    std::string name;
    double duration_s = 0.0;
    double ticks_per_second = 0.0;
    unsigned channels = 0;        ///< node channels
    unsigned mesh_channels = 0;   ///< vertex animation channels
    unsigned morph_channels = 0;  ///< morph target channels
    /// Node channel properties by interpolation mode, e.g. "linear 5, step 1" (glTF: the
    /// file's modes, which assimp 5.2.5 drops; other formats: linear).
    std::string interpolation;
  };
  std::filesystem::path file;
  std::string format;  ///< assimp's importer description
  std::vector<MeshInfo> meshes;
  std::vector<MaterialInfo> materials;
  unsigned embedded_textures = 0;
  std::vector<CameraInfo> cameras;
  std::vector<LightInfo> lights;
  std::vector<AnimationInfo> animations;
  unsigned nodes = 0;
  unsigned long long total_vertices = 0;
  unsigned long long total_triangles = 0;
  Eigen::AlignedBox3d bounds;  ///< of all meshes placed by their nodes; empty without meshes
  std::vector<ModelCorrection> corrections;  ///< fields read from the file instead of assimp
};

/// Inspects a model file. Throws InputError as load_model does (except for a file without
/// triangles, which inspect reports as it is).
ModelInfo inspect_model(const std::filesystem::path& file);

/// The structure of a model (nodes, animations with their interpolation modes, cameras with
/// corrected fields, corrections) without the requirement of triangles; for `quatcam info`.
/// Throws InputError as load_model does.
std::shared_ptr<const Model> load_model_structure(const std::filesystem::path& file);

}  // namespace quatcam::model
