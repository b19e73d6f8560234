#pragma once
// Ground footprints of obstacles: the rule behind "no goal inside an obstacle" (validate()) and
// the editor's "no obstacle on the running robot".
#include <Eigen/Core>

#include "core/scenario/scenario.hpp"

namespace ptnav {

// Boxes whose bottom is above this height [m] are overhead and do not block a goal or the robot.
inline constexpr double kGoalClearHeight = 0.45;

// True when the point p (x, y in W [m]), grown by `margin` [m], touches the ground footprint of
// the obstacle. Meshes have no extent known to core: only their origin counts.
bool footprint_contains(const Obstacle& obstacle, const Eigen::Vector2d& p, double margin);

}  // namespace ptnav
