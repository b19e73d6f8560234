// `ptnav experiments [SCENARIO...] [--controller ptc,clf] [--backend sim,kinematic] [--jobs N] --out DIR`:
// the five experiments of Section IV-B (and any scenario files given), each run as its own process
// (this binary's `run SCENARIO --headless --fast --report`, so runs are isolated and parallel), with
// progress on stderr (a bar on a terminal, one line per finished run otherwise). Writes
// DIR/<scenario>-<controller>-<backend>.json (the run reports), DIR/report.json (every run's headline
// figures, the load and the CPU time of each run), DIR/table.md (the README's table) and, with
// gnuplot, DIR/*.png from DIR/*.dat (arrival promise, time to goals, PT vs CLF).
// With --ablation (issue 17): ours, the paper-literal mode and one row per departure (kAblation), PT law
// only, on the five experiments and, planner only (`ptnav plan`), on the random disc maps of the
// paper's Section IX (--discs N, core/scenario/disc_maps.hpp); DIR/ablation.md instead of table.md.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "core/planning/planner.hpp"
#include "core/scenario/disc_maps.hpp"

extern char** environ;

namespace ptnav::app {
namespace {

using nlohmann::json;

const std::vector<std::string> kExperiments = {"indoor", "disturbances", "bridge", "bridge-detour", "grassland"};

// One child process of the matrix.
struct Job {
  bool plan_only{false};   // `ptnav plan` on a disc map (ablation) instead of `ptnav run`
  std::string scenario;    // built-in name or file
  std::string controller;  // ptc | clf (run jobs)
  std::string backend;     // sim | kinematic (run jobs)
  std::string variant;     // --ablation: the row's name ("ours", "literal (all)", one per departure); empty otherwise
  std::vector<std::string> sets;  // --ablation: the row's --set overrides
  bool reachable{true};    // plan jobs: the map has a grid path at our inflation (else not counted)
  std::string report;      // DIR/<name>.json
  std::string log;         // DIR/<name>.log (the child's stderr and stdout)
  int exit_code{-1};
  double wall_s{0.0};
  double cpu_s{0.0};       // user + sys CPU of the child (all its threads)
};

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

std::string stem(const std::string& scenario) {
  const std::filesystem::path p(scenario);
  return p.has_extension() ? p.stem().string() : scenario;
}

// The path of this executable (children are the same binary).
std::string self_exe() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("experiments: cannot find the ptnav executable (/proc/self/exe): " + ec.message());
  return p.string();
}

// The 1-minute load average (/proc/loadavg), or nullopt where it cannot be read.
std::optional<double> load_average() {
  std::ifstream in("/proc/loadavg");
  double l = 0.0;
  if (in >> l) return l;
  return std::nullopt;
}
std::string load_text(const std::optional<double>& l) { return l ? fmt::format("{:.1f}", *l) : std::string("unknown"); }

int online_cpus() {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error(fmt::format("experiments: cannot start {}: {}", argv[0], std::strerror(rc)));
  return pid;
}

std::string job_name(const Job& j) {
  if (j.plan_only) return fmt::format("{} {} (plan)", stem(j.scenario), j.variant);
  return j.variant.empty() ? fmt::format("{} {} {}", stem(j.scenario), j.controller, j.backend)
                           : fmt::format("{} {} {}", stem(j.scenario), j.variant, j.backend);
}

// Progress on stderr: a bar redrawn in place on a terminal; elsewhere (a log file, CI) one plain
// line per finished job, so the output stays readable.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) == 1) {}
  void update(std::size_t done, std::size_t running, const std::string& last) {
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
      std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
                << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << done << "/" << total_
                << " done, " << running << " running" << (last.empty() ? "" : "; last: " + last) << "\x1b[K" << std::flush;
    } else if (!last.empty()) {
      std::cerr << "experiments: [" << done << "/" << total_ << "] " << last << "\n" << std::flush;
    }
  }
  void finish() {
    if (tty_) std::cerr << "\n" << std::flush;
  }

 private:
  std::size_t total_;
  bool tty_;
};

// Safe readers: a missing or non-numeric field is nullopt, never an exception.
std::optional<double> num(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return j[key].get<double>();
}
std::optional<int> integer(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return std::nullopt;
  return static_cast<int>(j[key].get<double>());
}
std::string text(const json& j, const char* key, const std::string& none = "?") {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : none;
}
json at(const json& j, std::initializer_list<const char*> path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return *p;
}
json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

// Formatting for the tables (a missing figure is "–").
std::string f(const std::optional<double>& v, const char* spec = "{:.2f}") {
  return v && std::isfinite(*v) ? fmt::format(fmt::runtime(spec), *v) : std::string("–");
}
std::string cell(const json& s, const char* key, const char* spec = "{:.2f}") { return f(num(s, key), spec); }
std::string count_cell(const json& s, const char* key) {
  const auto v = integer(s, key);
  return v ? std::to_string(*v) : std::string("–");
}
// A table cell never breaks the table: '|' and newlines are escaped.
std::string md(const std::string& t) {
  std::string o;
  for (char c : t) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}

// --ablation (issue 17): ours, the paper-literal mode, and one row per departure from the paper,
// each flipping the one switch that apply_paper_literal() (app/config/app_config.hpp) would set.
struct Variant {
  const char* name;
  std::vector<std::string> sets;
  bool planner;  // the variant changes the planner (so the disc maps' planner-only rows differ from ours)
};
const std::vector<Variant> kAblation = {
    {"ours", {}, true},
    {"literal (all)", {"planner.literal=true"}, true},
    {"lambda_heu 1", {"planner.astar.lambda_heu=1"}, true},
    {"(12) as printed", {"planner.astar.cost_per_duration=false"}, true},
    {"m_o a count", {"planner.astar.obstacle_count=true"}, true},
    {"J_o/J_d at waypoints", {"planner.optimizer.waypoint_penalties=true"}, true},
    {"{s,v} pairs", {"planner.optimizer.sv_pairs=true"}, true},
    {"no J_e", {"planner.optimizer.weight_energy=0"}, true},
    {"no guide tube", {"planner.optimizer.guide_tube=false"}, true},
    {"+ J_o corridor scaling", {"planner.optimizer.corridor_clearance=true"}, true},
    {"+ geodesic A* heuristic", {"planner.astar.geodesic_heuristic=true"}, true},
    {"law unmodified on narrow terrain", {"narrow_terrain.heading_hold=false"}, false},
    {"law unmodified, targets not steered", {"narrow_terrain.heading_hold=false", "narrow_terrain.steer_gain=0"}, false},
    // The lead is per body: the A1's is 0 (reactive), the ideal body's 0.1 s (kinematic); each row
    // is the other choice, and equal to ours on the other backend.
    {"+ 0.1 s lead on the A1", {"reactive.lag_compensation_s=0.1"}, false},
    {"no lead on the ideal body", {"kinematic.lag_compensation_s=0"}, false},
    {"plan clock not held", {"local_target.hold_plan_clock=false"}, false},
    {"no retime after a push", {"local_target.retime_deviation=0"}, false},
    {"+ targets renewed at arrival", {"local_target.renew_at_T=false"}, false},
};

std::string slug(const std::string& name) {
  std::string o;
  for (char ch : name) o += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return o;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    json r;
    in >> r;
    return r;
  } catch (const std::exception&) {
    return nullptr;
  }
}

json job_fields(const Job& job) {
  json s;
  s["scenario"] = stem(job.scenario);
  if (!job.variant.empty()) s["variant"] = job.variant;
  if (!job.sets.empty()) s["sets"] = job.sets;
  s["kind"] = job.plan_only ? "plan" : "run";
  if (!job.plan_only) {
    s["controller"] = job.controller;
    s["backend"] = job.backend;
  }
  s["exit_code"] = job.exit_code;
  s["wall_s"] = job.wall_s;
  s["cpu_s"] = job.cpu_s;
  s["report"] = std::filesystem::path(job.report).filename().string();
  return s;
}

// The headline figures of one run report (`ptnav run --report`).
json run_summary(const Job& job, const json& r) {
  json s = job_fields(job);
  if (!r.is_object()) {
    s["outcome"] = fmt::format("no report (exit {}; see {})", job.exit_code, std::filesystem::path(job.log).filename().string());
    return s;
  }
  int reached = 0, goals = 0;
  if (r.contains("goals") && r["goals"].is_array()) {
    for (const auto& g : r["goals"]) {
      ++goals;
      reached += g.is_object() && g.value("reached", false) ? 1 : 0;
    }
  }
  s["outcome"] = text(r, "outcome");
  s["success"] = goals > 0 && reached == goals;
  s["goals_reached"] = reached;
  s["goals"] = goals;
  s["time_to_goals_s"] = s["success"].get<bool>() ? opt(num(r, "sim_time_s")) : json(nullptr);
  s["sim_time_s"] = opt(num(r, "sim_time_s"));
  s["real_time_factor"] = opt(num(r, "real_time_factor"));
  const auto sim = num(r, "sim_time_s");
  s["sim_s_per_cpu_s"] = sim && job.cpu_s > 0 ? json(*sim / job.cpu_s) : json(nullptr);
  for (const char* k : {"collisions", "falls", "replans", "plan_failures", "saturated_ticks"})
    s[k] = r.contains(k) && r[k].is_number() ? r[k] : json(nullptr);  // counts stay integers
  s["min_clearance_m"] = opt(num(r, "min_clearance_m"));
  const json a = r.contains("arrival_time_error") ? r["arrival_time_error"] : json::object();
  s["r_at_T_mean_m"] = at(a, {"r_at_T", "mean"});
  s["r_at_T_max_m"] = at(a, {"r_at_T", "max"});
  s["r_at_T_count"] = at(a, {"r_at_T", "count"});
  s["r_at_T_all_mean_m"] = at(a, {"r_at_T_all", "mean"});
  s["targets"] = a.contains("targets") && a["targets"].is_number() ? a["targets"] : json(nullptr);
  s["reached_by_T"] = a.contains("reached_by_T") && a["reached_by_T"].is_number() ? a["reached_by_T"] : json(nullptr);
  s["reached_by_T_fraction"] = opt(num(a, "reached_by_T_fraction"));
  s["superseded"] = a.contains("superseded") && a["superseded"].is_number() ? a["superseded"] : json(nullptr);
  s["arrival_error_mean_s"] = opt(num(a, "mean_s"));
  const auto ticks = num(at(r, {"control_loop"}), "ticks");
  const auto sat = num(r, "saturated_ticks");
  s["saturated_fraction"] = ticks && *ticks > 0 && sat ? json(*sat / *ticks) : json(nullptr);
  const auto ms = [&](std::initializer_list<const char*> path, const char* field) {
    const json st = at(r, path);
    const auto c = num(st, "count");
    const auto v = num(st, field);
    return c && *c > 0 && v ? json(1e3 * *v) : json(nullptr);
  };
  s["map_update_mean_ms"] = ms({"planner_time_s", "map_update"}, "mean");
  s["replan_mean_ms"] = ms({"planner_time_s", "total"}, "mean");
  s["replan_max_ms"] = ms({"planner_time_s", "total"}, "max");
  s["replan_count"] = at(r, {"planner_time_s", "total", "count"});
  s["law"] = r.contains("law") ? r["law"] : json(nullptr);
  return s;
}

// The headline figures of one plan report (`ptnav plan --json`, plan.schema.json).
json plan_summary(const Job& job, const json& r) {
  json s = job_fields(job);
  s["reachable"] = job.reachable;
  if (!r.is_object()) {
    s["outcome"] = fmt::format("no report (exit {}; see {})", job.exit_code, std::filesystem::path(job.log).filename().string());
    return s;
  }
  s["outcome"] = text(r, "status");
  s["success"] = r.value("success", false);
  s["duration_s"] = opt(num(r, "duration_s"));
  s["length_m"] = opt(num(r, "length_m"));
  s["min_clearance_m"] = opt(num(r, "min_clearance_m"));
  s["optimised"] = r.value("optimised", false);
  const auto total = num(at(r, {"compute_time"}), "total_s");
  s["plan_ms"] = total ? json(1e3 * *total) : json(nullptr);
  return s;
}

struct RunConditions {
  std::size_t runs{0};
  int jobs{1};
  int cpus{1};
  std::optional<double> load_start, load_end;
  double wall_s{0.0};
  double cpu_s{0.0};
};

std::string conditions_text(const RunConditions& c) {
  return fmt::format("{} runs, --jobs {} on {} CPUs; load average {} at the start, {} at the end; {:.0f} s wall, "
                     "{:.0f} s CPU (user + sys of the runs)",
                     c.runs, c.jobs, c.cpus, load_text(c.load_start), load_text(c.load_end), c.wall_s, c.cpu_s);
}

std::string markdown(const std::vector<json>& runs, const std::string& command, const RunConditions& c) {
  std::ostringstream o;
  o << "Generated by `" << command << "` (" << conditions_text(c) << ").\n\n";
  o << "| experiment | controller | backend | goals | time to goals [s] | collisions | falls | replans "
       "| reached by T | r(T) mean (max) [m] | r(T) all, mean [m] | saturated ticks | real-time factor (wall) "
       "| CPU [s] | outcome |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : runs) {
    const auto by_T = integer(s, "reached_by_T"), targets = integer(s, "targets");
    const auto frac = num(s, "reached_by_T_fraction");
    const std::string by_T_text =
        by_T && targets ? fmt::format("{} of {} ({} %)", *by_T, *targets, f(frac ? std::optional(100 * *frac) : std::nullopt, "{:.0f}"))
                        : "–";
    const auto goals = integer(s, "goals"), reached = integer(s, "goals_reached");
    const auto sat = num(s, "saturated_fraction");
    o << "| " << md(text(s, "scenario")) << " | " << text(s, "controller") << " | " << text(s, "backend") << " | "
      << (goals && reached ? fmt::format("{}/{}", *reached, *goals) : "–") << " | " << cell(s, "time_to_goals_s", "{:.1f}")
      << " | " << count_cell(s, "collisions") << " | " << count_cell(s, "falls") << " | " << count_cell(s, "replans")
      << " | " << by_T_text << " | " << cell(s, "r_at_T_mean_m", "{:.3f}") << " (" << cell(s, "r_at_T_max_m", "{:.3f}")
      << ", n = " << count_cell(s, "r_at_T_count") << ") | " << cell(s, "r_at_T_all_mean_m", "{:.3f}") << " | "
      << f(sat ? std::optional(100 * *sat) : std::nullopt, "{:.1f} %") << " | " << cell(s, "real_time_factor", "{:.1f}")
      << " | " << cell(s, "cpu_s", "{:.1f}") << " | " << md(text(s, "outcome")) << " |\n";
  }
  o << "\nreached by T: local targets within the arrival tolerance by the first tick at or after t0 + T, of all set. "
       "r(T): the report's arrival_time_error.r_at_T, the distance left at t0 + T over the targets still active "
       "then (n of them); r(T) all: every target not replaced before T (r at arrival for those reached and left "
       "earlier). Real-time factor: sim time over the run's wall time, which parallel runs and other load stretch; "
       "CPU: user + sys of the run's process.\n";
  return o.str();
}

// Aggregates of one variant's runs.
struct VariantTotals {
  int runs{0}, succeeded{0};
  double time_sum{0.0};
  int time_n{0};
  double replan_weighted{0.0}, replan_n{0.0};
  std::optional<double> replan_max, clearance_min;
  double r_sum{0.0}, r_n{0.0};
  double by_T{0.0}, targets{0.0};
  // Disc maps (planner only).
  int plans{0}, plans_ok{0};
  std::vector<double> durations, plan_ms, clearances;
};

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
std::optional<double> med(const std::vector<double>& v) {
  return v.empty() ? std::nullopt : std::optional(median(v));
}

VariantTotals totals_of(const std::vector<json>& runs, const std::string& variant) {
  VariantTotals t;
  for (const auto& s : runs) {
    if (text(s, "variant") != variant) continue;
    const bool ok = s.value("success", false);
    if (text(s, "kind") == "plan") {
      if (!s.value("reachable", true)) continue;
      ++t.plans;
      if (!ok) continue;
      ++t.plans_ok;
      if (auto v = num(s, "duration_s")) t.durations.push_back(*v);
      if (auto v = num(s, "plan_ms")) t.plan_ms.push_back(*v);
      if (auto v = num(s, "min_clearance_m")) t.clearances.push_back(*v);
      continue;
    }
    ++t.runs;
    t.succeeded += ok ? 1 : 0;
    if (auto v = num(s, "time_to_goals_s")) {
      t.time_sum += *v;
      ++t.time_n;
    }
    const auto rm = num(s, "replan_mean_ms"), rc = num(s, "replan_count");
    if (rm && rc && *rc > 0) {
      t.replan_weighted += *rm * *rc;
      t.replan_n += *rc;
    }
    if (auto v = num(s, "replan_max_ms")) t.replan_max = std::max(t.replan_max.value_or(*v), *v);
    if (auto v = num(s, "min_clearance_m")) t.clearance_min = std::min(t.clearance_min.value_or(*v), *v);
    const auto r = num(s, "r_at_T_mean_m"), n = num(s, "r_at_T_count");
    if (r && n && *n > 0) {
      t.r_sum += *r * *n;
      t.r_n += *n;
    }
    if (auto v = num(s, "reached_by_T")) t.by_T += *v;
    if (auto v = num(s, "targets")) t.targets += *v;
  }
  return t;
}

// The ablation tables: a summary with one row per variant, then every run.
std::string ablation_markdown(const std::vector<json>& runs, const std::string& command, const RunConditions& c,
                              const std::vector<std::string>& backends, bool with_discs) {
  std::ostringstream o;
  o << "Generated by `" << command << "` (" << conditions_text(c) << "). PT law (ptc) only; backend "
    << fmt::format("{}", fmt::join(backends, ", ")) << ".\n\n";
  const VariantTotals ours = totals_of(runs, "ours");
  o << "| variant | experiments: all goals | time to goals, sum [s] | replan mean / max [ms] | min clearance [m] "
       "| r(T) mean [m] | reached by T";
  if (with_discs) o << " | disc maps solved | disc: duration, median [s] | disc: plan time, median [ms] | disc: clearance, median [m]";
  o << " |\n|---|---|---|---|---|---|---";
  if (with_discs) o << "|---|---|---|---";
  o << "|\n";
  for (const Variant& v : kAblation) {
    const VariantTotals t = totals_of(runs, v.name);
    if (t.runs == 0 && t.plans == 0) continue;
    std::string time = "–";
    if (t.time_n > 0) {
      time = fmt::format("{:.1f}", t.time_sum);
      if (t.time_n < t.runs) time += fmt::format(" ({} of {})", t.time_n, t.runs);
      else if (std::string(v.name) != "ours" && ours.time_n == t.time_n)
        time += fmt::format(" ({:+.1f})", t.time_sum - ours.time_sum);
    }
    o << "| " << md(v.name) << " | " << (t.runs ? fmt::format("{}/{}", t.succeeded, t.runs) : "–") << " | " << time << " | "
      << f(t.replan_n > 0 ? std::optional(t.replan_weighted / t.replan_n) : std::nullopt, "{:.1f}") << " / "
      << f(t.replan_max, "{:.1f}") << " | " << f(t.clearance_min, "{:.3f}") << " | "
      << f(t.r_n > 0 ? std::optional(t.r_sum / t.r_n) : std::nullopt, "{:.3f}") << " | "
      << (t.targets > 0 ? fmt::format("{:.0f} of {:.0f}", t.by_T, t.targets) : "–");
    if (with_discs) {
      if (!v.planner) {
        o << " | as ours (no planner switch) | | | ";
      } else {
        o << " | " << (t.plans ? fmt::format("{}/{}", t.plans_ok, t.plans) : "–") << " | " << f(med(t.durations), "{:.1f}")
          << " | " << f(med(t.plan_ms), "{:.1f}") << " | " << f(med(t.clearances), "{:.3f}");
      }
    }
    o << " |\n";
  }
  o << "\nexperiments: the five experiments (Section IV-B), `ptnav run S --headless --fast`; time to goals summed "
       "over the runs that reached every goal (the difference to ours when the same runs did); replan: the planner's "
       "full cycle time over all plans of the runs (wall clock, stretched by parallel runs and load); r(T): the "
       "report's arrival_time_error.r_at_T pooled over the runs; disc maps: planner only (`ptnav plan`, exact map, "
       "start (1, 1) to goal (19, 19)), counted over the maps with a grid path at our inflation.\n\n";
  o << "| variant | experiment | success | goals | time to goals [s] | collisions | falls | replans | replan mean / max [ms] "
       "| min clearance [m] | reached by T | r(T) mean [m] | r(T) all, mean [m] | CPU [s] | outcome |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : runs) {
    if (text(s, "kind") == "plan") continue;
    const auto by_T = integer(s, "reached_by_T"), targets = integer(s, "targets");
    const auto goals = integer(s, "goals"), reached = integer(s, "goals_reached");
    o << "| " << md(text(s, "variant")) << " | " << md(text(s, "scenario")) << " | "
      << (s.value("success", false) ? "yes" : "no") << " | "
      << (goals && reached ? fmt::format("{}/{}", *reached, *goals) : "–") << " | " << cell(s, "time_to_goals_s", "{:.1f}")
      << " | " << count_cell(s, "collisions") << " | " << count_cell(s, "falls") << " | " << count_cell(s, "replans")
      << " | " << cell(s, "replan_mean_ms", "{:.1f}") << " / " << cell(s, "replan_max_ms", "{:.1f}") << " | "
      << cell(s, "min_clearance_m", "{:.3f}") << " | " << (by_T && targets ? fmt::format("{} of {}", *by_T, *targets) : "–")
      << " | " << cell(s, "r_at_T_mean_m", "{:.3f}") << " | " << cell(s, "r_at_T_all_mean_m", "{:.3f}") << " | "
      << cell(s, "cpu_s", "{:.1f}") << " | " << md(text(s, "outcome")) << " |\n";
  }
  o << "\nvariant: ours = the defaults; literal (all) = --set planner.literal=true; every other row flips one switch "
       "of the literal mode alone on top of ours (its --set is in report.json). Per-map disc rows are in report.json.\n";
  return o.str();
}

// Data files and a gnuplot script: per backend, one bar cluster per experiment (PT vs CLF).
void plots(const std::vector<json>& runs, const std::string& dir, const std::string& gnuplot) {
  std::map<std::string, std::map<std::string, std::map<std::string, json>>> by;  // backend/scenario/controller
  std::vector<std::string> order;
  for (const auto& s : runs) {
    const std::string sc = text(s, "scenario");
    if (std::find(order.begin(), order.end(), sc) == order.end()) order.push_back(sc);
    by[text(s, "backend")][sc][text(s, "controller")] = s;
  }
  const auto value = [](const json& s, const char* key, double scale) {
    const auto v = num(s, key);
    return v && std::isfinite(*v) ? fmt::format("{:.4f}", scale * *v) : std::string("NaN");
  };
  std::ofstream gp(dir + "/plots.gp");
  gp << "# Regenerate with: gnuplot plots.gp (in this directory)\nset terminal pngcairo size 900,420\n"
        "set datafile missing 'NaN'\nset style data histograms\nset style histogram clustered gap 1\n"
        "set style fill solid 0.8 border -1\nset xtics rotate by -20\nset key top left\nset grid ytics\nset yrange [0:*]\n";
  const struct { const char* key; double scale; const char* title; const char* file; } charts[] = {
      {"time_to_goals_s", 1.0, "time to all goals [s]", "time_to_goals"},
      {"reached_by_T_fraction", 100.0, "local targets reached by T [%]", "reached_by_T"},
      {"r_at_T_mean_m", 1.0, "r(T) of the targets active at T, mean [m]", "r_at_T"},
  };
  for (const auto& [backend, scen] : by) {
    const std::string dat = fmt::format("{}/{}.dat", dir, backend);
    std::ofstream d(dat);
    d << "# scenario";
    for (const auto& c : charts) d << " ptc_" << c.file << " clf_" << c.file;
    d << "\n";
    for (const std::string& sc : order) {
      if (!scen.count(sc)) continue;
      d << '"' << sc << '"';  // quoted: a scenario name with a space stays one column
      for (const auto& c : charts) {
        for (const char* ctl : {"ptc", "clf"}) {
          const auto it = scen.at(sc).find(ctl);
          d << " " << (it == scen.at(sc).end() ? std::string("NaN") : value(it->second, c.key, c.scale));
        }
      }
      d << "\n";
    }
    for (std::size_t k = 0; k < std::size(charts); ++k) {
      gp << fmt::format("set output '{}-{}.png'\nset title '{} ({} backend)'\n", backend, charts[k].file, charts[k].title,
                        backend);
      gp << fmt::format("plot '{}.dat' using {}:xtic(1) title 'PT (7)', '' using {} title 'CLF (9)'\n", backend, 2 + 2 * k,
                        3 + 2 * k);
    }
  }
  gp.close();
  if (gnuplot.empty()) return;
  // A missing gnuplot is not an error: the data and the script are there for later.
  const bool has_path = gnuplot.find('/') != std::string::npos;
  const std::string probe = has_path ? fmt::format("test -x '{}'", gnuplot) : fmt::format("command -v '{}' >/dev/null 2>&1", gnuplot);
  if (std::system(probe.c_str()) != 0) {
    spdlog::warn("experiments: '{}' not found; no PNGs ({}/plots.gp and the .dat files are written)", gnuplot, dir);
    return;
  }
  const std::string cmd = fmt::format("cd '{}' && '{}' plots.gp > plots.log 2>&1", dir, gnuplot);
  if (std::system(cmd.c_str()) != 0)
    spdlog::warn("experiments: gnuplot failed (see {}/plots.log); {}/plots.gp and the .dat files are written", dir, dir);
}

}  // namespace

void add_experiments_command(CLI::App* app, CliContext* ctx) {
  struct Options {
    std::vector<std::string> scenarios;
    std::string controllers{"ptc,clf"};
    std::string backends{"sim"};
    int jobs{2};
    std::string out{"out/experiments"};
    std::string map{"sensed"};
    std::uint64_t seed{1};
    std::string gnuplot{"gnuplot"};
    bool no_plots{false};
    bool only_given{false};
    bool ablation{false};
    int discs{20};
  };
  static Options o;
  CLI::App* cmd = app->add_subcommand(
      "experiments", "run the five experiments of Section IV-B (and scenario files given) in parallel and tabulate them");
  cmd->add_option("SCENARIO", o.scenarios, "extra scenario files or names (added to the five experiments)");
  cmd->add_flag("--only", o.only_given, "run only the scenarios given, not the five experiments");
  cmd->add_option("--controller", o.controllers, "comma-separated: ptc, clf (not with --ablation, which runs ptc)")
      ->capture_default_str();
  cmd->add_option("--backend", o.backends, "comma-separated: sim (Bullet A1, --map applies), kinematic (exact map)")
      ->capture_default_str();
  cmd->add_option("--jobs", o.jobs, "runs in parallel (processes; more than the CPUs stretches wall-clock figures)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--out", o.out, "output directory")->capture_default_str();
  cmd->add_option("--map", o.map, "map of the sim backend: sensed or exact")
      ->check(CLI::IsMember({"sensed", "exact"}))
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of every run")->capture_default_str();
  cmd->add_option("--gnuplot", o.gnuplot, "gnuplot program")->capture_default_str();
  cmd->add_flag("--ablation", o.ablation,
                "run ours, the paper-literal mode (planner.literal) and one variant per departure from the paper "
                "(PT law only) on the experiments and the --discs disc maps; writes DIR/ablation.md");
  cmd->add_option("--discs", o.discs,
                  "--ablation: how many random disc maps of Section IX (seeds 1000, 1001, ...) to plan on; 0: none")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--no-plots", o.no_plots, "no PNGs (the .dat files and plots.gp are still written)");
  cmd->callback([ctx, cmd] {
    guarded(ctx, [ctx, cmd] {
      const std::vector<std::string> controllers = split_list(o.controllers), backends = split_list(o.backends);
      for (const auto& c : controllers)
        if (c != "ptc" && c != "clf") throw LoadError("--controller", 0, o.controllers, "expected ptc and/or clf, got '" + c + "'");
      for (const auto& b : backends)
        if (b != "sim" && b != "kinematic")
          throw LoadError("--backend", 0, o.backends, "expected sim and/or kinematic, got '" + b + "'");
      if (controllers.empty() || backends.empty()) throw LoadError("--controller/--backend", 0, "", "nothing to run");
      if (o.ablation && cmd->count("--controller") > 0)
        throw LoadError("--controller", 0, o.controllers, "--ablation runs the PT law (ptc) only; leave --controller out");
      const AppConfig& config = ctx->config();  // a bad --config / --set fails here, once, not in every child
      std::vector<std::string> scenarios = o.only_given ? std::vector<std::string>{} : kExperiments;
      scenarios.insert(scenarios.end(), o.scenarios.begin(), o.scenarios.end());
      const int discs = o.ablation ? o.discs : 0;
      if (scenarios.empty() && discs == 0) throw LoadError("SCENARIO", 0, "", "--only needs at least one scenario");
      for (const auto& s : scenarios) (void)resolve_scenario_path(s);  // an unknown name fails before any run
      std::filesystem::create_directories(o.out);
      const std::string exe = self_exe();
      std::vector<Job> jobs;
      if (o.ablation) {
        for (const auto& b : backends)
          for (const Variant& v : kAblation)
            for (const auto& s : scenarios) {
              const std::string name = fmt::format("{}-{}-{}", stem(s), slug(v.name), b);
              Job j;
              j.scenario = s;
              j.controller = "ptc";
              j.backend = b;
              j.variant = v.name;
              j.sets = v.sets;
              j.report = o.out + "/" + name + ".json";
              j.log = o.out + "/" + name + ".log";
              jobs.push_back(j);
            }
        // The disc maps, planner only: written as scenario files, planned by `ptnav plan` per variant.
        if (discs > 0) std::filesystem::create_directories(o.out + "/discs");
        for (int k = 0; k < discs; ++k) {
          const Scenario map = disc_map(kFirstDiscMapSeed + static_cast<std::uint64_t>(k));
          const std::string file = o.out + "/discs/" + map.name + ".yaml";
          save_scenario(map, file);
          const GridPlanningMap grid = GridPlanningMap::from_scenario(map, {}, config.mapping);
          const bool reachable = grid_reachable(grid, map.robot.start.head<2>(), map.goals[0].position);
          for (const Variant& v : kAblation) {
            if (!v.planner) continue;
            const std::string name = fmt::format("discs/{}-{}", map.name, slug(v.name));
            Job j;
            j.plan_only = true;
            j.scenario = file;
            j.variant = v.name;
            j.sets = v.sets;
            j.reachable = reachable;
            j.report = o.out + "/" + name + ".json";
            j.log = o.out + "/" + name + ".log";
            jobs.push_back(j);
          }
        }
      } else {
        for (const auto& b : backends)
          for (const auto& s : scenarios)
            for (const auto& c : controllers) {
              const std::string name = fmt::format("{}-{}-{}", stem(s), c, b);
              Job j;
              j.scenario = s;
              j.controller = c;
              j.backend = b;
              j.report = o.out + "/" + name + ".json";
              j.log = o.out + "/" + name + ".log";
              jobs.push_back(j);
            }
      }
      RunConditions cond;
      cond.runs = jobs.size();
      cond.jobs = o.jobs;
      cond.cpus = online_cpus();
      cond.load_start = load_average();
      spdlog::info("experiments: {} runs, {} at a time on {} CPUs, load average {} now", jobs.size(), o.jobs, cond.cpus,
                   load_text(cond.load_start));
      if (o.jobs > cond.cpus)
        spdlog::warn("experiments: --jobs {} > {} CPUs: the runs share cores, so their wall-clock figures (real-time "
                     "factor, replan times) are stretched; CPU times are not",
                     o.jobs, cond.cpus);
      // Run: at most --jobs children at a time; each child is `ptnav [--config] [--set]... run|plan ...`.
      const auto t_start = std::chrono::steady_clock::now();
      std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
      std::size_t next = 0, done = 0;
      Progress progress(jobs.size());
      progress.update(0, 0, "");
      while (done < jobs.size()) {
        while (next < jobs.size() && static_cast<int>(running.size()) < o.jobs) {
          const Job& j = jobs[next];
          std::vector<std::string> args{exe, "--log-level", "warn"};
          if (!ctx->config_path.empty()) args.insert(args.end(), {"--config", ctx->config_path});
          for (const auto& kv : ctx->overrides) args.insert(args.end(), {"--set", kv});
          for (const auto& kv : j.sets) args.insert(args.end(), {"--set", kv});
          if (j.plan_only) {
            args.insert(args.end(), {"plan", j.scenario, "--deterministic", "--json", j.report});
          } else {
            args.insert(args.end(), {"run", j.scenario, "--headless", "--fast", "--controller", j.controller, "--backend",
                                     j.backend, "--map", j.backend == "kinematic" ? "exact" : o.map, "--seed",
                                     std::to_string(o.seed), "--report", j.report});
          }
          std::filesystem::remove(j.report);
          running[spawn(args, j.log)] = {next, std::chrono::steady_clock::now()};
          ++next;
        }
        int status = 0;
        rusage ru{};
        const pid_t pid = wait4(-1, &status, 0, &ru);
        if (pid < 0) {
          if (errno == EINTR) continue;
          throw std::runtime_error(std::string("experiments: wait4: ") + std::strerror(errno));
        }
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        Job& j = jobs[it->second.first];
        j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        j.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
        j.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                  1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
        cond.cpu_s += j.cpu_s;
        running.erase(it);
        ++done;
        progress.update(done, running.size(),
                        fmt::format("{}: exit {} in {:.0f} s wall, {:.1f} s CPU", job_name(j), j.exit_code, j.wall_s, j.cpu_s));
      }
      progress.finish();
      cond.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      cond.load_end = load_average();
      // Collect.
      std::vector<json> runs;
      bool all_reports = true, all_ok = true;
      for (const Job& j : jobs) {
        const json r = read_json(j.report);
        if (!r.is_object()) {
          spdlog::error("experiments: {} wrote no report (exit {}); see {}", j.report, j.exit_code, j.log);
          all_reports = false;
        }
        all_ok = all_ok && j.exit_code == 0;
        runs.push_back(j.plan_only ? plan_summary(j, r) : run_summary(j, r));
      }
      std::string command = "ptnav";
      if (!ctx->config_path.empty()) command += " --config " + ctx->config_path;
      for (const auto& kv : ctx->overrides) command += " --set " + kv;
      command += " experiments";
      if (o.ablation) command += " --ablation";
      else command += " --controller " + o.controllers;
      command += fmt::format(" --backend {} --map {} --seed {}", o.backends, o.map, o.seed);
      if (o.ablation) command += fmt::format(" --discs {}", o.discs);
      command += fmt::format(" --jobs {} --out {}", o.jobs, o.out);
      if (o.only_given) command += " --only";
      for (const auto& s : o.scenarios) command += " " + s;
      json report;
      report["command"] = command;
      report["conditions"] = {{"runs", cond.runs},          {"jobs", cond.jobs},
                              {"cpus", cond.cpus},          {"load_average_start", opt(cond.load_start)},
                              {"load_average_end", opt(cond.load_end)}, {"wall_s", cond.wall_s},
                              {"cpu_s", cond.cpu_s}};
      report["runs"] = runs;
      std::ofstream(o.out + "/report.json") << report.dump(2) << "\n";
      const std::string table = o.ablation ? ablation_markdown(runs, command, cond, backends, discs > 0)
                                           : markdown(runs, command, cond);
      const std::string table_file = o.out + (o.ablation ? "/ablation.md" : "/table.md");
      std::ofstream(table_file) << table;
      if (!o.ablation) plots(runs, o.out, o.no_plots ? std::string() : o.gnuplot);
      std::cout << table;
      spdlog::info("experiments: {}; {}/report.json, {}", conditions_text(cond), o.out, table_file);
      // A run that failed its goals is a result of the ablation (its row says so); elsewhere it is a failure.
      if (!all_reports) return kExitFailure;
      if (!o.ablation && !all_ok) {
        spdlog::warn("experiments: some runs failed (see the outcome column)");
        return kExitFailure;
      }
      return kExitOk;
    });
  });
}

}  // namespace ptnav::app
