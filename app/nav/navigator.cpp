#include "app/nav/navigator.hpp"

#include <chrono>
#include <cmath>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/nav/latest_worker.hpp"
#include "app/nav/nav_viewer.hpp"

namespace ptnav::app {

std::string to_string(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::kAllGoalsReached: return "all goals reached";
    case RunOutcome::kRobotFault: return "robot fault";
    case RunOutcome::kPlannerFault: return "planner fault";
    case RunOutcome::kControllerFault: return "controller fault";
    case RunOutcome::kTimeout: return "timeout";
    case RunOutcome::kStopped: return "stopped";
  }
  return "?";
}

double BackendState::yaw() const {
  const Eigen::Vector3d x_B = R_WB * Eigen::Vector3d::UnitX();
  return std::atan2(x_B.y(), x_B.x());
}

namespace {

using Clock = std::chrono::steady_clock;

bool finite(const VelocityCommand& c) {
  return std::isfinite(c.v_x) && std::isfinite(c.v_y) && std::isfinite(c.omega);
}

}  // namespace

struct Navigator::Impl {
  Impl(const Scenario& sc, const NavigatorParams& pa, RobotBackend* b, std::unique_ptr<HighLevelPlanner> pl,
       std::unique_ptr<LocalController> c, NavViewer* v)
      : scenario(sc), params(pa), backend(b), planner(std::move(pl)), controller(std::move(c)), viewer(v) {}
  const Scenario& scenario;
  NavigatorParams params;
  RobotBackend* backend;
  std::unique_ptr<HighLevelPlanner> planner;
  std::unique_ptr<LocalController> controller;
  NavViewer* viewer;
  std::unique_ptr<LatestWorker<HighLevelJob, HighLevelResult>> worker;

  // loop state
  RunResult res;
  int goal_index{0};
  bool goal_changed{true};
  double goal_start_t{0.0};
  Trajectory trajectory;              // being followed (start_time on the sim clock)
  bool has_plan{false};
  bool new_plan{false};
  NavTarget target;
  int consecutive_failures{0};
  std::optional<std::uint64_t> in_flight;  // ticket of the job posted and not adopted yet
  double in_flight_apply_t{0.0};           // fast mode: adopt at the first tick >= this
  double next_plan_t{0.0};
  std::int64_t last_collision_events{0};
  std::int64_t last_scan_seq{0};
  std::shared_ptr<LidarScan> scan_accum;   // sweeps since the last job

  void log_event(double t, const std::string& level, const std::string& text) {
    const std::string line = fmt::format("t={:.2f} s: {}", t, text);
    res.events.push_back(line);
    if (level == "error") spdlog::error("{}", line);
    else if (level == "warn") spdlog::warn("{}", line);
    else spdlog::info("{}", line);
    if (viewer) viewer->event(t, level, text);
  }

  // Adopts one finished planning cycle.
  void adopt(const LatestWorker<HighLevelJob, HighLevelResult>::Done& done, double t) {
    const HighLevelResult& r = done.result;
    ++res.planning_cycles;
    res.map_update_s.add(r.map_update_s);
    if (viewer && (!r.occupied.empty() || r.terrain)) viewer->map(t, r);
    switch (r.event) {
      case PlanEvent::kKeep:
        break;
      case PlanEvent::kNewPlan:
        res.planner_total_s.add(r.search_s + r.optimise_s);
        res.planner_search_s.add(r.search_s);
        res.planner_optimise_s.add(r.optimise_s);
        trajectory = r.trajectory;
        has_plan = !trajectory.empty();
        new_plan = true;
        consecutive_failures = 0;
        ++res.replans;
        // No wall-clock figures in event texts (they are in the report's planner_time), so that two
        // runs with the same seed give the same events.
        log_event(t, "info", fmt::format("plan {} for goal {}: {} ({:.1f} s, {:.1f} m)", res.replans, goal_index + 1,
                                         r.reason, trajectory.duration(), trajectory.length(0.05)));
        if (viewer) viewer->plan(t, r);
        break;
      case PlanEvent::kFailed:
        res.planner_total_s.add(r.search_s + r.optimise_s);
        ++res.plan_failures;
        ++consecutive_failures;
        // Without a valid plan the robot stops and waits for the next cycle.
        trajectory = Trajectory{};
        has_plan = false;
        target = NavTarget{};
        res.arrival.clear();
        log_event(t, "warn", fmt::format("planning failed for goal {} ({} of {} allowed): {}; robot stopped",
                                         goal_index + 1, consecutive_failures, params.max_plan_failures, r.reason));
        break;
    }
  }

  HighLevelJob make_job(const BackendState& s, double t) {
    HighLevelJob job;
    job.t = t;
    job.p_W = s.position2();
    job.v_W = s.v_WB_W.head<2>();
    job.yaw = s.yaw();
    job.plan_start_t = t + params.planner_latency_s;
    job.goal_index = goal_index;
    job.goal_W = scenario.goals[static_cast<std::size_t>(goal_index)].position;
    job.goal_changed = goal_changed;
    job.scan = scan_accum;
    scan_accum.reset();
    job.current = has_plan ? trajectory : Trajectory{};
    return job;
  }

  void collect_scan(const BackendState& s) {
    if (s.scan.sequence == 0 || s.scan.sequence == last_scan_seq) return;
    last_scan_seq = s.scan.sequence;
    if (!scan_accum) scan_accum = std::make_shared<LidarScan>(s.scan);
    else {  // merge sweeps since the last job (the latest origin is kept; the map inserts per point)
      scan_accum->points_W.insert(scan_accum->points_W.end(), s.scan.points_W.begin(), s.scan.points_W.end());
      scan_accum->origin_W = s.scan.origin_W;
      scan_accum->stamp = s.scan.stamp;
      scan_accum->sequence = s.scan.sequence;
    }
  }

  bool disturbed_at(double t) const {
    for (const Disturbance& d : scenario.disturbances) {
      if (const auto* k = std::get_if<Kick>(&d)) {
        if (t >= k->time && t <= k->time + 3.0) return true;
      } else if (const auto* g = std::get_if<Drag>(&d)) {
        if (t >= g->start && t <= g->end + 3.0) return true;
      }
    }
    return false;
  }

  void field_grid(const Eigen::Vector3d& pose, double t, NavFrame* f) const {
    const int n = std::max(2, params.field_grid_n);
    const double hw = params.field_grid_half_width;
    f->field_origins.reserve(static_cast<std::size_t>(n * n));
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const Eigen::Vector2d o(pose.x() - hw + 2 * hw * i / (n - 1), pose.y() - hw + 2 * hw * j / (n - 1));
        // The field is the velocity the law commands at a robot placed at o with the current heading.
        const Eigen::Vector2d v = controller->field(Eigen::Vector3d(o.x(), o.y(), pose.z()), t);
        if (!std::isfinite(v.x()) || !std::isfinite(v.y())) continue;
        f->field_origins.push_back(o);
        f->field_vectors.push_back(v);
      }
    }
  }
};

Navigator::Navigator(const Scenario& scenario, const NavigatorParams& params, RobotBackend* backend,
                     std::unique_ptr<HighLevelPlanner> planner, std::unique_ptr<LocalController> controller,
                     NavViewer* viewer)
    : impl_(std::make_unique<Impl>(scenario, params, backend, std::move(planner), std::move(controller), viewer)) {
  if (!backend) throw std::invalid_argument("Navigator: backend is null");
  if (!impl_->planner || !impl_->controller) throw std::invalid_argument("Navigator: planner or controller is null");
  if (scenario.goals.empty()) throw std::invalid_argument("Navigator: scenario '" + scenario.name + "' has no goals");
  if (!(params.control_rate_hz > 0) || !(params.planning_rate_hz > 0))
    throw std::invalid_argument(fmt::format("Navigator: rates must be positive (control {} Hz, planning {} Hz)",
                                            params.control_rate_hz, params.planning_rate_hz));
  HighLevelPlanner* p = impl_->planner.get();
  impl_->worker = std::make_unique<LatestWorker<HighLevelJob, HighLevelResult>>(
      [p](const HighLevelJob& job) { return p->cycle(job, true); });
}

Navigator::~Navigator() = default;

RunResult Navigator::run(const RunOptions& options, const std::function<bool()>& stop_flag) {
  Impl& m = *impl_;
  RunResult& res = m.res;
  res = RunResult{};
  res.arrival.arrival_tolerance = m.params.arrival_tolerance;
  res.disturbances = static_cast<std::int64_t>(m.scenario.disturbances.size());
  for (const Goal& g : m.scenario.goals) res.goals.push_back(GoalResult{g.position, false, 0.0, 0.0});
  const double dt = 1.0 / m.params.control_rate_hz;
  const double plan_period = 1.0 / m.params.planning_rate_hz;
  const double viewer_period = 1.0 / m.params.viewer_rate_hz;
  const auto wall0 = Clock::now();
  auto tick_deadline = wall0;
  auto last_tick_wall = wall0;
  double next_viewer_t = 0.0;
  double next_sample_t = 0.0;
  Eigen::Vector2d last_p = m.backend->state().position2();
  m.goal_start_t = m.backend->state().time;
  m.next_plan_t = m.backend->state().time;
  m.last_collision_events = m.backend->state().collision_events;
  if (m.viewer) m.viewer->begin(m.scenario);
  m.log_event(m.backend->state().time, "info",
              fmt::format("run '{}' with {} goals: planner {}, controller {}, backend {}, {} mode", m.scenario.name,
                          m.scenario.goals.size(), m.planner->name(), m.controller->name(),
                          m.backend->capabilities().name, options.fast ? "fast" : "real-time"));

  auto fault = [&](RunOutcome outcome, double t, const std::string& reason) {
    res.outcome = outcome;
    res.reason = reason;
    m.log_event(t, "error", reason + "; robot commanded to stop");
  };

  for (std::int64_t tick = 0;; ++tick) {
    const auto tick_start = Clock::now();
    if (tick > 0 && !options.fast) {
      const double period = std::chrono::duration<double>(tick_start - last_tick_wall).count();
      res.loop_period_s.add(period);
      if (period > 1.5 * dt) ++res.loop_misses;
    }
    last_tick_wall = tick_start;
    const BackendState& s = m.backend->state();
    const double t = s.time;
    const Eigen::Vector2d p = s.position2();
    const Eigen::Vector3d pose(p.x(), p.y(), s.yaw());
    res.ticks = tick;
    res.sim_time = t;

    // 1. metrics that need no decision
    res.path_length += (p - last_p).norm();
    last_p = p;
    if (t >= next_sample_t) {
      res.trajectory.push_back(s.p_WB);
      res.min_clearance = std::min(res.min_clearance, m.planner->true_clearance(p));
      next_sample_t += 0.05;
    }
    if (s.collision_events > m.last_collision_events) {
      res.collisions += s.collision_events - m.last_collision_events;
      m.last_collision_events = s.collision_events;
      if (m.disturbed_at(t)) res.recovered = false;
      m.log_event(t, "warn", fmt::format("collision with an obstacle at ({:.2f}, {:.2f}) ({} so far)", p.x(), p.y(),
                                         res.collisions));
      if (m.params.stop_on_collision) {
        fault(RunOutcome::kRobotFault, t, "the robot collided with an obstacle");
        break;
      }
    }
    m.collect_scan(s);

    // 2. faults of the robot
    if (s.fallen) {
      ++res.falls;
      res.recovered = false;
      fault(RunOutcome::kRobotFault, t, fmt::format("the robot fell at ({:.2f}, {:.2f})", p.x(), p.y()));
      break;
    }
    if (!s.fault.empty()) {
      fault(RunOutcome::kRobotFault, t, "backend fault: " + s.fault);
      break;
    }
    if (stop_flag && stop_flag()) {
      res.outcome = RunOutcome::kStopped;
      res.reason = "stopped by the user";
      m.log_event(t, "warn", res.reason);
      break;
    }

    // 3. goal reached? next goal
    const Eigen::Vector2d goal = m.scenario.goals[static_cast<std::size_t>(m.goal_index)].position;
    if ((goal - p).norm() <= m.params.goal_tolerance) {
      GoalResult& g = res.goals[static_cast<std::size_t>(m.goal_index)];
      g.reached = true;
      g.time = t;
      g.leg_time = t - m.goal_start_t;
      m.log_event(t, "info", fmt::format("goal {} of {} reached at ({:.2f}, {:.2f}) after {:.1f} s", m.goal_index + 1,
                                         m.scenario.goals.size(), goal.x(), goal.y(), g.leg_time));
      ++m.goal_index;
      if (m.goal_index >= static_cast<int>(m.scenario.goals.size())) {
        res.outcome = RunOutcome::kAllGoalsReached;
        break;
      }
      m.goal_changed = true;
      m.goal_start_t = t;
      m.has_plan = false;
      m.trajectory = Trajectory{};
      m.target = NavTarget{};
      m.res.arrival.clear();
      m.consecutive_failures = 0;
      m.next_plan_t = t;  // plan for the new goal right away
    }
    if (t >= options.timeout_s) {
      fault(RunOutcome::kTimeout, t,
            fmt::format("timeout: {:.0f} s of sim time passed with goal {} of {} not reached", options.timeout_s,
                        m.goal_index + 1, m.scenario.goals.size()));
      break;
    }

    // 4a. adopt a finished planning cycle (fast mode: exactly at its t + L, waiting for it if needed)
    if (m.in_flight) {
      std::optional<LatestWorker<HighLevelJob, HighLevelResult>::Done> done;
      if (options.fast) {
        if (t + 1e-9 >= m.in_flight_apply_t) {
          m.worker->wait(*m.in_flight);
          done = m.worker->poll();
        }
      } else {
        done = m.worker->poll();
      }
      if (done) {
        m.in_flight.reset();
        m.adopt(*done, t);
        if (m.consecutive_failures > 0 &&
            (done->result.fatal || m.consecutive_failures >= m.params.max_plan_failures)) {
          fault(RunOutcome::kPlannerFault, t,
                fmt::format("the planner failed {} time(s) in a row for goal {} ({}){}", m.consecutive_failures,
                            m.goal_index + 1, done->result.reason, done->result.fatal ? ", which retrying cannot fix" : ""));
          break;
        }
      }
    }

    // 4b. post the next planning cycle (one job in flight at a time)
    if (t + 1e-9 >= m.next_plan_t) {
      if (!m.in_flight) {
        HighLevelJob job = m.make_job(s, t);
        m.in_flight = m.worker->post(std::move(job));
        m.in_flight_apply_t = t + m.params.planner_latency_s;
        m.goal_changed = false;
      } else if (!options.fast) {
        ++res.planning_skipped;
      }
      m.next_plan_t += plan_period;
      if (m.next_plan_t <= t) m.next_plan_t = t + plan_period;
    }
    // 5. local target and T from the trajectory
    if (m.has_plan) {
      const NavTarget lt = m.planner->local_target(m.trajectory, t, pose, m.target, m.new_plan);
      m.new_plan = false;
      if (lt.valid && !(lt == m.target)) {
        m.target = lt;
        m.controller->set_target(lt);
        res.arrival.set_target(lt.target_W, lt.t0, lt.T);
      }
    }

    // 6. the reactive law; never a non-finite command to the backend
    ControlDiag diag;
    VelocityCommand cmd;
    if (m.has_plan && m.target.valid) cmd = m.controller->step(pose, t, &diag);
    if (diag.saturated) ++res.saturated_ticks;
    if (!finite(cmd)) {
      ++res.nan_commands;
      m.backend->send(VelocityCommand{});
      fault(RunOutcome::kControllerFault, t,
            fmt::format("the controller produced a non-finite command ({}, {}, {}); it was not sent", cmd.v_x, cmd.v_y,
                        cmd.omega));
      break;
    }
    m.backend->send(cmd);

    // 7. viewer
    if (m.viewer && t + 1e-9 >= next_viewer_t) {
      NavFrame f;
      f.t = t;
      f.step = tick;
      f.state = &s;
      f.command = cmd;
      f.diag = diag;
      f.target = m.target;
      f.goal_W = goal;
      if (m.has_plan && m.target.valid) m.field_grid(pose, t, &f);
      m.viewer->frame(f);
      next_viewer_t += viewer_period;
      if (next_viewer_t <= t) next_viewer_t = t + viewer_period;
    }

    // 8. advance the robot, then the arrival bookkeeping at the new time
    m.backend->advance(dt);
    res.arrival.update(m.backend->state().position2(), m.backend->state().time);
    res.tick_compute_s.add(std::chrono::duration<double>(Clock::now() - tick_start).count());
    if (!options.fast) {
      tick_deadline += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
      std::this_thread::sleep_until(tick_deadline);
    }
  }

  // Every exit path: the robot is commanded to stop and held for a moment so the stop shows.
  m.backend->stop();
  res.stop_commanded = true;
  if (res.outcome != RunOutcome::kAllGoalsReached) {
    const double t_end = m.backend->state().time + 0.5;
    while (m.backend->state().time < t_end) {
      m.backend->send(VelocityCommand{});
      m.backend->advance(dt);
      if (!options.fast) std::this_thread::sleep_for(std::chrono::duration<double>(dt));
    }
  }
  res.final_speed = m.backend->state().v_WB_W.head<2>().norm();
  res.trajectory.push_back(m.backend->state().p_WB);
  // Let a job still running finish before the worker is destroyed with the navigator.
  if (m.in_flight) m.worker->wait(*m.in_flight);
  res.wall_time = std::chrono::duration<double>(Clock::now() - wall0).count();
  if (res.outcome == RunOutcome::kAllGoalsReached)
    m.log_event(res.sim_time, "info",
                fmt::format("all {} goals reached in {:.1f} s ({} replans, {} collisions, {} falls)",
                            m.scenario.goals.size(), res.sim_time, res.replans, res.collisions, res.falls));
  if (m.viewer) m.viewer->finish();
  return res;
}

}  // namespace ptnav::app
