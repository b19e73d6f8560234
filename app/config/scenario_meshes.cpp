#include "app/config/scenario_meshes.hpp"

#include <filesystem>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "physics/mesh_io.hpp"

namespace ptnav::app {

std::vector<TriangleMesh> load_scenario_meshes(const Scenario& sc, const std::string& scenario_file) {
  std::vector<TriangleMesh> out;
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
    const auto* m = std::get_if<MeshObstacle>(&sc.obstacles[i]);
    if (!m) continue;
    std::filesystem::path file(m->file);
    if (file.is_relative()) {
      const auto root = std::filesystem::path(PTNAV_SOURCE_DIR) / file;
      file = std::filesystem::exists(root) ? root : std::filesystem::path(scenario_file).parent_path() / file;
    }
    const physics::TriangleMesh mesh = physics::load_mesh(file.string(), fmt::format("obstacles[{}].mesh.file", i));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(m->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    TriangleMesh w;
    w.vertices.reserve(mesh.vertices.size());
    for (const Eigen::Vector3f& v : mesh.vertices) w.vertices.push_back(m->position + R * (m->scale * v.cast<double>()));
    w.indices = mesh.triangles;
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace ptnav::app
