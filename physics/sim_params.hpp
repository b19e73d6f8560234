#pragma once
// Tunables of the simulated A1: physics engine, trot controller, command limits, LiDAR and the
// state-noise model. Plain values (CONTRIBUTING.md H4); app/config/app_config.hpp lists them for YAML and --set.
// Sources of defaults are cited per field (the A1 model's own sources: assets/a1/README.md).
#include <string>

namespace ptnav::physics {

// The Bullet world.
struct PhysicsParams {
  double step_s{0.001};          // fixed physics step [s]; 1 kHz like motion_imitation
  int solver_iterations{10};     // sequential-impulse iterations per step (motion_imitation uses 30; 10 suffice here)
  double friction{0.8};          // Coulomb friction of ground, terrain and obstacles; robot links are 1.0 and
                                 // Bullet multiplies the two, so this is the effective foot friction
                                 // (MuJoCo Menagerie foot friction 0.8)
  double restitution{0.0};       // coefficient of restitution of the world (robot links are 1.0, product)
  double gravity{9.81};          // [m/s^2], along -z
  double fallen_tilt_rad{0.8};   // `fallen` when |roll| or |pitch| exceeds this [rad] (or the trunk touches ground)
  bool operator==(const PhysicsParams&) const = default;
};

// Body-frame command limits. Commands beyond them are clamped and counted (issue 4).
// Inside the envelope measured on flat ground (physics/NOTES.md: forward tracked to 3 m/s, sideways
// to 0.7 m/s, yaw to 3 rad/s) with margin; Go1's documented trot range is vx -1.1..1.5, vy +-1.0,
// yaw +-4, and the A1 spec sheet says up to 3.3 m/s.
struct CommandLimits {
  double vx_max{1.5};         // |v_x| [m/s]
  double vy_max{0.5};         // |v_y| [m/s]
  double wz_max{2.0};         // |omega_z| [rad/s]
  double accel_max{2.0};      // the controller ramps its reference by at most this [m/s^2]
  double yaw_accel_max{4.0};  // [rad/s^2]
  bool operator==(const CommandLimits&) const = default;
};

// The trot and its stance (force) and swing (Cartesian PD) controllers.
struct GaitParams {
  double body_height{0.30};    // trunk origin above the ground under the feet [m] (legged_control and
                               // fast_and_efficient use 0.3)
  double stand_up_speed{0.15}; // rate at which the height reference rises to body_height when standing up [m/s]
  double period_s{0.36};       // trot period [s] (unitree_guide 0.45, fast_and_efficient 0.5)
  double duty{0.5};            // stance fraction of the period (unitree_guide, fast_and_efficient 0.5)
  double swing_height{0.08};   // foot apex above the lift-off/touch-down line [m] (unitree_guide 0.08)
  double raibert_gain{0.12};   // foot placement feedback on hip velocity error [s]
  double mu{0.5};              // friction coefficient the force distribution assumes
  double kp_xy{25.0};          // trunk horizontal position gain [1/s^2]
  double kd_xy{12.0};          // trunk horizontal velocity gain [1/s]
  double kp_z{150.0};          // trunk height gain [1/s^2]
  double kd_z{25.0};           // [1/s]
  double kp_rot{250.0};        // trunk attitude gain [1/s^2]
  double kd_rot{35.0};         // [1/s]
  double kp_swing{500.0};      // swing foot Cartesian stiffness [N/m] (unitree_guide 400)
  double kd_swing{12.0};       // swing foot damping [N s/m] (unitree_guide 10)
  double torque_max{33.5};     // motor torque limit [N m] (unitree_ros, assets/a1/README.md)
  double joint_speed_max{21.0};// motor speed limit [rad/s]: no torque further along beyond it (unitree_ros, assets/a1/README.md)
  bool operator==(const GaitParams&) const = default;
};

// A spinning multi-beam LiDAR on top of the trunk (defaults like a 16-beam unit at 10 Hz).
struct LidarParams {
  bool enabled{true};           // scan at all
  int beams{16};                // vertical channels
  double fov_up_deg{15.0};      // highest beam elevation [deg] (VLP-16: +-15)
  double fov_down_deg{-15.0};   // lowest beam elevation [deg]
  int samples_per_rev{360};     // azimuth samples per revolution (1 deg)
  double rate_hz{10.0};         // revolutions per second
  double range_min{0.1};        // returns closer than this are dropped [m]
  double range_max{30.0};       // rays end here [m]
  double mount_x{0.0};          // sensor origin in the trunk frame [m]
  double mount_y{0.0};
  double mount_z{0.12};
  // Rays meet the terrain's heightfield through our grid walk (physics/heightfield_ray.hpp: the
  // same hits as Bullet's heightfield ray test, bit for bit, several times cheaper); false: Bullet's.
  bool terrain_ray_walk{true};
  // Threads a scan's rays are cast on (1 or 2): the second casts half of them against its own copy
  // of the LiDAR's world. Every ray is independent, so the scan is the same bit for bit either way.
  int threads{2};
  bool operator==(const LidarParams&) const = default;
};

// Optional noise and drift on the reported (estimated) base state; the ground truth is always exact.
struct NoiseParams {
  bool enabled{false};              // add noise to RobotState::estimate
  double position_stddev{0.0};      // white noise on x, y, z [m]
  double yaw_stddev{0.0};           // white noise on yaw [rad]
  double velocity_stddev{0.0};      // white noise on the body-frame twist [m/s, rad/s]
  double drift_stddev{0.0};         // random-walk drift of x, y [m/sqrt(s)]
  bool operator==(const NoiseParams&) const = default;
};

// Everything the simulation takes.
struct SimParams {
  PhysicsParams physics;   // the engine
  CommandLimits limits;    // command clamping
  GaitParams gait;         // the controller
  LidarParams lidar;       // the sensor
  NoiseParams noise;       // the state estimate
  bool start_crouched{false};  // spawn crouched (trunk 0.12 m up, legs folded) and stand up, instead of standing
  bool operator==(const SimParams&) const = default;
};

// Checks value ranges; empty when valid, else "field: reason" (field relative to SimParams, e.g. "gait.duty").
std::string validate_sim_params(const SimParams& params);

}  // namespace ptnav::physics
