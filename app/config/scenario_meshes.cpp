#include "app/config/scenario_meshes.hpp"

#include <filesystem>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "app/config/asset_paths.hpp"
#include "app/config/scenario_io.hpp"
#include "physics/input_error.hpp"
#include "physics/mesh_io.hpp"

namespace ptnav::app {

std::vector<TriangleMesh> load_scenario_meshes(const Scenario& sc, const std::string& scenario_file) {
  std::vector<TriangleMesh> out;
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
    const auto* m = std::get_if<MeshObstacle>(&sc.obstacles[i]);
    if (!m) continue;
    const std::string field = fmt::format("obstacles[{}].mesh.file", i);
    TriangleMesh mesh;
    try {
      mesh = physics::load_mesh(resolve_scenario_file(m->file, scenario_file, field), field);
    } catch (const physics::InputError& e) {
      // Name the scenario file and the line that refers to the mesh, as every scenario error does.
      namespace fs = std::filesystem;
      std::error_code ec;
      const bool directory = fs::is_directory(m->file, ec) ||
                             (!scenario_file.empty() && fs::is_directory(fs::path(scenario_file).parent_path() / m->file, ec));
      throw LoadError(scenario_file, scenario_field_line(scenario_file, field), field,
                      fmt::format("'{}': {}", m->file, directory ? "is a directory, not a mesh file" : e.reason()));
    }
    const Eigen::Matrix3d R = Eigen::AngleAxisd(m->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (Eigen::Vector3d& v : mesh.vertices) v = m->position + R * (m->scale * v);  // file frame -> W
    out.push_back(std::move(mesh));
  }
  return out;
}

}  // namespace ptnav::app
