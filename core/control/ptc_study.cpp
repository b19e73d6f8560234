#include "core/control/ptc_study.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kConvR = 0.01;      // t_conv tolerance on r [m] (issue 2)
constexpr double kConvDelta = 0.01;  // t_conv tolerance on |delta| [rad]

StudyRun make_run(const ReactiveParams& params, std::string name, ReactiveController controller,
                  const ClosedLoopSetup& setup) {
  StudyRun run;
  run.name = std::move(name);
  run.controller = controller;
  run.setup = setup;
  ReactiveParams p = params;
  p.controller = controller;
  run.result = simulate_closed_loop(p, setup);
  run.metrics = compute_metrics(run.result, setup.T);
  return run;
}

}  // namespace

StudyMetrics compute_metrics(const ClosedLoopResult& run, double T) {
  StudyMetrics m;
  const auto& s = run.samples;
  if (s.empty()) return m;
  // State at T: the tick nearest to T (T is a multiple of h in the study).
  const auto k_T = static_cast<std::size_t>(std::clamp<double>(std::round(T / run.h), 0.0, static_cast<double>(s.size() - 1)));
  m.r_at_T = s[k_T].out.polar.r;
  m.delta_at_T = s[k_T].out.polar.delta;
  // t_conv: after the last sample violating the tolerance.
  std::optional<std::size_t> last_bad;
  for (std::size_t k = s.size(); k-- > 0;) {
    if (!(s[k].out.polar.r < kConvR && std::abs(s[k].out.polar.delta) < kConvDelta)) {
      last_bad = k;
      break;
    }
  }
  if (!last_bad) m.t_conv = s.front().t;
  else if (*last_bad + 1 < s.size()) m.t_conv = s[*last_bad + 1].t;
  // Peaks and integrals of the held commands (exact for a zero-order hold); the last sample's
  // command is never applied.
  for (std::size_t k = 0; k < s.size(); ++k) {
    const BodyTwist& u = s[k].out.twist;
    m.peak_vx = std::max(m.peak_vx, std::abs(u.v_x));
    m.peak_vy = std::max(m.peak_vy, std::abs(u.v_y));
    m.peak_wz = std::max(m.peak_wz, std::abs(u.omega));
    if (k + 1 < s.size()) {
      m.int_vy2 += u.v_y * u.v_y * run.h;
      m.int_wz2 += u.omega * u.omega * run.h;
    }
  }
  return m;
}

ReactiveParams ptc_study_params(const ReactiveParams& base, double r_stop) {
  ReactiveParams p = base;
  p.limits.enabled = false;
  p.r_stop = r_stop;
  return p;
}

std::vector<Pose2> fig4a_starts() {
  // Position at bearing b_i = i pi/4 from the target at radius 2; the line of sight points back
  // along b_i + pi, and yaw = (b_i + pi) - delta0_i.
  const double delta0[8] = {0.0, kPi / 6, -kPi / 4, kPi / 3, -kPi / 2, 2 * kPi / 3, -3 * kPi / 4, 0.9 * kPi};
  std::vector<Pose2> starts;
  for (int i = 0; i < 8; ++i) {
    const double b = i * kPi / 4;
    starts.push_back({2.0 * std::cos(b), 2.0 * std::sin(b), wrap_angle(b + kPi - delta0[i])});
  }
  return starts;
}

ClosedLoopSetup fig4bc_setup(double T) {
  ClosedLoopSetup s;
  s.start = {std::sqrt(2.0), -std::sqrt(2.0), 0.0};
  s.T = T;
  s.duration_s = std::max(15.0, 3.0 * T);
  s.disturbances = {{2.0, -0.3, -0.4, 0.5}};
  return s;
}

PtcStudyResult run_ptc_study(const ReactiveParams& base, Fig4aControllers fig4a, double r_stop) {
  PtcStudyResult study;
  study.params = ptc_study_params(base, r_stop);
  const double T = study.params.pt.prescribed_time_s;
  const std::vector<Pose2> starts = fig4a_starts();
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ClosedLoopSetup setup;
    setup.start = starts[i];
    setup.T = T;
    setup.duration_s = std::max(15.0, 3.0 * T);
    const std::string stem = "fig4a_" + std::to_string(i + 1);
    if (fig4a != Fig4aControllers::kClf) study.fig4a.push_back(make_run(study.params, stem + "_ptc", ReactiveController::kPtc, setup));
    if (fig4a != Fig4aControllers::kPtc) study.fig4a.push_back(make_run(study.params, stem + "_clf", ReactiveController::kClf, setup));
  }
  const ClosedLoopSetup bc = fig4bc_setup(T);
  study.fig4bc_ptc = make_run(study.params, "fig4bc_ptc", ReactiveController::kPtc, bc);
  study.fig4bc_clf = make_run(study.params, "fig4bc_clf", ReactiveController::kClf, bc);
  return study;
}

}  // namespace ptnav
