// `ptnav run SCENARIO …`: drives the robot through the scenario's goals with the full stack
// (mapping, high-level planner, PT law), live in the viewer unless --headless.
// `ptnav demo`: `indoor` live in the viewer page, printing its URL.
#include <atomic>
#include <csignal>
#include <iostream>

#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/cli/nav_session.hpp"

namespace ptnav::app {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop = true; }

int print_summary(const RunOutput& out) {
  const RunResult& r = out.result;
  int reached = 0;
  for (const GoalResult& g : r.goals) reached += g.reached ? 1 : 0;
  spdlog::info("{}: {} of {} goals in {:.1f} s sim ({:.1f} s wall, {:.1f}x real time); collisions {}, falls {}, "
               "replans {}, arrival-time error mean |e| {:.3f} s (max {:.3f} s, {} targets); exit {}",
               to_string(r.outcome), reached, r.goals.size(), r.sim_time, r.wall_time, r.real_time_factor(),
               r.collisions, r.falls, r.replans, r.arrival.abs_error.mean(),
               r.arrival.abs_error.count ? r.arrival.abs_error.max : 0.0, r.arrival.arrived, out.exit_code);
  if (!r.reason.empty()) spdlog::info("reason: {}", r.reason);
  return out.exit_code;
}

void add_run_options(CLI::App* cmd, RunRequest* req) {
  cmd->add_flag("--headless", req->headless, "no live viewer page (a --rrd file is still written)");
  cmd->add_flag("--fast", req->fast, "as fast as the machine allows (deterministic planner handoff), not real time");
  cmd->add_option("--seed", req->seed, "seed of the simulation's noise and the rough terrain");
  cmd->add_option("--map", req->map, "exact (scenario geometry) or sensed (LiDAR into the maps)")
      ->check(CLI::IsMember({"exact", "sensed"}));
  cmd->add_option("--controller", req->controller, "ptc (prescribed-time law) or clf (the CLF baseline)")
      ->check(CLI::IsMember({"ptc", "clf"}));
  cmd->add_option("--backend", req->backend, "sim (Bullet A1) or kinematic (ideal robot, exact map only)")
      ->check(CLI::IsMember({"sim", "kinematic"}));
  rerun::add_sink_options(cmd, &req->sinks);
  cmd->add_option("--report", req->report, "write the JSON report to FILE");
  cmd->add_option("--timeout", req->timeout_s, "give up after S seconds of sim time");
}

}  // namespace

void add_run_command(CLI::App* app, CliContext* ctx) {
  static RunRequest req;
  CLI::App* cmd = app->add_subcommand("run", "drive the robot through a scenario's goals (mapping, planning, PT law)");
  cmd->add_option("SCENARIO", req.scenario, "built-in name (indoor, disturbances, bridge, bridge-detour, grassland) or file")
      ->required();
  add_run_options(cmd, &req);
  cmd->callback([ctx] {
    guarded(ctx, [&] {
      RunRequest r = req;
      std::signal(SIGINT, on_sigint);
      const RunOutput out = run_navigation(
          r, ctx->config(), [](const std::string& url) { spdlog::info("viewer: open {}", url); },
          [] { return g_stop.load(); });
      return print_summary(out);
    });
  });

  CLI::App* demo = app->add_subcommand("demo", "run `indoor` live in the viewer page and print its URL");
  static int demo_port = 9090;
  static bool demo_fast = false;
  demo->add_option("--port", demo_port, "port of the viewer page");
  demo->add_flag("--fast", demo_fast, "do not pace to real time");
  demo->callback([ctx] {
    guarded(ctx, [&] {
      RunRequest r;
      r.scenario = "indoor";
      r.sinks.serve = true;
      r.sinks.port = demo_port;
      r.fast = demo_fast;
      std::signal(SIGINT, on_sigint);
      const RunOutput out = run_navigation(
          r, ctx->config(),
          [](const std::string& url) {
            std::cout << "ptnav demo: open " << url << " in a browser (Ctrl-C to stop)" << std::endl;
          },
          [] { return g_stop.load(); });
      return print_summary(out);
    });
  });
}

}  // namespace ptnav::app
