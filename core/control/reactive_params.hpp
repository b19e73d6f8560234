#pragma once
// Tunables of the reactive planner (Section III-B of the paper). Defaults are the paper's
// (Section IV-A: T = 4 s, k_r = k_delta = 0.01, alpha = m = k_r1 = k_r2 = k_delta1 = k_delta2 = 1).
// Velocity limits are the A1's: Unitree's reference controller (unitree_legged_sdk examples) uses
// vx ±0.4, vy ±0.3, yaw ±0.5; the body reaches far more (spec sheet: up to 3.3 m/s), and
// our simulated trot tracks 1.0 m/s forward, 0.4 m/s sideways and 1.0 rad/s, which we adopt.

namespace ptnav {

// Which law drives the robot to its local target.
enum class ReactiveController {
  kPtc,  // prescribed-time law (7) on [t0, t0 + T), then the extension (9) (the paper's method)
  kClf,  // the CLF law (9) from the start (the paper's baseline, Section IV-A)
};

// Spelled "ptc" / "clf" in YAML and on the command line (app/config/enum_names.hpp).

// Gains of the prescribed-time law, eq. (7).
struct PtLawParams {
  double prescribed_time_s{4.0};  // T: the target is reached exactly at t = T [s]
  double k_r{0.01};               // k_r of eq. (7a) [1/s]
  double k_delta{0.01};           // k_delta of eq. (7b) [1/s]
  int m{1};                       // m of eq. (7), a positive integer
  bool operator==(const PtLawParams&) const = default;
};

// Gains of the CLF law, eq. (9); the extension of (7) for t >= T and the baseline controller.
struct ClfLawParams {
  double k_r1{1.0};      // k_r1 of eq. (9a) [m/s]
  double k_r2{1.0};      // k_r2 of eq. (9a) [m]
  double k_delta1{1.0};  // k_delta1 of eq. (9b) [m/s]
  double k_delta2{1.0};  // k_delta2 of eq. (9b) [m]
  bool operator==(const ClfLawParams&) const = default;
};

// Body-frame command limits applied after the allocation (6), by one common scale factor.
struct VelocityLimits {
  bool enabled{true};   // apply the limits at all
  double vx_max{1.0};   // |v_x| [m/s]
  double vy_max{0.4};   // |v_y| [m/s]
  double wz_max{1.0};   // |omega| [rad/s]
  bool operator==(const VelocityLimits&) const = default;
};

// Everything the reactive planner needs.
struct ReactiveParams {
  ReactiveController controller{ReactiveController::kPtc};  // ptc | clf
  PtLawParams pt;                 // eq. (7)
  ClfLawParams clf;               // eq. (9)
  double alpha{1.0};              // weight of omega^2 in Proposition 1, eq. (6) [m^2]
  VelocityLimits limits;          // command saturation
  double control_rate_hz{500.0};  // rate of the discrete control loop [Hz]
  // Below r_stop the robot stops (zero command, delta control frozen: delta is undefined at r = 0
  // and its noise grows like sigma_p / r); it resumes above 2 r_stop. A few cm on the robot; the
  // numerical study uses <= 1e-4 m so that its r(T) < 1e-3 m checks mean something.
  double r_stop{0.03};            // [m]
  // Near delta = ±pi, (7b) flips sign with the wrap. Within this band of ±pi the controller keeps
  // the side it came from (uses the unwrapped delta, up to pi + band) [rad].
  double delta_hysteresis{0.1};
  // Lead compensation of a body that lags its velocity command by a first-order time constant
  // (core/control/lag_compensation.hpp), applied by the caller after the law; the laws ignore it.
  // 0 = off (the paper's law as it is, and what config/ptnav.yaml ships for the A1: with targets
  // held to T a 0.1 s lead made r(T) worse there, indoor 0.0073 -> 0.0104 m, disturbances 0.025 ->
  // 0.036 m; its response is mostly an acceleration limit). The kinematic backend, whose lag is a
  // known first-order kinematic.lag_s, uses kinematic.lag_compensation_s in its place (0.1 s).
  double lag_compensation_s{0.0};  // [s]
  bool operator==(const ReactiveParams&) const = default;
};

}  // namespace ptnav
