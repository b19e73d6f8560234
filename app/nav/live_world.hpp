#pragma once
// Scenario edits reaching a running simulation. The editor's thread queues each accepted edit
// (the whole scenario after it, with the items' ids); the navigator's tick hook applies the queue
// on the control thread between two ticks, so an edit lands at a control-tick boundary:
//   obstacles  -> the backend's bodies (EditableWorld: Bullet world and the LiDAR's ray twin),
//                 the planner's exact map (rebuilt at its next cycle) and true clearance, and a
//                 planning job at the next tick (an obstacle on the plan makes the policy replan)
//   goals      -> the step's goal list; a new or moved current goal is planned for at once
//   terrain, disturbances, the start pose -> recorded, not applied (the heightfield and the
//                 robot's start are built once; a new run takes them)
// Every edit is recorded in the run's result (RunResult::edits) with its sim time and the time
// of the first new plan after it.
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "app/backends/backend.hpp"
#include "app/nav/nav_ports.hpp"
#include "core/navigation/clearance.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

class NavStep;  // app/nav/nav_step.hpp

// One accepted edit as the editor saw it.
struct WorldEdit {
  Scenario scenario;                      // the whole scenario after the edit
  std::vector<std::string> goal_ids;      // ids of scenario.goals, in order
  std::vector<std::string> obstacle_ids;  // ids of scenario.obstacles, in order
  std::string op;                         // the cause ("add", "move", …)
  std::string id;                         // the item it acted on ("" when none)
  std::int64_t revision{0};               // the document's revision after it
};

class LiveWorld final {
 public:
  // What an edit changes; borrowed, must outlive the LiveWorld.
  struct Parts {
    EditableWorld* world{nullptr};        // the backend's bodies (null: obstacles are not applied to the robot's world)
    HighLevelPlanner* planner{nullptr};   // gets set_world() (null: none)
    std::function<ClearanceModel(const Scenario&)> truth;  // the true geometry of a scenario (empty: from its obstacles alone)
  };

  // The run starts in `initial`, whose goals and obstacles carry these ids. Names the backend's
  // obstacles. Throws std::invalid_argument for id lists that do not match the scenario.
  LiveWorld(const Scenario& initial, std::vector<std::string> goal_ids, std::vector<std::string> obstacle_ids, Parts parts);

  // Queues an edit. Any thread.
  void push(WorldEdit edit);
  // Edits queued and not applied yet. Any thread.
  std::size_t pending() const;
  // Applies every queued edit at sim time t (the tick hook; control thread). Returns how many.
  int apply(double t, NavStep* step);
  // The scenario as the run has it now (control thread).
  const Scenario& current() const { return current_; }

 private:
  std::string apply_one(double t, const WorldEdit& e, NavStep* step);

  Parts parts_;
  Scenario current_;
  std::vector<std::string> goal_ids_, obstacle_ids_;
  mutable std::mutex m_;
  std::vector<WorldEdit> queue_;
};

}  // namespace ptnav::app
