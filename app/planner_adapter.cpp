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
#include "core/planning/local_target.hpp"
#include "core/planning/planner.hpp"
#include "physics/mesh_io.hpp"

namespace ptnav::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


// The scenario's mesh obstacles loaded and placed in W (for the exact maps).
std::vector<TriangleMesh> load_meshes_W(const Scenario& sc, const std::string& scenario_file) {
  std::vector<TriangleMesh> out;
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
    PlanRequest q;
    q.start = p0;
    q.start_velocity = v0;
    q.goal = job.goal_W;
    if (!job.current.empty()) {
      q.previous = &job.current;
      q.previous_time = job.plan_start_t - job.current.start_time;
    }
    const auto t_plan = Clock::now();
    PlanBudget budget;
    budget.seconds = params_.budget_s;
    budget.now = [t_plan] { return since(t_plan); };
    PlanResult a = plan(*map_, q, PlannerKind::kPtnav, params_, budget);
    r.search_s = a.stats.search_time_s;
    r.optimise_s = a.stats.optimisation_time_s;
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
    r.event = PlanEvent::kNewPlan;
    r.reason = fmt::format("{}; {}", why, opt_note);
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
  PlannerParams params_;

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
  PlanningLimits limits_;      // the search's and the optimiser's
  PlanningLimits law_limits_;  // for the local-target rule's T bound
  LocalTargetParams local_;
  std::unique_ptr<GridPlanningMap> map_;
  std::unique_ptr<OccupancyMap> octo_;
  std::int64_t cycles_{0};
  std::int64_t scans_{0};
};

void PtnavHighLevel::read_params(const AppConfig& config) {
  params_ = config.planner;
  mapping_ = config.mapping;
  local_ = config.local_target;
  limits_ = params_.limits;
  // The local-target rule bounds the PT law's initial command by the law's own limit (the
  // reactive planner's v_x limit), not by the planner's: the law peaks at (1 + m)·r0/T, twice
  // the trajectory's average speed for m = 1, so a trajectory planned at v_max / (1 + m) is one
  // the law can follow on schedule (planning-anchors §5, §10.5; config/ptnav.yaml sets it).
  law_limits_ = limits_;
  law_limits_.v_max = config.reactive.limits.vx_max;
}

}  // namespace

std::unique_ptr<HighLevelPlanner> make_high_level_planner(const Scenario& scenario, const std::string& scenario_file,
                                                          const AppConfig& config, const ClearanceModel& truth,
                                                          const PlannerSetup& setup) {
  return std::make_unique<PtnavHighLevel>(scenario, scenario_file, config, truth, setup);
}

}  // namespace ptnav::app
