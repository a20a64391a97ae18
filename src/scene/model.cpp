#include "scene/model.h"

#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

namespace quatcam::scene {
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

/// Imports with `flags`; the importer owns the scene. Throws InputError as documented.
const aiScene* import(Assimp::Importer& importer, const std::filesystem::path& file,
                      unsigned flags, const SourceLoc& loc) {
  check_readable(file, loc);
  const std::string ext = lower(file.extension().string());
  if (ext.empty() || !importer.IsExtensionSupported(ext)) {
    throw InputError(loc, fmt::format("unsupported model format '{}' of '{}' (assimp {} reads "
                                      "none such; see `assimp listext`)",
                                      ext.empty() ? "(no extension)" : ext, file.string(), "5.2"));
  }
  const aiScene* scene = importer.ReadFile(file.string(), flags);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "the file holds no complete scene";
    throw InputError(loc, fmt::format("assimp cannot load '{}': {}", file.string(), why));
  }
  return scene;
}

Eigen::Vector3f color_of(const aiColor4D& c) { return {c.r, c.g, c.b}; }

render::Material material_of(const aiMaterial& m) {
  render::Material out;
  aiColor4D color;
  // glTF's base colour factor first, then the classic diffuse colour. Both are linear factors.
  if (m.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS) {
    out.base_color = color_of(color);
  } else if (m.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
    out.base_color = color_of(color);
  }
  float value = 0.0f;
  if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, value) == AI_SUCCESS) {
    out.roughness = value;
  } else if (m.Get(AI_MATKEY_SHININESS, value) == AI_SUCCESS && value > 0.0f) {
    // Blinn-Phong exponent n to roughness r: the inverse of n = 2 / r^4 - 2 in mesh.frag.
    out.roughness = std::pow(2.0f / (value + 2.0f), 0.25f);
  }
  if (m.Get(AI_MATKEY_METALLIC_FACTOR, value) == AI_SUCCESS) out.metallic = value;
  int shading = 0;
  if (m.Get(AI_MATKEY_SHADING_MODEL, shading) == AI_SUCCESS && shading == aiShadingMode_Unlit) {
    out.unlit = true;
  }
  return out;
}

std::shared_ptr<render::Mesh> mesh_of(const aiMesh& m) {
  auto mesh = std::make_shared<render::Mesh>();
  mesh->name = m.mName.C_Str();
  mesh->positions.reserve(m.mNumVertices);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    mesh->positions.emplace_back(m.mVertices[i].x, m.mVertices[i].y, m.mVertices[i].z);
  }
  mesh->normals.reserve(m.mNumVertices);
  for (unsigned i = 0; i < m.mNumVertices; ++i) {
    Eigen::Vector3f n(m.mNormals[i].x, m.mNormals[i].y, m.mNormals[i].z);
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
  mesh->indices.reserve(3u * m.mNumFaces);
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines: SortByPType removed them already
    for (unsigned k = 0; k < 3; ++k) mesh->indices.push_back(face.mIndices[k]);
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
    box.extend(model_from_mesh * Eigen::Vector3d(v.x, v.y, v.z));
  }
}

}  // namespace

std::shared_ptr<const Model> load_model(const std::filesystem::path& file, const SourceLoc& loc) {
  Assimp::Importer importer;
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 80.0f);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                         aiProcess_ValidateDataStructure | aiProcess_FindInvalidData;
  const aiScene* ai = import(importer, file, flags, loc);

  auto model = std::make_shared<Model>();
  model->file = file;
  std::vector<std::shared_ptr<const render::Mesh>> meshes(ai->mNumMeshes);
  std::vector<render::Material> materials(ai->mNumMaterials);
  for (unsigned i = 0; i < ai->mNumMaterials; ++i) materials[i] = material_of(*ai->mMaterials[i]);
  for (unsigned i = 0; i < ai->mNumMeshes; ++i) {
    if (ai->mMeshes[i]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) meshes[i] = mesh_of(*ai->mMeshes[i]);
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
           if (source.mMaterialIndex < materials.size()) part.material = materials[source.mMaterialIndex];
           extend(model->bounds, source, model_from_node);
           model->parts.push_back(std::move(part));
         }
       });
  if (model->parts.empty()) {
    throw InputError(loc, fmt::format("model file '{}' holds no triangles to draw", file.string()));
  }
  return model;
}

ModelInfo inspect_model(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  const SourceLoc loc{file.string(), 0, 0};
  const aiScene* ai = import(importer, file, flags, loc);

  ModelInfo info;
  info.file = file;
  if (const int index = importer.GetPropertyInteger("importerIndex", -1); index >= 0) {
    if (const aiImporterDesc* desc = importer.GetImporterInfo(static_cast<std::size_t>(index)))
      info.format = desc->mName;
  }
  for (unsigned i = 0; i < ai->mNumMeshes; ++i) {
    const aiMesh& m = *ai->mMeshes[i];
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
  for (unsigned i = 0; i < ai->mNumMaterials; ++i) {
    const aiMaterial& m = *ai->mMaterials[i];
    ModelInfo::MaterialInfo material;
    material.name = m.GetName().C_Str();
    material.base_color = material_of(m).base_color;
    for (int type = aiTextureType_NONE; type <= AI_TEXTURE_TYPE_MAX; ++type) {
      const auto t = static_cast<aiTextureType>(type);
      for (unsigned k = 0; k < m.GetTextureCount(t); ++k) {
        aiString path;
        if (m.GetTexture(t, k, &path) == AI_SUCCESS) material.textures.emplace_back(path.C_Str());
      }
    }
    info.materials.push_back(std::move(material));
  }
  info.embedded_textures = ai->mNumTextures;
  for (unsigned i = 0; i < ai->mNumCameras; ++i) {
    const aiCamera& c = *ai->mCameras[i];
    ModelInfo::CameraInfo camera;
    camera.name = c.mName.C_Str();
    // assimp documents mHorizontalFOV as HALF the horizontal angle, but assimp 5.2.5's glTF 2
    // and Collada importers store the FULL angle (tests/scene/model_test.cpp checks both files'
    // own yfov). Taken as the full angle here; issue-5 work corrects per format.
    camera.horizontal_fov_deg = c.mHorizontalFOV * 180.0 / M_PI;
    camera.aspect = c.mAspect;
    if (c.mAspect > 0.0f) {
      camera.fov_y_deg = 2.0 * std::atan(std::tan(0.5 * c.mHorizontalFOV) / c.mAspect) * 180.0 / M_PI;
    }
    camera.near_m = c.mClipPlaneNear;
    camera.far_m = c.mClipPlaneFar;
    info.cameras.push_back(std::move(camera));
  }
  for (unsigned i = 0; i < ai->mNumLights; ++i) {
    const aiLight& l = *ai->mLights[i];
    ModelInfo::LightInfo light;
    light.name = l.mName.C_Str();
    switch (l.mType) {
      case aiLightSource_DIRECTIONAL: light.type = "directional"; break;
      case aiLightSource_POINT: light.type = "point"; break;
      case aiLightSource_SPOT: light.type = "spot"; break;
      case aiLightSource_AMBIENT: light.type = "ambient"; break;
      case aiLightSource_AREA: light.type = "area"; break;
      default: light.type = "unknown"; break;
    }
    info.lights.push_back(std::move(light));
  }
  for (unsigned i = 0; i < ai->mNumAnimations; ++i) {
    const aiAnimation& a = *ai->mAnimations[i];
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
    info.animations.push_back(std::move(animation));
  }
  walk(*ai->mRootNode, Eigen::Affine3d::Identity(),
       [&](const aiNode& node, const Eigen::Affine3d& model_from_node) {
         ++info.nodes;
         for (unsigned k = 0; k < node.mNumMeshes; ++k) {
           if (node.mMeshes[k] < ai->mNumMeshes) extend(info.bounds, *ai->mMeshes[node.mMeshes[k]], model_from_node);
         }
       });
  return info;
}

}  // namespace quatcam::scene
