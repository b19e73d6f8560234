#pragma once
// Ground-truth clearance of a point from a scenario's obstacles, in the plane: the distance from
// (x, y) to the nearest obstacle footprint (boxes as rotated rectangles, cylinders as discs,
// meshes as the discs the caller measured from their vertices). Used for the run report's
// `min_clearance` and the kinematic backend's collision check, independently of the planner's
// maps (so the report does not grade the planner with its own ruler). Obstacles whose bottom is
// above `max_z` (e.g. a tree crown) are ignored.
#include <vector>

#include <Eigen/Core>

#include "core/scenario/scenario.hpp"

namespace ptnav {

// A disc footprint (e.g. of a mesh obstacle's vertices below the robot's height).
struct FootprintDisc {
  Eigen::Vector2d center{0, 0};  // [m]
  double radius{0.0};            // [m]
};

// The obstacle footprints of a scenario, built once.
struct ClearanceModel {
  struct Rect {
    Eigen::Vector2d center{0, 0};
    Eigen::Vector2d half{0, 0};
    double yaw{0.0};
  };
  std::vector<Rect> rects;             // boxes
  std::vector<FootprintDisc> discs;    // cylinders and meshes
};

// Builds the model; `mesh_discs[i]` is the footprint of the i-th mesh obstacle in scenario order
// (missing entries: that mesh is ignored).
ClearanceModel make_clearance_model(const Scenario& scenario, const std::vector<FootprintDisc>& mesh_discs = {});

// Distance from p to the nearest footprint (0 inside one); +inf without obstacles [m].
double clearance(const ClearanceModel& model, const Eigen::Vector2d& p);

}  // namespace ptnav
