#pragma once
// An indexed triangle mesh: the one mesh type. physics::load_mesh reads a file (OBJ/STL/glTF via
// assimp) into it in the file's own frame; app places a scenario's meshes in the world frame W
// (position, yaw, scale: app/config/scenario_meshes.hpp) before core rasterises them into the maps
// (core never reads files). Vertices are double; assimp's float positions convert
// exactly, and converting back to float for Bullet gives the same numbers again.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace ptnav {

// Triangles in one frame (the file's, or W once placed) [m]; triangle k has corners
// vertices[indices[k](0..2)], counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // corner positions [m]
  std::vector<Eigen::Vector3i> indices;   // one row of three vertex indices per triangle
  bool operator==(const TriangleMesh&) const = default;
};

// Calls visit(p) for points covering every triangle of `mesh` on a barycentric grid whose spacing
// along the two edges from the first corner is at most `step` [m] (corners and edges included).
template <class Visit>
void for_each_surface_sample(const TriangleMesh& mesh, double step, Visit&& visit) {
  for (const Eigen::Vector3i& tri : mesh.indices) {
    const Eigen::Vector3d& a = mesh.vertices.at(static_cast<std::size_t>(tri(0)));
    const Eigen::Vector3d& b = mesh.vertices.at(static_cast<std::size_t>(tri(1)));
    const Eigen::Vector3d& c = mesh.vertices.at(static_cast<std::size_t>(tri(2)));
    const int n = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm(), (c - a).norm()) / step)));
    for (int u = 0; u <= n; ++u) {
      for (int v = 0; u + v <= n; ++v) {
        visit(Eigen::Vector3d(a + (b - a) * (static_cast<double>(u) / n) + (c - a) * (static_cast<double>(v) / n)));
      }
    }
  }
}

}  // namespace ptnav
