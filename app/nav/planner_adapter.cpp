#include "app/nav/planner_adapter.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <mutex>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <octomap/OcTree.h>
#include <spdlog/spdlog.h>

#include "app/config/scenario_meshes.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "core/mapping/occupancy_map.hpp"
#include "core/planning/local_target.hpp"
#include "core/planning/planner.hpp"

namespace ptnav::app {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }


// The straight line through `pts` (at least 5) along their principal axis: their mean and the
// unit direction of the largest eigenvalue of their scatter. False when fewer points, or when
// they spread no more than `min_spread` (rms along the axis) [m].
bool principal_axis(const std::vector<Eigen::Vector2d>& pts, double min_spread, Eigen::Vector2d* mean, Eigen::Vector2d* dir) {
  if (pts.size() < 5) return false;
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& q : pts) m += q;
  m /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& q : pts) cov += (q - m) * (q - m).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const double largest = eig.eigenvalues()(1);
  if (!(largest > 1e-9 && std::sqrt(largest / static_cast<double>(pts.size())) > min_spread)) return false;
  *mean = m;
  *dir = eig.eigenvectors().col(1);
  return true;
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
      : setup_(setup), truth_(truth), k_r_(config.reactive.pt.k_r), m_(config.reactive.pt.m) {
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

    // The map the planner queries this cycle (exact maps: no unknown cells, so the same answers).
    const NearRobotMap view(*map_, job.p_W, setup_.sensed ? narrow_.shadow_radius : 0.0);
    if (!job.current.empty()) annotate_corridor(view, job.current, job.t, job.p_W);

    // 3. the replanning policy
    std::string why;
    if (job.current.empty()) {
      why = job.goal_changed ? "new goal" : "no plan";
    } else {
      const ReplanReason rr = should_replan(local_, view, job.current, job.t - job.current.start_time, job.p_W,
                                            job.goal_W);
      if (rr == ReplanReason::kNone) return r;
      why = to_string(rr);
    }

    // 4. plan: kinodynamic A* from the state predicted at t + L, then MINCO
    const double L = job.plan_start_t - job.t;
    Eigen::Vector2d v0 = job.v_W;
    if (v0.norm() > limits_.v_max) v0 *= limits_.v_max / v0.norm();
    Eigen::Vector2d p0 = job.p_W + L * v0;
    if (view.in_collision(p0)) p0 = job.p_W;
    if (view.in_collision(p0)) {
      // pushed into the inflated zone (a kick, a new obstacle): start from the nearest free point
      // within 0.6 m; the PT law walks the robot back out along the plan's first metres
      if (!nearest_free(view, p0, 0.6, &p0)) {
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
    PlanResult a = plan(view, q, PlannerKind::kPtnav, params_, budget);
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
    annotate_corridor(view, traj, traj.start_time, q.start);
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
    // Narrow terrain (a plank, a ramp, a doorway): a near target on the corridor's centre line,
    // renewed every narrow_.retarget_period_s, at a walking speed of narrow_.speed.
    NavTarget narrow;
    const bool is_narrow = narrow_target(tr, t, p, &narrow);
    if (is_narrow) {
      const bool stale = !cur.valid || new_plan || reached || t >= cur.t0 + narrow_.retarget_period_s;
      return stale ? narrow : cur;
    }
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

  // The trajectory sampled every kCorridorDt with, per sample, the centre of the free interval
  // across it (along the normal, within ±narrow_.search_half_width) and whether that interval is
  // narrower than narrow_.width. Computed on the worker thread when the plan is made (the map is
  // not read from the control thread); looked up by the trajectory's start time.
  struct CorridorSample {
    double t{0.0};
    Eigen::Vector2d centre{0, 0};
    bool narrow{false};
    bool blocked{false};  // the trajectory point itself is in collision on the current map
  };
  static constexpr double kCorridorDt = 0.05;  // [s]
  static constexpr double kApproach = 1.0;     // line up with narrow terrain this far past the target [m]
  static constexpr double kFitMargin = 0.5;    // centre-line fit: this far behind the robot and past the target [m]

  // The interval is searched only from kCorridorBehind before the trajectory point nearest the
  // robot to kCorridorAhead after it (the local target looks no further); it is refreshed every
  // planning cycle as the map fills in.
  static constexpr double kCorridorBehind = 1.0, kCorridorAhead = 4.0;  // [s]

  void annotate_corridor(const PlanningMap& map, const Trajectory& tr, double t, const Eigen::Vector2d& robot) {
    std::vector<CorridorSample> out;
    const double end = tr.duration(), ds = 0.1 * map.resolution();  // 1 cm steps at 0.1 m cells
    const double clock = t - tr.start_time;
    double t_robot = std::clamp(clock, 0.0, end), best = std::numeric_limits<double>::infinity();
    for (double u = std::max(0.0, clock - 5.0); u <= std::min(end, clock + 5.0); u += kCorridorDt) {
      const double d = (tr.position(u) - robot).squaredNorm();
      if (d < best) {
        best = d;
        t_robot = u;
      }
    }
    for (double u = 0.0;; u += kCorridorDt) {
      const double tc = std::min(u, end);
      CorridorSample c;
      c.t = tc;
      const Eigen::Vector2d q = tr.position(tc);
      c.centre = q;
      Eigen::Vector2d v = tr.velocity(tc);
      if (v.norm() < 1e-3) v = tr.position(std::min(end, tc + 0.2)) - tr.position(std::max(0.0, tc - 0.2));
      const bool in_window = tc >= t_robot - kCorridorBehind && tc <= t_robot + kCorridorAhead;
      c.blocked = in_window && map.in_collision(q);
      if (in_window && v.norm() > 1e-6 && !c.blocked) {
        const Eigen::Vector2d n(-v.y() / v.norm(), v.x() / v.norm());
        auto free_to = [&](double sign) {
          double d = 0.0;
          while (d + ds <= narrow_.search_half_width && !map.in_collision(q + sign * (d + ds) * n)) d += ds;
          return d;
        };
        const double a = free_to(1.0), b = free_to(-1.0);
        c.narrow = a + b < narrow_.width;
        if (c.narrow) {
          c.centre = q + 0.5 * (a - b) * n;
          // The free interval is biased where one side is an unseen drop (blocked cell by cell) and
          // the other a seen step (blocked by the inflation disc): by up to a cell, more than a
          // plank's ±0.045 m margin. The middle of the walkable surface itself, when it is bounded
          // by steps or unseen cells on both sides and narrow, is the better centre line.
          Eigen::Vector2d s;
          if (surface_centre(q, n, &s)) c.centre = s;  // even over a cell the map blocks: a gap in the sweeps
        }
      }
      out.push_back(c);
      if (tc >= end) break;
    }
    std::lock_guard<std::mutex> lock(corridor_mutex_);
    corridors_[tr.start_time] = std::move(out);
    while (corridors_.size() > 4) corridors_.erase(corridors_.begin());
  }

  // The middle of the walkable surface under q across the direction n: from q's cell along ±n (1 cm
  // steps) while the cells are known and level with their neighbour (ground difference below the
  // map's step_critical). False when q's cell is unknown, a side is not bounded within
  // narrow_.search_half_width, or the surface is not narrower than narrow_.width.
  bool surface_centre(const Eigen::Vector2d& q, const Eigen::Vector2d& n, Eigen::Vector2d* out) const {
    const ElevationMap& e = map_->elevation();
    const double step = e.params().step_critical, ds = 0.1 * e.resolution();
    const Eigen::Vector2i c0 = e.cell_of(q);
    if (!e.contains(c0.x(), c0.y()) || !e.known(c0.x(), c0.y())) return false;
    // Unknown cells (a gap in the sweeps on the plank top, or the unseen side of a drop) neither
    // extend nor end the surface: it ends at the last level known cell before a step, or before
    // unknown cells that run to the end of the search.
    auto walk = [&](double sign, double* d) {
      Eigen::Vector2i last = c0;  // the last known level cell
      double d_last = 0.0, u = 0.0;
      for (; u + ds <= narrow_.search_half_width; u += ds) {
        const Eigen::Vector2i c2 = e.cell_of(q + sign * (u + ds) * n);
        if (!e.contains(c2.x(), c2.y())) break;
        if (c2 == last) {
          d_last = u + ds;
          continue;
        }
        if (!e.known(c2.x(), c2.y())) continue;
        if (std::abs(e.ground(c2.x(), c2.y()) - e.ground(last.x(), last.y())) >= step) {
          *d = d_last;
          return true;
        }
        last = c2;
        d_last = u + ds;
      }
      *d = d_last;
      return d_last + e.resolution() < u;  // ended in unknown cells: bounded at the last known one
    };
    double a = 0.0, b = 0.0;
    if (!walk(1.0, &a) || !walk(-1.0, &b) || a + b >= narrow_.width) return false;
    *out = q + 0.5 * (a - b) * n;
    return true;
  }

  // The narrow-terrain target: from the sample nearest the robot (within ±5 s of the trajectory's
  // clock), the centre-line point narrow_.look_ahead further on. False when the terrain there is
  // not narrow (or the trajectory has no corridor record).
  bool narrow_target(const Trajectory& tr, double t, const Eigen::Vector2d& p, NavTarget* out) const {
    if (!narrow_.enabled) return false;
    std::lock_guard<std::mutex> lock(corridor_mutex_);
    const auto it = corridors_.find(tr.start_time);
    if (it == corridors_.end() || it->second.empty()) return false;
    const std::vector<CorridorSample>& c = it->second;
    const double clock = t - tr.start_time;
    std::size_t k0 = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (std::abs(c[k].t - clock) > 5.0) continue;
      const double d = (c[k].centre - p).squaredNorm();
      if (d < best) {
        best = d;
        k0 = k;
      }
    }
    if (!std::isfinite(best)) return false;
    bool any = false;
    std::size_t k = k0;
    double along = 0.0;
    // Walk on along the centre line; on narrow terrain never past a point that the map now shows
    // in collision (the plan leaving a ramp over a drop just seen): wait short of it for the replan.
    for (; k + 1 < c.size() && along < narrow_.look_ahead; ++k) {
      any = any || c[k].narrow;
      if (any && c[k + 1].blocked) break;
      along += (c[k + 1].centre - c[k].centre).norm();
    }
    any = any || c[k].narrow;
    // Approach: narrow terrain within kApproach past the target. The robot lines up with the
    // corridor's centre line and heading before it gets there (entering a ramp diagonally near its
    // low end, where its sides are no steps yet, leaves it off-centre and turning on the slope).
    bool approach = false;
    if (!any) {
      double ahead = 0.0;
      for (std::size_t j = k + 1; j < c.size() && ahead < kApproach; ++j) {
        ahead += (c[j].centre - c[j - 1].centre).norm();
        if (c[j].blocked) break;
        if (c[j].narrow) {
          approach = true;
          break;
        }
      }
      if (!approach) return false;
    }
    // The centre line near the robot as a straight line fitted (principal axis) to the narrow
    // samples from kFitMargin behind the robot to kFitMargin past the target: one sample's centre
    // is off by a cell where the sweeps left a gap, and a heading taken between two samples
    // 0.35 m apart turns the robot by 0.3 rad for it, enough to put a foot off a plank.
    Eigen::Vector2d target = c[k].centre, axis = c[k].centre - c[k0].centre;
    bool fitted = false;
    {
      std::vector<Eigen::Vector2d> pts;
      double back = 0.0;
      std::size_t j0 = k0;
      while (j0 > 0 && back < kFitMargin) {
        back += (c[j0].centre - c[j0 - 1].centre).norm();
        --j0;
      }
      double fwd = 0.0;
      for (std::size_t j = j0; j < c.size(); ++j) {
        if (j > k) {
          fwd += (c[j].centre - c[j - 1].centre).norm();
          if (fwd > (approach ? kApproach + kFitMargin : kFitMargin)) break;
        }
        if (c[j].narrow) pts.push_back(c[j].centre);
      }
      Eigen::Vector2d mean, d;
      if (principal_axis(pts, 0.05, &mean, &d)) {
        Eigen::Vector2d ref = c[k].centre - c[k0].centre;
        if (ref.norm() < 0.05) ref = tr.velocity(c[k].t);
        axis = d.dot(ref) < 0.0 ? Eigen::Vector2d(-d) : d;
        target = mean + axis * axis.dot(c[k].centre - mean);
        fitted = true;
      }
    }
    if (approach && !fitted) return false;
    const double r0 = (target - p).norm();
    const double T_rule = feasible_prescribed_time(r0, law_limits_.v_max, k_r_, m_, std::max(local_.min_time, c[k].t - c[k0].t));
    if (T_rule < 0.0) return false;
    out->valid = true;
    out->target_W = target;
    // The law's initial speed is (k_r + (1 + m)/T)·r0: this T makes it narrow_.speed.
    out->T = std::max(T_rule, (1.0 + m_) * r0 / narrow_.speed);
    out->t0 = t;
    out->final = k + 1 == c.size();
    Eigen::Vector2d dir = axis;
    if (dir.norm() < 0.05) dir = tr.velocity(c[k].t);
    if (dir.norm() > 1e-6) {
      out->has_heading = true;
      out->heading = std::atan2(dir.y(), dir.x());
    }
    return true;
  }

  static bool nearest_free(const PlanningMap& map, const Eigen::Vector2d& p, double max_r, Eigen::Vector2d* out) {
    const double res = map.resolution();
    for (double rad = res; rad <= max_r + 1e-9; rad += res) {
      const int n = std::max(8, static_cast<int>(2 * M_PI * rad / res));
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector2d c = p + rad * Eigen::Vector2d(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n));
        if (!map.in_collision(c)) {
          *out = c;
          return true;
        }
      }
    }
    return false;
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
  ClearanceModel truth_;
  double k_r_;
  int m_;
  MappingParams mapping_;
  PlanningLimits limits_;      // the search's and the optimiser's
  PlanningLimits law_limits_;  // for the local-target rule's T bound
  LocalTargetParams local_;
  std::unique_ptr<GridPlanningMap> map_;
  std::unique_ptr<OccupancyMap> octo_;
  NarrowTerrainParams narrow_;
  mutable std::mutex corridor_mutex_;
  std::map<double, std::vector<CorridorSample>> corridors_;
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
