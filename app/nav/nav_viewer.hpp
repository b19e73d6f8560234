#pragma once
// What the navigator shows while it runs. An interface so that the loop does not depend on the
// viewer; app/viz/rerun_nav_viewer.hpp implements it over the Rerun recording API (app/rerun/).
// Called from the control thread only.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/backends/backend.hpp"
#include "app/nav/nav_ports.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// One viewer frame of the control loop.
struct NavFrame {
  double t{0.0};                    // sim time [s]
  std::int64_t step{0};             // control tick
  const BackendState* state{nullptr};
  VelocityCommand command;          // as sent
  ControlDiag diag;                 // r, delta, …
  NavTarget target;               // the active local target
  Eigen::Vector2d goal_W{0, 0};     // the active goal
  // PT vector field on a grid around the robot: arrow origins and world-frame velocities.
  std::vector<Eigen::Vector2d> field_origins;
  std::vector<Eigen::Vector2d> field_vectors;
};

class NavViewer {
 public:
  virtual ~NavViewer() = default;
  // The static world: scenario geometry and terrain, goals, the layout.
  virtual void begin(const Scenario& scenario) = 0;
  // One frame of the loop (robot, target, field, time series).
  virtual void frame(const NavFrame& frame) = 0;
  // A new plan (kinodynamic path + optimised trajectory coloured by speed) at time t.
  virtual void plan(double t, const HighLevelResult& result) = 0;
  // Map visuals (occupied voxels) at time t.
  virtual void map(double t, const HighLevelResult& result) = 0;
  // A line of the event log; level "info" | "warn" | "error".
  virtual void event(double t, const std::string& level, const std::string& text) = 0;
  // Flush everything (end of run).
  virtual void finish() = 0;
};

}  // namespace ptnav::app
