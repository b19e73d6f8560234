#pragma once
// The robot backend: what the navigator reads from a robot and sends to it. The simulated A1
// (app/backends/sim/sim_backend.hpp, over physics/) and the ideal kinematic robot (app/backends/kinematic/kinematic_backend.hpp)
// implement it today; a live A1 over the UDP high-level protocol (Unitree's high-level UDP protocol) can implement it
// later without touching the navigator.
//
// What only some backends offer is an optional capability: an interface of its own that a backend
// hands out through a RobotBackend virtual (nullptr: not offered), so callers never cast. Today:
// ArticulatedRobot (link poses and the robot model, for drawing the legs) and Supervisable (the
// operator's gate and the link's health, operator_gate.hpp).
//
// Frames: W is the world frame (x forward, y left, z up), B the trunk (x forward, y left, z up).
// X_WB is the trunk pose in W; v_WB_W its linear velocity in W; the body-frame planar twist is
// what the locomotion controller takes (v_x, v_y in B, omega CCW about z).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "app/backends/operator_gate.hpp"
#include "core/mapping/lidar_scan.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::physics {
struct RobotModel;  // physics/robot_model.hpp
}  // namespace ptnav::physics

namespace ptnav::app {

// What a backend can do; the navigator adapts to it (e.g. no LiDAR -> only the exact map).
struct BackendCapabilities {
  bool has_lidar{false};               // state().scan is filled at the sensor's rate
  bool has_ground_truth_map{false};    // the scenario geometry is the true world (simulation)
  bool simulated{false};               // time advances only when the navigator calls advance()
  bool has_contacts{false};            // collisions with obstacles are detected and reported
  std::string name;                    // for logs and the report ("sim-a1", "kinematic", "a1-udp")
  bool operator==(const BackendCapabilities&) const = default;
};

// A body-frame velocity command for the locomotion controller.
struct VelocityCommand {
  double v_x{0.0};    // forward [m/s]
  double v_y{0.0};    // leftward [m/s]
  double omega{0.0};  // yaw rate, CCW positive [rad/s]
  bool operator==(const VelocityCommand&) const = default;
};

// The robot state a backend reports (ground truth in simulation, the estimate on hardware).
struct BackendState {
  double time{0.0};                                          // backend clock [s] since the run started
  Eigen::Vector3d p_WB{0, 0, 0};                             // trunk position in W [m]
  Eigen::Quaterniond R_WB{Eigen::Quaterniond::Identity()};   // trunk orientation in W
  Eigen::Vector3d v_WB_W{0, 0, 0};                           // trunk linear velocity in W [m/s]
  Eigen::Vector3d w_WB_W{0, 0, 0};                           // trunk angular velocity in W [rad/s]
  std::vector<bool> foot_contacts;                           // per foot (FR, FL, RR, RL) touching the ground
  int obstacle_contacts{0};                                  // robot links touching an obstacle right now
  std::int64_t collision_events{0};                          // new robot–obstacle contacts since the run started
  bool fallen{false};                                        // trunk tilted beyond the threshold or on the ground
  std::string fault;                                         // backend-side fault in words ("" = none)
  LidarScan scan;                                            // the latest sweep in W, backend clock (if has_lidar)

  double yaw() const;                 // heading of B's x axis in W, CCW [rad]
  Eigen::Vector2d position2() const { return p_WB.head<2>(); }  // (x, y) in W [m]
};

// The pose of one robot link in W (drawing the robot).
struct LinkPose {
  std::string name;                                        // the link's name (entity name under world/a1)
  Eigen::Vector3d p_W{0, 0, 0};                            // link origin in W [m]
  Eigen::Quaterniond R_W{Eigen::Quaterniond::Identity()};  // link orientation in W
};

// Capability: a robot whose links can be drawn (the simulated A1). Same thread rules as the backend.
class ArticulatedRobot {
 public:
  virtual ~ArticulatedRobot() = default;
  // The pose of every link of robot_model() in W at the backend's current state.
  virtual std::vector<LinkPose> link_poses() const = 0;
  // The robot's description (links and their visuals); lives as long as the backend.
  virtual const physics::RobotModel& robot_model() const = 0;
};

// Capability: a world whose obstacles can change during a run (the simulation; scenario edits,
// app/nav/live_world.hpp). Same thread rules as the backend: called between two advance() calls.
class EditableWorld {
 public:
  virtual ~EditableWorld() = default;
  // Makes the world's obstacles `obstacles`, named by `ids` (same length, unique). The first call
  // names the obstacles the world was built with (they must be the scenario's, in order); later
  // calls remove the bodies of ids no longer listed, add new ids, and move (or rebuild, when the
  // shape changed) those whose value changed. Returns the number of bodies changed. Throws
  // std::invalid_argument for mismatched lengths or an invalid obstacle.
  virtual int set_obstacles(const std::vector<Obstacle>& obstacles, const std::vector<std::string>& ids) = 0;
};

// The interface. Not thread-safe: the navigator's control thread is its only user.
class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  // What this backend can do.
  virtual BackendCapabilities capabilities() const = 0;
  // The current state (after the last advance()).
  virtual const BackendState& state() const = 0;
  // Sets the command held until the next call. The caller guarantees finite values (the
  // navigator checks; see Navigator). A backend may clamp to its limits.
  virtual void send(const VelocityCommand& command) = 0;
  // Lets dt_s of robot time pass under the current command: a simulation integrates it; a live
  // robot blocks until the next state arrives (about dt_s later). Never throws; trouble shows in
  // state().fault / fallen.
  virtual void advance(double dt_s) = 0;
  // Brings the robot to a safe stop (zero command, stand). Called on every fault path.
  virtual void stop() { send(VelocityCommand{}); }

  // Optional capabilities (nullptr: this backend does not offer it); owned by the backend.
  // Link poses and the robot model for drawing the robot.
  virtual const ArticulatedRobot* articulated() const { return nullptr; }
  // Obstacles that can change during the run.
  virtual EditableWorld* editable_world() { return nullptr; }
  // The operator's gate and the link's health (operator_gate.hpp), for the supervision page.
  virtual Supervisable* supervisable() { return nullptr; }
};

}  // namespace ptnav::app
