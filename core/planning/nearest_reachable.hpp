#pragma once
// Where to head for when the goal is cut off on a sensed map (app/nav/planner_adapter.cpp): the
// free cell reachable from the start, through 8-connected free cells as grid_reachable() walks
// them (core/planning/planner.hpp), that lies nearest to the goal. A live map's far side is
// seen least well — a plank's far ramp is shadowed by the plank's own end for a LiDAR on the floor
// behind it, and side-face returns there read as steps — so a goal that looks cut off from afar may
// be reachable once the robot has come closer and seen more.
#include <optional>

#include <Eigen/Core>

#include "core/planning/planning_map.hpp"

namespace ptnav {

// The centre of the reachable free cell nearest to `goal` (Euclidean), the start's own cell when
// nothing reachable is nearer; nullopt when the start's cell is not free or lies outside the map.
std::optional<Eigen::Vector2d> nearest_reachable(const PlanningMap& map, const Eigen::Vector2d& start,
                                                 const Eigen::Vector2d& goal);

}  // namespace ptnav
