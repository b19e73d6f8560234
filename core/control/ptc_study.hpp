#pragma once
// The paper's numerical study (Section IV-A, Fig. 4) as data: the runs, their time series and
// metrics. `ptnav study ptc` writes it out (app/cli/commands/study_command.cpp); the viewer can log
// the same runs.
//
// Fig. 4(a): eight starts on a circle of radius 2 m around the target (the origin), at bearings
// 0°, 45°, …, 315° from the target, with headings chosen so that the initial delta is, in that
// order, 0, pi/6, -pi/4, pi/3, -pi/2, 2pi/3, -3pi/4 and 0.9 pi (a target nearly behind the robot):
// distinct |delta0| (on the circle only delta0 matters, and ±delta0 mirror each other).
// Fig. 4(b, c): start (sqrt 2, -sqrt 2) facing +x (delta0 = 3pi/4), PT law vs the CLF baseline (9)
// with the same gains, and a disturbance at t = 2 s: the pose jumps by (-0.3, -0.4) m (0.5 m, away
// from the target for both runs) and +0.5 rad.
// Both use the paper's gains from the given params, T = params.pt.prescribed_time_s, limits off
// (the paper's study has none) and r_stop = 1e-5 m.
#include <optional>
#include <string>
#include <vector>

#include "core/control/closed_loop_sim.hpp"

namespace ptnav {

// Metrics of one run (summary.json's "M").
struct StudyMetrics {
  double r_at_T{0.0};            // r at t = T [m]
  double delta_at_T{0.0};        // delta at t = T (signed) [rad]
  std::optional<double> t_conv;  // first time after which r < 0.01 m and |delta| < 0.01 rad hold; none if not within the run [s]
  double peak_vx{0.0};           // max |v_x| [m/s]
  double peak_vy{0.0};           // max |v_y| [m/s]
  double peak_wz{0.0};           // max |omega| [rad/s]
  double int_vy2{0.0};           // integral of v_y^2 dt [m^2/s]
  double int_wz2{0.0};           // integral of omega^2 dt [rad^2/s]
};

// Metrics of a run with prescribed time T.
StudyMetrics compute_metrics(const ClosedLoopResult& run, double T);

// One simulated run of the study.
struct StudyRun {
  std::string name;                // file stem, e.g. "fig4a_3_ptc", "fig4bc_clf"
  ReactiveController controller{ReactiveController::kPtc};
  ClosedLoopSetup setup;
  ClosedLoopResult result;
  StudyMetrics metrics;
};

// The whole study.
struct PtcStudyResult {
  ReactiveParams params;           // what the runs used
  std::vector<StudyRun> fig4a;     // 8 starts x the chosen controllers, start-major
  StudyRun fig4bc_ptc;             // Fig. 4(b, c), PT law
  StudyRun fig4bc_clf;             // Fig. 4(b, c), CLF baseline
};

// Which controllers Fig. 4(a) runs.
enum class Fig4aControllers { kPtc, kClf, kBoth };

// The study's parameters: `base` with limits off and r_stop = r_stop.
ReactiveParams ptc_study_params(const ReactiveParams& base, double r_stop = 1e-5);
// The eight Fig. 4(a) starts (see the header comment).
std::vector<Pose2> fig4a_starts();
// The Fig. 4(b, c) setup (start, disturbance); T from `T`, long enough for the CLF to converge.
ClosedLoopSetup fig4bc_setup(double T);
// Runs the study with ptc_study_params(base, r_stop).
PtcStudyResult run_ptc_study(const ReactiveParams& base, Fig4aControllers fig4a = Fig4aControllers::kPtc,
                             double r_stop = 1e-5);

}  // namespace ptnav
