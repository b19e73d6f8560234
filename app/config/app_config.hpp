#pragma once
// The single application configuration: defaults (the structs' own), then a YAML file
// (config/ptnav.yaml by default), then command-line overrides. Each module's sub-struct is handed
// down by const& (CONTRIBUTING.md H4). The list of fields comes from one place, describe_fields() below,
// which the reader, the writer and the editor all use.
#include <string>

#include "app/config/yaml_io.hpp"
#include "app/backends/a1/a1_link_params.hpp"
#include "app/backends/kinematic/kinematic_params.hpp"
#include "core/navigation/narrow_terrain.hpp"
#include "app/nav/navigator_params.hpp"
#include "core/control/reactive_params.hpp"
#include "core/planning/trajectory_optimizer.hpp"
#include "physics/sim_params.hpp"
#include "core/mapping/mapping_params.hpp"
#include "core/planning/local_target.hpp"
#include "core/planning/planner.hpp"

namespace ptnav::app {

// Everything tunable in ptnav, by module.
struct AppConfig {
  ReactiveParams reactive;  // the reactive planner, Section III-B
  MappingParams mapping;    // occupancy / elevation / planning maps (core/mapping)
  PlannerParams planner;    // the high-level planner, Section III-C (core/planning/planner.hpp)
  LocalTargetParams local_target;  // local target, T and replanning policy (core/planning/local_target.hpp)
  NarrowTerrainParams narrow_terrain;  // tracking on planks, ramps, doorways (core/navigation/narrow_terrain.hpp)
  physics::SimParams sim;   // the simulated A1: physics, gait, limits, LiDAR, noise (physics/sim_params.hpp)
  NavigatorParams nav;      // the navigator loop (app/nav/navigator_params.hpp)
  KinematicBackendParams kinematic;  // the ideal-robot backend (app/backends/kinematic/kinematic_params.hpp)
  a1::A1LinkParams a1;      // the live A1 link: rate, watchdogs, limits (app/backends/a1/a1_link_params.hpp)
  bool operator==(const AppConfig&) const = default;
};

// Visits every field of a parameter struct: v.field(key, &value, "unit/comment") and
// v.section(key, [&]{...}) for nested structs. One list, used for load, save and listing.
// A key that is no longer a setting is named with retired_field(v, key, reason): visitors that
// read input (the YAML reader, --set) reject it with that reason; the others skip it.
template <class V> void retired_field(V& v, const char* key, const char* reason) {
  if constexpr (requires { v.retired(key, reason); }) v.retired(key, reason);
}
template <class V> void describe_fields(V& v, PtLawParams* p) {
  v.field("prescribed_time_s", &p->prescribed_time_s, "T of eq. (7) [s]");
  v.field("k_r", &p->k_r, "k_r of eq. (7a) [1/s]");
  v.field("k_delta", &p->k_delta, "k_delta of eq. (7b) [1/s]");
  v.field("m", &p->m, "m of eq. (7), positive integer");
}
template <class V> void describe_fields(V& v, ClfLawParams* p) {
  v.field("k_r1", &p->k_r1, "k_r1 of eq. (9a) [m/s]");
  v.field("k_r2", &p->k_r2, "k_r2 of eq. (9a) [m]");
  v.field("k_delta1", &p->k_delta1, "k_delta1 of eq. (9b) [m/s]");
  v.field("k_delta2", &p->k_delta2, "k_delta2 of eq. (9b) [m]");
}
template <class V> void describe_fields(V& v, VelocityLimits* p) {
  v.field("enabled", &p->enabled, "apply the limits");
  v.field("vx_max", &p->vx_max, "[m/s]");
  v.field("vy_max", &p->vy_max, "[m/s]");
  v.field("wz_max", &p->wz_max, "[rad/s]");
}
template <class V> void describe_fields(V& v, ReactiveParams* p) {
  v.field("controller", &p->controller, "ptc (prescribed-time law (7), then (9)) | clf (the CLF baseline (9))");
  v.section("pt", &p->pt);
  v.section("clf", &p->clf);
  v.field("alpha", &p->alpha, "weight of omega^2 in eq. (6) [m^2]");
  v.section("limits", &p->limits);
  v.field("control_rate_hz", &p->control_rate_hz, "[Hz]");
  v.field("r_stop", &p->r_stop, "translation stops below this distance [m]");
  v.field("delta_hysteresis", &p->delta_hysteresis, "band near delta = ±pi keeping the previous side [rad]");
  v.field("lag_compensation_s", &p->lag_compensation_s,
          "lead compensation of a first-order body lag, applied after the law (0 = off) [s]");
}
template <class V> void describe_fields(V& v, NavigatorParams* p) {
  v.field("planning_rate_hz", &p->planning_rate_hz, "planning cycles per second [Hz]");
  v.field("planner_latency_s", &p->planner_latency_s, "a plan requested at t starts at t + this [s]");
  v.field("goal_tolerance", &p->goal_tolerance, "goal reached within this distance [m]");
  v.field("max_plan_failures", &p->max_plan_failures, "consecutive failed planning cycles before a planner fault");
  v.field("keep_narrow_plan_on_failure", &p->keep_narrow_plan_on_failure,
          "a failed cycle on narrow terrain keeps the last plan instead of stopping the robot");
  v.field("arrival_tolerance", &p->arrival_tolerance, "local target arrived within this distance [m]");
  v.field("viewer_rate_hz", &p->viewer_rate_hz, "viewer frames per second of sim time [Hz]");
  v.field("field_grid_half_width", &p->field_grid_half_width, "PT field arrows: grid half width [m]");
  v.field("field_grid_n", &p->field_grid_n, "PT field arrows per side");
  v.field("stop_on_collision", &p->stop_on_collision, "end the run at the first collision");
  v.field("stuck_time_s", &p->stuck_time_s,
          "colliding while within stuck_distance for this long ends the run as stuck (0: off) [s]");
  v.field("stuck_distance", &p->stuck_distance, "the stuck watchdog's distance [m]");
  v.field("stuck_collisions", &p->stuck_collisions, "contact events the stuck watchdog needs within stuck_time_s");
}
template <class V> void describe_fields(V& v, KinematicBackendParams* p) {
  v.field("lag_s", &p->lag_s, "velocity tracking time constant [s]");
  v.field("lag_compensation_s", &p->lag_compensation_s,
          "the controller's lead on this backend, in place of reactive.lag_compensation_s (0: off) [s]");
  v.field("mass", &p->mass, "trunk mass for disturbances [kg]");
  v.field("body_radius", &p->body_radius, "collision footprint radius [m]");
  v.field("height", &p->height, "trunk height [m]");
}
template <class V> void describe_fields(V& v, a1::A1LinkParams* p) {
  v.field("rate_hz", &p->rate_hz, "HighCmd send / HighState receive rate [Hz]");
  v.field("state_timeout_s", &p->state_timeout_s, "no valid HighState for longer: zero velocity, latched [s]");
  v.field("link_lost_s", &p->link_lost_s, "no valid HighState for longer: link lost, the run ends [s]");
  v.field("connect_timeout_s", &p->connect_timeout_s, "the first valid HighState must arrive within [s]");
  v.field("command_ttl_s", &p->command_ttl_s, "a navigator command older than this is replaced by zero [s] (<= 0.25)");
  v.field("roll_limit", &p->roll_limit, "|roll| beyond this stops the robot [rad]");
  v.field("pitch_limit", &p->pitch_limit, "|pitch| beyond this stops the robot [rad]");
  v.field("vx_max", &p->vx_max, "|forward speed| sent [m/s]");
  v.field("vy_max", &p->vy_max, "|leftward speed| sent [m/s]");
  v.field("yaw_speed_max", &p->yaw_speed_max, "|yaw rate| sent [rad/s]");
  v.field("accel_max", &p->accel_max, "slew limit of the sent speeds [m/s^2]");
  v.field("yaw_accel_max", &p->yaw_accel_max, "slew limit of the sent yaw rate [rad/s^2]");
  v.field("deadband_speed", &p->deadband_speed, "below this speed (and the yaw deadband) the robot stands [m/s]");
  v.field("deadband_yaw_speed", &p->deadband_yaw_speed, "[rad/s]");
  v.field("mismatch_rejects", &p->mismatch_rejects, "rejected datagrams in a row that mean a protocol/version mismatch");
  v.field("settle_stand_s", &p->settle_stand_s, "e-stop SETTLE: stand this long before lying down [s]");
  v.field("settle_down_s", &p->settle_down_s, "e-stop SETTLE: stand down (mode 5) this long before damping [s]");
  v.field("stop_burst_s", &p->stop_burst_s, "mode-0 zero-velocity commands sent before the socket closes [s]");
  v.field("gait_type", &p->gait_type, "gait sent with mode 2 (1 trot, 2 trot running, 3 climb stair)");
}
template <class V> void describe_fields(V& v, TrajectoryOptimizerParams* p) {
  v.field("weight_time", &p->weight_time, "lambda_t of eq. (13), per second of total time");
  v.field("weight_obstacle", &p->weight_obstacle, "lambda_o of eq. (13), on the sampled collision penalty [1/(m^3 s)]");
  v.field("weight_dynamics", &p->weight_dynamics, "lambda_d of eq. (13), on the cubic relative v/a/j excess");
  v.field("weight_terrain", &p->weight_terrain, "lambda_h of eq. (13), per metre travelled at terrain cost 1");
  v.field("weight_energy", &p->weight_energy, "lambda_e, on the jerk energy [s^5/m^2]");
  v.field("clearance_margin", &p->clearance_margin, "d_c = map inflation radius + this [m]");
  // The optimiser's limits are the planner's (Planner copies planner.limits into them), so they
  // are no settings of their own: setting one is an error that names the key to use instead.
  retired_field(v, "max_vel", "not a setting: the optimiser uses planner.limits.v_max");
  retired_field(v, "max_acc", "not a setting: the optimiser uses planner.limits.a_max");
  retired_field(v, "max_jerk", "not a setting: the optimiser uses planner.limits.j_max");
  v.field("per_axis_limits", &p->per_axis_limits, "limits per axis (the A*'s box); false = on the norm");
  v.field("piece_length", &p->piece_length, "arc length per MINCO piece of the search guess [m]");
  v.field("samples_per_piece", &p->samples_per_piece, "N_t: penalty samples per piece");
  v.field("memory_size", &p->memory_size, "L-BFGS correction pairs");
  v.field("max_iterations", &p->max_iterations, "L-BFGS iterations per solve");
  v.field("rel_cost_tol", &p->rel_cost_tol, "L-BFGS relative cost decrease test");
  v.field("past", &p->past, "L-BFGS iterations spanned by the decrease test");
  v.field("max_restarts", &p->max_restarts, "re-solves with raised weights after a failed post-check");
  v.field("weight_growth", &p->weight_growth, "weight factor per re-solve");
  v.field("warm_restarts", &p->warm_restarts, "re-solve from the last result (true) or from the guess");
  v.field("check_dt", &p->check_dt, "post-check sampling step [s]");
  v.field("limit_tolerance", &p->limit_tolerance, "allowed relative limit excess in the post-check");
  v.field("waypoint_penalties", &p->waypoint_penalties, "paper-literal J_o/J_d: at the waypoints with max{.}, not sampled");
  v.field("sv_pairs", &p->sv_pairs, "paper-literal J_o distance from the nearest {s, v} obstacle pair, not the interpolated field");
  v.field("corridor_clearance", &p->corridor_clearance,
          "J_o beside an uninflated drop measured in units of the clearance the guess keeps there (2-cell planks; false: the field alone)");
  v.field("guide_tube", &p->guide_tube,
          "an addition to (13): on the search path's narrow stretches keep the result within the free half-width of the path (false: (13) alone)");
  v.field("tube_width", &p->tube_width, "guide_tube: corridors narrower than this [m]");
}
template <class V> void describe_fields(V& v, physics::PhysicsParams* p) {
  v.field("step_s", &p->step_s, "fixed physics step [s]");
  v.field("solver_iterations", &p->solver_iterations, "constraint solver iterations per step");
  v.field("friction", &p->friction, "friction coefficient of the world (effective foot friction)");
  v.field("restitution", &p->restitution, "restitution of the world");
  v.field("gravity", &p->gravity, "[m/s^2]");
  v.field("fallen_tilt_rad", &p->fallen_tilt_rad, "fallen when |roll| or |pitch| exceeds this [rad]");
}
template <class V> void describe_fields(V& v, physics::CommandLimits* p) {
  v.field("vx_max", &p->vx_max, "|v_x| limit [m/s]");
  v.field("vy_max", &p->vy_max, "|v_y| limit [m/s]");
  v.field("wz_max", &p->wz_max, "|omega_z| limit [rad/s]");
  v.field("accel_max", &p->accel_max, "reference ramp [m/s^2]");
  v.field("yaw_accel_max", &p->yaw_accel_max, "reference ramp [rad/s^2]");
}
template <class V> void describe_fields(V& v, physics::GaitParams* p) {
  v.field("body_height", &p->body_height, "trunk height above the feet [m]");
  v.field("stand_up_speed", &p->stand_up_speed, "height reference rate when standing up [m/s]");
  v.field("period_s", &p->period_s, "trot period [s]");
  v.field("duty", &p->duty, "stance fraction");
  v.field("swing_height", &p->swing_height, "foot lift [m]");
  v.field("raibert_gain", &p->raibert_gain, "foot placement velocity feedback [s]");
  v.field("mu", &p->mu, "friction coefficient assumed by the force distribution");
  v.field("kp_xy", &p->kp_xy, "[1/s^2]");
  v.field("kd_xy", &p->kd_xy, "[1/s]");
  v.field("kp_z", &p->kp_z, "[1/s^2]");
  v.field("kd_z", &p->kd_z, "[1/s]");
  v.field("kp_rot", &p->kp_rot, "[1/s^2]");
  v.field("kd_rot", &p->kd_rot, "[1/s]");
  v.field("kp_swing", &p->kp_swing, "swing foot stiffness [N/m]");
  v.field("kd_swing", &p->kd_swing, "swing foot damping [N s/m]");
  v.field("torque_max", &p->torque_max, "motor torque limit [N m]");
  v.field("joint_speed_max", &p->joint_speed_max, "motor speed limit [rad/s]");
}
template <class V> void describe_fields(V& v, physics::LidarParams* p) {
  v.field("enabled", &p->enabled, "simulate the LiDAR");
  v.field("beams", &p->beams, "vertical channels");
  v.field("fov_up_deg", &p->fov_up_deg, "highest beam elevation [deg]");
  v.field("fov_down_deg", &p->fov_down_deg, "lowest beam elevation [deg]");
  v.field("samples_per_rev", &p->samples_per_rev, "azimuth samples per revolution");
  v.field("rate_hz", &p->rate_hz, "revolutions per second [Hz]");
  v.field("range_min", &p->range_min, "[m]");
  v.field("range_max", &p->range_max, "[m]");
  v.field("mount_x", &p->mount_x, "sensor origin in the trunk frame [m]");
  v.field("mount_y", &p->mount_y, "[m]");
  v.field("mount_z", &p->mount_z, "[m]");
  v.field("terrain_ray_walk", &p->terrain_ray_walk, "terrain rays by our grid walk (Bullet's hits, faster); false: Bullet's");
  v.field("threads", &p->threads, "threads a scan's rays are cast on, 1 or 2 (the same scan either way)");
}
template <class V> void describe_fields(V& v, physics::NoiseParams* p) {
  v.field("enabled", &p->enabled, "add noise to the reported base estimate");
  v.field("position_stddev", &p->position_stddev, "[m]");
  v.field("yaw_stddev", &p->yaw_stddev, "[rad]");
  v.field("velocity_stddev", &p->velocity_stddev, "[m/s, rad/s]");
  v.field("drift_stddev", &p->drift_stddev, "random-walk drift [m/sqrt(s)]");
}
template <class V> void describe_fields(V& v, physics::SimParams* p) {
  v.section("physics", &p->physics);
  v.section("limits", &p->limits);
  v.section("gait", &p->gait);
  v.section("lidar", &p->lidar);
  v.section("noise", &p->noise);
  v.field("start_crouched", &p->start_crouched, "spawn crouched and stand up");
}
template <class V> void describe_fields(V& v, MappingParams* p) {
  v.field("resolution", &p->resolution, "grid / voxel size [m]");
  v.field("robot_radius", &p->robot_radius, "A1 footprint radius [m]");
  v.field("safety_margin", &p->safety_margin, "clearance kept beyond the robot radius [m]");
  v.field("slope_critical", &p->slope_critical, "slope score reaches 0 [rad]");
  v.field("step_critical", &p->step_critical, "step score reaches 0; obstacle height above local ground [m]");
  v.field("roughness_critical", &p->roughness_critical, "roughness score reaches 0 [m]");
  v.field("footprint_radius", &p->footprint_radius, "disc averaged into the terrain cost h [m]");
  v.field("body_height", &p->body_height, "obstacles higher above the ground are overhangs [m]");
  v.field("sensor_max_range", &p->sensor_max_range, "LiDAR ray insertion range [m]");
  v.field("incremental", &p->incremental, "live map updates only where a sweep changed something (false: full rebuild)");
}
template <class V> void describe_fields(V& v, PlanningLimits* p) {
  v.field("v_max", &p->v_max, "speed limit (norm) [m/s]");
  v.field("a_max", &p->a_max, "acceleration limit (norm) [m/s^2]");
  v.field("j_max", &p->j_max, "jerk limit (norm) [m/s^3]");
}
template <class V> void describe_fields(V& v, KinodynamicAstarParams* p) {
  v.field("m_u", &p->m_u, "input samples per axis");
  v.field("m_t", &p->m_t, "durations per input (tau ... m_t tau)");
  v.field("tau", &p->tau, "base primitive duration [s]");
  v.field("w_t", &p->w_t, "weight of time in (12) [1/s]");
  v.field("w_e", &p->w_e, "weight of ||u||^2 in (12)");
  v.field("w_o", &p->w_o, "weight of m_o(d_s) in (12) [1/s]");
  v.field("w_te", &p->w_te, "weight of h^2 in (12) [1/s]");
  v.field("d_s", &p->d_s, "m_o window half-side [m]");
  v.field("lambda_heu", &p->lambda_heu, "heuristic inflation");
  v.field("w_tb", &p->w_tb, "tie-breaker weight [1/m^2]");
  v.field("tb_velocity_weight", &p->tb_velocity_weight, "velocity weight in the tie-breaker [s]");
  v.field("shot_radius", &p->shot_radius, "analytic shot tried within this distance [m]");
  v.field("max_expansions", &p->max_expansions, "node budget");
  v.field("start_speed_tolerance", &p->start_speed_tolerance, "accepted relative start speed excess");
  v.field("cost_per_duration", &p->cost_per_duration, "every term of (12) times the primitive's duration (false: as printed)");
  v.field("obstacle_count", &p->obstacle_count, "m_o = occupied cells within d_s of the node (true, as printed) or their fraction");
  v.field("geodesic_heuristic", &p->geodesic_heuristic, "heuristic time bound from the distance around the obstacles (false: the straight line, as printed)");
}
template <class V> void describe_fields(V& v, OmplParams* p) {
  v.field("sst_selection_radius", &p->sst_selection_radius, "SST selection radius (state units)");
  v.field("sst_pruning_radius", &p->sst_pruning_radius, "SST pruning radius (state units)");
  v.field("sst_goal_bias", &p->sst_goal_bias, "SST goal bias");
  v.field("goal_radius", &p->goal_radius, "SST goal disc [m]");
  v.field("propagation_step", &p->propagation_step, "SST propagation step [s]");
  v.field("max_control_steps", &p->max_control_steps, "SST steps per control");
  v.field("seed", &p->seed, "OMPL seed per plan (> 0 repeatable, 0 = OMPL's time-based seeds)");
  v.field("solve_fraction", &p->solve_fraction, "share of the budget for the OMPL solve (rest: simplification)");
}
template <class V> void describe_fields(V& v, PlannerParams* p) {
  v.section("limits", &p->limits);
  v.section("astar", &p->astar);
  v.section("ompl", &p->ompl);
  v.section("optimizer", &p->optimizer);
  v.field("optimise", &p->optimise, "run the spatiotemporal optimisation after the search");
  v.field("budget_s", &p->budget_s, "time budget per plan [s] (real-time runs; --fast enforces only the node and iteration budgets, so it is deterministic)");
  v.field("check_dt", &p->check_dt, "final collision re-check spacing [s]");
  v.field("warm_start", &p->warm_start, "on a replan, start the optimiser from the rest of the previous trajectory when it follows the new search path");
  v.field("warm_start_distance", &p->warm_start_distance, "largest distance between the previous trajectory and the new search path for a warm start [m]");
  v.field("partial_plans", &p->partial_plans,
          "sensed map: a goal cut off on the map is replaced by the reachable point nearest to it, if >= 1 m nearer (false: the cycle fails)");
  v.field("literal", &p->literal,
          "paper-literal mode: lambda_heu 1, (12) as printed, m_o a count, straight-line heuristic, J_o/J_d at the waypoints, {s,v} pairs, "
          "no J_e, the law unmodified on narrow terrain and without the lag lead, targets held to T (sets those switches; apply_paper_literal)");
}
template <class V> void describe_fields(V& v, LocalTargetParams* p) {
  v.field("look_ahead", &p->look_ahead, "local target look-ahead on the trajectory [s]");
  v.field("min_time", &p->min_time, "smallest prescribed time [s]");
  v.field("reach_radius", &p->reach_radius, "target reached within [m]");
  v.field("check_horizon", &p->check_horizon, "replanning collision check horizon [s]");
  v.field("check_dt", &p->check_dt, "replanning check spacing [s]");
  v.field("max_deviation", &p->max_deviation, "tracking deviation forcing a replan [m]");
  v.field("goal_tolerance", &p->goal_tolerance, "goal move that counts as a new goal [m]");
  v.field("body_limits", &p->body_limits, "T keeps the law's command within every body-frame limit after (6)");
  v.field("limit_margin", &p->limit_margin, "fraction of each body-frame limit the law's first command may use");
  v.field("renew_at_T", &p->renew_at_T,
          "open terrain: renew the local target at its prescribed time t0 + T or on a new plan (false: also at "
          "reach_radius)");
  v.field("hold_plan_clock", &p->hold_plan_clock,
          "with renew_at_T: a held target whose T outran its time on the plan holds the plan's clock back to it "
          "(false: the clock runs on and the robot falls behind the plan target after target)");
  v.field("retime_deviation", &p->retime_deviation,
          "with renew_at_T: a held target the robot is pushed this much farther from than the law's own solution is set "
          "again from there with a new T (0: off) [m]");
}
template <class V> void describe_fields(V& v, NarrowTerrainParams* p) {
  v.field("enabled", &p->enabled, "use the narrow-terrain target rule");
  v.field("width", &p->width, "free interval across the path below which it is narrow [m]");
  v.field("search_half_width", &p->search_half_width, "interval search along the normal, each side [m]");
  v.field("look_ahead", &p->look_ahead, "target distance from the robot, the law unmodified [m]");
  v.field("hold_look_ahead", &p->hold_look_ahead, "with heading_hold: centre-line target distance [m]");
  v.field("steer_gain", &p->steer_gain,
          "target turned towards the centre line by atan(steer_gain * offset), renewed every retarget_period_s (0: centre-line target) [1/m]");
  v.field("steer_max", &p->steer_max, "largest turn of the steered target [rad]");
  v.field("speed", &p->speed, "PT law initial speed towards each narrow-terrain target [m/s]");
  v.field("retarget_period_s", &p->retarget_period_s, "with periodic_retarget or steering: new narrow-terrain target this often [s]");
  v.field("periodic_retarget", &p->periodic_retarget,
          "renew narrow-terrain targets every retarget_period_s (false: at arrival, at T or on a new plan)");
  v.field("heading_hold", &p->heading_hold,
          "true (the default, an addition): hold the corridor heading (replaces the law's omega, scales its translation); false: the law (6)/(7) unmodified");
  v.field("line_up", &p->line_up,
          "law unmodified: staging point this far before narrow terrain on its centre line's extension (0: off; 2.33 sqrt(alpha)) [m]");
  v.field("line_up_tolerance", &p->line_up_tolerance, "line-up: the robot gets a line-up target when farther off the line [m]");
  v.field("line_up_range", &p->line_up_range, "line-up: narrow terrain this far ahead along the plan [m]");
  v.field("line_up_speed", &p->line_up_speed, "line-up: PT law initial speed towards staging and entry targets [m/s]");
  v.field("shadow_radius", &p->shadow_radius, "sensed map: unseen cells beside raised ones within this range are drops [m]");
}
template <class V> void describe_fields(V& v, AppConfig* c) {
  v.section("reactive", &c->reactive);
  v.section("mapping", &c->mapping);
  v.section("planner", &c->planner);
  v.section("local_target", &c->local_target);
  v.section("narrow_terrain", &c->narrow_terrain);
  v.section("sim", &c->sim);
  v.section("nav", &c->nav);
  v.section("kinematic", &c->kinematic);
  v.section("a1", &c->a1);
}

// planner.literal (issue 17): the paper's method as printed, one switch per departure. When
// config->planner.literal is true, sets planner.astar.lambda_heu = 1, astar.cost_per_duration =
// false, astar.obstacle_count = true, optimizer.waypoint_penalties = true, optimizer.sv_pairs =
// true, optimizer.corridor_clearance = false, optimizer.guide_tube = false, optimizer.weight_energy = 0,
// narrow_terrain.heading_hold = false,
// narrow_terrain.look_ahead = 1.0, narrow_terrain.steer_gain = 0, narrow_terrain.line_up = 0,
// reactive.lag_compensation_s = 0, local_target.renew_at_T = true, local_target.hold_plan_clock =
// false and local_target.retime_deviation = 0 (over any value given for them); otherwise leaves the config alone. To measure one departure, leave literal false and
// flip that switch alone (ptnav experiments --ablation).
void apply_paper_literal(AppConfig* config);

// Checks value ranges that the types cannot (positive T, m >= 1, …); empty when valid, else "key: reason".
std::string validate(const AppConfig& config);

// Loads `path` on top of the defaults. Unknown key, wrong type, missing file: LoadError naming file, line, key.
AppConfig load_app_config(const std::string& path);
// Parses config YAML text on top of the defaults; `file` names it in errors.
AppConfig parse_app_config(const std::string& text, const std::string& file);
// The YAML text of a config, every field written out.
std::string app_config_to_yaml(const AppConfig& config);
// Applies one override "reactive.pt.k_r=0.05" (from --set); throws LoadError with file "--set".
void apply_override(AppConfig* config, const std::string& assignment);
// Every dotted key of AppConfig ("reactive.pt.k_r", ...), in describe_fields() order.
std::vector<std::string> config_keys();
// Default config file: <source>/config/ptnav.yaml.
std::string default_config_path();

}  // namespace ptnav::app
