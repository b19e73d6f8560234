// `ptnav study ptc`: the paper's numerical study (Fig. 4) on the nonlinear model (3): writes
// DIR/summary.json, one CSV per run and PNG figures (gnuplot).
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/rerun/sink_options.hpp"
#include "app/viz/study_output.hpp"
#include "app/viz/study_rerun.hpp"
#include "core/control/ptc_study.hpp"

namespace ptnav::app {
namespace {

std::string t_conv_text(const StudyMetrics& m) { return m.t_conv ? fmt::format("{:.3f} s", *m.t_conv) : "not converged"; }

void log_run(const StudyRun& run) {
  const Pose2& s = run.setup.start;
  spdlog::info("{}: start ({:.3f}, {:.3f}, {:.3f} rad): r(T) = {:.3g} m, delta(T) = {:.3g} rad, t_conv = {}, "
               "peak |v_x| {:.3f} m/s, |v_y| {:.3f} m/s, |omega| {:.3f} rad/s",
               run.name, s.x, s.y, s.yaw, run.metrics.r_at_T, run.metrics.delta_at_T, t_conv_text(run.metrics),
               run.metrics.peak_vx, run.metrics.peak_vy, run.metrics.peak_wz);
}

}  // namespace

void add_study_command(CLI::App* app, CliContext* ctx) {
  CLI::App* cmd = app->add_subcommand("study", "reproduce the paper's numerical studies");
  cmd->require_subcommand(1);
  CLI::App* ptc = cmd->add_subcommand(
      "ptc", "Fig. 4: the PT law from eight starts (a) and PT vs CLF with a disturbance (b, c), on model (3)");
  static std::string out_dir = "out/study-ptc";
  static std::string controller = "ptc";
  static std::string gnuplot = "gnuplot";
  static double r_stop = 1e-5;
  static bool no_plots = false;
  ptc->add_option("--out", out_dir, "output directory (summary.json, CSVs, PNGs)")->capture_default_str();
  ptc->add_option("--controller", controller, "controller(s) for the Fig. 4(a) runs")
      ->check(CLI::IsMember({"ptc", "clf", "both"}))
      ->capture_default_str();
  ptc->add_option("--r-stop", r_stop, "r_stop of the study [m] (<= 1e-4 so that r(T) means something)")
      ->check(CLI::Range(0.0, 1e-4))
      ->capture_default_str();
  ptc->add_flag("--no-plots", no_plots, "write summary.json and the CSVs only");
  ptc->add_option("--gnuplot", gnuplot, "gnuplot program")->capture_default_str();
  static rerun::SinkOptions sinks;
  rerun::add_sink_options(ptc, &sinks);
  ptc->callback([ctx] {
    guarded(ctx, [ctx] {
      const ReactiveParams& base = ctx->config().reactive;
      // Open the viewer outputs first: a bad --rrd path or a busy port fails before the work.
      auto session = rerun::RecordingSession::open(sinks, "study-ptc");
      const Fig4aControllers which = controller == "both"  ? Fig4aControllers::kBoth
                                     : controller == "clf" ? Fig4aControllers::kClf
                                                           : Fig4aControllers::kPtc;
      spdlog::info("study ptc: T = {} s, k_r = {}, k_delta = {}, m = {}, alpha = {}, CLF k = ({}, {}, {}, {}), "
                   "{} Hz, limits off, r_stop = {} m",
                   base.pt.prescribed_time_s, base.pt.k_r, base.pt.k_delta, base.pt.m, base.alpha, base.clf.k_r1,
                   base.clf.k_r2, base.clf.k_delta1, base.clf.k_delta2, base.control_rate_hz, r_stop);
      const auto t0 = std::chrono::steady_clock::now();
      const PtcStudyResult study = run_ptc_study(base, which, r_stop);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      spdlog::info("simulated {} runs in {:.2f} s", study.fig4a.size() + 2, secs);
      for (const StudyRun& run : study.fig4a) log_run(run);
      log_run(study.fig4bc_ptc);
      log_run(study.fig4bc_clf);
      if (session) {
        log_ptc_study(&session->rec(), study);
        session->rec().flush();
      }

      try {
        write_study_data(study, out_dir);
      } catch (const std::runtime_error& e) {
        spdlog::error("{}", e.what());
        return static_cast<int>(kExitIoError);
      }
      spdlog::info("wrote {}/summary.json and {} CSV files", out_dir, study.fig4a.size() + 2);
      if (no_plots) {
        if (session) session->finish();
        return static_cast<int>(kExitOk);
      }
      const PlotResult plots = plot_study(study, out_dir, gnuplot);
      if (plots.status != PlotStatus::kOk) {
        spdlog::error("{}", plots.detail);
        return static_cast<int>(kExitFailure);
      }
      spdlog::info("wrote {0}/fig4a.png, {0}/fig4b.png, {0}/fig4c.png, {0}/fig4_commands.png", out_dir);
      if (session) session->finish();
      return static_cast<int>(kExitOk);
    });
  });
}

}  // namespace ptnav::app
