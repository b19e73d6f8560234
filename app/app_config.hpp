#pragma once
// The single application configuration: defaults (the structs' own), then a YAML file
// (config/ptnav.yaml by default), then command-line overrides. Each module's sub-struct is handed
// down by const& (STYLE.md §6). The list of fields comes from one place, describe_fields() below,
// which the reader, the writer and the editor all use.
#include <string>

#include "app/yaml_io.hpp"
#include "app/kinematic_backend.hpp"
#include "app/navigator.hpp"
#include "core/control/reactive_params.hpp"
#include "core/planning/trajectory_optimizer.hpp"

namespace ptnav::app {

// The high-level planner, Section III-C (the search and maps add their structs here).
struct PlannerConfig {
  TrajectoryOptimizerParams optimizer;  // spatiotemporal optimisation, Section III-C-2
  bool operator==(const PlannerConfig&) const = default;
};

// Everything tunable in ptnav, by module.
struct AppConfig {
  ReactiveParams reactive;  // the reactive planner, Section III-B
  PlannerConfig planner;    // the high-level planner, Section III-C
  NavigatorParams nav;      // the navigator loop (app/navigator.hpp)
  KinematicBackendParams kinematic;  // the ideal-robot backend (app/kinematic_backend.hpp)
  bool operator==(const AppConfig&) const = default;
};

// Visits every field of a parameter struct: v.field(key, &value, "unit/comment") and
// v.section(key, [&]{...}) for nested structs. One list, used for load, save and listing.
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
  v.section("pt", &p->pt);
  v.section("clf", &p->clf);
  v.field("alpha", &p->alpha, "weight of omega^2 in eq. (6) [m^2]");
  v.section("limits", &p->limits);
  v.field("control_rate_hz", &p->control_rate_hz, "[Hz]");
  v.field("r_stop", &p->r_stop, "translation stops below this distance [m]");
  v.field("delta_hysteresis", &p->delta_hysteresis, "band near delta = ±pi keeping the previous side [rad]");
}
template <class V> void describe_fields(V& v, NavigatorParams* p) {
  v.field("planning_rate_hz", &p->planning_rate_hz, "planning cycles per second [Hz]");
  v.field("planner_latency_s", &p->planner_latency_s, "a plan requested at t starts at t + this [s]");
  v.field("goal_tolerance", &p->goal_tolerance, "goal reached within this distance [m]");
  v.field("max_plan_failures", &p->max_plan_failures, "consecutive failed planning cycles before a planner fault");
  v.field("arrival_tolerance", &p->arrival_tolerance, "local target arrived within this distance [m]");
  v.field("viewer_rate_hz", &p->viewer_rate_hz, "viewer frames per second of sim time [Hz]");
  v.field("field_grid_half_width", &p->field_grid_half_width, "PT field arrows: grid half width [m]");
  v.field("field_grid_n", &p->field_grid_n, "PT field arrows per side");
  v.field("stop_on_collision", &p->stop_on_collision, "end the run at the first collision");
}
template <class V> void describe_fields(V& v, KinematicBackendParams* p) {
  v.field("lag_s", &p->lag_s, "velocity tracking time constant [s]");
  v.field("mass", &p->mass, "trunk mass for disturbances [kg]");
  v.field("body_radius", &p->body_radius, "collision footprint radius [m]");
  v.field("height", &p->height, "trunk height [m]");
}
template <class V> void describe_fields(V& v, TrajectoryOptimizerParams* p) {
  v.field("weight_time", &p->weight_time, "lambda_t of eq. (13), per second of total time");
  v.field("weight_obstacle", &p->weight_obstacle, "lambda_o of eq. (13), on the sampled collision penalty [1/(m^3 s)]");
  v.field("weight_dynamics", &p->weight_dynamics, "lambda_d of eq. (13), on the cubic relative v/a/j excess");
  v.field("weight_terrain", &p->weight_terrain, "lambda_h of eq. (13), per metre travelled at terrain cost 1");
  v.field("weight_energy", &p->weight_energy, "lambda_e, on the jerk energy [s^5/m^2]");
  v.field("clearance", &p->clearance, "d_c: wanted distance to obstacle surfaces, above the map inflation [m]");
  v.field("max_vel", &p->max_vel, "velocity limit, per axis or on the norm [m/s]");
  v.field("max_acc", &p->max_acc, "acceleration limit [m/s^2]");
  v.field("max_jerk", &p->max_jerk, "jerk limit [m/s^3]");
  v.field("per_axis_limits", &p->per_axis_limits, "limits per axis (the A*'s box); false = on the norm");
  v.field("samples_per_piece", &p->samples_per_piece, "N_t: penalty samples per piece");
  v.field("memory_size", &p->memory_size, "L-BFGS correction pairs");
  v.field("max_iterations", &p->max_iterations, "L-BFGS iterations per solve");
  v.field("rel_cost_tol", &p->rel_cost_tol, "L-BFGS relative cost decrease test");
  v.field("past", &p->past, "L-BFGS iterations spanned by the decrease test");
  v.field("max_restarts", &p->max_restarts, "re-solves with raised weights after a failed post-check");
  v.field("weight_growth", &p->weight_growth, "weight factor per re-solve");
  v.field("check_dt", &p->check_dt, "post-check sampling step [s]");
  v.field("limit_tolerance", &p->limit_tolerance, "allowed relative limit excess in the post-check");
}
template <class V> void describe_fields(V& v, PlannerConfig* p) {
  v.section("optimizer", &p->optimizer);
}
template <class V> void describe_fields(V& v, AppConfig* c) {
  v.section("reactive", &c->reactive);
  v.section("planner", &c->planner);
  v.section("nav", &c->nav);
  v.section("kinematic", &c->kinematic);
}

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
// Default config file: <source>/config/ptnav.yaml.
std::string default_config_path();

}  // namespace ptnav::app
