#pragma once
// The reactive planner's tick (Section III-B): from the robot pose and the local target to a body
// twist, every 1/control_rate_hz seconds. Params by const&, the per-target state passed explicitly
// (CONTRIBUTING.md H3); no allocation, never throws.
//
// One tick: (r, delta) from the pose (3) -> delta hysteresis near ±pi -> law: PT (7) discretised
// with the integrated gain on [t0, t0 + T), the CLF (9) after T (or throughout for the CLF
// baseline) -> allocation (6) -> one common scale factor for the limits -> finite check.
//
// Decisions (core/DESIGN.md D1–D5):
// - omega is CCW positive; (3) reads delta_dot = ... - omega (see polar_model.hpp).
// - Discretisation: the exact solution of (4) under (7) over one step (pt_law_step), so the
//   sampled loop neither overshoots nor diverges near T, with no gain cap.
// - r < r_stop: zero command and delta control frozen (phase kStopped); resumes above 2 r_stop.
// - delta = ±pi: within delta_hysteresis of ±pi the side last used is kept (the unwrapped delta,
//   up to ±(pi + band)), so noise across the wrap does not flip the turning direction. The omni
//   model then walks backwards toward a target behind, as the paper's (6) does.
// - Limits: after (6), v_x, v_y, omega are scaled by one common factor s in (0, 1], which keeps
//   the direction of the field. If that makes T unreachable the law keeps running (its step
//   fraction reaches 1 at T, i.e. "go now" at the limit) and switches to (9) at T; the output
//   reports saturation, the scale and the predicted arrival slip. Nothing throws.
#include <cstdint>

#include <Eigen/Core>

#include "core/control/polar_model.hpp"
#include "core/control/reactive_params.hpp"

namespace ptnav {

// What produced a tick's command.
enum class ReactivePhase {
  kIdle,      // no target set: zero command
  kPt,        // prescribed-time law (7), tau in [0, T)
  kExtended,  // tau >= T: the extension (9)
  kClf,       // the CLF baseline (9) (controller = clf)
  kStopped,   // r < r_stop: zero command, target reached
  kFault,     // a non-finite input or result was replaced by a zero command
};

// "idle", "pt", "extended", "clf", "stopped", "fault".
const char* phase_name(ReactivePhase phase);

// What the controller keeps between ticks for the current local target.
struct ReactiveState {
  Eigen::Vector2d target_W{Eigen::Vector2d::Zero()};  // local target in W [m]
  double t0{0.0};                  // time the current target was set, on the caller's clock [s]
  double T{4.0};                   // prescribed time for this target, relative to t0 [s]
  bool has_target{false};          // false: idle
  int delta_side{0};               // hysteresis memory: side (+1/-1) of the delta last used, 0 = none yet
  bool stopped{false};             // inside r_stop (until r > 2 r_stop)
  double arrival_tau{-1.0};        // tau at which r_stop was first reached for this target, -1 if not yet [s]
  // Counters, over the state's whole life (not reset by set_reactive_target).
  std::int64_t steps{0};           // ticks run
  std::int64_t saturated_steps{0}; // ticks whose command was scaled down by the limits
  std::int64_t stopped_steps{0};   // ticks in kStopped
  std::int64_t faults{0};          // ticks in kFault
  bool operator==(const ReactiveState&) const = default;
};

// Starts a new local target at time t0 with prescribed time T (> 0) and clears the hysteresis,
// stop and arrival memory; counters are kept.
void set_reactive_target(const Eigen::Vector2d& target_W, double t0, double T, ReactiveState* state);

// The result of one tick.
struct ReactiveOutput {
  BodyTwist twist;               // command to the locomotion controller, after limits (omega CCW)
  PolarRates rates;              // (v_r, v_delta) that `twist` realises through (5) [m/s, rad/s]
  PolarRates rates_law;          // (v_r, v_delta) of the law before the limits
  PolarState polar;              // measured (r, delta), delta wrapped [m, rad]
  double delta_used{0.0};        // delta after hysteresis, may reach ±(pi + band) [rad]
  double tau{0.0};               // t - t0 [s]
  ReactivePhase phase{ReactivePhase::kIdle};  // which law ran
  double scale{1.0};             // common factor applied for the limits, in (0, 1]
  bool saturated{false};         // scale < 1
  double predicted_arrival_s{0.0};  // predicted tau of arrival (= T when on schedule) [s]
  double arrival_slip_s{0.0};       // max(0, predicted arrival - T) [s]
};

// One control tick at time t (caller's clock) for the robot at `pose`; the step is
// h = 1 / params.control_rate_hz. Never throws, never returns NaN/inf.
ReactiveOutput step_reactive(const ReactiveParams& params, const Pose2& pose, double t,
                             ReactiveState* state) noexcept;

// Smallest T for which the PT law's largest command, at tau = 0 where |v_r| and |v_delta| peak
// (Proposition 2, core/DESIGN.md D3), meets a speed bound: T >= (1+m) r0 / (v_max - k_r r0).
// +inf when v_max <= k_r r0 (no T suffices); 0 for r0 = 0.
double min_prescribed_time(const PtLawParams& pt, double r0, double v_max);

// Outcome of choose_prescribed_time.
enum class PrescribedTimeStatus { kOk, kInfeasible };
struct [[nodiscard]] PrescribedTimeChoice {
  PrescribedTimeStatus status{PrescribedTimeStatus::kOk};
  double T{0.0};  // chosen prescribed time [s]; t_min when infeasible
  bool operator==(const PrescribedTimeChoice&) const = default;
};

// Smallest T >= t_min such that the PT law's command from `s0`, allocated through (6), fits all
// three limits of params.limits along the law's nominal solution on (4) (sampled, then refined;
// core/DESIGN.md D6; the high-level planner's helper). On (3) the realised state drifts a
// little from (4), so a run may still saturate briefly; the controller then degrades as above.
// Limits disabled: T = t_min. kInfeasible when the k_r, k_delta terms alone exceed a limit.
// Costs ~0.2 ms (tests/bench/reactive_bench.cpp): call it once per local target, not per tick.
// Precondition t_min > 0.
PrescribedTimeChoice choose_prescribed_time(const ReactiveParams& params, const PolarState& s0, double t_min);

}  // namespace ptnav
