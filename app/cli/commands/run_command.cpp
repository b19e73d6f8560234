// `ptnav run SCENARIO …`: drives the robot through the scenario's goals with the full stack
// (mapping, high-level planner, PT law), live in the viewer unless --headless.
// `ptnav demo`: `indoor` live in the viewer page, printing its URL.
#include <atomic>
#include <csignal>
#include <iostream>

#include <fmt/format.h>

#include <spdlog/spdlog.h>

#include "app/backends/sim/sim_backend.hpp"
#include "app/cli/cli.hpp"
#include "app/cli/nav_session.hpp"
#include "app/config/enum_names.hpp"
#include "app/config/scenario_checks.hpp"
#include "app/config/scenario_io.hpp"
#include "app/config/scenario_meshes.hpp"
#include "app/render/run_capture.hpp"
#include "app/render/snapshot_writer.hpp"

namespace ptnav::app {

namespace {

std::atomic<bool> g_stop{false};
// SIGINT (Ctrl-C) and SIGTERM (a supervisor stopping us) both end the run cleanly: the robot is
// stopped, the report and the recording are written, and the exit status says why.
extern "C" void on_stop_signal(int) { g_stop = true; }
void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

// Refuses what cannot run before anything moves: the same rules as `scenario check`.
void check_before_run(const RunRequest& r, const AppConfig& config) {
  if (r.report == "-" && r.sinks.rrd_path == "-") {
    throw LoadError("--report", 0, "-", "stdout already carries the recording of --rrd -; write the report to a file");
  }
  const std::string file = resolve_scenario_path(r.scenario);
  check_scenario_ready(load_scenario(file), file, config.mapping);
}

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
  cmd->add_flag("--edit", req->edit,
                "serve the scenario editor with the run (page editor.html): edits reach the running simulation "
                "(goals, obstacles; simulated backends)");
  cmd->add_option("--seed", req->seed, "seed of the simulation's noise and the rough terrain (same seed, same run)");
  cmd->add_option("--map", req->map, "exact (scenario geometry) or sensed (LiDAR into the maps)")
      ->check(CLI::IsMember(enum_spellings<MapSource>()));
  cmd->add_option("--controller", req->controller, "ptc (prescribed-time law) or clf (the CLF baseline)")
      ->check(CLI::IsMember(enum_spellings<ReactiveController>()));
  cmd->add_option("--backend", req->backend,
                  "sim (Bullet A1), kinematic (ideal robot, exact map only) or a1 (a live A1 over UDP, exact map only)")
      ->check(CLI::IsMember(enum_spellings<BackendKind>()));
  cmd->add_option("--a1-address", req->a1_address, "--backend a1: the robot's sport-mode server HOST:PORT")
      ->capture_default_str();
  cmd->add_option("--a1-local-port", req->a1_local_port, "--backend a1: local UDP port to bind")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_flag("--arm-from-page", req->arm_from_page,
                "the robot stands until the supervision page (editor.html on the live page) arms it "
                "(always so with --backend a1 and a served page)");
  rerun::add_sink_options(cmd, &req->sinks);
  cmd->add_option("--report", req->report, "write the JSON report to FILE ('-' for stdout)");
  cmd->add_option("--timeout", req->timeout_s, "give up after S seconds of sim time [s]");
}

// --snapshot-every S --snapshot-dir DIR
struct SnapshotFlags {
  double every_s{0.0};
  std::string dir;
};

// Runs `r`, writing snapshots (off the control thread) when asked.
int run_with_snapshots(CliContext* ctx, RunRequest r, const SnapshotFlags& snap) {
  if ((snap.every_s > 0) != !snap.dir.empty())
    throw std::invalid_argument("--snapshot-every S and --snapshot-dir DIR go together");
  if (snap.every_s < 0) throw std::invalid_argument(fmt::format("--snapshot-every {}: must be positive", snap.every_s));
  install_stop_handlers();
  const auto viewer_ready = [](const std::string& url) { spdlog::info("viewer: open {}", url); };
  if (snap.every_s <= 0) return print_summary(run_navigation(r, ctx->config(), viewer_ready, [] { return g_stop.load(); }));

  const std::string path = resolve_scenario_path(r.scenario);
  const Scenario scenario = load_scenario(path);
  const std::vector<TriangleMesh> meshes = load_scenario_meshes(scenario, path);
  render::SnapshotOptions so;
  so.dir = snap.dir;
  render::SnapshotWriter writer(scenario, meshes, &render::a1_model(), so);
  r.observer = [&](RobotBackend* backend) -> std::unique_ptr<NavViewer> {
    return std::make_unique<render::RunCapture>(
        render::CaptureTimes{0.0, snap.every_s}, link_pose_source(backend),
        [&](double t, const render::RunOverlay& overlay) { writer.push(t, overlay); });
  };
  const RunOutput out = run_navigation(r, ctx->config(), viewer_ready, [] { return g_stop.load(); });
  writer.finish();
  spdlog::info("snapshots: {} written to {}", writer.written(), snap.dir);
  const int code = print_summary(out);
  if (!writer.error().empty()) {
    spdlog::error("snapshots: {}", writer.error());
    if (code == kExitOk) return kExitRenderError;
  }
  return code;
}

}  // namespace

void add_run_command(CLI::App* app, CliContext* ctx) {
  static RunRequest req;
  CLI::App* cmd = app->add_subcommand("run", "drive the robot through a scenario's goals (mapping, planning, PT law)");
  cmd->add_option("SCENARIO", req.scenario, "built-in name (indoor, disturbances, bridge, bridge-detour, grassland) or file")
      ->required();
  add_run_options(cmd, &req);
  static SnapshotFlags snap;
  cmd->add_option("--snapshot-every", snap.every_s,
                  "write a PNG snapshot (iso view, 640x480, off-screen) every S seconds of sim time, off the control thread");
  cmd->add_option("--snapshot-dir", snap.dir, "folder for the snapshots (DIR/tSSSSS.SS.png)");
  cmd->callback([ctx] {
    guarded(ctx, [&] {
      check_before_run(req, ctx->config());
      return run_with_snapshots(ctx, req, snap);
    });
  });

  CLI::App* demo = app->add_subcommand("demo", "run `indoor` live in the viewer page and print its URL");
  static int demo_port = 9090;
  static bool demo_fast = false;
  static bool demo_edit = true;
  demo->add_option("--port", demo_port, "port of the viewer page");
  demo->add_flag("--fast", demo_fast, "do not pace to real time");
  demo->add_flag("--edit,!--no-edit", demo_edit, "with the scenario editor (default on): edits reach the running robot");
  demo->callback([ctx] {
    guarded(ctx, [&] {
      RunRequest r;
      r.scenario = "indoor";
      r.sinks.serve = true;
      r.sinks.port = demo_port;
      r.fast = demo_fast;
      r.edit = demo_edit;
      install_stop_handlers();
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
