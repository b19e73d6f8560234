#pragma once
// The navigator: closes the loop of Section III of the paper. The loop's logic is one pure step
// per control tick (NavStep, app/nav/nav_step.hpp); Navigator is the runner around it that owns
// the clock, the sleeping, the planning worker thread and the backend calls.
//
//   every control tick (default 500 Hz, on the calling thread):
//     state from the backend -> fault checks (fall, backend fault) -> goal reached? next goal
//     -> adopt a finished high-level result -> local target and T from the trajectory
//     -> PT law (or CLF) -> NaN check -> command to the backend -> advance -> metrics, viewer
//   every planning cycle (default 10 Hz, on a worker thread, app/nav/latest_worker.hpp):
//     new LiDAR sweeps into the maps -> replanning policy -> kinodynamic A* + MINCO when it says so
//
// Timing of the handoff. A job is posted at sim time t with the state at t; its plan starts at
// t + L (L = planner_latency_s). Real-time mode: the result is adopted at the first tick after
// it is ready (truly asynchronous; a job is skipped while the previous one still runs, and the
// skip is counted). --fast mode: the simulation does not advance past t + L until the job's
// result is in, and adopts it exactly at the first tick >= t + L; so a run is deterministic for
// a seed regardless of machine speed (the planner's wall time never changes what happens).
//
// Faults (each stops the robot — zero command, held — logs the reason once and ends the run):
// fall -> kRobotFault; backend fault -> kRobotFault; high-level failures on `max_plan_failures`
// consecutive cycles (or one fatal failure: goal inside an obstacle, outside the map) ->
// kPlannerFault; a non-finite command -> never sent (zero instead), counted, kControllerFault;
// sim time beyond the timeout -> kTimeout. Collisions are counted, logged and reported but do
// not stop the run (the exit status says so at the end).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/backends/backend.hpp"
#include "app/nav/nav_ports.hpp"
#include "app/nav/navigator_params.hpp"
#include "core/navigation/run_metrics.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// How a run ended.
enum class RunOutcome { kAllGoalsReached, kRobotFault, kPlannerFault, kControllerFault, kTimeout, kStopped };

// One goal's result.
struct GoalResult {
  Eigen::Vector2d position{0, 0};  // [m]
  std::optional<double> yaw;       // desired heading at arrival, if the scenario gives one [rad]
  bool reached{false};
  double time{0.0};                // sim time of arrival since the run started [s] (0 if not reached)
  double leg_time{0.0};            // since the previous goal [s]
  bool attempted{false};           // the robot pursued it (reached, or the goal when the run ended)
  Eigen::Vector3d final_pose{0, 0, 0};  // robot (x [m], y [m], yaw [rad]) on arrival, or at the end of the run
};

// One sample of the trunk's path.
struct PoseSample {
  double t{0.0};                  // sim time [s]
  Eigen::Vector3d p_W{0, 0, 0};   // trunk position in W [m]
  double yaw{0.0};                // trunk heading [rad]
  bool operator==(const PoseSample&) const = default;
};

// One scenario edit that reached the run (app/nav/live_world.hpp).
struct EditEvent {
  double t{0.0};                    // sim time at which it took effect (a control-tick boundary) [s]
  std::string op;                   // the operation ("add", "move", "remove", "undo", …)
  std::string id;                   // the item acted on ("" when none)
  std::int64_t revision{0};         // the scenario's revision after it
  std::string effect;               // what changed in the run, in words ("2 bodies, exact map, goals")
  std::optional<double> replan_t;   // sim time of the first new plan made after it [s] (none: no new plan)
  bool operator==(const EditEvent&) const = default;
};

// Everything the report holds.
struct RunResult {
  RunOutcome outcome{RunOutcome::kStopped};
  std::string reason;                      // the fault's reason in words ("" when all goals were reached)
  std::vector<GoalResult> goals;
  double sim_time{0.0};                    // [s]
  double wall_time{0.0};                   // [s]
  std::int64_t collisions{0};              // robot–obstacle contact events
  std::int64_t falls{0};
  double min_clearance{1e9};               // smallest true clearance of the trunk centre seen [m]
  double path_length{0.0};                 // travelled distance in the plane [m]
  std::int64_t replans{0};                 // new plans adopted (the first plan of each goal included)
  std::int64_t plan_failures{0};           // failed planning cycles
  std::int64_t planning_cycles{0};         // planning cycles run
  std::int64_t planning_skipped{0};        // real-time mode: cycles skipped because the worker was busy
  std::int64_t nan_commands{0};            // non-finite commands caught before the backend
  std::int64_t saturated_ticks{0};         // ticks where the limits scaled the command
  std::int64_t ticks{0};                   // control ticks
  std::vector<std::string> events;         // replans and goal events, "t=12.30 s: …"
  std::vector<EditEvent> edits;            // scenario edits applied during the run, in order
  ArrivalTracker arrival;                  // local-target arrival-time error
  SampleStats planner_total_s;             // wall time per planning cycle that planned [s]
  SampleStats planner_search_s;            // … of the search [s]
  SampleStats planner_optimise_s;          // … of the optimisation [s]
  std::vector<double> replan_cpu_s;        // per adopted plan: the whole plan() call on the planning thread's CPU clock [s]
  std::vector<double> replan_search_cpu_s;    // … its search [s]
  std::vector<double> replan_optimise_cpu_s;  // … its optimisation [s]
  SampleStats map_update_s;                // wall time of map updates per cycle [s]
  SampleStats loop_period_s;               // wall period between ticks (real-time mode) [s]
  SampleStats tick_compute_s;              // wall compute time of one tick [s]
  std::int64_t loop_misses{0};             // real-time ticks later than 1.5 periods
  std::vector<PoseSample> trajectory;      // trunk pose every 0.05 s of sim time (coarser past 600 s:
                                           // kMaxTrajectorySamples, run_report.hpp), and at the end
  std::int64_t disturbances{0};            // kicks and drags in the scenario
  bool recovered{true};                    // no fall and no collision during or after any disturbance
  bool stop_commanded{false};              // the run ended with the robot commanded to stop (every non-success end)
  double final_speed{0.0};                 // trunk speed at the very end (after the stop was held 0.5 s) [m/s]
  double real_time_factor() const { return wall_time > 0 ? sim_time / wall_time : 0.0; }
};

// What the run options choose.
struct RunOptions {
  bool fast{false};           // as fast as the machine allows (deterministic handoff), else real time
  double timeout_s{300.0};    // sim time limit [s]
  bool verbose_events{true};  // log events at info level
};

class NavViewer;  // app/nav/nav_viewer.hpp
class NavStep;    // app/nav/nav_step.hpp

// Called by the runner at every control-tick boundary, before the tick, with the backend's sim
// time [s] and the step: the place where external events (a scenario edit, an operator command)
// enter a run between two ticks, on the control thread.
using TickHook = std::function<void(double t, NavStep* step)>;

// Runs one scenario on one backend. Owns nothing but its own loop state; the parts are passed in.
class Navigator final {
 public:
  Navigator(const Scenario& scenario, const NavigatorParams& params, RobotBackend* backend,
            std::unique_ptr<HighLevelPlanner> planner, std::unique_ptr<LocalController> controller,
            NavViewer* viewer /* may be null */);
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  // Runs until every goal is reached, a fault, the timeout, or `stop_flag` (if given) turns true.
  // Per tick: the hook (if set), hand a finished planning cycle to the step (fast mode: waits for
  // it at its t + L), the step, post its planning job, send its command, advance the backend, and
  // in real-time mode sleep to the next tick.
  RunResult run(const RunOptions& options, const std::function<bool()>& stop_flag = {});
  // Sets the hook called at each control-tick boundary (empty: none).
  void set_tick_hook(TickHook hook);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Human-readable name of an outcome ("all goals reached", "robot fault", …).
std::string to_string(RunOutcome outcome);

}  // namespace ptnav::app
