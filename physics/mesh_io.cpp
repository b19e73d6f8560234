#include "physics/mesh_io.hpp"

#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "physics/input_error.hpp"

namespace ptnav::physics {
namespace {

// Appends the meshes of `node` and its children with the accumulated transform.
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh* out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);  // float -> double: exact
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out->indices.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, out);
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const std::string& field) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, field, "no such mesh file");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw InputError(path, field, std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), &mesh);
  if (mesh.indices.empty()) throw InputError(path, field, "mesh has no triangles");
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (!v.allFinite()) throw InputError(path, field, "mesh has a non-finite vertex");
  }
  return mesh;
}

}  // namespace ptnav::physics
