#pragma once
// The rules every command applies to a scenario before anything moves (`scenario check`, `plan`,
// `run`): beyond the file's own validity (load_scenario), its meshes load, and the robot's start
// and every goal lie clear of the obstacles. One function, so `check` never says "ok" for a file
// that `plan` or `run` then refuse.
#include <string>

#include "core/mapping/mapping_params.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// Throws LoadError naming `scenario_file`, the line and the field when a mesh does not load
// (missing, a directory, not a mesh) or when the start or a goal is within `mapping.robot_radius`
// of a box or cylinder whose bottom is below `mapping.body_height` (naming that obstacle and its
// line). Mesh obstacles are checked for loading only, not for placement.
void check_scenario_ready(const Scenario& scenario, const std::string& scenario_file, const MappingParams& mapping);

}  // namespace ptnav::app
