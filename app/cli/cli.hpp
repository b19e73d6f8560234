#pragma once
// The ptnav command line (CLI11). Each subcommand lives in app/commands/<name>_command.cpp and
// registers itself through one add_<name>_command() call in cli.cpp.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/config/app_config.hpp"

namespace ptnav::app {

// Process exit statuses; distinct so scripts can tell failures apart.
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,       // the job ran and failed (e.g. no path, goal not reached)
  kExitBadInput = 2,      // bad command line, config or scenario (LoadError)
  kExitIoError = 3,       // cannot write an output (unwritable path, disk full, …)
  kExitRobotFault = 4,    // the robot fell or collided; it was stopped
  kExitPlannerFault = 5,  // the planner failed repeatedly; the robot was stopped
  kExitTimeout = 6,       // the run hit its timeout before every goal was reached
  kExitPortInUse = 7,     // cannot listen on the requested port (in use, no permission)
  kExitControllerFault = 8,  // the controller produced a non-finite command (never sent); the robot was stopped
  kExitRenderError = 9,   // off-screen rendering unavailable: no EGL display or OpenGL 3.3 context (ptnav render)
};

// Options shared by every subcommand, filled before the subcommand's callback runs.
struct CliContext {
  std::string config_path;              // --config FILE (default config/ptnav.yaml)
  std::vector<std::string> overrides;   // --set KEY=VALUE, in order
  std::string log_level{"info"};        // --log-level
  int exit_code{kExitOk};               // set by the subcommand
  // Loads the configuration once: defaults, file, overrides. Throws LoadError.
  const AppConfig& config();
 private:
  bool loaded_{false};
  AppConfig config_;
};

// Registration hooks, one per subcommand file.
void add_config_command(CLI::App* app, CliContext* ctx);
void add_scenario_command(CLI::App* app, CliContext* ctx);
void add_walk_command(CLI::App* app, CliContext* ctx);
void add_study_command(CLI::App* app, CliContext* ctx);
void add_plan_command(CLI::App* app, CliContext* ctx);
void add_view_command(CLI::App* app, CliContext* ctx);
void add_rrd_demo_command(CLI::App* app, CliContext* ctx);
void add_run_command(CLI::App* app, CliContext* ctx);  // run and demo
void add_render_command(CLI::App* app, CliContext* ctx);
void add_experiments_command(CLI::App* app, CliContext* ctx);

// "1 goal", "3 goals": a count with its noun pluralised (noun + "s").
std::string plural(std::size_t n, const std::string& noun);
// True when an output option's argument means standard output ("-"), for every output option.
inline bool is_stdout(const std::string& path) { return path == "-"; }
void add_fake_a1_command(CLI::App* app, CliContext* ctx);

// Runs the CLI; returns the process exit status.
int run_cli(int argc, char** argv);

// Runs a subcommand body, turning LoadError and std::invalid_argument into kExitBadInput,
// rerun::ListenError into kExitPortInUse, rerun::SinkError into kExitIoError and other
// exceptions into kExitFailure, each reported once on the log.
void guarded(CliContext* ctx, const std::function<int()>& body);

}  // namespace ptnav::app
