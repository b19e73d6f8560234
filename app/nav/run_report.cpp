#include "app/nav/run_report.hpp"

#include <cstdio>

#include <algorithm>
#include "app/rerun/sinks.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "core/control/polar_model.hpp"

namespace ptnav::app {

namespace {

using nlohmann::json;

// A finite number or null (JSON has no inf/NaN).
json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// {count, mean, min, max, stddev}; every statistic is null when there were no samples.
json stats(const SampleStats& s) {
  if (s.count == 0) return {{"count", 0}, {"mean", nullptr}, {"min", nullptr}, {"max", nullptr}, {"stddev", nullptr}};
  return {{"count", s.count}, {"mean", num(s.mean())}, {"min", num(s.min)}, {"max", num(s.max)}, {"stddev", num(s.stddev())}};
}

// count, p50, p95, max (nearest rank) of the samples; null without samples.
json quantiles(std::vector<double> v) {
  if (v.empty()) return {{"count", 0}, {"p50", nullptr}, {"p95", nullptr}, {"max", nullptr}};
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
  };
  return {{"count", v.size()}, {"p50", num(rank(0.5))}, {"p95", num(rank(0.95))}, {"max", num(v.back())}};
}

json goal_json(const GoalResult& g) {
  json j{{"position_m", {g.position.x(), g.position.y()}},
         {"yaw_rad", g.yaw ? num(*g.yaw) : json(nullptr)},
         {"reached", g.reached},
         {"time_s", g.reached ? num(g.time) : json(nullptr)},
         {"leg_time_s", g.reached ? num(g.leg_time) : json(nullptr)},
         {"final_pose", nullptr},
         {"position_error_m", nullptr},
         {"heading_error_rad", nullptr}};
  if (g.attempted) {
    const Eigen::Vector3d& p = g.final_pose;
    j["final_pose"] = {{"x_m", num(p.x())}, {"y_m", num(p.y())}, {"yaw_rad", num(p.z())}};
    j["position_error_m"] = num((p.head<2>() - g.position).norm());
    if (g.yaw) j["heading_error_rad"] = num(wrap_angle(p.z() - *g.yaw));
  }
  return j;
}

}  // namespace

std::string describe_law(const std::string& controller, const NarrowTerrainParams& narrow, double lag_lead_s) {
  std::string law = controller == "clf" ? "CLF law (9) with allocation (6)" : "PT law (7) with allocation (6), then (9) after T";
  if (lag_lead_s > 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "; its output led by u + %.2f s u' for the body's lag (an addition)", lag_lead_s);
    law += buf;
  }
  if (narrow.enabled && narrow.heading_hold) {
    return law + "; on narrow terrain its omega is replaced by a heading hold and its translation scaled by cos^2 of the heading error (an addition)";
  }
  return law + (lag_lead_s > 0.0 ? "; otherwise unmodified everywhere" : ", unmodified everywhere");
}

std::string describe_narrow_rule(const NarrowTerrainParams& n) {
  if (!n.enabled) return "off: the trajectory's look-ahead target everywhere";
  char buf[1024];  // the longest rule (steered targets and the line-up) is ~800 characters
  if (n.heading_hold) {
    std::snprintf(buf, sizeof buf,
                  "centre-line target %.2f m on where the free width < %.2f m, T for an initial speed of %.2f m/s, renewed %s; "
                  "heading held along the corridor by the controller (an addition: the law's omega replaced, its translation scaled)",
                  n.hold_look_ahead, n.width, n.speed,
                  n.periodic_retarget ? "periodically" : "at arrival, at T or on a new plan");
  } else if (narrow_steers(n)) {
    std::snprintf(buf, sizeof buf,
                  "target %.2f m from the robot where the free width < %.2f m, in the corridor direction turned towards the "
                  "centre line by atan(%.1f/m x offset) (at most %.2f rad; an addition to the target choice), T for an initial "
                  "speed of %.2f m/s, renewed every %.2f s; the law (6)/(7) unmodified (heading from the law itself)",
                  n.look_ahead, n.width, n.steer_gain, n.steer_max, n.speed, n.retarget_period_s);
  } else {
    std::snprintf(buf, sizeof buf,
                  "centre-line target %.2f m on where the free width < %.2f m, T for an initial speed of %.2f m/s, renewed %s; "
                  "the law (6)/(7) unmodified (heading from the law itself: the target lies on the centre line ahead)",
                  n.look_ahead, n.width, n.speed, n.periodic_retarget ? "periodically" : "at arrival, at T or on a new plan");
  }
  std::string rule = buf;
  if (!n.heading_hold && n.line_up > 0.0) {
    std::snprintf(buf, sizeof buf,
                  "; before narrow terrain within %.1f m ahead, more than %.2f m off its centre line: a line-up target "
                  "on that line between the staging point %.2f m before the entry and the entry (the one from which "
                  "the law, predicted on the ideal body, reaches the entry heading along the corridor), then the "
                  "entry, each held to arrival, T for %.2f m/s; where even that line-up would reach the entry more "
                  "than %.2f rad off the corridor's heading, first one via point beside and behind the staging point "
                  "(chosen the same way, held to arrival; once per entry) (an addition to the target choice)",
                  n.line_up_range, n.line_up_tolerance, n.line_up, n.line_up_speed, kLineUpViaAbove);
    rule += buf;
  }
  return rule;
}

void append_bounded(std::vector<PoseSample>* trajectory, int* stride, const PoseSample& sample) {
  trajectory->push_back(sample);
  if (trajectory->size() < kMaxTrajectorySamples) return;
  // keep samples 0, 2, 4, ...: they were taken every 2 x stride (kMaxTrajectorySamples is even,
  // so the next sample, at a multiple of the doubled stride, continues the spacing)
  std::size_t kept = 0;
  for (std::size_t i = 0; i < trajectory->size(); i += 2) (*trajectory)[kept++] = (*trajectory)[i];
  trajectory->resize(kept);
  *stride *= 2;
}

nlohmann::json run_report_json(const RunInfo& info, const RunResult& r, int exit_code) {
  json j;
  j["schema_version"] = kRunReportSchemaVersion;
  j["scenario"] = info.scenario;
  j["backend"] = info.backend;
  j["controller"] = info.controller;
  j["law"] = info.law;
  j["narrow_terrain_rule"] = info.narrow_terrain_rule;
  j["paper_literal"] = info.paper_literal;
  j["map"] = info.map;
  j["planner"] = info.planner;
  j["fast"] = info.fast;
  j["seed"] = info.seed;
  j["outcome"] = to_string(r.outcome);
  j["reason"] = r.outcome == RunOutcome::kAllGoalsReached ? json(nullptr) : json(r.reason);
  j["exit_code"] = exit_code;
  json goals = json::array();
  for (const GoalResult& g : r.goals) goals.push_back(goal_json(g));
  j["goals"] = goals;
  j["goals_reached"] = std::count_if(r.goals.begin(), r.goals.end(), [](const GoalResult& g) { return g.reached; });
  j["sim_time_s"] = num(r.sim_time);
  j["wall_time_s"] = num(r.wall_time);
  j["real_time_factor"] = num(r.real_time_factor());
  j["collisions"] = r.collisions;
  j["falls"] = r.falls;
  j["min_clearance_m"] = r.min_clearance < 1e9 ? num(r.min_clearance) : json(nullptr);  // null: never sampled
  j["path_length_m"] = num(r.path_length);
  j["replans"] = r.replans;
  j["plan_failures"] = r.plan_failures;
  j["planning_cycles"] = r.planning_cycles;
  j["planning_skipped"] = r.planning_skipped;
  j["nan_commands"] = r.nan_commands;
  j["saturated_ticks"] = r.saturated_ticks;
  j["disturbances"] = r.disturbances;
  j["recovered"] = r.recovered;
  j["stop_commanded"] = r.stop_commanded;
  j["final_speed_m_s"] = num(r.final_speed);
  const ArrivalTracker& a = r.arrival;
  j["arrival_time_error"] = {{"tolerance_m", a.arrival_tolerance},
                             {"arrived", a.arrived},
                             {"superseded", a.superseded},
                             {"retimed", a.retimed},
                             {"mean_s", a.error.count ? num(a.error.mean()) : json(nullptr)},
                             {"mean_abs_s", a.abs_error.count ? num(a.abs_error.mean()) : json(nullptr)},
                             {"max_abs_s", a.abs_error.count ? num(a.abs_error.max) : json(nullptr)},
                             {"targets", a.targets},
                             {"reached_by_T", a.reached_by_T},
                             {"reached_by_T_fraction",
                              a.targets ? num(static_cast<double>(a.reached_by_T) / static_cast<double>(a.targets)) : json(nullptr)},
                             {"r_at_T", stats(a.r_at_T)},
                             {"r_at_T_all", stats(a.r_at_T_all)}};
  j["planner_time_s"] = {{"total", stats(r.planner_total_s)}, {"search", stats(r.planner_search_s)},
                         {"optimise", stats(r.planner_optimise_s)}, {"map_update", stats(r.map_update_s)},
                         {"replan_cpu", {{"total", quantiles(r.replan_cpu_s)}, {"search", quantiles(r.replan_search_cpu_s)},
                                         {"optimise", quantiles(r.replan_optimise_cpu_s)}}}};
  j["control_loop"] = {{"ticks", r.ticks}, {"period_s", stats(r.loop_period_s)}, {"misses", r.loop_misses},
                       {"tick_compute_s", stats(r.tick_compute_s)}};
  j["events"] = r.events;
  json edits = json::array();
  for (const EditEvent& e : r.edits)
    edits.push_back({{"t_s", num(e.t)}, {"op", e.op}, {"id", e.id}, {"revision", e.revision}, {"effect", e.effect},
                     {"replan_t_s", e.replan_t ? num(*e.replan_t) : json(nullptr)}});
  j["edits"] = edits;
  j["trajectory_columns"] = {"t_s", "x_m", "y_m", "z_m", "yaw_rad"};
  json traj = json::array();
  for (const PoseSample& p : r.trajectory) traj.push_back({p.t, p.p_W.x(), p.p_W.y(), p.p_W.z(), p.yaw});
  j["trajectory"] = traj;
  return j;
}

void write_run_report(const std::string& path, const nlohmann::json& report) {
  if (path == "-") {  // `--report -`: standard output
    std::cout << report.dump(2) << "\n" << std::flush;
    if (!std::cout) throw rerun::SinkError("cannot write the report to stdout");
    return;
  }
  // Something that is not a regular file (/dev/null, /dev/full, a FIFO) is written, never replaced.
  std::error_code status_ec;
  const auto status = std::filesystem::status(path, status_ec);
  const bool special = !status_ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status);
  const std::string tmp = special ? path : path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw rerun::SinkError("cannot write the report '" + path + "'");
    out << report.dump(2) << "\n";
    out.flush();  // a full disk shows here, not in the buffered write
    if (!out) {
      out.close();
      std::error_code ignored;
      if (!special) std::filesystem::remove(tmp, ignored);
      throw rerun::SinkError("cannot write the report '" + path + "'");
    }
  }
  if (special) return;
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw rerun::SinkError("cannot write the report '" + path + "': " + ec.message());
  }
}

nlohmann::json without_wall_clock(const nlohmann::json& report) {
  nlohmann::json out = report;
  for (const char* field : kWallClockReportFields) {
    const nlohmann::json::json_pointer ptr(field);
    if (out.contains(ptr)) out[ptr.parent_pointer()].erase(ptr.back());
  }
  return out;
}

}  // namespace ptnav::app
