#pragma once
// The A1 locomotion controller: stand and trot on body-frame (v_x, v_y, omega_z) commands.
//
// - Gait: a trot (diagonal pairs FR+RL and FL+RR), fixed period and duty, from GaitParams.
// - Stance: a force-based balance controller. A desired trunk wrench from PD laws on the trunk's
//   position/velocity and attitude (level laterally, pitched with the ground plane fitted through
//   the feet) is distributed over the stance feet by regularised least squares, clipped to the
//   friction cone, and mapped to joint torques by tau = -J^T f.
// - Swing: Raibert foot placement with velocity feedback, a smooth lift/lower trajectory, tracked by
//   Cartesian PD through J^T.
// - Every torque is clipped to the motor limits (torque and speed).
// Only joint torques come out: the trunk moves by contact forces alone.
//
// Frames: W world (z up), B trunk link frame. Pure maths, no Bullet; never throws in update().
#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "physics/leg_kinematics.hpp"
#include "physics/sim_params.hpp"

namespace ptnav::physics {

// What the controller reads each tick (ground truth from the simulation).
struct ControllerInput {
  Eigen::Vector3d p_WB{0.0, 0.0, 0.0};                     // trunk origin in W [m]
  Eigen::Matrix3d R_WB{Eigen::Matrix3d::Identity()};       // trunk orientation
  Eigen::Vector3d v_WB{0.0, 0.0, 0.0};                     // trunk origin velocity in W [m/s]
  Eigen::Vector3d w_WB{0.0, 0.0, 0.0};                     // trunk angular velocity in W [rad/s]
  std::array<double, kJoints> q{};                         // joint angles, SDK order [rad]
  std::array<double, kJoints> qd{};                        // joint speeds [rad/s]
  std::array<bool, kLegs> contact{};                       // foot touches something
};

// Lumped rigid-body data of the whole robot in the nominal stance, for the balance controller.
struct BodyInertia {
  double mass{12.78};                                       // total mass [kg]
  Eigen::Vector3d com_B{0.0, 0.0, 0.0};                     // whole-robot COM in B [m]
  Eigen::Matrix3d inertia_B{Eigen::Matrix3d::Identity()};   // about that COM, B axes [kg m^2]
};

// Phase of each leg this tick.
enum class LegPhase { kStance, kSwing };

// The controller's mutable state and its outputs.
class TrotController final {
 public:
  TrotController(const GaitParams& gait, const CommandLimits& limits, const LegGeometry& legs,
                 const BodyInertia& body, double gravity);

  // Resets to standing at the current pose (feet where they are).
  void reset(const ControllerInput& in);
  // Sets the (already clamped, finite) body-frame command target.
  void set_command(const Eigen::Vector3d& cmd) { cmd_target_ = cmd; }
  // Advances by dt and returns joint torques (SDK order) [N m].
  std::array<double, kJoints> update(const ControllerInput& in, double dt);

  bool trotting() const { return trotting_; }                       // false while standing
  bool standing_up() const { return height_ref_ < gait_.body_height; }  // still rising to the nominal height
  const std::array<LegPhase, kLegs>& phases() const { return phase_; }  // this tick's leg phases
  const Eigen::Vector3d& command_reference() const { return cmd_ref_; } // ramped command being tracked
  long torque_saturations() const { return torque_saturations_; }   // torque or speed limit hits, total
  const std::array<Eigen::Vector3d, kLegs>& foot_targets_W() const { return foot_target_W_; }  // swing targets

 private:
  void fit_ground(const ControllerInput& in);
  GaitParams gait_;
  CommandLimits limits_;
  LegGeometry legs_;
  BodyInertia body_;
  double gravity_;

  Eigen::Vector3d cmd_target_{0.0, 0.0, 0.0};
  Eigen::Vector3d cmd_ref_{0.0, 0.0, 0.0};
  bool trotting_{false};
  bool stop_requested_{false};
  double phase_clock_{0.0};       // gait phase in [0, 1)
  double yaw_des_{0.0};
  Eigen::Vector2d p_des_xy_{0.0, 0.0};
  std::array<LegPhase, kLegs> phase_{};
  std::array<Eigen::Vector3d, kLegs> anchor_W_{};     // last stance position of each foot
  std::array<Eigen::Vector3d, kLegs> liftoff_W_{};    // swing start
  std::array<Eigen::Vector3d, kLegs> foot_target_W_{};
  std::array<Eigen::Vector3d, kLegs> f_prev_{};
  Eigen::Vector3d ground_{0.0, 0.0, 0.0};             // plane z = a + b x + c y: (a, b, c)
  double height_ref_{0.3};                            // trunk height reference, rising to body_height [m]
  long torque_saturations_{0};
};

// Whole-robot mass, COM and inertia for the joint angles q (SDK order) of an A1 model.
BodyInertia compute_body_inertia(const RobotModel& model, const LegGeometry& legs, const std::array<double, kJoints>& q);

}  // namespace ptnav::physics
