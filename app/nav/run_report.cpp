#include "app/nav/run_report.hpp"

#include "app/rerun/sinks.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace ptnav::app {

namespace {

// A finite number or null (JSON has no inf/NaN).
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json stats(const SampleStats& s) {
  return {{"count", s.count}, {"mean", num(s.mean())}, {"max", s.count ? num(s.max) : nlohmann::json(nullptr)},
          {"min", s.count ? num(s.min) : nlohmann::json(nullptr)}, {"stddev", num(s.stddev())}};
}

}  // namespace

nlohmann::json run_report_json(const RunInfo& info, const RunResult& r, int exit_code) {
  nlohmann::json j;
  j["scenario"] = info.scenario;
  j["backend"] = info.backend;
  j["controller"] = info.controller;
  j["map"] = info.map;
  j["planner"] = info.planner;
  j["fast"] = info.fast;
  j["seed"] = info.seed;
  j["outcome"] = to_string(r.outcome);
  j["reason"] = r.reason;
  j["exit_code"] = exit_code;
  nlohmann::json goals = nlohmann::json::array();
  for (const GoalResult& g : r.goals) {
    goals.push_back({{"position", {g.position.x(), g.position.y()}},
                     {"reached", g.reached},
                     {"time", g.reached ? num(g.time) : nlohmann::json(nullptr)},
                     {"leg_time", g.reached ? num(g.leg_time) : nlohmann::json(nullptr)}});
  }
  j["goals"] = goals;
  j["goals_reached"] = std::count_if(r.goals.begin(), r.goals.end(), [](const GoalResult& g) { return g.reached; });
  j["sim_time"] = num(r.sim_time);
  j["wall_time"] = num(r.wall_time);
  j["real_time_factor"] = num(r.real_time_factor());
  j["collisions"] = r.collisions;
  j["falls"] = r.falls;
  j["min_clearance"] = num(r.min_clearance);
  j["path_length"] = num(r.path_length);
  j["replans"] = r.replans;
  j["plan_failures"] = r.plan_failures;
  j["planning_cycles"] = r.planning_cycles;
  j["planning_skipped"] = r.planning_skipped;
  j["nan_commands"] = r.nan_commands;
  j["saturated_ticks"] = r.saturated_ticks;
  j["disturbances"] = r.disturbances;
  j["recovered"] = r.recovered;
  j["stop_commanded"] = r.stop_commanded;
  j["final_speed"] = num(r.final_speed);
  j["arrival_time_error"] = {{"mean", num(r.arrival.error.mean())},
                             {"mean_abs", num(r.arrival.abs_error.mean())},
                             {"max_abs", r.arrival.abs_error.count ? num(r.arrival.abs_error.max) : nlohmann::json(nullptr)},
                             {"arrived", r.arrival.arrived},
                             {"superseded", r.arrival.superseded},
                             {"r_at_T", stats(r.arrival.r_at_T)},
                             {"tolerance", r.arrival.arrival_tolerance}};
  j["planner_time"] = {{"total", stats(r.planner_total_s)}, {"search", stats(r.planner_search_s)},
                       {"optimise", stats(r.planner_optimise_s)}, {"map_update", stats(r.map_update_s)}};
  j["control_loop"] = {{"ticks", r.ticks}, {"period", stats(r.loop_period_s)}, {"misses", r.loop_misses},
                       {"tick_compute", stats(r.tick_compute_s)}};
  j["events"] = r.events;
  nlohmann::json traj = nlohmann::json::array();
  for (const Eigen::Vector3d& p : r.trajectory) traj.push_back({p.x(), p.y(), p.z()});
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
