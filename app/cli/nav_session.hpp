#pragma once
// One navigation run put together: scenario, backend, high-level planner, controller, viewer
// sinks, the navigator, the report and the exit status. `ptnav run`, `ptnav demo`, the
// integration tests and the benchmark all go through run_navigation().
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "app/config/app_config.hpp"
#include "app/nav/nav_viewer.hpp"
#include "app/nav/navigator.hpp"
#include "app/rerun/sink_options.hpp"

namespace ptnav::app {

class RunChannel;  // app/cli/run_channel.hpp

// What to run and how (the options of `ptnav run`).
struct RunRequest {
  std::string scenario;               // built-in name or path
  bool fast{false};                   // --fast
  bool headless{false};               // --headless: no live viewer page
  std::uint64_t seed{1};              // --seed
  std::string map{"sensed"};          // --map exact|sensed
  std::string controller{"ptc"};      // --controller ptc|clf
  std::string backend{"sim"};         // --backend sim|kinematic|a1
  std::string a1_address{"192.168.123.161:8082"};  // --a1-address HOST:PORT (the robot's sport-mode server)
  int a1_local_port{8090};            // --a1-local-port N
  rerun::SinkOptions sinks;           // --rrd FILE|-, --serve [PORT], --realtime, --serve-linger
  std::string report;                 // --report FILE ("" = none)
  double timeout_s{300.0};            // --timeout (sim time) [s]
  // The editor: one more sink for the run's recording (its page's stream); the scenario is run
  // from this file instead of `scenario` when set (its folder resolves relative mesh paths).
  std::function<std::unique_ptr<rerun::RrdSink>()> extra_sink;
  // --edit: the control channel with the editor on the run's page (app/cli/run_channel.hpp); the
  // page is served (port from sinks.serve_port) and edits reach the running simulation.
  bool edit{false};
  // Called once the run's control channel exists, before the run starts (to add operations or
  // tick actions: the supervision page, tests). Setting it also serves the channel without --edit.
  std::function<void(RunChannel&)> on_channel;
  // Supervision (app/supervision): when the live page is served, the run's page carries the control
  // channel and the supervision panel (e-stop, arm, lease, link health) for the sim and a1 backends.
  bool arm_from_page{false};          // --arm-from-page: the robot stands until a page arms it (always so for --backend a1)
  // Fault injection (tests; `--set`-free so a user cannot trip it by accident):
  double planner_fault_after_s{-1.0}; // from this sim time on every planning cycle fails (< 0: never)
  // An extra observer of the run (the renderer's snapshots), made once the backend exists and fed
  // the same calls as the recording viewer (after it). Empty: none. It also turns on the map visuals.
  std::function<std::unique_ptr<NavViewer>(RobotBackend*)> observer;
};

// What came out.
struct RunOutput {
  RunResult result;
  nlohmann::json report;
  int exit_code{0};
  std::string viewer_url;  // the live page, if served
};

// Maps an outcome (and the collision count) to the process exit status (ExitCode in cli.hpp).
int exit_code_for(const RunResult& result);

// Runs it. Without --headless and without any sink option the live page is served on the default
// port. `on_viewer_ready(url)` is called once the live page serves (before the run starts). When
// serving, returns after the page has lingered (sinks.linger_s, default until Ctrl-C).
// Throws LoadError for a bad scenario, std::invalid_argument for a bad option value.
RunOutput run_navigation(const RunRequest& request, const AppConfig& config,
                         const std::function<void(const std::string&)>& on_viewer_ready = {},
                         const std::function<bool()>& stop_flag = {});

}  // namespace ptnav::app
