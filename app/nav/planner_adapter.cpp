#include "app/nav/planner_adapter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include "app/config/scenario_meshes.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "core/mapping/occupancy_map.hpp"
#include "core/navigation/narrow_terrain.hpp"
#include "core/navigation/replan_policy.hpp"
#include "core/navigation/start_state.hpp"
#include "core/navigation/target_rule.hpp"
#include "core/planning/local_target.hpp"
#include "core/planning/nearest_reachable.hpp"
#include "core/planning/planner.hpp"

namespace ptnav::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// The calling thread's CPU time [s] (the planner's own cost, whatever else the machine runs).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}


// The sensed map as the planner sees it near the robot: within `radius` of the robot (inside the
// LiDAR's nearest ring, where every visible cell has been hit) unknown cells beside a raised known
// cell are possible drops (GridPlanningMap::shadow_edge) and count as collisions; everything else
// is the map's own answer.
class NearRobotMap final : public PlanningMap {
 public:
  NearRobotMap(const GridPlanningMap& map, const Eigen::Vector2d& robot, double radius)
      : map_(map), robot_(robot), radius_(radius) {}
  Eigen::Vector2d min_corner() const override { return map_.min_corner(); }
  Eigen::Vector2d max_corner() const override { return map_.max_corner(); }
  double resolution() const override { return map_.resolution(); }
  double inflation_radius() const override { return map_.inflation_radius(); }
  bool in_collision(const Eigen::Vector2d& p) const override {
    if (map_.in_collision(p)) return true;
    if (radius_ <= 0.0 || (p - robot_).norm() > radius_) return false;
    const Eigen::Vector2i c = map_.elevation().cell_of(p);
    return map_.shadow_edge(c.x(), c.y()) && !gap_in_surface(c.x(), c.y());
  }
  // An unknown cell between two known cells of one level on opposite sides (a gap the sweeps left
  // on a plank's top) is no drop.
  bool gap_in_surface(int i, int j) const {
    const ElevationMap& e = map_.elevation();
    const double step = e.params().step_critical;
    auto level = [&](int di, int dj) {
      const int i1 = i + di, j1 = j + dj, i2 = i - di, j2 = j - dj;
      return e.contains(i1, j1) && e.contains(i2, j2) && e.known(i1, j1) && e.known(i2, j2) &&
             std::abs(e.ground(i1, j1) - e.ground(i2, j2)) < step;
    };
    return level(1, 0) || level(0, 1) || level(1, 1) || level(1, -1);
  }
  double clearance(const Eigen::Vector2d& p) const override { return map_.clearance(p); }
  bool nearest_obstacle(const Eigen::Vector2d& p, double max_range, ObstaclePair* pair) const override {
    return map_.nearest_obstacle(p, max_range, pair);
  }
  double terrain_cost(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const override {
    return map_.terrain_cost(p, gradient);
  }
  double obstacle_density(const Eigen::Vector2d& p, double d_s) const override { return map_.obstacle_density(p, d_s); }

 private:
  const GridPlanningMap& map_;
  Eigen::Vector2d robot_;
  double radius_;
};

class PtnavHighLevel final : public HighLevelPlanner {
 public:
  PtnavHighLevel(const Scenario& sc, const std::string& scenario_file, const AppConfig& config,
                 const ClearanceModel& truth, const PlannerSetup& setup)
      : setup_(setup), truth_(truth), scenario_file_(scenario_file), k_r_(config.reactive.pt.k_r), m_(config.reactive.pt.m) {
    read_params(config);
    const auto t0 = Clock::now();
    if (setup.sensed) {
      // Optimistic: unknown space is flat free ground until a sweep says otherwise.
      map_ = std::make_unique<GridPlanningMap>(ElevationMap(sc.bounds.min, sc.bounds.max, mapping_));
      octo_ = std::make_unique<OccupancyMap>(mapping_.resolution);
    } else {
      const std::vector<TriangleMesh> meshes = load_scenario_meshes(sc, scenario_file);
      map_ = std::make_unique<GridPlanningMap>(GridPlanningMap::from_scenario(sc, meshes, mapping_));
      octo_ = std::make_unique<OccupancyMap>(mapping_.resolution);
      octo_->insert_scenario(sc, meshes);
    }
    spdlog::debug("maps built in {:.1f} ms ({} map)", 1e3 * since(t0), setup.sensed ? "sensed" : "exact");
  }

  HighLevelResult cycle(const HighLevelJob& job, bool want_visuals) override {
    HighLevelResult r;
    ++cycles_;
    // 1. the maps (an edited world first: the exact maps are rebuilt from the scenario as it is now)
    const auto t_map = Clock::now();
    apply_pending_world();
    if (setup_.sensed && job.scan && !job.scan->points_W.empty()) {
      map_->insert_point_cloud(job.scan->points_W);
      // The OctoMap is the 3-D record the viewer draws; ray insertion costs tens of ms per sweep
      // on this machine, so it runs only with a viewer attached, on every 5th sweep.
      if (setup_.viewer && scans_ % 5 == 0)
        octo_->insert_point_cloud(job.scan->points_W, job.scan->origin_W, setup_.octomap_range);
      ++scans_;
    }
    r.map_update_s = since(t_map);
    if (want_visuals && setup_.viewer && (cycles_ % 10 == 1)) fill_visuals(&r);
    if (setup_.sensed && scans_ == 0) return r;  // nothing seen yet: wait for the first sweep

    // 2. fault injection (tests)
    if (setup_.fault_after_s >= 0 && job.t >= setup_.fault_after_s) {
      r.event = PlanEvent::kFailed;
      r.reason = "injected planner fault (test): every planning cycle fails";
      return r;
    }

    // The map the planner queries this cycle (exact maps: no unknown cells, so the same answers).
    const NearRobotMap view(*map_, job.p_W, setup_.sensed ? narrow_.shadow_radius : 0.0);
    if (!job.current.empty()) record_corridor(view, job.current, job.t, job.p_W, &r);

    // 3. the replanning policy. A plan towards the nearest reachable point (the goal cut off on
    // the sensed map, below) is judged as a plan to that point, while the goal stays cut off; once a
    // corridor joins the robot to the goal again it is replaced at once.
    Eigen::Vector2d policy_goal = job.goal_W;
    bool towards_partial = false, reachable_again = false;
    if (partial_goal_ && !job.goal_changed && !job.current.empty() &&
        (job.current.position(job.current.duration()) - *partial_goal_).norm() < 1e-6) {
      if (grid_reachable(view, job.p_W, job.goal_W)) {
        partial_goal_.reset();
        reachable_again = true;
      } else {
        policy_goal = *partial_goal_;
        towards_partial = true;
      }
    }
    ReplanDecision decision = decide_replan(local_, view, job.current, job.t, job.p_W, policy_goal, job.goal_changed);
    if (reachable_again) decision = {true, "the goal is reachable again on the sensed map"};
    if (towards_partial && (job.p_W - policy_goal).norm() <= kPartialArrived && !decision.replan) {
      // At the nearest reachable point and the goal still cut off: a failed cycle (the navigator's
      // max_plan_failures ends the run if nothing changes).
      r.event = PlanEvent::kFailed;
      r.reason = fmt::format("planner: unreachable (goal ({:.2f}, {:.2f}) is cut off on the sensed map; the robot is at "
                             "the nearest reachable point ({:.2f}, {:.2f}))",
                             job.goal_W.x(), job.goal_W.y(), policy_goal.x(), policy_goal.y());
      return r;
    }
    if (!decision.replan) return r;
    std::string why = decision.reason;

    // 4. plan: kinodynamic A* from the state predicted at t + L, then MINCO
    const PlanStart start = plan_start_state(view, job.p_W, job.v_W, job.plan_start_t - job.t, limits_.v_max);
    if (start.status == PlanStartStatus::kNoFreePoint) {
      r.event = PlanEvent::kFailed;
      r.reason = fmt::format("the robot at ({:.2f}, {:.2f}) is inside an obstacle's safety zone with no free "
                             "point within 0.6 m", job.p_W.x(), job.p_W.y());
      return r;
    }
    PlanRequest q;
    q.start = start.position;
    q.start_velocity = start.velocity;
    q.goal = job.goal_W;
    if (!job.current.empty()) {
      q.previous = &job.current;
      q.previous_time = job.current.clock(job.plan_start_t);
    }
    const auto t_plan = Clock::now();
    PlanBudget budget;
    budget.seconds = params_.budget_s;
    budget.now = [t_plan] { return since(t_plan); };
    budget.cpu_now = thread_cpu_s;
    budget.enforce_time = setup_.time_budget;
    const double cpu0 = thread_cpu_s();
    PlanResult a = plan(view, q, PlannerKind::kPtnav, params_, budget);
    // The goal cut off on the sensed map: head for the reachable point nearest to it, if that is
    // kPartialProgress nearer than the robot (the map's far side fills in as the robot comes
    // closer: a plank's far ramp, shadowed by the plank's end, is seen only from the plank).
    // Exact maps and the other failures are as before.
    partial_goal_.reset();
    if (a.status == PlanStatus::kUnreachable && setup_.sensed && params_.partial_plans) {
      const std::optional<Eigen::Vector2d> near = nearest_reachable(view, q.start, q.goal);
      if (near && (q.start - q.goal).norm() - (*near - q.goal).norm() >= kPartialProgress) {
        PlanRequest qp = q;
        qp.goal = *near;
        PlanResult b = plan(view, qp, PlannerKind::kPtnav, params_, budget);
        if (b.status == PlanStatus::kSuccess) {
          a = std::move(b);
          partial_goal_ = *near;
          why = fmt::format("goal cut off on the sensed map, towards the nearest reachable point ({:.2f}, {:.2f})",
                            near->x(), near->y());
        }
      }
    }
    r.plan_cpu_s = thread_cpu_s() - cpu0;
    r.search_s = a.stats.search_time_s;
    r.optimise_s = a.stats.optimisation_time_s;
    r.search_cpu_s = a.stats.search_cpu_s;
    r.optimise_cpu_s = a.stats.optimisation_cpu_s;
    spdlog::debug("plan at t = {:.2f} s: {} in {:.2f} ms CPU (search {:.2f} ms, {} expansions, {} nodes; optimiser "
                  "{:.2f} ms, {} iterations{}{})",
                  job.t, ptnav::to_string(a.status), 1e3 * r.plan_cpu_s, 1e3 * r.search_cpu_s, a.stats.expansions,
                  a.stats.nodes, 1e3 * r.optimise_cpu_s, a.stats.optimiser_iterations,
                  a.stats.warm_started ? ", warm" : "", a.stats.optimised ? "" : ", A* path kept");
    if (!a.stats.optimised && a.status == PlanStatus::kSuccess) spdlog::debug("  optimiser: {}", a.stats.optimiser_detail);
    if (a.status != PlanStatus::kSuccess) {
      r.event = PlanEvent::kFailed;
      // Retrying cannot help on the exact map when the goal itself is blocked, outside the map or
      // walled off; on the sensed map the map may still change, so those are retried too.
      r.fatal = !setup_.sensed && (a.status == PlanStatus::kGoalInCollision || a.status == PlanStatus::kGoalOutOfBounds ||
                                   a.status == PlanStatus::kUnreachable);
      if (a.status == PlanStatus::kGoalOutOfBounds) r.fatal = true;
      r.reason = fmt::format("planner: {} ({})", ptnav::to_string(a.status), a.detail);
      return r;
    }
    if (setup_.viewer) {
      const Trajectory& k = a.search_trajectory;  // the facade's kinodynamic search result
      for (double t = 0; t <= k.duration() + 1e-9; t += 0.1) r.kino_path.push_back(k.position(t));
    }
    Trajectory traj = std::move(a.trajectory);
    // (The facade runs the optimiser and keeps the search's trajectory when its result fails the checks.)
    const std::string& od = a.stats.optimiser_detail;
    const std::string opt_note = a.stats.optimised ? "optimised"
                                 : params_.optimise ? fmt::format("A* path kept (optimiser: {})", od.substr(0, od.find(':')))
                                                    : "";
    traj.start_time = job.plan_start_t;
    record_corridor(view, traj, traj.start_time, q.start, &r);
    r.event = PlanEvent::kNewPlan;
    r.reason = fmt::format("{}; {}", why, opt_note);
    r.trajectory = std::move(traj);
    return r;
  }

  double true_clearance(const Eigen::Vector2d& p) const override {
    std::lock_guard<std::mutex> lock(truth_mutex_);
    return clearance(truth_, p);
  }

  void set_world(const Scenario& scenario, const ClearanceModel& truth) override {
    {
      std::lock_guard<std::mutex> lock(truth_mutex_);
      truth_ = truth;
    }
    std::lock_guard<std::mutex> lock(world_mutex_);
    pending_world_ = scenario;
  }

  NavTarget local_target(const Trajectory& tr, double t, const Eigen::Vector3d& pose, const NavTarget& cur,
                         bool new_plan) const override {
    std::lock_guard<std::mutex> lock(corridor_mutex_);
    const auto it = corridors_.find(tr.start_time);
    const std::vector<CorridorSample>* corridor = it == corridors_.end() ? nullptr : &it->second;
    return next_nav_target(rule_, corridor, tr, t, pose, cur, new_plan);
  }

  std::string name() const override { return "ptnav (kinodynamic A* + MINCO)"; }

 private:
  void read_params(const AppConfig& config);
  PlannerParams params_;

  // The corridor record (core/navigation/narrow_terrain.hpp) of each recent trajectory, by its
  // start time. Made on the worker thread when the plan is made and refreshed every planning cycle
  // as the map fills in (the map is not read from the control thread); carried in the cycle's
  // result and installed by adopt() on the control thread; read by local_target().
  void record_corridor(const PlanningMap& map, const Trajectory& tr, double t, const Eigen::Vector2d& robot,
                       HighLevelResult* r) {
    r->corridors.emplace_back(tr.start_time, annotate_corridor(narrow_, map, map_->elevation(), tr, t, robot));
  }

 public:
  void adopt(const HighLevelResult& r) const override {
    if (r.corridors.empty()) return;
    std::lock_guard<std::mutex> lock(corridor_mutex_);
    for (const auto& [start, samples] : r.corridors) corridors_[start] = samples;
    while (corridors_.size() > 4) corridors_.erase(corridors_.begin());
  }

 private:
  // The sensed map learns an edit from the LiDAR (the simulated world changed); the exact maps
  // are rebuilt here from the edited scenario (worker thread).
  void apply_pending_world() {
    std::optional<Scenario> sc;
    {
      std::lock_guard<std::mutex> lock(world_mutex_);
      sc.swap(pending_world_);
    }
    if (!sc || setup_.sensed) return;
    const auto t0 = Clock::now();
    try {
      const std::vector<TriangleMesh> meshes = load_scenario_meshes(*sc, scenario_file_);
      auto map = std::make_unique<GridPlanningMap>(GridPlanningMap::from_scenario(*sc, meshes, mapping_));
      auto octo = std::make_unique<OccupancyMap>(mapping_.resolution);
      octo->insert_scenario(*sc, meshes);
      map_ = std::move(map);
      octo_ = std::move(octo);
      spdlog::info("exact maps rebuilt after an edit in {:.1f} ms", 1e3 * since(t0));
    } catch (const std::exception& e) {
      spdlog::warn("the edited world could not be mapped (the map stays as it was): {}", e.what());
    }
  }

  void fill_visuals(HighLevelResult* r) const {
    r->terrain = std::make_shared<const TerrainSnapshot>(snapshot_terrain(map_->elevation()));
    r->voxel_size = static_cast<float>(octo_->resolution());
    const octomap::OcTree& tree = octo_->tree();
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const double z = it.getZ();
      if (z < 0.05) continue;  // the floor
      r->occupied.emplace_back(static_cast<float>(it.getX()), static_cast<float>(it.getY()), static_cast<float>(z));
      if (r->occupied.size() >= 60000) break;
    }
  }

  PlannerSetup setup_;
  // The nearest reachable point the current plan heads for while the goal is cut off (sensed map).
  std::optional<Eigen::Vector2d> partial_goal_;
  static constexpr double kPartialProgress = 1.0;  // a partial plan must bring the robot this much nearer the goal [m]
  static constexpr double kPartialArrived = 0.3;   // … and counts as done within this of its end [m]
  mutable std::mutex truth_mutex_;       // truth_ (set_world on the control thread)
  ClearanceModel truth_;
  std::string scenario_file_;            // resolves the scenario's mesh files
  std::mutex world_mutex_;               // pending_world_
  std::optional<Scenario> pending_world_;  // an edited world for the next cycle
  double k_r_;
  int m_;
  MappingParams mapping_;
  PlanningLimits limits_;      // the search's and the optimiser's
  PlanningLimits law_limits_;  // for the local-target rule's T bound
  LocalTargetParams local_;
  std::unique_ptr<GridPlanningMap> map_;
  std::unique_ptr<OccupancyMap> octo_;
  NarrowTerrainParams narrow_;
  TargetRuleParams rule_;      // the local-target rule's parameters (from the above)
  mutable std::mutex corridor_mutex_;
  mutable std::map<double, std::vector<CorridorSample>> corridors_;  // written by adopt() (control thread)
  std::int64_t cycles_{0};
  std::int64_t scans_{0};
};

void PtnavHighLevel::read_params(const AppConfig& config) {
  params_ = config.planner;
  mapping_ = config.mapping;
  local_ = config.local_target;
  narrow_ = config.narrow_terrain;
  limits_ = params_.limits;
  // The local-target rule bounds the PT law's initial command by the law's own limit (the
  // reactive planner's v_x limit), not by the planner's: the law peaks at (1 + m)·r0/T, twice
  // the trajectory's average speed for m = 1, so a trajectory planned at v_max / (1 + m) is one
  // the law can follow on schedule (core/DESIGN.md D3, D6; config/ptnav.yaml sets it).
  law_limits_ = limits_;
  law_limits_.v_max = config.reactive.limits.vx_max;
  rule_ = TargetRuleParams{local_, law_limits_, k_r_, m_, narrow_, config.reactive};
}

}  // namespace

std::unique_ptr<HighLevelPlanner> make_high_level_planner(const Scenario& scenario, const std::string& scenario_file,
                                                          const AppConfig& config, const ClearanceModel& truth,
                                                          const PlannerSetup& setup) {
  return std::make_unique<PtnavHighLevel>(scenario, scenario_file, config, truth, setup);
}

}  // namespace ptnav::app
