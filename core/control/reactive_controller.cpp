#include "core/control/reactive_controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/control/reactive_laws.hpp"

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;
// Sanity cap on every command component even with the limits off [m/s, rad/s]: the study's
// worst case needs tens of m/s, so this only keeps absurd inputs (r ~ 1e300 m) finite.
constexpr double kMaxAbsCommand = 1e6;
// Predicted arrival times are capped here [s] so they stay finite.
constexpr double kMaxPredicted = 1e9;

bool finite(const BodyTwist& u) { return std::isfinite(u.v_x) && std::isfinite(u.v_y) && std::isfinite(u.omega); }

// Largest s in (0, 1] with |s u_i| <= limit_i (limit = +inf means none).
double common_scale(const BodyTwist& u, double vx_max, double vy_max, double wz_max) {
  double s = 1.0;
  if (std::abs(u.v_x) > vx_max) s = std::min(s, vx_max / std::abs(u.v_x));
  if (std::abs(u.v_y) > vy_max) s = std::min(s, vy_max / std::abs(u.v_y));
  if (std::abs(u.omega) > wz_max) s = std::min(s, wz_max / std::abs(u.omega));
  return s;
}

// Applies the hysteresis near ±pi; updates the side memory.
double apply_hysteresis(double delta, double band, int* side) {
  band = std::clamp(band, 0.0, kPi / 2.0);
  const int sign = delta > 0.0 ? 1 : (delta < 0.0 ? -1 : 0);
  if (band > 0.0 && std::abs(delta) > kPi - band) {
    // Inside the band: keep the side we came from (first tick: take the measured one).
    if (*side == 0) *side = delta >= 0.0 ? 1 : -1;
    if (sign != 0 && sign != *side) return delta + 2.0 * kPi * (*side);
    return delta;
  }
  if (sign != 0) *side = sign;
  return delta;
}

}  // namespace

const char* phase_name(ReactivePhase phase) {
  switch (phase) {
    case ReactivePhase::kIdle: return "idle";
    case ReactivePhase::kPt: return "pt";
    case ReactivePhase::kExtended: return "extended";
    case ReactivePhase::kClf: return "clf";
    case ReactivePhase::kStopped: return "stopped";
    case ReactivePhase::kFault: return "fault";
  }
  return "?";
}

void set_reactive_target(const Eigen::Vector2d& target_W, double t0, double T, ReactiveState* state) {
  state->target_W = target_W;
  state->t0 = t0;
  state->T = T;
  state->has_target = true;
  state->delta_side = 0;
  state->stopped = false;
  state->arrival_tau = -1.0;
}

ReactiveOutput step_reactive(const ReactiveParams& params, const Pose2& pose, double t,
                             ReactiveState* state) noexcept {
  ReactiveOutput out;
  ++state->steps;
  out.tau = t - state->t0;
  const double T = state->T;
  const double h = 1.0 / params.control_rate_hz;
  if (!state->has_target) {
    out.phase = ReactivePhase::kIdle;
    return out;
  }
  const bool inputs_ok = std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw) &&
                         std::isfinite(t) && std::isfinite(state->t0) && state->target_W.allFinite() &&
                         std::isfinite(out.tau) && h > 0.0 && std::isfinite(h);
  if (!inputs_ok) {
    ++state->faults;
    out.phase = ReactivePhase::kFault;
    out.predicted_arrival_s = std::isfinite(T) ? T : 0.0;
    out.tau = std::isfinite(out.tau) ? out.tau : 0.0;
    return out;
  }

  // Measure (r, delta); stop inside r_stop (resume only beyond 2 r_stop).
  out.polar = polar_state(pose, state->target_W);
  const double r = out.polar.r;
  if (state->stopped ? r <= 2.0 * params.r_stop : r < params.r_stop) {
    state->stopped = true;
    if (state->arrival_tau < 0.0) state->arrival_tau = out.tau;
    ++state->stopped_steps;
    out.phase = ReactivePhase::kStopped;
    out.delta_used = out.polar.delta;
    out.predicted_arrival_s = state->arrival_tau;
    out.arrival_slip_s = std::isfinite(T) ? std::max(0.0, state->arrival_tau - T) : 0.0;
    return out;
  }
  state->stopped = false;

  // The law on the hysteresis-adjusted delta.
  out.delta_used = apply_hysteresis(out.polar.delta, params.delta_hysteresis, &state->delta_side);
  const PolarState s{r, out.delta_used};
  const bool pt_window = params.controller == ReactiveController::kPtc && T > 0.0 && out.tau < T;
  if (pt_window) {
    out.phase = ReactivePhase::kPt;
    out.rates_law = pt_law_step(params.pt, T, s, out.tau, h);
  } else {
    out.phase = params.controller == ReactiveController::kPtc ? ReactivePhase::kExtended : ReactivePhase::kClf;
    out.rates_law = clf_law_step(params.clf, s, h);
  }

  // Allocation (6), then one common scale factor for the limits (and the sanity cap).
  const BodyTwist u = allocate_twist(params.alpha, s, out.rates_law);
  const VelocityLimits& lim = params.limits;
  double scale = common_scale(u, kMaxAbsCommand, kMaxAbsCommand, kMaxAbsCommand);
  if (lim.enabled) scale = std::min(scale, common_scale(u, lim.vx_max, lim.vy_max, lim.wz_max));
  out.twist = {scale * u.v_x, scale * u.v_y, scale * u.omega};
  out.rates = {scale * out.rates_law.v_r, scale * out.rates_law.v_delta};
  out.scale = scale;
  out.saturated = scale < 1.0;
  if (out.saturated) ++state->saturated_steps;

  // Never hand on a non-finite command (NaN gains from invalid params, …).
  if (!finite(out.twist) || !std::isfinite(out.rates.v_r) || !std::isfinite(out.rates.v_delta) || !(scale > 0.0)) {
    ++state->faults;
    out.twist = {};
    out.rates = {};
    out.rates_law = {};
    out.scale = 1.0;
    out.saturated = false;
    out.phase = ReactivePhase::kFault;
  }

  // Predicted arrival: T while the PT law runs unsaturated; otherwise the time to cover r at the
  // current closing speed (a lower bound for a saturated or post-T approach).
  const double closing = -out.rates.v_r;
  double eta = kMaxPredicted;
  if (closing > 0.0) eta = std::min(kMaxPredicted, out.tau + r / closing);
  if (out.phase == ReactivePhase::kPt && !out.saturated) {
    out.predicted_arrival_s = T;
  } else if (out.phase == ReactivePhase::kPt) {
    out.predicted_arrival_s = std::max(T, eta);
  } else {
    out.predicted_arrival_s = eta;
  }
  out.arrival_slip_s = std::isfinite(T) ? std::clamp(out.predicted_arrival_s - T, 0.0, kMaxPredicted) : 0.0;
  return out;
}

double min_prescribed_time(const PtLawParams& pt, double r0, double v_max) {
  if (!(r0 > 0.0)) return 0.0;
  const double margin = v_max - pt.k_r * r0;
  if (!(margin > 0.0)) return std::numeric_limits<double>::infinity();
  return (1.0 + std::max(pt.m, 1)) * r0 / margin;
}

namespace {

// max_i |u_i| / L_i of the PT law's command along its nominal solution on (4) from s0 with
// prescribed time T. The solution is parameterised by x = c_r Phi = -ln(r/r0) in [0, 18.4]
// (r/r0 down to 1e-8): delta = delta0 exp(-c_delta Phi), mu = (1 + m Phi/T)^((1+m)/m) (from
// Phi = (T/m)(s^m - 1), mu = s^(1+m)). The ratio has a sharp peak where delta crosses ±pi/2 (there
// (6) puts all of v_r into v_y).
double command_ratio(const ReactiveParams& params, const PolarState& s0, double T, double x) {
  const int m = std::max(params.pt.m, 1);
  const double c_r = pt_rate_constant(params.pt.k_r, m, T);
  const double c_d = pt_rate_constant(params.pt.k_delta, m, T);
  const VelocityLimits& L = params.limits;
  const double phi = x / c_r;
  const double mu = std::pow(1.0 + m * phi / T, (1.0 + m) / m);
  const PolarState s{s0.r * std::exp(-x), s0.delta * std::exp(-c_d * phi)};
  const BodyTwist u = allocate_twist(params.alpha, s, {-c_r * mu * s.r, -c_d * mu * s.delta});
  return std::max({std::abs(u.v_x) / L.vx_max, std::abs(u.v_y) / L.vy_max, std::abs(u.omega) / L.wz_max});
}

// Whether command_ratio <= tol along the whole nominal solution: a 256-point grid in x, the
// point where delta crosses ±pi/2, and a golden-section refinement of every local maximum of the
// grid. Returns false at the first sample above tol.
bool nominal_fits(const ReactiveParams& params, const PolarState& s0, double T, double tol) {
  constexpr int kSamples = 256;
  constexpr double kXMax = 18.42;  // ln(1e8)
  const double dx = kXMax / kSamples;
  std::array<double, kSamples + 1> v{};
  for (int j = 0; j <= kSamples; ++j) {
    v[j] = command_ratio(params, s0, T, j * dx);
    if (!(v[j] <= tol)) return false;
  }
  if (std::abs(s0.delta) > kPi / 2) {
    const int m = std::max(params.pt.m, 1);
    const double ratio = pt_rate_constant(params.pt.k_r, m, T) / pt_rate_constant(params.pt.k_delta, m, T);
    if (!(command_ratio(params, s0, T, std::min(kXMax, ratio * std::log(std::abs(s0.delta) / (kPi / 2)))) <= tol)) {
      return false;
    }
  }
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int j = 0; j <= kSamples; ++j) {
    const bool local_max = (j == 0 || v[j] >= v[j - 1]) && (j == kSamples || v[j] >= v[j + 1]);
    if (!local_max) continue;
    double lo = std::max(0.0, (j - 1) * dx), hi = std::min(kXMax, (j + 1) * dx);
    for (int i = 0; i < 30; ++i) {
      const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
      const double fa = command_ratio(params, s0, T, a), fb = command_ratio(params, s0, T, b);
      if (!(fa <= tol) || !(fb <= tol)) return false;
      if (fa > fb) hi = b;
      else lo = a;
    }
  }
  return true;
}

}  // namespace

PrescribedTimeChoice choose_prescribed_time(const ReactiveParams& params, const PolarState& s0, double t_min) {
  PrescribedTimeChoice choice{PrescribedTimeStatus::kOk, t_min};
  if (!params.limits.enabled) return choice;
  // 1. Closed form at tau = 0. (7) there is (v_r, v_delta) = -(k_r + a) r0, -(k_delta + a) delta0
  // with a = (1+m)/T, and (6) is linear in (v_r, v_delta): u(a) = p + a q per component. Each
  // |p_i + a q_i| <= L_i is an interval of a; the largest a in their intersection gives the
  // smallest T (and a <= (1+m)/t_min).
  const double m1 = 1.0 + std::max(params.pt.m, 1);
  const BodyTwist ur = allocate_twist(params.alpha, s0, {-s0.r, 0.0});      // per unit of (k_r + a)
  const BodyTwist ud = allocate_twist(params.alpha, s0, {0.0, -s0.delta});  // per unit of (k_delta + a)
  const double p[3] = {params.pt.k_r * ur.v_x + params.pt.k_delta * ud.v_x,
                       params.pt.k_r * ur.v_y + params.pt.k_delta * ud.v_y,
                       params.pt.k_r * ur.omega + params.pt.k_delta * ud.omega};
  const double q[3] = {ur.v_x + ud.v_x, ur.v_y + ud.v_y, ur.omega + ud.omega};
  const double L[3] = {params.limits.vx_max, params.limits.vy_max, params.limits.wz_max};
  double lo = 0.0;
  double hi = m1 / t_min;
  for (int i = 0; i < 3; ++i) {
    if (q[i] == 0.0) {
      if (std::abs(p[i]) > L[i]) return {PrescribedTimeStatus::kInfeasible, t_min};
      continue;
    }
    const double a1 = (-L[i] - p[i]) / q[i];
    const double a2 = (L[i] - p[i]) / q[i];
    lo = std::max(lo, std::min(a1, a2));
    hi = std::min(hi, std::max(a1, a2));
  }
  if (!(hi >= lo) || !(hi > 0.0)) return {PrescribedTimeStatus::kInfeasible, t_min};
  const double T0 = m1 / hi;
  // 2. The allocated commands need not peak at tau = 0 (as r shrinks, (6) moves effort from
  // omega to v_y), so check the whole nominal solution; the command there falls monotonically
  // with T at every point of the solution, so bisect on T.
  constexpr double kTol = 1.0 + 1e-9;
  if (nominal_fits(params, s0, T0, kTol)) return {PrescribedTimeStatus::kOk, T0};
  double T_lo = T0;
  double T_hi = 2.0 * T0;
  for (int i = 0; !nominal_fits(params, s0, T_hi, kTol); ++i) {
    if (i == 60) return {PrescribedTimeStatus::kInfeasible, t_min};
    T_lo = T_hi;
    T_hi *= 2.0;
  }
  for (int i = 0; i < 24; ++i) {  // bracket [T, 2T] to 2^-24 relative
    const double mid = 0.5 * (T_lo + T_hi);
    (nominal_fits(params, s0, mid, kTol) ? T_hi : T_lo) = mid;
  }
  return {PrescribedTimeStatus::kOk, T_hi};
}

}  // namespace ptnav
