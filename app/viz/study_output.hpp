#pragma once
// Writes the Fig. 4 study (core/control/ptc_study.hpp) to disk: summary.json, one CSV time series
// per run, and PNG figures drawn by gnuplot (called as a subprocess).
#include <string>

#include <nlohmann/json.hpp>

#include "core/control/ptc_study.hpp"

namespace ptnav::app {

// {"fig4a": [{"start": [x, y, yaw], "ptc": M}, …8], "fig4bc": {"start": [x, y, yaw], "ptc": M, "clf": M}}
// with M = {r_at_T, delta_at_T, t_conv (null if not converged within the run), peak_vx, peak_vy,
// peak_wz, int_vy2, int_wz2}. A Fig. 4(a) entry holds a member per controller that ran.
nlohmann::json study_summary_json(const PtcStudyResult& study);

// The CSV text of one run: a '#' header line naming the columns (t,x,y,yaw,r,delta,v_x,v_y,omega,
// v_r,v_delta,phase,scale), then one row per control tick.
std::string run_csv(const StudyRun& run);

// Writes summary.json and <run.name>.csv for every run into `dir` (created if needed).
// Throws std::runtime_error naming the path on an I/O failure.
void write_study_data(const PtcStudyResult& study, const std::string& dir);

// Outcome of drawing the figures.
enum class PlotStatus { kOk, kGnuplotMissing, kGnuplotFailed };
struct [[nodiscard]] PlotResult {
  PlotStatus status{PlotStatus::kOk};
  std::string detail;  // what went wrong, in words
};

// Draws fig4a.png (the eight paths), fig4b.png (PT vs CLF paths with the disturbance),
// fig4c.png (r and delta over time) and fig4_commands.png (v_x, v_y, omega over time) into `dir`
// from the CSVs written by write_study_data, by running `gnuplot` (the program name or path).
PlotResult plot_study(const PtcStudyResult& study, const std::string& dir, const std::string& gnuplot = "gnuplot");

}  // namespace ptnav::app
