#pragma once
// The control channel of a running `ptnav run` (app/net/PROTOCOL.md) on the run's live page
// server, and what it needs from the run: the one place where a run and its pages meet.
//   - Editing (`ptnav run SCENARIO --edit`, `ptnav demo`): the scenario as a live document
//     (app/editor/edit_session.hpp); accepted edits are queued from the server's thread and reach
//     the running simulation at a control-tick boundary (app/nav/live_world.hpp); the editor's
//     items are drawn by id in the run's recording; an obstacle may not land on the robot.
//   - Goals only (a supervised run without --edit, on a real robot always): the editor's goal
//     tool sets, moves and removes goals during the run; obstacles, terrain, disturbances, the
//     start and load/new/run are refused (409) with the reason.
//   - Other pages' operations (the live-robot supervision: "estop", "arm", "heartbeat") are added
//     beside the editor's with channel().add_op(), and their per-tick work with add_tick_action().
// Lifetime: made after the run's live server, destroyed after the page stopped lingering (the
// channel's destructor stops the server).
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/backends/backend.hpp"
#include "app/nav/live_world.hpp"
#include "app/nav/navigator.hpp"
#include "app/net/control_channel.hpp"
#include "core/navigation/clearance.hpp"

namespace ptnav::app {

namespace rerun {
class LiveServer;
class RecordingStream;
}  // namespace rerun
namespace editor {
class EditSession;
class ScenarioViewer;
}  // namespace editor

// How the channel of a run is set up.
struct RunChannelOptions {
  bool edit{false};            // the editor's operations (else only ops added with add_op)
  // edit: only the goals may change (a supervised run: `--backend a1`, or sim without --edit);
  // every other edit is refused (409) with `goals_only_reason` in the error.
  bool goals_only{false};
  std::string goals_only_reason;
  std::string scenario_file;   // edit: the file the run loaded (the document opens it)
  double robot_radius{0.45};   // edit: obstacles may not come closer to the trunk centre than this [m]
};

class RunChannel final {
 public:
  // Serves the channel on `server` (not owned). With editing on, `rec` (the run's recording, not
  // owned; may be null) gets the editor's items; it is logged into only on the control thread.
  // Throws LoadError when the scenario cannot be opened.
  RunChannel(rerun::LiveServer* server, rerun::RecordingStream* rec, const RunChannelOptions& options);
  ~RunChannel();
  RunChannel(const RunChannel&) = delete;
  RunChannel& operator=(const RunChannel&) = delete;

  // The channel (add_op for more operations, broadcast for events).
  net::ControlChannel& channel() { return *channel_; }
  // Editing is on.
  bool editing() const { return static_cast<bool>(session_); }
  // The editor session, or null without editing.
  editor::EditSession* session() { return session_.get(); }
  // One editor message as the page's POST /api/edit or WebSocket reaches it (the goals-only rule
  // included); 409 without editing. Tests drive edits through it.
  net::ControlReply handle(const net::EditMessage& m);

  // Connects the run once its parts exist (before Navigator::run; same thread as the run):
  // `scenario` is what the run loaded, `truth` makes the true geometry of an edited scenario.
  void attach(const Scenario& scenario, RobotBackend* backend, HighLevelPlanner* planner,
              std::function<ClearanceModel(const Scenario&)> truth);
  // Adds work done at every control-tick boundary, before the edits (control thread).
  void add_tick_action(TickHook action);
  // The navigator's tick hook: the tick actions, then the queued edits, then the viewer.
  TickHook tick_hook();

 private:
  void on_tick(double t, NavStep* step);

  std::unique_ptr<editor::EditSession> session_;
  std::unique_ptr<editor::ScenarioViewer> viewer_;
  std::unique_ptr<LiveWorld> world_;
  std::unique_ptr<net::ControlChannel> channel_;
  RunChannelOptions options_;
  std::function<net::ControlReply(const net::EditMessage&)> on_message_;  // what the channel calls
  std::vector<TickHook> actions_;
  // Filled on the server's thread, taken on the control thread:
  std::mutex m_;
  Scenario initial_;                              // the document when opened (what the run loaded)
  std::vector<std::string> initial_goal_ids_, initial_obstacle_ids_;
  std::vector<WorldEdit> early_;                  // edits before attach()
  bool view_dirty_{true};                         // the items or the selection need drawing
  std::string selected_;                          // the selected item ("" none)
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> measure_;  // the measuring line
  bool measure_dirty_{false};
  double next_robot_t_{0.0};                      // next update of the robot's place in the document [s]
};

}  // namespace ptnav::app
