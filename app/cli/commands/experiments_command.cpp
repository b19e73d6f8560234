// `ptnav experiments [SCENARIO...] [--controller ptc,clf] [--backend sim,kinematic] [--jobs N] --out DIR`:
// the five experiments of Section IV-B (and any scenario files given), each run as its own process
// (this binary's `run SCENARIO --headless --fast --report`, so runs are isolated and parallel), with
// a progress bar on stderr. Writes DIR/<scenario>-<controller>-<backend>.json (the run reports),
// DIR/report.json (every run's headline figures), DIR/table.md (the README's tables) and, with
// gnuplot, DIR/*.png from DIR/*.dat (arrival promise, time to goals, PT vs CLF).
// With --ablation: ours, the paper-literal mode and one row per departure (kAblation), PT law only,
// DIR/ablation.md instead of table.md.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"

extern char** environ;

namespace ptnav::app {
namespace {

const std::vector<std::string> kExperiments = {"indoor", "disturbances", "bridge", "bridge-detour", "grassland"};

// One run of the matrix.
struct Job {
  std::string scenario;    // built-in name or file
  std::string controller;  // ptc | clf
  std::string backend;     // sim | kinematic
  std::string variant;     // --ablation: the row's name ("ours", "literal", one per departure); empty otherwise
  std::vector<std::string> sets;  // --ablation: the row's --set overrides
  std::string report;      // DIR/<name>.json
  std::string log;         // DIR/<name>.log (the run's stderr and stdout)
  int exit_code{-1};
  double wall_s{0.0};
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

void progress(std::size_t done, std::size_t total, std::size_t running, const std::string& last) {
  constexpr int kWidth = 30;
  const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
  std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
            << std::string(static_cast<std::size_t>(kWidth - filled), '.') << "] " << done << "/" << total << " done, "
            << running << " running" << (last.empty() ? "" : "; last: " + last) << "\x1b[K" << std::flush;
}

// Formatting helpers for the tables (a missing figure is "–").
std::string f(const nlohmann::json& v, const char* spec = "{:.2f}") {
  return v.is_number() ? fmt::format(fmt::runtime(spec), v.get<double>()) : std::string("–");
}
nlohmann::json at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* p = &j;
  for (const char* k : path) {
    if (!p->is_object() || !p->contains(k)) return nullptr;
    p = &(*p)[k];
  }
  return *p;
}

// --ablation (issue 17): ours, the paper-literal mode, and one row per departure from the paper,
// each flipping the one switch that apply_paper_literal() (app/config/app_config.hpp) would set.
struct Variant {
  const char* name;
  std::vector<std::string> sets;
};
const std::vector<Variant> kAblation = {
    {"ours", {}},
    {"literal (all)", {"planner.literal=true"}},
    {"lambda_heu 1", {"planner.astar.lambda_heu=1"}},
    {"(12) as printed", {"planner.astar.cost_per_duration=false"}},
    {"m_o a count", {"planner.astar.obstacle_count=true"}},
    {"J_o/J_d at waypoints", {"planner.optimizer.waypoint_penalties=true"}},
    {"{s,v} pairs", {"planner.optimizer.sv_pairs=true"}},
    {"no J_e", {"planner.optimizer.weight_energy=0"}},
    {"J_o without corridor scaling", {"planner.optimizer.corridor_clearance=false"}},
    {"narrow targets not steered", {"narrow_terrain.steer_gain=0"}},
    {"+ heading hold (an addition)", {"narrow_terrain.heading_hold=true"}},
};

std::string slug(const std::string& name) {
  std::string o;
  for (char ch : name) o += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return o;
}

// The headline figures of one run report.
nlohmann::json summary(const Job& job, const nlohmann::json& r) {
  nlohmann::json s;
  s["scenario"] = stem(job.scenario);
  if (!job.variant.empty()) s["variant"] = job.variant;
  s["controller"] = job.controller;
  s["backend"] = job.backend;
  s["exit_code"] = job.exit_code;
  s["wall_s"] = job.wall_s;
  s["report"] = std::filesystem::path(job.report).filename().string();
  if (r.is_null()) {
    s["outcome"] = "no report";
    return s;
  }
  int reached = 0, goals = 0;
  for (const auto& g : r.value("goals", nlohmann::json::array())) {
    ++goals;
    reached += g.value("reached", false) ? 1 : 0;
  }
  s["outcome"] = r.value("outcome", "?");
  s["goals_reached"] = reached;
  s["goals"] = goals;
  s["time_to_goals_s"] = reached == goals && goals > 0 ? r["sim_time_s"] : nlohmann::json(nullptr);
  s["sim_time_s"] = r["sim_time_s"];
  s["real_time_factor"] = r["real_time_factor"];
  s["collisions"] = r["collisions"];
  s["falls"] = r["falls"];
  s["replans"] = r["replans"];
  s["min_clearance_m"] = r["min_clearance_m"];
  const nlohmann::json a = r.value("arrival_time_error", nlohmann::json::object());
  s["r_at_T_mean_m"] = at(a, {"r_at_T", "count"}).is_number() && at(a, {"r_at_T", "count"}).get<int>() > 0
                           ? at(a, {"r_at_T", "mean"}) : nlohmann::json(0.0);
  s["r_at_T_count"] = at(a, {"r_at_T", "count"});
  s["r_at_T_all_mean_m"] = at(a, {"r_at_T_all", "mean"});
  s["targets"] = a.value("targets", nlohmann::json(nullptr));
  s["reached_by_T"] = a.value("reached_by_T", nlohmann::json(nullptr));
  s["reached_by_T_fraction"] = a.value("reached_by_T_fraction", nlohmann::json(nullptr));
  s["superseded"] = a.value("superseded", nlohmann::json(nullptr));
  s["arrival_error_mean_s"] = a.value("mean_s", nlohmann::json(nullptr));
  const double ticks = at(r, {"control_loop", "ticks"}).is_number() ? at(r, {"control_loop", "ticks"}).get<double>() : 0.0;
  s["saturated_fraction"] = ticks > 0 ? nlohmann::json(r["saturated_ticks"].get<double>() / ticks) : nlohmann::json(nullptr);
  s["map_update_mean_ms"] = at(r, {"planner_time_s", "map_update", "count"}).is_number() &&
                                    at(r, {"planner_time_s", "map_update", "count"}).get<int>() > 0
                                ? nlohmann::json(1e3 * at(r, {"planner_time_s", "map_update", "mean"}).get<double>())
                                : nlohmann::json(nullptr);
  s["replan_mean_ms"] = at(r, {"planner_time_s", "total", "count"}).is_number() &&
                                at(r, {"planner_time_s", "total", "count"}).get<int>() > 0
                            ? nlohmann::json(1e3 * at(r, {"planner_time_s", "total", "mean"}).get<double>())
                            : nlohmann::json(nullptr);
  s["replan_max_ms"] = at(r, {"planner_time_s", "total", "max"}).is_number()
                           ? nlohmann::json(1e3 * at(r, {"planner_time_s", "total", "max"}).get<double>())
                           : nlohmann::json(nullptr);
  return s;
}

std::string markdown(const std::vector<nlohmann::json>& runs, const std::string& command) {
  std::ostringstream o;
  o << "Generated by `" << command << "`.\n\n";
  o << "| experiment | controller | backend | goals | time to goals [s] | collisions | falls | replans "
       "| reached by T | r(T) missed, mean [m] | r(T) all, mean [m] | saturated ticks | real-time factor | outcome |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : runs) {
    const std::string by_T = s.contains("reached_by_T") && s["reached_by_T"].is_number()
                                 ? fmt::format("{} of {} ({} %)", s["reached_by_T"].get<int>(), s["targets"].get<int>(),
                                               f(s["reached_by_T_fraction"].is_number()
                                                     ? nlohmann::json(100 * s["reached_by_T_fraction"].get<double>())
                                                     : nlohmann::json(nullptr),
                                                 "{:.0f}"))
                                 : "–";
    o << "| " << s["scenario"].get<std::string>() << " | " << s["controller"].get<std::string>() << " | "
      << s["backend"].get<std::string>() << " | "
      << (s.contains("goals") ? fmt::format("{}/{}", s["goals_reached"].get<int>(), s["goals"].get<int>()) : "–") << " | "
      << f(s.value("time_to_goals_s", nlohmann::json(nullptr)), "{:.1f}") << " | "
      << (s.contains("collisions") ? s["collisions"].dump() : "–") << " | " << (s.contains("falls") ? s["falls"].dump() : "–")
      << " | " << (s.contains("replans") ? s["replans"].dump() : "–") << " | " << by_T << " | "
      << f(s.value("r_at_T_mean_m", nlohmann::json(nullptr))) << " (" << s.value("r_at_T_count", nlohmann::json(0)).dump()
      << ") | " << f(s.value("r_at_T_all_mean_m", nlohmann::json(nullptr)), "{:.3f}") << " | "
      << f(s.value("saturated_fraction", nlohmann::json(nullptr)).is_number()
               ? nlohmann::json(100 * s["saturated_fraction"].get<double>())
               : nlohmann::json(nullptr),
           "{:.1f} %")
      << " | " << f(s.value("real_time_factor", nlohmann::json(nullptr)), "{:.1f}") << " | "
      << s["outcome"].get<std::string>() << " |\n";
  }
  o << "\nreached by T: local targets within the arrival tolerance by the first tick at or after t0 + T, of all set. "
       "r(T) missed: the distance left at T over the targets still short then (their count in brackets); "
       "r(T) all: every target not replaced before T (r at arrival for those reached earlier).\n";
  return o.str();
}

// The ablation table: one row per variant and experiment.
std::string ablation_markdown(const std::vector<nlohmann::json>& runs, const std::string& command) {
  std::ostringstream o;
  o << "Generated by `" << command << "`.\n\n";
  o << "| variant | experiment | goals | time to goals [s] | collisions | falls | replans | replan mean / max [ms] "
       "| min clearance [m] | reached by T | r(T) all, mean [m] | outcome |\n";
  o << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : runs) {
    const std::string by_T = s.contains("reached_by_T") && s["reached_by_T"].is_number()
                                 ? fmt::format("{} of {}", s["reached_by_T"].get<int>(), s["targets"].get<int>())
                                 : "–";
    o << "| " << s.value("variant", std::string("?")) << " | " << s["scenario"].get<std::string>() << " | "
      << (s.contains("goals") ? fmt::format("{}/{}", s["goals_reached"].get<int>(), s["goals"].get<int>()) : "–") << " | "
      << f(s.value("time_to_goals_s", nlohmann::json(nullptr)), "{:.1f}") << " | "
      << (s.contains("collisions") ? s["collisions"].dump() : "–") << " | " << (s.contains("falls") ? s["falls"].dump() : "–")
      << " | " << (s.contains("replans") ? s["replans"].dump() : "–") << " | "
      << f(s.value("replan_mean_ms", nlohmann::json(nullptr)), "{:.1f}") << " / "
      << f(s.value("replan_max_ms", nlohmann::json(nullptr)), "{:.1f}") << " | "
      << f(s.value("min_clearance_m", nlohmann::json(nullptr)), "{:.3f}") << " | " << by_T << " | "
      << f(s.value("r_at_T_all_mean_m", nlohmann::json(nullptr)), "{:.3f}") << " | " << s["outcome"].get<std::string>()
      << " |\n";
  }
  o << "\nvariant: ours = the defaults; literal (all) = --set planner.literal=true; every other row flips one switch "
       "of the literal mode alone on top of ours (its --set is in report.json). replan: the planner's full cycle time "
       "(wall clock, this machine). r(T) all: the distance left at t0 + T over the local targets not replaced before T.\n";
  return o.str();
}

// Data files and a gnuplot script: per backend, one bar cluster per experiment (PT vs CLF).
void plots(const std::vector<nlohmann::json>& runs, const std::string& dir, const std::string& gnuplot) {
  std::map<std::string, std::map<std::string, std::map<std::string, nlohmann::json>>> by;  // backend/scenario/controller
  std::vector<std::string> order;
  for (const auto& s : runs) {
    const std::string sc = s["scenario"].get<std::string>();
    if (std::find(order.begin(), order.end(), sc) == order.end()) order.push_back(sc);
    by[s["backend"].get<std::string>()][sc][s["controller"].get<std::string>()] = s;
  }
  const auto num = [](const nlohmann::json& s, const char* key, double scale) {
    return s.contains(key) && s[key].is_number() ? fmt::format("{:.4f}", scale * s[key].get<double>()) : std::string("NaN");
  };
  std::ofstream gp(dir + "/plots.gp");
  gp << "# Regenerate with: gnuplot plots.gp (in this directory)\nset terminal pngcairo size 900,420\n"
        "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
        "set xtics rotate by -20\nset key top left\nset grid ytics\n";
  const struct { const char* key; double scale; const char* title; const char* file; } charts[] = {
      {"time_to_goals_s", 1.0, "time to all goals [s]", "time_to_goals"},
      {"reached_by_T_fraction", 100.0, "local targets reached by T [%]", "reached_by_T"},
      {"r_at_T_all_mean_m", 1.0, "r(T) over all targets, mean [m]", "r_at_T"},
  };
  for (const auto& [backend, scen] : by) {
    const std::string dat = fmt::format("{}/{}.dat", dir, backend);
    std::ofstream d(dat);
    d << "# scenario";
    for (const auto& c : charts) d << " ptc_" << c.file << " clf_" << c.file;
    d << "\n";
    for (const std::string& sc : order) {
      if (!scen.count(sc)) continue;
      d << sc;
      for (const auto& c : charts) {
        for (const char* ctl : {"ptc", "clf"}) {
          const auto it = scen.at(sc).find(ctl);
          d << " " << (it == scen.at(sc).end() ? std::string("NaN") : num(it->second, c.key, c.scale));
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
  const std::string cmd = fmt::format("cd '{}' && '{}' plots.gp 2>&1", dir, gnuplot);
  if (std::system(cmd.c_str()) != 0) spdlog::warn("experiments: gnuplot failed; {}/plots.gp and the .dat files are written", dir);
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
  };
  static Options o;
  CLI::App* cmd = app->add_subcommand(
      "experiments", "run the five experiments of Section IV-B (and scenario files given) in parallel and tabulate them");
  cmd->add_option("SCENARIO", o.scenarios, "extra scenario files or names (added to the five experiments)");
  cmd->add_flag("--only", o.only_given, "run only the scenarios given, not the five experiments");
  cmd->add_option("--controller", o.controllers, "comma-separated: ptc, clf")->capture_default_str();
  cmd->add_option("--backend", o.backends, "comma-separated: sim (Bullet A1, --map applies), kinematic (exact map)")
      ->capture_default_str();
  cmd->add_option("--jobs", o.jobs, "runs in parallel (processes)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--out", o.out, "output directory")->capture_default_str();
  cmd->add_option("--map", o.map, "map of the sim backend: sensed or exact")
      ->check(CLI::IsMember({"sensed", "exact"}))
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "seed of every run")->capture_default_str();
  cmd->add_option("--gnuplot", o.gnuplot, "gnuplot program")->capture_default_str();
  cmd->add_flag("--ablation", o.ablation,
                "run ours, the paper-literal mode (planner.literal) and one variant per departure from the paper "
                "(PT law only); writes DIR/ablation.md");
  cmd->add_flag("--no-plots", o.no_plots, "no PNGs (the .dat files and plots.gp are still written)");
  cmd->callback([ctx] {
    guarded(ctx, [ctx] {
      const std::vector<std::string> controllers = split_list(o.controllers), backends = split_list(o.backends);
      for (const auto& c : controllers)
        if (c != "ptc" && c != "clf") throw LoadError("--controller", 0, o.controllers, "expected ptc and/or clf, got '" + c + "'");
      for (const auto& b : backends)
        if (b != "sim" && b != "kinematic")
          throw LoadError("--backend", 0, o.backends, "expected sim and/or kinematic, got '" + b + "'");
      if (controllers.empty() || backends.empty()) throw LoadError("--controller/--backend", 0, "", "nothing to run");
      (void)ctx->config();  // a bad --config / --set fails here, once, not in every child
      std::vector<std::string> scenarios = o.only_given ? std::vector<std::string>{} : kExperiments;
      scenarios.insert(scenarios.end(), o.scenarios.begin(), o.scenarios.end());
      if (scenarios.empty()) throw LoadError("SCENARIO", 0, "", "--only needs at least one scenario");
      std::filesystem::create_directories(o.out);
      const std::string exe = self_exe();
      std::vector<Job> jobs;
      if (o.ablation) {
        for (const auto& b : backends)
          for (const Variant& v : kAblation)
            for (const auto& s : scenarios) {
              const std::string name = fmt::format("{}-{}-{}", stem(s), slug(v.name), b);
              jobs.push_back(Job{s, "ptc", b, v.name, v.sets, o.out + "/" + name + ".json", o.out + "/" + name + ".log"});
            }
      } else {
        for (const auto& b : backends)
          for (const auto& s : scenarios)
            for (const auto& c : controllers) {
              const std::string name = fmt::format("{}-{}-{}", stem(s), c, b);
              jobs.push_back(Job{s, c, b, {}, {}, o.out + "/" + name + ".json", o.out + "/" + name + ".log"});
            }
      }
      // Run: at most --jobs children at a time; each child is `ptnav [--config] [--set]... run ...`.
      std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
      std::size_t next = 0, done = 0;
      std::string last;
      progress(0, jobs.size(), 0, "");
      while (done < jobs.size()) {
        while (next < jobs.size() && static_cast<int>(running.size()) < o.jobs) {
          const Job& j = jobs[next];
          std::vector<std::string> args{exe, "--log-level", "warn"};
          if (!ctx->config_path.empty()) args.insert(args.end(), {"--config", ctx->config_path});
          for (const auto& kv : ctx->overrides) args.insert(args.end(), {"--set", kv});
          for (const auto& kv : j.sets) args.insert(args.end(), {"--set", kv});
          args.insert(args.end(), {"run", j.scenario, "--headless", "--fast", "--controller", j.controller, "--backend",
                                   j.backend, "--map", j.backend == "kinematic" ? "exact" : o.map, "--seed",
                                   std::to_string(o.seed), "--report", j.report});
          std::filesystem::remove(j.report);
          running[spawn(args, j.log)] = {next, std::chrono::steady_clock::now()};
          ++next;
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) throw std::runtime_error(std::string("experiments: waitpid: ") + std::strerror(errno));
        const auto it = running.find(pid);
        if (it == running.end()) continue;
        Job& j = jobs[it->second.first];
        j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        j.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
        running.erase(it);
        ++done;
        last = fmt::format("{} {} {}: exit {} in {:.0f} s", stem(j.scenario), j.controller, j.backend, j.exit_code, j.wall_s);
        progress(done, jobs.size(), running.size(), last);
      }
      std::cerr << "\n";
      // Collect.
      std::vector<nlohmann::json> runs;
      bool all_ok = true;
      for (const Job& j : jobs) {
        nlohmann::json r;
        std::ifstream in(j.report);
        if (in) {
          try {
            in >> r;
          } catch (const std::exception&) {
            r = nullptr;
          }
        }
        if (r.is_null()) spdlog::error("experiments: {} wrote no report (exit {}); see {}", j.report, j.exit_code, j.log);
        all_ok = all_ok && j.exit_code == 0;
        runs.push_back(summary(j, r));
        if (!j.sets.empty()) runs.back()["sets"] = j.sets;
      }
      std::string command = "ptnav";
      if (!ctx->config_path.empty()) command += " --config " + ctx->config_path;
      for (const auto& kv : ctx->overrides) command += " --set " + kv;
      command += fmt::format(" experiments --controller {} --backend {} --map {} --seed {} --out {}", o.controllers,
                             o.backends, o.map, o.seed, o.out);
      if (o.ablation) command += " --ablation";
      if (o.only_given) command += " --only";
      for (const auto& s : o.scenarios) command += " " + s;
      if (o.ablation) {
        nlohmann::json report;
        report["command"] = command;
        report["runs"] = runs;
        std::ofstream(o.out + "/report.json") << report.dump(2) << "\n";
        std::ofstream(o.out + "/ablation.md") << ablation_markdown(runs, command);
        std::cout << ablation_markdown(runs, command);
        spdlog::info("experiments: {} runs, {}; {}/report.json, {}/ablation.md", runs.size(),
                     all_ok ? "all exited 0" : "some failed (see the outcome column)", o.out, o.out);
        return all_ok ? kExitOk : kExitFailure;
      }
      nlohmann::json report;
      report["command"] = command;
      report["runs"] = runs;
      std::ofstream(o.out + "/report.json") << report.dump(2) << "\n";
      std::ofstream(o.out + "/table.md") << markdown(runs, command);
      plots(runs, o.out, o.no_plots ? std::string() : o.gnuplot);
      std::cout << markdown(runs, command);
      spdlog::info("experiments: {} runs, {}; {}/report.json, {}/table.md", runs.size(),
                   all_ok ? "all exited 0" : "some failed (see the outcome column)", o.out, o.out);
      return all_ok ? kExitOk : kExitFailure;
    });
  });
}

}  // namespace ptnav::app
