#include "app/config/scenario_checks.hpp"

#include <fmt/format.h>

#include "app/config/scenario_io.hpp"
#include "app/config/scenario_meshes.hpp"
#include "core/navigation/clearance.hpp"

namespace ptnav::app {
namespace {

// The first box or cylinder the robot at p would touch: its index, or -1; *gap is its clearance.
int touching_obstacle(const Scenario& scenario, const MappingParams& mapping, const Eigen::Vector2d& p, double* gap) {
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const Obstacle& o = scenario.obstacles[i];
    if (std::holds_alternative<MeshObstacle>(o)) continue;
    if (const auto* b = std::get_if<BoxObstacle>(&o); b && b->center.z() - 0.5 * b->size.z() > mapping.body_height) continue;
    Scenario one;
    one.obstacles = {o};
    const double c = clearance(make_clearance_model(one), p);
    if (c < mapping.robot_radius) {
      *gap = c;
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::string kind_name(const Obstacle& o) {
  if (std::holds_alternative<BoxObstacle>(o)) return "box";
  if (std::holds_alternative<CylinderObstacle>(o)) return "cylinder";
  return "mesh";
}

}  // namespace

void check_scenario_ready(const Scenario& scenario, const std::string& scenario_file, const MappingParams& mapping) {
  // Every mesh loads (throws LoadError with the scenario file and line).
  (void)load_scenario_meshes(scenario, scenario_file);
  // The start and the goals are clear of the boxes and cylinders.
  auto check = [&](const std::string& field, const std::string& what, const Eigen::Vector2d& p) {
    double gap = 0.0;
    const int i = touching_obstacle(scenario, mapping, p, &gap);
    if (i < 0) return;
    const std::string obstacle = fmt::format("obstacles[{}]", i);
    const int line = scenario_field_line(scenario_file, obstacle);
    throw LoadError(scenario_file, scenario_field_line(scenario_file, field), field,
                    fmt::format("the {} is in collision with {} (the {}{}): {:.2f} m from it, the robot needs "
                                "{:.2f} m (mapping.robot_radius); move one of them",
                                what, obstacle, kind_name(scenario.obstacles[static_cast<std::size_t>(i)]),
                                line > 0 ? fmt::format(" on line {}", line) : "", gap, mapping.robot_radius));
  };
  check("robot.start", "start", scenario.robot.start.head<2>());
  for (std::size_t g = 0; g < scenario.goals.size(); ++g) {
    check(fmt::format("goals[{}]", g), "goal", scenario.goals[g].position);
  }
}

}  // namespace ptnav::app
