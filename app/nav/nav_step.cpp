#include "app/nav/nav_step.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/nav/nav_viewer.hpp"
#include "app/nav/run_report.hpp"

namespace ptnav::app {

namespace {

bool finite(const VelocityCommand& c) { return std::isfinite(c.v_x) && std::isfinite(c.v_y) && std::isfinite(c.omega); }

}  // namespace

NavStep::NavStep(const Scenario& scenario, const NavigatorParams& params, const HighLevelPlanner* planner,
                 LocalController* controller, NavViewer* viewer)
    : scenario_(scenario), params_(params), planner_(planner), controller_(controller), viewer_(viewer) {
  if (!planner_ || !controller_) throw std::invalid_argument("NavStep: planner or controller is null");
  if (scenario.goals.empty()) throw std::invalid_argument("NavStep: scenario '" + scenario.name + "' has no goals");
}

void NavStep::log_event(double t, const std::string& level, const std::string& text) {
  const std::string line = fmt::format("t={:.2f} s: {}", t, text);
  res_.events.push_back(line);
  if (level == "error") spdlog::error("{}", line);
  else if (level == "warn") spdlog::warn("{}", line);
  else spdlog::info("{}", line);
  if (viewer_) viewer_->event(t, level, text);
}

bool NavStep::stuck(double t, const Eigen::Vector2d& p) {
  if (params_.stuck_time_s <= 0.0) return false;
  if ((p - stuck_anchor_p_).norm() > params_.stuck_distance) {
    stuck_anchor_p_ = p;
    stuck_anchor_t_ = t;
    stuck_collision_mark_ = res_.collisions;
    return false;
  }
  const std::int64_t contacts = res_.collisions - stuck_collision_mark_;
  if (t - stuck_anchor_t_ < params_.stuck_time_s || contacts < params_.stuck_collisions) return false;
  fault(RunOutcome::kRobotFault, t,
        fmt::format("stuck against an obstacle at ({:.2f}, {:.2f}): {} collisions and less than {:.2f} m moved in {:.1f} s",
                    p.x(), p.y(), contacts, params_.stuck_distance, t - stuck_anchor_t_));
  return true;
}

void NavStep::fault(RunOutcome outcome, double t, const std::string& reason) {
  res_.outcome = outcome;
  res_.reason = reason;
  log_event(t, "error", reason + "; robot commanded to stop");
}

void NavStep::change_world(double t, const Scenario& scenario, const std::vector<int>& from, int goal_index) {
  if (scenario.goals.empty()) throw std::invalid_argument("NavStep::change_world: a run needs at least one goal");
  if (from.size() != scenario.goals.size())
    throw std::invalid_argument(fmt::format("NavStep::change_world: {} goals but {} entries in from", scenario.goals.size(), from.size()));
  if (goal_index < 0 || goal_index >= static_cast<int>(scenario.goals.size()))
    throw std::invalid_argument(fmt::format("NavStep::change_world: goal_index {} outside [0, {})", goal_index, scenario.goals.size()));
  const Goal old_goal = scenario_.goals[static_cast<std::size_t>(std::min<int>(goal_index_, static_cast<int>(scenario_.goals.size()) - 1))];
  // The goals' results follow their goals.
  std::vector<GoalResult> goals;
  for (std::size_t i = 0; i < scenario.goals.size(); ++i) {
    const int j = from[i];
    if (j >= 0 && j < static_cast<int>(res_.goals.size())) goals.push_back(res_.goals[static_cast<std::size_t>(j)]);
    else goals.push_back(GoalResult{});
    goals.back().position = scenario.goals[i].position;
    goals.back().yaw = scenario.goals[i].yaw;
  }
  res_.goals = std::move(goals);
  const int old_index = goal_index_;
  const bool same_goal = from[static_cast<std::size_t>(goal_index)] == old_index &&
                         scenario.goals[static_cast<std::size_t>(goal_index)] == old_goal;
  scenario_ = scenario;
  res_.disturbances = static_cast<std::int64_t>(scenario_.disturbances.size());
  goal_index_ = goal_index;
  if (!same_goal) {
    // A new or moved goal: plan for it at once (the policy plans on goal_changed); the old plan
    // is followed until the new one is in.
    goal_changed_ = true;
    goal_start_t_ = t;
    consecutive_failures_ = 0;
    plan_now(t);
    const Eigen::Vector2d g = scenario_.goals[static_cast<std::size_t>(goal_index_)].position;
    log_event(t, "info", fmt::format("goal {} of {} is now ({:.2f}, {:.2f}) (edited)", goal_index_ + 1,
                                     scenario_.goals.size(), g.x(), g.y()));
  }
}

void NavStep::record_edit(EditEvent edit) {
  log_event(edit.t, "info", fmt::format("edit r{}: {} {}{}", edit.revision, edit.op, edit.id.empty() ? "-" : edit.id,
                                        edit.effect.empty() ? "" : " -> " + edit.effect));
  res_.edits.push_back(std::move(edit));
}

void NavStep::begin(const BackendState& s, const std::string& backend_name, const RunOptions& options) {
  options_ = options;
  res_ = RunResult{};
  res_.arrival.arrival_tolerance = params_.arrival_tolerance;
  res_.disturbances = static_cast<std::int64_t>(scenario_.disturbances.size());
  for (const Goal& g : scenario_.goals) res_.goals.push_back(GoalResult{.position = g.position, .yaw = g.yaw});
  goal_index_ = 0;
  goal_changed_ = true;
  trajectory_ = Trajectory{};
  has_plan_ = false;
  new_plan_ = false;
  target_ = NavTarget{};
  consecutive_failures_ = 0;
  in_flight_ = false;
  in_flight_apply_t_ = 0.0;
  next_viewer_t_ = 0.0;
  next_sample_t_ = 0.0;
  sample_index_ = 0;
  trajectory_stride_ = 1;
  last_scan_seq_ = 0;
  scan_accum_.reset();
  last_p_ = s.position2();
  goal_start_t_ = s.time;
  next_plan_t_ = s.time;
  last_collision_events_ = s.collision_events;
  stuck_anchor_p_ = s.position2();
  stuck_anchor_t_ = s.time;
  stuck_collision_mark_ = 0;
  if (viewer_) viewer_->begin(scenario_);
  log_event(s.time, "info",
            fmt::format("run '{}' with {} goals: planner {}, controller {}, backend {}, {} mode", scenario_.name,
                        scenario_.goals.size(), planner_->name(), controller_->name(), backend_name,
                        options.fast ? "fast" : "real-time"));
}

void NavStep::adopt(const HighLevelResult& r, double t) {
  planner_->adopt(r);
  ++res_.planning_cycles;
  res_.map_update_s.add(r.map_update_s);
  if (viewer_ && (!r.occupied.empty() || r.terrain)) viewer_->map(t, r);
  switch (r.event) {
    case PlanEvent::kKeep:
      break;
    case PlanEvent::kNewPlan:
      res_.planner_total_s.add(r.search_s + r.optimise_s);
      res_.planner_search_s.add(r.search_s);
      res_.planner_optimise_s.add(r.optimise_s);
      res_.replan_cpu_s.push_back(r.plan_cpu_s);
      res_.replan_search_cpu_s.push_back(r.search_cpu_s);
      res_.replan_optimise_cpu_s.push_back(r.optimise_cpu_s);
      trajectory_ = r.trajectory;
      has_plan_ = !trajectory_.empty();
      new_plan_ = true;
      consecutive_failures_ = 0;
      ++res_.replans;
      // No wall-clock figures in event texts (they are in the report's planner_time_s), so that two
      // runs with the same seed give the same events.
      log_event(t, "info", fmt::format("plan {} for goal {}: {} ({:.1f} s, {:.1f} m)", res_.replans, goal_index_ + 1,
                                       r.reason, trajectory_.duration(), trajectory_.length(0.05)));
      for (EditEvent& e : res_.edits) {
        if (!e.replan_t && in_flight_job_t_ + 1e-9 >= e.t) e.replan_t = t;
      }
      if (viewer_) viewer_->plan(t, r);
      break;
    case PlanEvent::kFailed:
      res_.planner_total_s.add(r.search_s + r.optimise_s);
      ++res_.plan_failures;
      ++consecutive_failures_;
      // On narrow terrain the robot walks on with the last plan (NavigatorParams::keep_narrow_plan_on_failure).
      if (params_.keep_narrow_plan_on_failure && has_plan_ && target_.valid && target_.narrow) {
        log_event(t, "warn",
                  fmt::format("planning failed for goal {} ({} of {} allowed): {}; on narrow terrain: the robot "
                              "goes on with the last plan",
                              goal_index_ + 1, consecutive_failures_, params_.max_plan_failures, r.reason));
        break;
      }
      // Without a valid plan the robot stops and waits for the next cycle.
      trajectory_ = Trajectory{};
      has_plan_ = false;
      target_ = NavTarget{};
      res_.arrival.clear();
      log_event(t, "warn", fmt::format("planning failed for goal {} ({} of {} allowed): {}; robot stopped",
                                       goal_index_ + 1, consecutive_failures_, params_.max_plan_failures, r.reason));
      break;
  }
}

HighLevelJob NavStep::make_job(const BackendState& s, double t) {
  HighLevelJob job;
  job.t = t;
  job.p_W = s.position2();
  job.v_W = s.v_WB_W.head<2>();
  job.yaw = s.yaw();
  job.plan_start_t = t + params_.planner_latency_s;
  job.goal_index = goal_index_;
  job.goal_W = scenario_.goals[static_cast<std::size_t>(goal_index_)].position;
  job.goal_changed = goal_changed_;
  job.scan = scan_accum_;
  scan_accum_.reset();
  job.current = has_plan_ ? trajectory_ : Trajectory{};
  return job;
}

void NavStep::collect_scan(const BackendState& s) {
  if (s.scan.sequence == 0 || s.scan.sequence == last_scan_seq_) return;
  last_scan_seq_ = s.scan.sequence;
  if (!scan_accum_) scan_accum_ = std::make_shared<LidarScan>(s.scan);
  else {  // merge sweeps since the last job (the latest origin is kept; the map inserts per point)
    scan_accum_->points_W.insert(scan_accum_->points_W.end(), s.scan.points_W.begin(), s.scan.points_W.end());
    scan_accum_->origin_W = s.scan.origin_W;
    scan_accum_->stamp = s.scan.stamp;
    scan_accum_->sequence = s.scan.sequence;
  }
}

bool NavStep::disturbed_at(double t) const {
  for (const Disturbance& d : scenario_.disturbances) {
    if (const auto* k = std::get_if<Kick>(&d)) {
      if (t >= k->time && t <= k->time + 3.0) return true;
    } else if (const auto* g = std::get_if<Drag>(&d)) {
      if (t >= g->start && t <= g->end + 3.0) return true;
    }
  }
  return false;
}

void NavStep::field_grid(const Eigen::Vector3d& pose, double t, NavFrame* f) const {
  const int n = std::max(2, params_.field_grid_n);
  const double hw = params_.field_grid_half_width;
  f->field_origins.reserve(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d o(pose.x() - hw + 2 * hw * i / (n - 1), pose.y() - hw + 2 * hw * j / (n - 1));
      // The field is the velocity the law commands at a robot placed at o with the current heading.
      const Eigen::Vector2d v = controller_->field(Eigen::Vector3d(o.x(), o.y(), pose.z()), t);
      if (!std::isfinite(v.x()) || !std::isfinite(v.y())) continue;
      f->field_origins.push_back(o);
      f->field_vectors.push_back(v);
    }
  }
}

TickOutput NavStep::tick(std::int64_t tick, const BackendState& s, std::optional<HighLevelResult> finished,
                         const std::function<bool()>& stop_requested) {
  TickOutput out;
  auto end_run = [&out] {
    out.done = true;
    out.send = false;
    return out;
  };
  const double t = s.time;
  const Eigen::Vector2d p = s.position2();
  const Eigen::Vector3d pose(p.x(), p.y(), s.yaw());
  res_.ticks = tick;
  res_.sim_time = t;

  // 1. metrics that need no decision
  res_.path_length += (p - last_p_).norm();
  last_p_ = p;
  if (t >= next_sample_t_) {
    if (sample_index_++ % trajectory_stride_ == 0)
      append_bounded(&res_.trajectory, &trajectory_stride_, PoseSample{t, s.p_WB, s.yaw()});
    res_.min_clearance = std::min(res_.min_clearance, planner_->true_clearance(p));
    next_sample_t_ += 0.05;
  }
  if (s.collision_events > last_collision_events_) {
    res_.collisions += s.collision_events - last_collision_events_;
    last_collision_events_ = s.collision_events;
    if (disturbed_at(t)) res_.recovered = false;
    log_event(t, "warn", fmt::format("collision with an obstacle at ({:.2f}, {:.2f}) ({} so far)", p.x(), p.y(),
                                     res_.collisions));
    if (params_.stop_on_collision) {
      fault(RunOutcome::kRobotFault, t, "the robot collided with an obstacle");
      return end_run();
    }
  }
  if (stuck(t, p)) return end_run();
  collect_scan(s);

  // 2. faults of the robot, then the user's stop
  if (s.fallen) {
    ++res_.falls;
    res_.recovered = false;
    fault(RunOutcome::kRobotFault, t, fmt::format("the robot fell at ({:.2f}, {:.2f})", p.x(), p.y()));
    return end_run();
  }
  if (!s.fault.empty()) {
    fault(RunOutcome::kRobotFault, t, "backend fault: " + s.fault);
    return end_run();
  }
  if (stop_requested && stop_requested()) {
    res_.outcome = RunOutcome::kStopped;
    res_.reason = "stopped by the user";
    log_event(t, "warn", res_.reason);
    return end_run();
  }

  // 3. goal reached? next goal
  const Eigen::Vector2d goal = scenario_.goals[static_cast<std::size_t>(goal_index_)].position;
  if ((goal - p).norm() <= params_.goal_tolerance) {
    GoalResult& g = res_.goals[static_cast<std::size_t>(goal_index_)];
    g.reached = true;
    g.time = t;
    g.leg_time = t - goal_start_t_;
    g.attempted = true;
    g.final_pose = pose;
    log_event(t, "info", fmt::format("goal {} of {} reached at ({:.2f}, {:.2f}) after {:.1f} s", goal_index_ + 1,
                                     scenario_.goals.size(), goal.x(), goal.y(), g.leg_time));
    ++goal_index_;
    if (goal_index_ >= static_cast<int>(scenario_.goals.size())) {
      res_.outcome = RunOutcome::kAllGoalsReached;
      return end_run();
    }
    goal_changed_ = true;
    goal_start_t_ = t;
    has_plan_ = false;
    trajectory_ = Trajectory{};
    target_ = NavTarget{};
    res_.arrival.clear();
    consecutive_failures_ = 0;
    next_plan_t_ = t;  // plan for the new goal right away
  }
  if (t >= options_.timeout_s) {
    fault(RunOutcome::kTimeout, t,
          fmt::format("timeout: {:.0f} s of sim time passed with goal {} of {} not reached", options_.timeout_s,
                      goal_index_ + 1, scenario_.goals.size()));
    return end_run();
  }

  // 4a. adopt the finished planning cycle handed in
  if (in_flight_ && finished) {
    in_flight_ = false;
    adopt(*finished, t);
    if (consecutive_failures_ > 0 && (finished->fatal || consecutive_failures_ >= params_.max_plan_failures)) {
      fault(RunOutcome::kPlannerFault, t,
            fmt::format("the planner failed {} time(s) in a row for goal {} ({}){}", consecutive_failures_,
                        goal_index_ + 1, finished->reason, finished->fatal ? ", which retrying cannot fix" : ""));
      return end_run();
    }
  }

  // 4b. the next planning job when due (one job in flight at a time)
  const double plan_period = 1.0 / params_.planning_rate_hz;
  if (t + 1e-9 >= next_plan_t_) {
    if (!in_flight_) {
      out.job = make_job(s, t);
      in_flight_ = true;
      in_flight_apply_t_ = t + params_.planner_latency_s;
      in_flight_job_t_ = t;
      goal_changed_ = false;
    } else if (!options_.fast) {
      ++res_.planning_skipped;
    }
    next_plan_t_ += plan_period;
    if (next_plan_t_ <= t) next_plan_t_ = t + plan_period;
  }

  // 5. local target and T from the trajectory
  if (has_plan_) {
    const NavTarget lt = planner_->local_target(trajectory_, t, pose, target_, new_plan_);
    new_plan_ = false;
    if (lt.valid && !(lt == target_)) {
      trajectory_.delay += lt.clock_slip;  // a held target that outran the plan (LocalTargetParams::hold_plan_clock)
      if (lt.retimed) ++res_.arrival.retimed;
      target_ = lt;
      controller_->set_target(lt);
      res_.arrival.set_target(lt.target_W, lt.t0, lt.T);
    }
  }

  // 6. the reactive law; never a non-finite command to the backend
  ControlDiag diag;
  VelocityCommand cmd;
  if (has_plan_ && target_.valid) cmd = controller_->step(pose, t, &diag);
  if (diag.saturated) ++res_.saturated_ticks;
  if (!finite(cmd)) {
    ++res_.nan_commands;
    fault(RunOutcome::kControllerFault, t,
          fmt::format("the controller produced a non-finite command ({}, {}, {}); it was not sent", cmd.v_x, cmd.v_y,
                      cmd.omega));
    out.done = true;
    out.send = true;
    out.command = VelocityCommand{};
    return out;
  }
  out.command = cmd;

  // 7. viewer
  const double viewer_period = 1.0 / params_.viewer_rate_hz;
  if (viewer_ && t + 1e-9 >= next_viewer_t_) {
    NavFrame f;
    f.t = t;
    f.step = tick;
    f.state = &s;
    f.command = cmd;
    f.diag = diag;
    f.target = target_;
    f.goal_W = goal;
    if (has_plan_ && target_.valid) field_grid(pose, t, &f);
    viewer_->frame(f);
    next_viewer_t_ += viewer_period;
    if (next_viewer_t_ <= t) next_viewer_t_ = t + viewer_period;
  }
  return out;
}

void NavStep::after_advance(const BackendState& s) { res_.arrival.update(s.position2(), s.time); }

void NavStep::finish(const BackendState& s) {
  res_.stop_commanded = true;
  res_.final_speed = s.v_WB_W.head<2>().norm();
  res_.trajectory.push_back(PoseSample{s.time, s.p_WB, s.yaw()});
  if (res_.outcome != RunOutcome::kAllGoalsReached && goal_index_ < static_cast<int>(res_.goals.size())) {
    GoalResult& g = res_.goals[static_cast<std::size_t>(goal_index_)];  // the goal the run ended pursuing
    g.attempted = true;
    g.final_pose = Eigen::Vector3d(s.position2().x(), s.position2().y(), s.yaw());
  }
  if (res_.outcome == RunOutcome::kAllGoalsReached)
    log_event(res_.sim_time, "info",
              fmt::format("all {} goals reached in {:.1f} s ({} replans, {} collisions, {} falls)",
                          scenario_.goals.size(), res_.sim_time, res_.replans, res_.collisions, res_.falls));
}

}  // namespace ptnav::app
