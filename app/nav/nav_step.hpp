#pragma once
// One control tick of the navigator as a step: the robot state (and a finished planning cycle, if
// the runner has one) in; the velocity command, the planning job to post and the events out. The
// step owns the loop's state (goal, trajectory, local target, failure count, the RunResult being
// filled) but no clock, no thread and no sleeping: the runner (Navigator, app/nav/navigator.hpp)
// decides when a tick happens, when a planning result is handed in (fast mode: exactly at its
// t + L; real time: when the worker has it), sends the command, advances the backend and times
// everything. So the same step runs in the fast simulation, in real time and against a live
// robot, and it is unit-testable with a state sequence of one's own (tests/app/nav/nav_step_test.cpp).
//
// Per tick (NavStep::tick):
//   metrics (path length, 20 Hz trajectory samples with true clearance, collisions) -> scan
//   collection -> faults (fall, backend fault) -> stop request -> goal reached? next goal ->
//   timeout -> adopt the finished planning cycle (planner fault after max_plan_failures or a fatal
//   failure) -> the next planning job when due -> local target -> controller -> NaN check ->
//   viewer frame.
// Events are appended to result().events, logged (spdlog) and shown in the viewer (if any).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/nav/navigator.hpp"

namespace ptnav::app {

struct NavFrame;  // app/nav/nav_viewer.hpp

// What the runner does after a tick.
struct TickOutput {
  bool done{false};                 // the run ends at this tick (result().outcome and reason say how)
  bool send{true};                  // send `command` to the backend (false: the run ended before a command was made)
  VelocityCommand command;          // the command (zero without a target, and on a controller fault)
  std::optional<HighLevelJob> job;  // post this planning job now (at most one in flight)
};

class NavStep final {
 public:
  // The parts are borrowed and must outlive the step; `viewer` may be null. The planner is used
  // only through its const, thread-safe methods (local_target, true_clearance, name): its cycle()
  // runs where the runner puts it.
  NavStep(const Scenario& scenario, const NavigatorParams& params, const HighLevelPlanner* planner,
          LocalController* controller, NavViewer* viewer);

  // Starts a run from the backend's first state: resets the result, logs the start.
  void begin(const BackendState& state, const std::string& backend_name, const RunOptions& options);
  // One tick at the backend state `state` (tick index `tick` from 0). `finished` is a planning
  // cycle's result handed in at this tick (the job last posted; nullopt: none). `stop_requested`
  // is asked once, after the robot's own fault checks.
  TickOutput tick(std::int64_t tick, const BackendState& state, std::optional<HighLevelResult> finished,
                  const std::function<bool()>& stop_requested = {});
  // After the backend advanced: the local-target arrival bookkeeping at the new state.
  void after_advance(const BackendState& state);
  // After the final stop: final speed and position; the summary event when every goal was reached.
  void finish(const BackendState& state);

  // Scenario edits during a run (app/nav/live_world.hpp), between two ticks:
  // The world as it is now: obstacles, terrain and disturbances are taken as given; the goals are
  // `scenario.goals`, with `from[i]` the index in the old goal list of new goal i (-1: new), and
  // the robot drives on to goal `goal_index`. When that goal is new or moved, a plan for it is
  // made at once. Throws std::invalid_argument for an empty goal list, a wrong `from` size or an
  // index out of range.
  void change_world(double t, const Scenario& scenario, const std::vector<int>& from, int goal_index);
  // Asks for a planning job at the next tick (the world changed under the plan).
  void plan_now(double t) { next_plan_t_ = std::min(next_plan_t_, t); }
  // Records an edit; its replan_t is filled by the first new plan whose job was posted at or after it.
  void record_edit(EditEvent edit);
  // The scenario as the run sees it now.
  const Scenario& scenario() const { return scenario_; }

  // A job was posted and its result not handed in yet.
  bool job_in_flight() const { return in_flight_; }
  // The sim time at which the job in flight is to be adopted in fast mode (its t + L) [s].
  double adopt_at() const { return in_flight_apply_t_; }
  // The goal being driven to (index into scenario.goals).
  int goal_index() const { return goal_index_; }
  // The active local target.
  const NavTarget& target() const { return target_; }
  // The result so far (the runner adds its wall-clock figures here).
  RunResult& result() { return res_; }
  const RunResult& result() const { return res_; }

 private:
  void log_event(double t, const std::string& level, const std::string& text);
  void fault(RunOutcome outcome, double t, const std::string& reason);
  // The stuck watchdog at tick time t, robot at p: true (the run ended, reason recorded) when it fires.
  bool stuck(double t, const Eigen::Vector2d& p);
  void adopt(const HighLevelResult& r, double t);
  HighLevelJob make_job(const BackendState& s, double t);
  void collect_scan(const BackendState& s);
  bool disturbed_at(double t) const;
  void field_grid(const Eigen::Vector3d& pose, double t, NavFrame* f) const;

  Scenario scenario_;                  // a copy: edits during the run change it
  NavigatorParams params_;
  const HighLevelPlanner* planner_;
  LocalController* controller_;
  NavViewer* viewer_;
  RunOptions options_;

  RunResult res_;
  int goal_index_{0};
  bool goal_changed_{true};
  double goal_start_t_{0.0};
  Trajectory trajectory_;              // being followed (start_time on the sim clock)
  bool has_plan_{false};
  bool new_plan_{false};
  NavTarget target_;
  int consecutive_failures_{0};
  bool in_flight_{false};              // a job posted and not adopted yet
  double in_flight_apply_t_{0.0};      // fast mode: adopt at the first tick >= this [s]
  double in_flight_job_t_{0.0};        // sim time the job in flight was posted at [s]
  double next_plan_t_{0.0};            // the next planning job is due at this sim time [s]
  double next_viewer_t_{0.0};          // the next viewer frame at this sim time [s]
  double next_sample_t_{0.0};          // the next trajectory sample at this sim time [s]
  std::int64_t sample_index_{0};       // 0.05 s samples taken (the clearance is checked at each)
  int trajectory_stride_{1};           // every this many of them goes into res_.trajectory
  Eigen::Vector2d last_p_{0, 0};       // position at the previous tick [m]
  std::int64_t last_collision_events_{0};
  // The stuck watchdog (NavigatorParams::stuck_time_s): where and when the robot last moved more
  // than stuck_distance, and the contact events since.
  Eigen::Vector2d stuck_anchor_p_{0, 0};
  double stuck_anchor_t_{0.0};
  std::int64_t stuck_collision_mark_{0};  // res_.collisions when the anchor was set
  std::int64_t last_scan_seq_{0};
  std::shared_ptr<LidarScan> scan_accum_;  // sweeps since the last job
};

}  // namespace ptnav::app
