#include "app/viz/study_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "app/config/enum_names.hpp"
#include "app/config/yaml_io.hpp"
#include "core/control/polar_model.hpp"

namespace ptnav::app {
namespace {

nlohmann::json metrics_json(const StudyMetrics& m) {
  nlohmann::json j;
  j["r_at_T"] = m.r_at_T;
  j["delta_at_T"] = m.delta_at_T;
  j["t_conv"] = m.t_conv ? nlohmann::json(*m.t_conv) : nlohmann::json(nullptr);
  j["peak_vx"] = m.peak_vx;
  j["peak_vy"] = m.peak_vy;
  j["peak_wz"] = m.peak_wz;
  j["int_vy2"] = m.int_vy2;
  j["int_wz2"] = m.int_wz2;
  return j;
}

nlohmann::json start_json(const Pose2& p) { return nlohmann::json::array({p.x, p.y, p.yaw}); }

// Single-quoted for gnuplot and sh; paths with a quote are refused rather than mis-quoted.
std::string quoted(const std::string& s) {
  if (s.find('\'') != std::string::npos) throw std::runtime_error("path contains a quote: " + s);
  return "'" + s + "'";
}

std::string csv_path(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / (name + ".csv")).string();
}

// An angle as a multiple of pi the way a reader writes it: "0", "π/6", "-3π/4", "0.9π".
std::string pi_multiple(double a) {
  for (int q = 1; q <= 6; ++q) {
    const long p = std::lround(a * q / M_PI);
    if (std::abs(static_cast<double>(p) * M_PI / q - a) > 1e-6) continue;
    if (p == 0) return "0";
    const std::string sign = p < 0 ? "-" : "";
    const std::string num = std::labs(p) == 1 ? "π" : fmt::format("{}π", std::labs(p));
    return q == 1 ? sign + num : fmt::format("{}{}/{}", sign, num, q);
  }
  return fmt::format("{:.3g}π", a / M_PI);
}

// The legend entry of a Fig. 4(a) run: its initial delta and distance to the target (the origin).
std::string fig4a_title(const StudyRun& run, bool with_controller) {
  const PolarState p = polar_state(run.setup.start, Eigen::Vector2d::Zero());
  std::string t = fmt::format("δ0 = {} ({:.0f}°), r0 = {:.3g} m", pi_multiple(p.delta), p.delta * 180.0 / M_PI, p.r);
  if (with_controller) t += run.controller == ReactiveController::kPtc ? ", PT" : ", CLF";
  return t;
}

}  // namespace

nlohmann::json study_summary_json(const PtcStudyResult& study) {
  nlohmann::json root;
  nlohmann::json fig4a = nlohmann::json::array();
  // Runs are start-major; group them by start.
  for (const StudyRun& run : study.fig4a) {
    if (fig4a.empty() || fig4a.back()["start"] != start_json(run.setup.start)) {
      fig4a.push_back({{"start", start_json(run.setup.start)}});
    }
    fig4a.back()[std::string(enum_name(run.controller))] = metrics_json(run.metrics);
  }
  root["fig4a"] = fig4a;
  root["fig4bc"] = {{"start", start_json(study.fig4bc_ptc.setup.start)},
                    {"ptc", metrics_json(study.fig4bc_ptc.metrics)},
                    {"clf", metrics_json(study.fig4bc_clf.metrics)}};
  return root;
}

std::string run_csv(const StudyRun& run) {
  std::string out = "# t,x,y,yaw,r,delta,v_x,v_y,omega,v_r,v_delta,phase,scale\n";
  out.reserve(out.size() + run.result.samples.size() * 160);
  for (const ClosedLoopSample& s : run.result.samples) {
    const ReactiveOutput& o = s.out;
    out += fmt::format("{:.4f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{:.6g}\n", s.t,
                       s.pose.x, s.pose.y, s.pose.yaw, o.polar.r, o.polar.delta, o.twist.v_x, o.twist.v_y,
                       o.twist.omega, o.rates.v_r, o.rates.v_delta, phase_name(o.phase), o.scale);
  }
  return out;
}

void write_study_data(const PtcStudyResult& study, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
  write_file_atomically((std::filesystem::path(dir) / "summary.json").string(), study_summary_json(study).dump(2) + "\n");
  for (const StudyRun& run : study.fig4a) write_file_atomically(csv_path(dir, run.name), run_csv(run));
  write_file_atomically(csv_path(dir, study.fig4bc_ptc.name), run_csv(study.fig4bc_ptc));
  write_file_atomically(csv_path(dir, study.fig4bc_clf.name), run_csv(study.fig4bc_clf));
  // Start markers for the Fig. 4(a) plot: x, y and a 0.4 m heading arrow.
  std::string starts = "# x,y,dx,dy\n";
  for (const Pose2& p : fig4a_starts()) {
    starts += fmt::format("{},{},{},{}\n", p.x, p.y, 0.4 * std::cos(p.yaw), 0.4 * std::sin(p.yaw));
  }
  write_file_atomically((std::filesystem::path(dir) / "fig4a_starts.csv").string(), starts);
}

PlotResult plot_study(const PtcStudyResult& study, const std::string& dir, const std::string& gnuplot) {
  const std::string probe = quoted(gnuplot) + " --version >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) {
    return {PlotStatus::kGnuplotMissing,
            "gnuplot not found ('" + gnuplot + "'): install it (apt-get install gnuplot-nox; app/setup.sh does) "
            "or pass --no-plots; summary.json and the CSVs were written"};
  }
  const std::string abs_dir = std::filesystem::absolute(dir).string();
  auto csv = [&](const std::string& name) { return quoted(csv_path(abs_dir, name)); };
  auto png = [&](const std::string& name) { return quoted((std::filesystem::path(abs_dir) / name).string()); };
  const double T = study.params.pt.prescribed_time_s;
  const double t_plot = std::max(10.0, 2.5 * T);
  const Pose2 s_bc = study.fig4bc_ptc.setup.start;
  const double t_dist = study.fig4bc_ptc.setup.disturbances.empty() ? -1.0 : study.fig4bc_ptc.setup.disturbances[0].time_s;

  std::string gp;
  gp += "set terminal pngcairo noenhanced size 900,750 font 'Sans,11'\nset datafile separator ','\nset grid\n";
  gp += "set label 1 'target' at 0,0 point pt 2 ps 2 lw 2 lc rgb 'black' offset 0.6,0.6\n";
  // Fig. 4(a): the paths of the PT runs (or whatever ran), one legend entry per initial delta.
  gp += fmt::format("set terminal pngcairo noenhanced size 1040,680 font 'Sans,11'\n"
                    "set output {}\nset title 'Fig. 4(a): closed-loop paths from eight starts, T = {} s (model (3), 500 Hz)'\n",
                    png("fig4a.png"), T);
  gp += "set xlabel 'x [m]'\nset ylabel 'y [m]'\nset size ratio -1\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
        "set key outside right title \"initial δ (heading to target)\\nand distance to it\"\nplot ";
  bool both = false;
  for (const StudyRun& run : study.fig4a) both = both || run.controller != study.fig4a.front().controller;
  for (const StudyRun& run : study.fig4a) {
    gp += fmt::format("{} using 2:3 with lines lw 2{} title '{}', ", csv(run.name),
                      run.controller == ReactiveController::kClf ? " dt 2" : "", fig4a_title(run, both));
  }
  gp += fmt::format("{} using 1:2:3:4 with vectors head filled lw 2 lc rgb 'red' title 'start, arrow = heading', "
                    "'' using 1:2 with points pt 7 ps 1.2 lc rgb 'red' notitle\n",
                    quoted((std::filesystem::path(abs_dir) / "fig4a_starts.csv").string()));
  gp += "set key title ''\n";
  // Fig. 4(b): PT vs CLF paths with the disturbance. The axes hug the paths (equal scale) and the
  // picture's size follows their aspect, so the plot fills the image.
  const double h = study.fig4bc_ptc.result.h;
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;  // the target is in view too
  for (const StudyRun* run : {&study.fig4bc_ptc, &study.fig4bc_clf}) {
    for (const auto& k : run->result.samples) {
      x0 = std::min(x0, k.pose.x), x1 = std::max(x1, k.pose.x);
      y0 = std::min(y0, k.pose.y), y1 = std::max(y1, k.pose.y);
    }
  }
  const double pad = 0.08 * std::max(x1 - x0, y1 - y0);
  x0 -= pad, x1 += pad, y0 -= pad, y1 += 2.5 * pad;  // room above for the legend
  const int plot_w = 760, plot_h = static_cast<int>(std::clamp(plot_w * (y1 - y0) / (x1 - x0), 250.0, 900.0));
  gp += fmt::format("set terminal pngcairo noenhanced size 900,{} font 'Sans,11'\n", plot_h + 130);
  gp += fmt::format("set output {}\nset title 'Fig. 4(b): PT vs CLF from ({:.3f}, {:.3f}), pose jump at t = {} s'\n",
                    png("fig4b.png"), s_bc.x, s_bc.y, t_dist);
  gp += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\nset offsets 0, 0, 0, 0\nset key inside top right box opaque\n",
                    x0, x1, y0, y1);
  gp += fmt::format("set label 3 'start' at {},{} point pt 7 ps 1.5 lc rgb 'red' offset 0.6,0.6\n", s_bc.x, s_bc.y);
  // The disturbance: break each path at the jump and draw the jump as a dashed grey arrow (in the legend).
  std::string jumps = "$jumps << EOD\n";
  for (const StudyRun* run : {&study.fig4bc_ptc, &study.fig4bc_clf}) {
    const auto& s = run->result.samples;
    for (std::size_t k = 1; t_dist >= 0 && k < s.size(); ++k) {
      if (s[k].t >= t_dist - 0.5 * h) {
        jumps += fmt::format("{},{},{},{}\n", s[k - 1].pose.x, s[k - 1].pose.y, s[k].pose.x - s[k - 1].pose.x,
                             s[k].pose.y - s[k - 1].pose.y);
        break;
      }
    }
  }
  gp += jumps + "EOD\n";
  const std::string jump_gap = fmt::format("(abs($1 - {}) < {} ? 1/0 : $3)", t_dist, 0.5 * h);
  gp += fmt::format("plot {} using 2:{} with lines lw 2 lc rgb '#1f77b4' title 'PT law (7), then (9) after T', "
                    "{} using 2:{} with lines lw 2 dt 2 lc rgb '#d62728' title 'CLF baseline (9)'{}\n",
                    csv("fig4bc_ptc"), jump_gap, csv("fig4bc_clf"), jump_gap,
                    t_dist < 0 ? std::string()
                               : fmt::format(", $jumps using 1:2:3:4 with vectors head filled dt 2 lw 1.5 lc rgb 'gray40' "
                                             "title 'disturbance: pose jump at t = {} s'", t_dist));
  gp += "set terminal pngcairo noenhanced size 900,750 font 'Sans,11'\nset autoscale xy\nset key default\n";
  gp += "unset label 1\nunset label 3\nset size noratio\nset offsets 0, 0, 0, 0\nset key inside top right\n";
  // Fig. 4(c): r and delta over time.
  auto time_marks = [&]() {
    std::string m = fmt::format("set arrow 1 from {0},graph 0 to {0},graph 1 nohead dt 3 lc rgb 'black'\n", T);
    if (t_dist >= 0) m += fmt::format("set arrow 2 from {0},graph 0 to {0},graph 1 nohead dt 4 lc rgb 'gray'\n", t_dist);
    return m;
  };
  gp += fmt::format("set output {}\nset multiplot layout 2,1 title 'Fig. 4(c): convergence, PT vs CLF (T = {} s dotted, disturbance dashed)'\n",
                    png("fig4c.png"), T);
  gp += fmt::format("set xrange [0:{}]\nunset title\n", t_plot) + time_marks();
  gp += fmt::format("set ylabel 'r [m]'\nset xlabel ''\nplot {} using 1:5 with lines lw 2 lc rgb '#1f77b4' title 'PT', "
                    "{} using 1:5 with lines lw 2 dt 2 lc rgb '#d62728' title 'CLF'\n",
                    csv("fig4bc_ptc"), csv("fig4bc_clf"));
  gp += fmt::format("set ylabel 'delta [rad]'\nset xlabel 't [s]'\nplot {} using 1:6 with lines lw 2 lc rgb '#1f77b4' title 'PT', "
                    "{} using 1:6 with lines lw 2 dt 2 lc rgb '#d62728' title 'CLF'\nunset multiplot\n",
                    csv("fig4bc_ptc"), csv("fig4bc_clf"));
  // Commands over time.
  gp += fmt::format("set output {}\nset terminal pngcairo noenhanced size 900,900 font 'Sans,11'\n"
                    "set multiplot layout 3,1 title 'Fig. 4(b, c): body-frame commands, PT vs CLF'\n",
                    png("fig4_commands.png"));
  const char* labels[3] = {"v_x [m/s]", "v_y [m/s]", "omega [rad/s]"};
  for (int i = 0; i < 3; ++i) {
    gp += fmt::format("set ylabel '{}'\nset xlabel '{}'\nplot {} using 1:{} with lines lw 2 lc rgb '#1f77b4' title 'PT', "
                      "{} using 1:{} with lines lw 2 dt 2 lc rgb '#d62728' title 'CLF'\n",
                      labels[i], i == 2 ? "t [s]" : "", csv("fig4bc_ptc"), 7 + i, csv("fig4bc_clf"), 7 + i);
  }
  gp += "unset multiplot\n";

  const std::string script = (std::filesystem::path(abs_dir) / "plots.gp").string();
  write_file_atomically(script, gp);
  const std::string log = (std::filesystem::path(abs_dir) / "gnuplot.log").string();
  const std::string cmd = quoted(gnuplot) + " " + quoted(script) + " >" + quoted(log) + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    return {PlotStatus::kGnuplotFailed, "gnuplot failed on " + script + "; see " + log};
  }
  for (const char* f : {"fig4a.png", "fig4b.png", "fig4c.png", "fig4_commands.png"}) {
    if (!std::filesystem::exists(std::filesystem::path(abs_dir) / f)) {
      return {PlotStatus::kGnuplotFailed, std::string("gnuplot did not write ") + f + "; see " + log};
    }
  }
  return {};
}

}  // namespace ptnav::app
