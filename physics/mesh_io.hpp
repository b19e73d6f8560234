#pragma once
// Triangle meshes from files (OBJ, STL, glTF/GLB and whatever else assimp reads).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace ptnav::physics {

// An indexed triangle mesh in its file's own frame, metres.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;   // positions
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside
  bool operator==(const TriangleMesh&) const = default;
};

// Loads every mesh of a file, node transforms applied, into one mesh. Throws InputError naming
// the file and `field` (the place that referenced it) when it is missing, unreadable or empty.
TriangleMesh load_mesh(const std::string& path, const std::string& field);

}  // namespace ptnav::physics
