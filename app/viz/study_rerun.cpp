#include "app/viz/study_rerun.hpp"

#include <cmath>

#include <fmt/format.h>

#include "app/rerun/entities.hpp"

namespace ptnav::app {
namespace {

using namespace rerun;

struct LoggedRun {
  const StudyRun* run;
  std::string name;    // entity-path part, e.g. fig4a_3_ptc
  std::string world;   // world/study/<group>/<name>
  Color color;
  float dx{0.0f};      // drawing offset in x [m]
};

Quaternion yaw_quaternion(double yaw) {
  return Quaternion{0.0f, 0.0f, static_cast<float>(std::sin(yaw / 2)), static_cast<float>(std::cos(yaw / 2))};
}

}  // namespace

void log_ptc_study(RecordingStream* rec, const PtcStudyResult& study) {
  const double T = study.params.pt.prescribed_time_s;
  std::vector<LoggedRun> runs;
  for (std::size_t i = 0; i < study.fig4a.size(); ++i) {
    const StudyRun& r = study.fig4a[i];
    runs.push_back({&r, r.name, entities::child(entities::kStudy, "fig4a/" + r.name), colors::kPalette[i % 8], 0.0f});
  }
  runs.push_back({&study.fig4bc_ptc, study.fig4bc_ptc.name, entities::child(entities::kStudy, "fig4bc/ptc"),
                  colors::kTrajectory, kStudyComparisonOffsetX});
  runs.push_back({&study.fig4bc_clf, study.fig4bc_clf.name, entities::child(entities::kStudy, "fig4bc/clf"),
                  colors::kDelta, kStudyComparisonOffsetX});

  // What this recording is.
  rec->log_static(entities::kAbout,
                  TextDocument(fmt::format(
                      "# ptnav study ptc\nThe paper's numerical study (Fig. 4) on the nonlinear model (3), T = {} s.\n\n"
                      "* **world/study/fig4a**: the PT law from eight starts on a 2 m circle around the target.\n"
                      "* **world/study/fig4bc** (drawn {} m to the right): PT law vs the CLF baseline, with a pose "
                      "jump at t = 2 s.\n* Signals: r, delta and the commands of every run (toggle series in the legend).",
                      T, kStudyComparisonOffsetX)));
  // The target pads (the target is the origin of each group).
  const Vec3f pad_half{0.8f, 0.8f, 0.01f};
  rec->log_static(entities::child(entities::kStudy, "target"),
                  Boxes3D({pad_half, pad_half})
                      .with_centers({{0.0f, 0.0f, 0.01f}, {kStudyComparisonOffsetX, 0.0f, 0.01f}})
                      .with_colors({colors::kGoal})
                      .with_fill_mode({FillMode::kSolid}));

  // Static per run: the whole path, its start, the robot's body; series styling.
  for (const LoggedRun& lr : runs) {
    std::vector<Vec3f> path;
    const auto& samples = lr.run->result.samples;
    for (std::size_t k = 0; k < samples.size(); k += 5) {
      path.push_back({static_cast<float>(samples[k].pose.x) + lr.dx, static_cast<float>(samples[k].pose.y), 0.03f});
    }
    if (!samples.empty()) {
      path.push_back({static_cast<float>(samples.back().pose.x) + lr.dx, static_cast<float>(samples.back().pose.y), 0.03f});
    }
    rec->log_static(lr.world + "/path",
                    LineStrips3D({path}).with_colors({lr.color}).with_radii({0.015f}));
    if (!samples.empty()) {
      rec->log_static(lr.world + "/start", Points3D({path.front()}).with_colors({lr.color}).with_radii({0.06f}));
    }
    rec->log_static(lr.world + "/robot/body",
                    Boxes3D({{0.19f, 0.07f, 0.05f}}).with_colors({lr.color}).with_fill_mode({FillMode::kSolid}));
    rec->log_static(lr.world + "/robot/heading", Arrows3D({{0.35f, 0.0f, 0.0f}}).with_colors({lr.color}).with_radii({0.008f}));
    rec->log_static(entities::child(entities::kPlotR, lr.name),
                    SeriesLines().with_colors({lr.color}).with_names({"r " + lr.name}));
    rec->log_static(entities::child(entities::kPlotDelta, lr.name),
                    SeriesLines().with_colors({lr.color}).with_names({"delta " + lr.name}));
    rec->log_static(entities::child(entities::kPlotCmdVx, lr.name),
                    SeriesLines().with_colors({lr.color}).with_names({"vx " + lr.name}));
    rec->log_static(entities::child(entities::kPlotCmdVy, lr.name),
                    SeriesLines().with_colors({lr.color}).with_names({"vy " + lr.name}));
    rec->log_static(entities::child(entities::kPlotCmdWz, lr.name),
                    SeriesLines().with_colors({lr.color}).with_names({"wz " + lr.name}));
  }

  // Temporal, time-major: robot poses and the signals at 50 Hz.
  double h = 0.002;
  for (const LoggedRun& lr : runs) h = lr.run->result.h;
  const auto stride = static_cast<std::size_t>(std::max(1.0, std::round(kStudyLogPeriodS / h)));
  std::vector<bool> disturbed(runs.size(), false);
  for (std::size_t k = 0;; k += stride) {
    bool any = false;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const LoggedRun& lr = runs[i];
      const auto& samples = lr.run->result.samples;
      if (k >= samples.size()) continue;
      if (!any) {
        rec->set_time_sequence(timelines::kStep, static_cast<std::int64_t>(k));
        rec->set_time_duration_secs(timelines::kSimTime, samples[k].t);
        any = true;
      }
      const ClosedLoopSample& s = samples[k];
      rec->log(lr.world + "/robot", Transform3D({static_cast<float>(s.pose.x) + lr.dx, static_cast<float>(s.pose.y), 0.08f},
                                                yaw_quaternion(s.pose.yaw)));
      rec->log(entities::child(entities::kPlotR, lr.name), Scalars(s.out.polar.r));
      rec->log(entities::child(entities::kPlotDelta, lr.name), Scalars(s.out.polar.delta));
      rec->log(entities::child(entities::kPlotCmdVx, lr.name), Scalars(s.out.twist.v_x));
      rec->log(entities::child(entities::kPlotCmdVy, lr.name), Scalars(s.out.twist.v_y));
      rec->log(entities::child(entities::kPlotCmdWz, lr.name), Scalars(s.out.twist.omega));
      for (const PoseJump& j : lr.run->setup.disturbances) {
        if (!disturbed[i] && s.t >= j.time_s) {
          disturbed[i] = true;
          rec->log(entities::kLog, TextLog(fmt::format("{}: disturbance at t = {:.2f} s: pose jump ({:+.2f} m, {:+.2f} m, "
                                                       "{:+.2f} rad)", lr.name, j.time_s, j.dx, j.dy, j.dyaw), "WARN"));
        }
      }
    }
    if (!any) break;
    // At t = T: the metrics of every run, in the log.
    if (k <= static_cast<std::size_t>(std::llround(T / h)) && k + stride > static_cast<std::size_t>(std::llround(T / h))) {
      for (const LoggedRun& lr : runs) {
        const StudyMetrics& m = lr.run->metrics;
        rec->log(entities::kLog,
                 TextLog(fmt::format("{}: r(T) = {:.3g} m, delta(T) = {:.3g} rad, t_conv = {}, peak |vx| {:.3f} m/s, "
                                     "|vy| {:.3f} m/s, |wz| {:.3f} rad/s",
                                     lr.name, m.r_at_T, m.delta_at_T,
                                     m.t_conv ? fmt::format("{:.3f} s", *m.t_conv) : std::string("not converged"),
                                     m.peak_vx, m.peak_vy, m.peak_wz),
                         "INFO"));
      }
    }
  }
}

}  // namespace ptnav::app
