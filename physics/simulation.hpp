#pragma once
// The simulated A1 in a scenario world, on Bullet's btMultiBody: the navigator's simulation backend.
//
//   Simulation sim(scenario, params, seed, paths);   // builds the world and the robot, standing
//   sim.set_command(0.5, 0.0, 0.2);                  // body-frame (v_x, v_y, omega_z), clamped
//   sim.step(0.002);                                  // advances in fixed physics steps
//   const RobotState& s = sim.state();                // ground truth (+ noisy estimate)
//   if (auto scan = sim.lidar_scan()) { ... }         // the newest LiDAR revolution, once
//
// Deterministic: single-threaded, fixed step; the same scenario, parameters and seed give
// bit-identical trajectories. Not thread-safe; one thread drives one Simulation.
// Frames: W world (z up), B trunk link frame (x forward, y left). Units SI, angles in radians.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/mapping/lidar_scan.hpp"
#include "core/scenario/scenario.hpp"
#include "physics/leg_kinematics.hpp"
#include "physics/robot_model.hpp"
#include "physics/sim_params.hpp"

namespace ptnav::physics {

// Where the simulation finds its files.
struct SimPaths {
  std::string urdf_file;      // the robot (e.g. <source>/assets/a1/a1.urdf)
  std::string scenario_file;  // where the scenario came from, named in errors; may be empty
  // Maps a mesh file named in the scenario (and the field naming it, for errors) to the file to
  // load; throws InputError when there is none. The app passes its one resolver
  // (app/config/asset_paths.hpp); empty: names are used as given.
  std::function<std::string(const std::string& file, const std::string& field)> resolve_mesh;
};

// The base state as a (possibly noisy) estimator would report it.
struct BaseEstimate {
  Eigen::Vector3d position{0.0, 0.0, 0.0};  // trunk origin in W [m]
  double yaw{0.0};                          // heading [rad]
  Eigen::Vector3d v_B{0.0, 0.0, 0.0};       // linear velocity in B [m/s]
  Eigen::Vector3d w_B{0.0, 0.0, 0.0};       // angular velocity in B [rad/s]
};

// Everything observable about the robot after a step.
struct RobotState {
  double time{0.0};                                        // simulated time since construction [s]
  Eigen::Vector3d p_WB{0.0, 0.0, 0.0};                     // trunk origin in W [m] (ground truth)
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()}; // trunk orientation
  Eigen::Vector3d v_WB{0.0, 0.0, 0.0};                     // trunk origin velocity in W [m/s]
  Eigen::Vector3d w_WB{0.0, 0.0, 0.0};                     // angular velocity in W [rad/s]
  Eigen::Vector3d v_B{0.0, 0.0, 0.0};                      // linear velocity in B [m/s]
  Eigen::Vector3d w_B{0.0, 0.0, 0.0};                      // angular velocity in B [rad/s]
  double roll{0.0};                                        // Z-Y-X Euler angles [rad]
  double pitch{0.0};
  double yaw{0.0};
  std::array<double, kJoints> q{};                         // joint angles, SDK order [rad]
  std::array<double, kJoints> qd{};                        // joint speeds [rad/s]
  std::array<double, kJoints> tau{};                       // applied joint torques [N m]
  std::array<bool, kLegs> foot_contact{};                  // FR, FL, RR, RL touch something
  std::array<Eigen::Vector3d, kLegs> foot_W{};             // foot centres in W [m]
  bool fallen{false};                                      // tilt beyond the limit or trunk on the ground (latched)
  bool obstacle_contact{false};                            // some robot link touches an obstacle now
  long collisions{0};                                      // robot-obstacle contact onsets (per link), total
  bool trotting{false};                                    // the gait runs (false: standing)
  bool standing_up{false};                                 // still rising to the nominal height (commands wait)
  Eigen::Vector3d command{0.0, 0.0, 0.0};                  // the command in force, after clamping
  long commands_clamped{0};                                // set_command calls that were clamped
  long commands_rejected{0};                               // set_command calls rejected (non-finite)
  long torque_saturations{0};                              // motor limit hits (joint-steps)
  BaseEstimate estimate;                                   // ground truth plus the noise model
};

// What set_command did with its arguments.
enum class CommandStatus { kAccepted, kClamped, kRejected };

class Simulation final {
 public:
  // Builds the world from `scenario` and places the A1 standing at scenario.robot.start.
  // Throws InputError for a missing/bad URDF or mesh (naming file and field) and
  // std::invalid_argument for an invalid scenario or parameters.
  Simulation(const Scenario& scenario, const SimParams& params, std::uint64_t seed, const SimPaths& paths);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Sets the body-frame command. Non-finite values are rejected (the previous command stays) and
  // counted; values beyond CommandLimits are clamped and counted.
  CommandStatus set_command(double vx, double vy, double wz);
  // Advances by dt (>= 0) in fixed physics steps; a remainder below one step carries over.
  void step(double dt);
  // The state after the last step.
  const RobotState& state() const;
  // Simulated time [s].
  double time() const;
  // The newest LiDAR revolution taken during step() since the last call, if any (LiDAR enabled).
  // Its sequence is the revolution's number on the schedule (1 for the first); ranges, beams and
  // samples_per_rev are filled; points are computed in float (as the ray cast) and stored exactly.
  std::optional<LidarScan> lidar_scan();
  // Takes a scan now, whatever the schedule (also when the LiDAR is disabled); sequence 0.
  LidarScan scan_now() const;
  // Casts one ray against the world (not the robot); distance to the first hit or +inf.
  double cast_ray(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const;

  // Obstacles during a run (scenario edits), applied between two steps. Each obstacle has a
  // handle: the scenario's obstacles get 0 .. n-1 at construction, add_obstacle() the next free
  // one. Each call changes the physics world and the LiDAR's ray world together. A body added
  // where the robot stands pushes it (the caller keeps obstacles off the robot).
  // Adds a static obstacle body; returns its handle. Throws std::invalid_argument for an invalid
  // obstacle (non-finite or non-positive sizes) and InputError for a mesh that cannot be loaded.
  int add_obstacle(const Obstacle& obstacle);
  // Moves obstacle `handle` to `obstacle`'s placement (same shape and size: only the pose is
  // read). Throws std::invalid_argument for an unknown handle.
  void move_obstacle(int handle, const Obstacle& obstacle);
  // Removes obstacle `handle`. Throws std::invalid_argument for an unknown handle.
  void remove_obstacle(int handle);
  // Handles of the obstacles in the world now, ascending.
  std::vector<int> obstacle_handles() const;

  // The robot description (link tree, visual meshes) and the world poses of its links now.
  const RobotModel& model() const;
  const LegGeometry& legs() const;
  std::vector<Eigen::Isometry3d> link_transforms() const;
  const SimParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ptnav::physics
