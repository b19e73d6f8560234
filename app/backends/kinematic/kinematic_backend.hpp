#pragma once
// The ideal-robot backend: the planar body follows the commanded body twist through a first-order
// lag (the locomotion controller's tracking), kicks change its velocity by impulse / mass and
// drags accelerate it while they last; collisions are footprint overlaps with the scenario's
// obstacles (core/navigation/clearance.hpp). No LiDAR (exact map only), no falls. It is what the
// navigator runs on when the Bullet A1 is not wanted (--backend kinematic): fast, and the
// reference that separates planner/controller behaviour from legged dynamics.
#include "app/backends/backend.hpp"
#include "app/backends/kinematic/kinematic_params.hpp"
#include "core/navigation/clearance.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

class KinematicBackend final : public RobotBackend {
 public:
  KinematicBackend(const Scenario& scenario, const KinematicBackendParams& params, ClearanceModel clearance);
  BackendCapabilities capabilities() const override;
  const BackendState& state() const override { return state_; }
  void send(const VelocityCommand& command) override { command_ = command; }
  void advance(double dt_s) override;

 private:
  const Scenario& scenario_;
  KinematicBackendParams params_;
  ClearanceModel clearance_;
  BackendState state_;
  VelocityCommand command_;
  Eigen::Vector3d twist_B_{0, 0, 0};   // actual (v_x, v_y, omega) in B
  Eigen::Vector2d push_v_W_{0, 0};     // velocity from disturbances, decaying with the lag [m/s]
  double yaw_{0.0};
  bool in_contact_{false};
};

}  // namespace ptnav::app
