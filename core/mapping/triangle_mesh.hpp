#pragma once
// A triangle soup already placed in the world frame W: how mesh obstacles reach core. Loading the
// file (OBJ/STL/glTF via assimp) and applying the scenario's position/yaw/scale happen in app or
// physics (STYLE.md §2); core only rasterises the triangles.
#include <vector>

#include <Eigen/Core>

namespace ptnav {

// Triangles in W [m]; triangle k has corners vertices[indices[k](0..2)].
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // corner positions in W [m]
  std::vector<Eigen::Vector3i> indices;   // one row of three vertex indices per triangle
  bool operator==(const TriangleMesh&) const = default;
};

}  // namespace ptnav
