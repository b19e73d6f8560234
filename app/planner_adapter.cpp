#include "app/planner_adapter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include "core/mapping/grid_planning_map.hpp"
#include "core/mapping/occupancy_map.hpp"
#include "core/planning/kinodynamic_astar.hpp"
#include "core/planning/trajectory_optimizer.hpp"
#if __has_include("core/planning/local_target.hpp")
#include "core/planning/local_target.hpp"
#define PTNAV_HAVE_LOCAL_TARGET 1
#endif
#if __has_include("physics/mesh_io.hpp")
#include "physics/mesh_io.hpp"
#define PTNAV_HAVE_MESH_IO 1
#endif

namespace ptnav::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

#ifndef PTNAV_HAVE_LOCAL_TARGET
// Interim stand-in until core/planning/local_target.hpp (issue 5) is in main: the same rule
// (planning-anchors §10.5, §10.17) reduced to what the navigator needs.
struct LocalTargetParams {
  double look_ahead{2.0};
  double min_time{0.5};
  double reach_radius{0.05};
  double check_horizon{6.0};
  double check_dt{0.05};
  double max_deviation{0.3};
};
struct LocalTarget {
  bool feasible{false};
  Eigen::Vector2d position{0, 0};
  double T{0.0};
  double trajectory_time{0.0};
  bool is_goal{false};
};
LocalTarget choose_local_target(const LocalTargetParams& p, const PlanningLimits& lim, double k_r, int m,
                                const Trajectory& tr, double t_now, const Eigen::Vector2d& robot) {
  LocalTarget lt;
  if (tr.empty()) return lt;
  const double tt = std::min(tr.duration(), std::max(0.0, t_now) + p.look_ahead);
  lt.position = tr.position(tt);
  lt.trajectory_time = tt;
  lt.is_goal = tt >= tr.duration() - 1e-9;
  const double r0 = (lt.position - robot).norm();
  if (k_r * r0 >= lim.v_max) return lt;
  lt.T = std::max({tt - t_now, (1 + m) * r0 / (lim.v_max - k_r * r0), p.min_time});
  lt.feasible = true;
  return lt;
}
enum class ReplanReason { kNone, kPlanBlocked, kDeviated };
const char* to_string(ReplanReason r) {
  return r == ReplanReason::kPlanBlocked ? "plan blocked" : r == ReplanReason::kDeviated ? "deviated" : "none";
}
ReplanReason should_replan(const LocalTargetParams& p, const PlanningMap& map, const Trajectory& tr, double t_now,
                           const Eigen::Vector2d& robot, const Eigen::Vector2d&) {
  for (double t = std::max(0.0, t_now); t <= std::min(tr.duration(), t_now + p.check_horizon); t += p.check_dt)
    if (map.in_collision(tr.position(t))) return ReplanReason::kPlanBlocked;
  if ((tr.position(t_now) - robot).norm() > p.max_deviation) return ReplanReason::kDeviated;
  return ReplanReason::kNone;
}
#endif

// The scenario's mesh obstacles loaded and placed in W (for the exact maps).
std::vector<TriangleMesh> load_meshes_W(const Scenario& sc, const std::string& scenario_file) {
  std::vector<TriangleMesh> out;
#ifndef PTNAV_HAVE_MESH_IO
  for (const Obstacle& o : sc.obstacles)
    if (std::holds_alternative<MeshObstacle>(o))
      throw std::invalid_argument("exact map of '" + sc.name + "': mesh obstacles need physics/mesh_io (issue 4) ("
                                  + scenario_file + ")");
  return out;
#else
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
    const auto* m = std::get_if<MeshObstacle>(&sc.obstacles[i]);
    if (!m) continue;
    std::filesystem::path file(m->file);
    if (file.is_relative()) {
      const auto root = std::filesystem::path(PTNAV_SOURCE_DIR) / file;
      file = std::filesystem::exists(root) ? root : std::filesystem::path(scenario_file).parent_path() / file;
    }
    const physics::TriangleMesh mesh = physics::load_mesh(file.string(), fmt::format("obstacles[{}].mesh.file", i));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(m->yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    TriangleMesh w;
    w.vertices.reserve(mesh.vertices.size());
    for (const Eigen::Vector3f& v : mesh.vertices) w.vertices.push_back(m->position + R * (m->scale * v.cast<double>()));
    w.indices = mesh.triangles;
    out.push_back(std::move(w));
  }
  return out;
#endif
}

class PtnavHighLevel final : public HighLevelPlanner {
 public:
  PtnavHighLevel(const Scenario& sc, const std::string& scenario_file, const AppConfig& config,
                 const ClearanceModel& truth, const PlannerSetup& setup)
      : setup_(setup), truth_(truth), k_r_(config.reactive.pt.k_r), m_(config.reactive.pt.m) {
    read_params(config);
    const auto t0 = Clock::now();
    if (setup.sensed) {
      // Optimistic: unknown space is flat free ground until a sweep says otherwise.
      map_ = std::make_unique<GridPlanningMap>(ElevationMap(sc.bounds.min, sc.bounds.max, mapping_));
      octo_ = std::make_unique<OccupancyMap>(mapping_.resolution);
    } else {
      const std::vector<TriangleMesh> meshes = load_meshes_W(sc, scenario_file);
      map_ = std::make_unique<GridPlanningMap>(GridPlanningMap::from_scenario(sc, meshes, mapping_));
      octo_ = std::make_unique<OccupancyMap>(mapping_.resolution);
      octo_->insert_scenario(sc, meshes);
    }
    spdlog::debug("maps built in {:.1f} ms ({} map)", 1e3 * since(t0), setup.sensed ? "sensed" : "exact");
  }

  HighLevelResult cycle(const HighLevelJob& job, bool want_visuals) override {
    HighLevelResult r;
    ++cycles_;
    // 1. the maps
    const auto t_map = Clock::now();
    if (setup_.sensed && job.scan && !job.scan->points_W.empty()) {
      map_->insert_point_cloud(job.scan->points_W);
      octo_->insert_point_cloud(job.scan->points_W, job.scan->origin_W, setup_.octomap_range);
      ++scans_;
    }
    r.map_update_s = since(t_map);
    if (want_visuals && (cycles_ % 10 == 1)) fill_visuals(&r);
    if (setup_.sensed && scans_ == 0) return r;  // nothing seen yet: wait for the first sweep

    // 2. fault injection (tests)
    if (setup_.fault_after_s >= 0 && job.t >= setup_.fault_after_s) {
      r.event = PlanEvent::kFailed;
      r.reason = "injected planner fault (test): every planning cycle fails";
      return r;
    }

    // 3. the replanning policy
    std::string why;
    if (job.current.empty()) {
      why = job.goal_changed ? "new goal" : "no plan";
    } else {
      const ReplanReason rr = should_replan(local_, *map_, job.current, job.t - job.current.start_time, job.p_W,
                                            job.goal_W);
      if (rr == ReplanReason::kNone) return r;
      why = to_string(rr);
    }

    // 4. plan: kinodynamic A* from the state predicted at t + L, then MINCO
    const double L = job.plan_start_t - job.t;
    Eigen::Vector2d v0 = job.v_W;
    if (v0.norm() > limits_.v_max) v0 *= limits_.v_max / v0.norm();
    Eigen::Vector2d p0 = job.p_W + L * v0;
    if (map_->in_collision(p0)) p0 = job.p_W;
    if (map_->in_collision(p0)) {
      // pushed into the inflated zone (a kick, a new obstacle): start from the nearest free point
      // within 0.6 m; the PT law walks the robot back out along the plan's first metres
      if (!nearest_free(p0, 0.6, &p0)) {
        r.event = PlanEvent::kFailed;
        r.reason = fmt::format("the robot at ({:.2f}, {:.2f}) is inside an obstacle's safety zone with no free "
                               "point within 0.6 m", job.p_W.x(), job.p_W.y());
        return r;
      }
      v0.setZero();
    }
    AstarQuery q;
    q.start = p0;
    q.start_velocity = v0;
    q.goal = job.goal_W;
    if (!job.current.empty()) {
      q.previous = &job.current;
      q.previous_time = job.plan_start_t - job.current.start_time;
    }
    const auto t_search = Clock::now();
    AstarResult a = kinodynamic_astar(astar_, limits_, *map_, q);
    r.search_s = since(t_search);
    if (a.status != AstarStatus::kReachedGoal) {
      r.event = PlanEvent::kFailed;
      r.fatal = a.status == AstarStatus::kGoalInCollision || a.status == AstarStatus::kGoalOutOfBounds;
      if (setup_.sensed && a.status == AstarStatus::kGoalInCollision) r.fatal = false;  // the map may still change
      r.reason = fmt::format("kinodynamic A*: {} ({})", ptnav::to_string(a.status), a.detail);
      return r;
    }
    const auto t_opt = Clock::now();
    Trajectory traj = a.trajectory;
    std::string opt_note = "optimised";
    try {
      const OptimizerInput in = make_optimizer_input(a.trajectory, optimizer_piece_length_);
      OptimizeResult o = optimize_trajectory(optimizer_, *map_, in);
      if (o.status == OptimizeStatus::kSuccess) traj = std::move(o.trajectory);
      else opt_note = fmt::format("A* path kept (optimiser: {})", ptnav::to_string(o.status));
    } catch (const std::exception& e) {
      opt_note = fmt::format("A* path kept (optimiser: {})", e.what());
    }
    r.optimise_s = since(t_opt);
    traj.start_time = job.plan_start_t;
    r.event = PlanEvent::kNewPlan;
    r.reason = fmt::format("{}; {}", why, opt_note);
    for (double t = 0; t <= a.trajectory.duration() + 1e-9; t += 0.1) r.kino_path.push_back(a.trajectory.position(t));
    r.kino_path.push_back(a.trajectory.position(a.trajectory.duration()));
    r.trajectory = std::move(traj);
    return r;
  }

  double true_clearance(const Eigen::Vector2d& p) const override { return clearance(truth_, p); }

  NavTarget local_target(const Trajectory& tr, double t, const Eigen::Vector3d& pose, const NavTarget& cur,
                         bool new_plan) const override {
    const Eigen::Vector2d p = pose.head<2>();
    const bool reached = cur.valid && (t >= cur.t0 + cur.T || (cur.target_W - p).norm() <= local_.reach_radius);
    if (cur.valid && !new_plan && !reached) return cur;
    if (cur.valid && cur.final && !new_plan) return cur;  // the goal itself: hold it (the law's (9) after T)
    const LocalTarget lt = choose_local_target(local_, law_limits_, k_r_, m_, tr, t - tr.start_time, p);
    if (!lt.feasible) return NavTarget{};
    NavTarget out;
    out.valid = true;
    out.target_W = lt.position;
    out.T = lt.T;
    out.t0 = t;
    out.final = lt.is_goal;
    return out;
  }

  std::string name() const override { return "ptnav (kinodynamic A* + MINCO)"; }

 private:
  void read_params(const AppConfig& config);

  bool nearest_free(const Eigen::Vector2d& p, double max_r, Eigen::Vector2d* out) const {
    const double res = map_->resolution();
    for (double rad = res; rad <= max_r + 1e-9; rad += res) {
      const int n = std::max(8, static_cast<int>(2 * M_PI * rad / res));
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d c = p + rad * Eigen::Vector2d(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n));
        if (!map_->in_collision(c)) {
          *out = c;
          return true;
        }
      }
    }
    return false;
  }

  void fill_visuals(HighLevelResult* r) const {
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
  ClearanceModel truth_;
  double k_r_;
  int m_;
  MappingParams mapping_;
  KinodynamicAstarParams astar_;
  PlanningLimits limits_;      // the search's and the optimiser's
  PlanningLimits law_limits_;  // for the local-target rule's T bound
  TrajectoryOptimizerParams optimizer_;
  double optimizer_piece_length_{0.75};
  LocalTargetParams local_;
  std::unique_ptr<GridPlanningMap> map_;
  std::unique_ptr<OccupancyMap> octo_;
  std::int64_t cycles_{0};
  std::int64_t scans_{0};
};

void PtnavHighLevel::read_params(const AppConfig& config) {
  optimizer_ = config.planner.optimizer;
  // One set of limits for the search and the optimiser (the optimiser's, from the config).
  limits_.v_max = optimizer_.max_vel;
  limits_.a_max = optimizer_.max_acc;
  limits_.j_max = optimizer_.max_jerk;
  // The local-target rule bounds the PT law's initial command by the law's own limit (the
  // reactive planner's v_x limit), not by the planner's: the law peaks at (1 + m)·r0/T, twice
  // the trajectory's average speed for m = 1, so a trajectory planned at v_max / (1 + m) is one
  // the law can follow on schedule (planning-anchors §5, §10.5).
  law_limits_ = limits_;
  law_limits_.v_max = config.reactive.limits.vx_max;
  // The PT law front-loads each local target (r(t) = r0·exp(-c·Phi(t)): 87 % of the way after
  // half of T), so the robot runs up to ~0.4 r0 ahead of the trajectory's clock by design; a
  // 0.3 m deviation trigger (§10.17) then replans on every target. 0.6 m keeps the trigger for
  // real deviations (kicks, drags, slips).
  local_.max_deviation = 0.6;
}

}  // namespace

std::unique_ptr<HighLevelPlanner> make_high_level_planner(const Scenario& scenario, const std::string& scenario_file,
                                                          const AppConfig& config, const ClearanceModel& truth,
                                                          const PlannerSetup& setup) {
  return std::make_unique<PtnavHighLevel>(scenario, scenario_file, config, truth, setup);
}

}  // namespace ptnav::app
