#include "app/config/scenario_meshes.hpp"

#include <filesystem>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "app/config/scenario_io.hpp"
#include "physics/input_error.hpp"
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
    const std::string field = fmt::format("obstacles[{}].mesh.file", i);
    physics::TriangleMesh mesh;
    try {
      mesh = physics::load_mesh(file.string(), field);
    } catch (const physics::InputError& e) {
      // Name the scenario file and the line that refers to the mesh, as every scenario error does.
      const std::string reason = std::filesystem::is_directory(file) ? "is a directory, not a mesh file" : e.reason();
      throw LoadError(scenario_file, scenario_field_line(scenario_file, field), field,
                      fmt::format("'{}': {}", m->file, reason));
    }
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
