#pragma once
// A closed-loop simulator of the nonlinear model (3) (not of the linearised (4)): the reactive
// controller runs at params.control_rate_hz and its body twist is held over each step and
// integrated exactly (integrate_twist), with disturbances as pose jumps at given times.
#include <vector>

#include <Eigen/Core>

#include "core/control/polar_model.hpp"
#include "core/control/reactive_controller.hpp"
#include "core/control/reactive_params.hpp"

namespace ptnav {

// A disturbance: the pose jumps by (dx, dy) in W and dyaw at the first tick with t >= time_s.
struct PoseJump {
  double time_s{0.0};  // [s]
  double dx{0.0};      // [m], world frame
  double dy{0.0};      // [m], world frame
  double dyaw{0.0};    // [rad]
  bool operator==(const PoseJump&) const = default;
};

// One closed-loop run.
struct ClosedLoopSetup {
  Pose2 start;                                        // initial pose in W
  Eigen::Vector2d target_W{Eigen::Vector2d::Zero()};  // the (local) target [m]
  double T{4.0};                                      // prescribed time, set at t0 = 0 [s]
  double duration_s{10.0};                            // simulated time [s]
  std::vector<PoseJump> disturbances;                 // applied in time order
  bool end_on_arrival{false};                         // end at the first tick in kStopped (r < r_stop)
  bool operator==(const ClosedLoopSetup&) const = default;
};

// The state and command at one tick t_k = k h. The command is held over [t_k, t_k + h).
struct ClosedLoopSample {
  double t{0.0};       // [s]
  Pose2 pose;          // pose at t_k (after a disturbance due at t_k)
  ReactiveOutput out;  // the controller's tick at t_k
};

// The time series of a run: samples at t = 0, h, …, duration_s (the last command is not applied),
// or up to the arrival tick with end_on_arrival.
struct ClosedLoopResult {
  std::vector<ClosedLoopSample> samples;  // one per tick
  ReactiveState final_state;              // controller state after the run (counters)
  double h{0.002};                        // control period [s]
};

// Runs the controller on the nonlinear model (3) for setup.duration_s. Precondition:
// params.control_rate_hz > 0 and setup.duration_s >= 0 (throws std::invalid_argument otherwise).
ClosedLoopResult simulate_closed_loop(const ReactiveParams& params, const ClosedLoopSetup& setup);

}  // namespace ptnav
