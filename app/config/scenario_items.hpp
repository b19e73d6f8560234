#pragma once
// The readers of one scenario list item, as written in the YAML lists (`[x, y]` or `[x, y, yaw]`
// for a goal, `{box: {...}}` for an obstacle …), for the editor: the same code and rules as the
// file reader (app/config/scenario_io.cpp), the same LoadErrors; `where` is the field path used
// in errors. They check types and keys; validate() (core) checks the values.
#include <string>

#include "app/config/yaml_io.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

Goal parse_goal_item(const YAML::Node& node, const std::string& file, const std::string& where);
Obstacle parse_obstacle_item(const YAML::Node& node, const std::string& file, const std::string& where);
TerrainFeature parse_terrain_item(const YAML::Node& node, const std::string& file, const std::string& where);
Disturbance parse_disturbance_item(const YAML::Node& node, const std::string& file, const std::string& where);

}  // namespace ptnav::app
