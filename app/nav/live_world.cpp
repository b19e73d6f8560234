#include "app/nav/live_world.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/nav/nav_step.hpp"

namespace ptnav::app {

LiveWorld::LiveWorld(const Scenario& initial, std::vector<std::string> goal_ids, std::vector<std::string> obstacle_ids,
                     Parts parts)
    : parts_(std::move(parts)), current_(initial), goal_ids_(std::move(goal_ids)), obstacle_ids_(std::move(obstacle_ids)) {
  if (goal_ids_.size() != current_.goals.size() || obstacle_ids_.size() != current_.obstacles.size())
    throw std::invalid_argument(fmt::format("LiveWorld: {} goal ids for {} goals, {} obstacle ids for {} obstacles",
                                            goal_ids_.size(), current_.goals.size(), obstacle_ids_.size(),
                                            current_.obstacles.size()));
  if (parts_.world) (void)parts_.world->set_obstacles(current_.obstacles, obstacle_ids_);
}

void LiveWorld::push(WorldEdit edit) {
  std::lock_guard lock(m_);
  queue_.push_back(std::move(edit));
}

std::size_t LiveWorld::pending() const {
  std::lock_guard lock(m_);
  return queue_.size();
}

int LiveWorld::apply(double t, NavStep* step) {
  std::vector<WorldEdit> edits;
  {
    std::lock_guard lock(m_);
    if (queue_.empty()) return 0;
    edits.swap(queue_);
  }
  for (const WorldEdit& e : edits) {
    EditEvent ev;
    ev.t = t;
    ev.op = e.op;
    ev.id = e.id;
    ev.revision = e.revision;
    ev.effect = apply_one(t, e, step);
    step->record_edit(std::move(ev));
  }
  return static_cast<int>(edits.size());
}

std::string LiveWorld::apply_one(double t, const WorldEdit& e, NavStep* step) {
  std::vector<std::string> effects;
  // obstacles: the bodies, the planner's maps, a planning job now
  if (e.scenario.obstacles != current_.obstacles || e.obstacle_ids != obstacle_ids_) {
    bool applied = true;
    if (parts_.world) {
      try {
        const int n = parts_.world->set_obstacles(e.scenario.obstacles, e.obstacle_ids);
        effects.push_back(fmt::format("{} bod{}", n, n == 1 ? "y" : "ies"));
      } catch (const std::exception& ex) {
        applied = false;
        effects.push_back(fmt::format("obstacles not applied: {}", ex.what()));
        spdlog::warn("edit r{}: the simulation refused the obstacles: {}", e.revision, ex.what());
      }
    }
    if (applied) {
      current_.obstacles = e.scenario.obstacles;
      obstacle_ids_ = e.obstacle_ids;
      if (parts_.planner) {
        const ClearanceModel truth = parts_.truth ? parts_.truth(current_) : make_clearance_model(current_);
        parts_.planner->set_world(current_, truth);
        effects.push_back("maps");
      }
      step->plan_now(t);
    }
  }
  // goals: follow the ids; the robot keeps the goal it drives to if it is still there
  if (e.scenario.goals != current_.goals || e.goal_ids != goal_ids_) {
    if (e.scenario.goals.empty()) {
      effects.push_back("goals kept (a run needs a goal)");
    } else {
      std::vector<int> from(e.goal_ids.size(), -1);
      for (std::size_t i = 0; i < e.goal_ids.size(); ++i) {
        const auto it = std::find(goal_ids_.begin(), goal_ids_.end(), e.goal_ids[i]);
        if (it != goal_ids_.end()) from[i] = static_cast<int>(it - goal_ids_.begin());
      }
      const int old_index = step->goal_index();
      int goal_index = std::clamp(old_index, 0, static_cast<int>(e.scenario.goals.size()) - 1);
      if (old_index < static_cast<int>(goal_ids_.size())) {
        const auto it = std::find(e.goal_ids.begin(), e.goal_ids.end(), goal_ids_[static_cast<std::size_t>(old_index)]);
        if (it != e.goal_ids.end()) goal_index = static_cast<int>(it - e.goal_ids.begin());
      }
      step->change_world(t, Scenario{current_.name, current_.description, current_.bounds, current_.robot,
                                     e.scenario.goals, current_.obstacles, current_.terrain, current_.disturbances},
                         from, goal_index);
      current_.goals = e.scenario.goals;
      goal_ids_ = e.goal_ids;
      effects.push_back("goals");
    }
  }
  // what a running simulation does not take
  if (!(e.scenario.terrain == current_.terrain)) effects.push_back("terrain not applied during a run");
  if (!(e.scenario.disturbances == current_.disturbances)) effects.push_back("disturbances not applied during a run");
  if (!(e.scenario.robot == current_.robot)) effects.push_back("start pose not applied during a run");
  if (effects.empty()) effects.push_back("nothing for the run");
  std::string out;
  for (const std::string& x : effects) out += (out.empty() ? "" : ", ") + x;
  return out;
}

}  // namespace ptnav::app
