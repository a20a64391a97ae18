#pragma once
// Models imported with assimp: triangle meshes with their node transforms and materials, and a
// summary of everything assimp found in a file (for `quatcam info`).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "math/error.h"
#include "render/draw_list.h"

namespace quatcam::scene {

/// One mesh of a model placed by its node: model_from_mesh is the product of the node
/// transforms from the root down.
struct ModelPart {
  std::shared_ptr<const render::Mesh> mesh;
  Eigen::Affine3d model_from_mesh = Eigen::Affine3d::Identity();
  render::Material material;
};

struct Model {
  std::filesystem::path file;
  std::vector<ModelPart> parts;
  Eigen::AlignedBox3d bounds;  ///< of all parts, in the model frame
};

/// Imports a model file with assimp: triangulated, normals computed where the file has none
/// (smooth up to 80 degrees between faces), points and lines dropped. `loc` is where the scene
/// names the file. Throws InputError for a missing or unreadable file, an extension assimp does
/// not read, a file assimp rejects (its message passed on) or one without triangles.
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
    double far_m = 0.0;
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
};

/// Inspects a model file. Throws InputError as load_model does (except for a file without
/// triangles, which inspect reports as it is).
ModelInfo inspect_model(const std::filesystem::path& file);

}  // namespace quatcam::scene
