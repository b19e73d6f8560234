#pragma once
// The two seams of the navigator besides the backend: the high-level side (mapping, replanning
// policy, kinodynamic search + optimisation, off the control thread) and the local controller
// (the PT law or the CLF baseline, on the control thread). Each is a thin adapter over the part
// that owns the algorithm (core/planning, core/mapping, core/control); the navigator itself only
// sequences, times and checks them.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/backends/backend.hpp"
#include "core/mapping/terrain_snapshot.hpp"
#include "core/navigation/clearance.hpp"
#include "core/navigation/nav_target.hpp"
#include "core/navigation/narrow_terrain.hpp"
#include "core/planning/trajectory.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// What the control thread hands to the high-level side once per planning cycle.
struct HighLevelJob {
  double t{0.0};                        // sim time of the request [s]
  Eigen::Vector2d p_W{0, 0};            // robot position at t [m]
  Eigen::Vector2d v_W{0, 0};            // robot velocity at t, in W [m/s]
  double yaw{0.0};                      // heading at t [rad]
  double plan_start_t{0.0};             // the time a new plan will start at (t + latency) [s]
  int goal_index{0};                    // which goal of the scenario
  Eigen::Vector2d goal_W{0, 0};         // the goal [m]
  bool goal_changed{false};             // first plan for this goal
  std::shared_ptr<const LidarScan> scan;  // sweeps since the last job (null: none / exact map)
  Trajectory current;                   // the trajectory being followed (empty: none); start_time on the sim clock
  double min_clearance_now{1e9};        // robot's clearance from the map right now (policy input) [m]
};

// Why a new plan was made (or not).
enum class PlanEvent { kKeep, kNewPlan, kFailed };

// What the high-level side returns.
struct HighLevelResult {
  PlanEvent event{PlanEvent::kKeep};
  Trajectory trajectory;                    // kNewPlan: the optimised trajectory, start_time on the sim clock
  std::vector<Eigen::Vector2d> kino_path;   // kNewPlan: the kinodynamic path, sampled (viewer)
  std::string reason;                       // kNewPlan: the policy's trigger; kFailed: the planner's detail
  bool fatal{false};                        // kFailed: retrying cannot help (goal inside an obstacle, out of bounds)
  double search_s{0.0};                     // compute time of the search [s, wall]
  double optimise_s{0.0};                   // compute time of the optimisation [s, wall]
  double plan_cpu_s{0.0};                   // the whole plan() call on the planning thread's CPU clock [s]
  double search_cpu_s{0.0};                 // … of the search [s, CPU]
  double optimise_cpu_s{0.0};               // … of the optimisation [s, CPU]
  double map_update_s{0.0};                 // compute time of the map update [s, wall]
  // Map visuals (filled only when the job asked for them; cheap copies for the viewer).
  std::vector<Eigen::Vector3f> occupied;    // occupied voxel centres [m]
  float voxel_size{0.1f};                   // [m]
  std::shared_ptr<const TerrainSnapshot> terrain;  // the elevation map's terrain cost / mask (null: none)
  // Corridor records (narrow terrain) made this cycle, by trajectory start time. They take effect
  // when the result is handed to the control thread (HighLevelPlanner::adopt), never while the
  // cycle runs, so what the local-target rule sees does not depend on thread timing.
  std::vector<std::pair<double, std::vector<CorridorSample>>> corridors;
};

// NavTarget (the local target) is core/navigation/nav_target.hpp; NarrowTerrainParams (the
// narrow-terrain rule) core/navigation/narrow_terrain.hpp.

// The high-level side. Runs on the planning worker thread only (never concurrently with itself).
class HighLevelPlanner {
 public:
  virtual ~HighLevelPlanner() = default;
  // One planning cycle: integrate the scan into the map, ask the replanning policy, plan if it says so.
  virtual HighLevelResult cycle(const HighLevelJob& job, bool want_map_visuals) = 0;
  // Clearance of a point from the true world geometry (for the report, not for planning) [m].
  // Const and thread-safe.
  virtual double true_clearance(const Eigen::Vector2d& p_W) const = 0;
  // The local-target rule: the target and its planned time T from the trajectory at time t,
  // given the robot pose (x, y, yaw) and the target now active (`current`, maybe invalid);
  // `new_plan` is true on the first call after a new trajectory was adopted. Returns `current`
  // unchanged to keep it. Pure, const and thread-safe (it runs on the control thread).
  virtual NavTarget local_target(const Trajectory& trajectory, double t, const Eigen::Vector3d& pose,
                                   const NavTarget& current, bool new_plan) const = 0;
  // For logs ("ptnav", "direct").
  virtual std::string name() const = 0;
  // The world changed during the run (a scenario edit, app/nav/live_world.hpp): the scenario as
  // it is now and its true geometry. Called on the control thread between ticks; the exact map
  // takes it at the start of the next planning cycle, true_clearance() at once. Default: ignored.
  virtual void set_world(const Scenario& scenario, const ClearanceModel& truth) { (void)scenario, (void)truth; }
  // A finished cycle's result is being taken by the control thread (fast mode: at exactly its
  // t + L): the moment what the cycle learnt may change local_target(). Const like
  // local_target() (the control thread holds the planner const); thread-safe. Default: nothing.
  virtual void adopt(const HighLevelResult& result) const { (void)result; }
};

// Diagnostics of one controller step (for the viewer and the checks).
struct ControlDiag {
  double r{0.0};          // distance to the local target [m]
  double delta{0.0};      // bearing of the target from the heading [rad]
  double t_rel{0.0};      // time since the target was set [s]
  bool saturated{false};  // the limits scaled the command
  bool extended{false};   // t >= T: the CLF extension (9) is active
};

// The local controller on the control thread.
class LocalController {
 public:
  virtual ~LocalController() = default;
  // A new local target; resets the law's clock to t0.
  virtual void set_target(const NavTarget& target) = 0;
  // One step at time t from the planar pose (x, y, yaw); writes the command and diagnostics.
  virtual VelocityCommand step(const Eigen::Vector3d& pose, double t, ControlDiag* diag) = 0;
  // The PT vector field at a hypothetical pose (viewer arrows), no state change. Returns the
  // world-frame velocity the law would command there.
  virtual Eigen::Vector2d field(const Eigen::Vector3d& pose, double t) const = 0;
  virtual std::string name() const = 0;
};

}  // namespace ptnav::app
