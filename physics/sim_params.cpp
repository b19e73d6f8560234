#include "physics/sim_params.hpp"

// validate_sim_params lives apart from simulation.cpp (Bullet), so the config reader (and its fuzz
// targets) can check simulation parameters without compiling or linking the physics engine.
namespace ptnav::physics {

std::string validate_sim_params(const SimParams& p) {
  if (!(p.physics.step_s > 0.0 && p.physics.step_s <= 0.01)) return "physics.step_s: must be in (0, 0.01]";
  if (p.physics.solver_iterations < 1) return "physics.solver_iterations: must be >= 1";
  if (!(p.physics.friction >= 0.0 && p.physics.friction <= 10.0)) return "physics.friction: must be in [0, 10]";
  if (!(p.physics.restitution >= 0.0 && p.physics.restitution <= 1.0)) return "physics.restitution: must be in [0, 1]";
  if (!(p.physics.gravity >= 0.0)) return "physics.gravity: must be >= 0";
  if (!(p.physics.fallen_tilt_rad > 0.0)) return "physics.fallen_tilt_rad: must be positive";
  if (!(p.limits.vx_max > 0.0)) return "limits.vx_max: must be positive";
  if (!(p.limits.vy_max > 0.0)) return "limits.vy_max: must be positive";
  if (!(p.limits.wz_max > 0.0)) return "limits.wz_max: must be positive";
  if (!(p.limits.accel_max > 0.0)) return "limits.accel_max: must be positive";
  if (!(p.limits.yaw_accel_max > 0.0)) return "limits.yaw_accel_max: must be positive";
  if (!(p.gait.body_height > 0.1 && p.gait.body_height < 0.38)) return "gait.body_height: must be in (0.1, 0.38)";
  if (!(p.gait.stand_up_speed > 0.0)) return "gait.stand_up_speed: must be positive";
  if (!(p.gait.period_s > 0.05)) return "gait.period_s: must exceed 0.05";
  if (!(p.gait.duty > 0.2 && p.gait.duty < 0.95)) return "gait.duty: must be in (0.2, 0.95)";
  if (!(p.gait.swing_height >= 0.0)) return "gait.swing_height: must be >= 0";
  if (!(p.gait.mu > 0.0)) return "gait.mu: must be positive";
  if (!(p.gait.torque_max > 0.0)) return "gait.torque_max: must be positive";
  if (!(p.gait.joint_speed_max > 0.0)) return "gait.joint_speed_max: must be positive";
  if (p.lidar.beams < 1) return "lidar.beams: must be >= 1";
  if (p.lidar.samples_per_rev < 1) return "lidar.samples_per_rev: must be >= 1";
  if (!(p.lidar.rate_hz > 0.0)) return "lidar.rate_hz: must be positive";
  if (p.lidar.threads < 1 || p.lidar.threads > 2) return "lidar.threads: must be 1 or 2";
  if (!(p.lidar.range_min >= 0.0 && p.lidar.range_max > p.lidar.range_min)) return "lidar.range_max: must exceed range_min >= 0";
  if (!(p.lidar.fov_up_deg >= p.lidar.fov_down_deg)) return "lidar.fov_up_deg: must be >= fov_down_deg";
  if (!(p.noise.position_stddev >= 0.0) || !(p.noise.yaw_stddev >= 0.0) || !(p.noise.velocity_stddev >= 0.0) ||
      !(p.noise.drift_stddev >= 0.0)) {
    return "noise: standard deviations must be >= 0";
  }
  return {};
}

}  // namespace ptnav::physics
