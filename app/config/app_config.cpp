#include "app/config/app_config.hpp"
#include "app/config/asset_paths.hpp"

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "app/config/enum_names.hpp"

namespace ptnav::app {
namespace {

// Fills fields from a YAML mapping, rejecting unknown keys.
struct Reader {
  MapReader* map;
  template <class T> void field(const char* key, T* value, const char* /*doc*/) { map->read(key, value); }
  void field(const char* key, ReactiveController* value, const char*) {
    std::string text(enum_name(*value));
    map->read(key, &text);
    const std::optional<ReactiveController> parsed = parse_enum<ReactiveController>(text);
    if (!parsed) map->fail(key, "expected " + enum_expected<ReactiveController>() + ", got '" + text + "'" + did_you_mean(text, enum_spellings<ReactiveController>()));
    *value = *parsed;
  }
  void retired(const char* key, const char* reason) {
    if (map->has(key)) map->fail(key, reason);
  }
  template <class S> void section(const char* key, S* sub) {
    MapReader child(map->child(key), map->file(), map->key_path(key));
    Reader r{&child};
    describe_fields(r, sub);
    child.finish();
  }
};

// Lists every dotted key ("reactive.pt.k_r"), for "did you mean" on --set.
struct KeyLister {
  std::vector<std::string>* keys;
  std::string prefix;
  template <class T> void field(const char* key, T*, const char*) { keys->push_back(prefix + key); }
  template <class S> void section(const char* key, S* sub) {
    KeyLister inner{keys, prefix + key + "."};
    describe_fields(inner, sub);
  }
};

// Writes every field to an emitter.
struct Writer {
  YAML::Emitter* out;
  void field(const char* key, double* v, const char*) { *out << YAML::Key << key << YAML::Value << format_double(*v); }
  void field(const char* key, int* v, const char*) { *out << YAML::Key << key << YAML::Value << *v; }
  void field(const char* key, bool* v, const char*) { *out << YAML::Key << key << YAML::Value << (*v ? "true" : "false"); }
  void field(const char* key, std::string* v, const char*) { *out << YAML::Key << key << YAML::Value << YAML::DoubleQuoted << *v; }
  void field(const char* key, ReactiveController* v, const char*) { *out << YAML::Key << key << YAML::Value << std::string(enum_name(*v)); }
  template <class S> void section(const char* key, S* sub) {
    *out << YAML::Key << key << YAML::Value << YAML::BeginMap;
    describe_fields(*this, sub);
    *out << YAML::EndMap;
  }
};

// Finds one dotted key and sets it from text.
struct Setter {
  std::vector<std::string> parts;
  std::size_t depth{0};
  std::string text;
  bool done{false};
  template <class T> void field(const char* key, T* value, const char*) {
    if (done || depth + 1 != parts.size() || parts[depth] != key) return;
    const YAML::Node node = load_yaml_string(fmt::format("{{{}: {}}}", key, text), "--set");
    MapReader r(node, "--set", join(depth));
    r.read(key, value, true);
    r.finish();
    done = true;
  }
  void field(const char* key, ReactiveController* value, const char* doc) {
    if (done || depth + 1 != parts.size() || parts[depth] != key) return;
    std::string name;
    field(key, &name, doc);
    const std::optional<ReactiveController> parsed = parse_enum<ReactiveController>(name);
    if (!parsed)
      throw LoadError("--set", 0, join(depth + 1), "expected " + enum_expected<ReactiveController>() + ", got '" + name + "'" + did_you_mean(name, enum_spellings<ReactiveController>()));
    *value = *parsed;
  }
  void retired(const char* key, const char* reason) {
    if (done || depth + 1 != parts.size() || parts[depth] != key) return;
    throw LoadError("--set", 0, join(depth + 1), reason);
  }
  template <class S> void section(const char* key, S* sub) {
    if (done || depth + 1 >= parts.size() || parts[depth] != key) return;
    ++depth;
    describe_fields(*this, sub);
    --depth;
  }
  std::string join(std::size_t n) const {
    std::string s;
    for (std::size_t i = 0; i < n; ++i) s += (i ? "." : "") + parts[i];
    return s;
  }
};

}  // namespace

void apply_override_checked(AppConfig* config, const std::string& key, const std::string& text);

std::string validate(const AppConfig& c) {
  const ReactiveParams& r = c.reactive;
  if (!(r.pt.prescribed_time_s > 0.0)) return "reactive.pt.prescribed_time_s: must be positive";
  if (!(r.pt.k_r > 0.0)) return "reactive.pt.k_r: must be positive";
  if (!(r.pt.k_delta > 0.0)) return "reactive.pt.k_delta: must be positive";
  if (r.pt.m < 1) return "reactive.pt.m: must be a positive integer";
  if (!(r.clf.k_r1 > 0.0)) return "reactive.clf.k_r1: must be positive";
  if (!(r.clf.k_r2 > 0.0)) return "reactive.clf.k_r2: must be positive";
  if (!(r.clf.k_delta1 > 0.0)) return "reactive.clf.k_delta1: must be positive";
  if (!(r.clf.k_delta2 > 0.0)) return "reactive.clf.k_delta2: must be positive";
  if (!(r.alpha > 0.0)) return "reactive.alpha: must be positive";
  if (!(r.limits.vx_max > 0.0)) return "reactive.limits.vx_max: must be positive";
  if (!(r.limits.vy_max > 0.0)) return "reactive.limits.vy_max: must be positive";
  if (!(r.limits.wz_max > 0.0)) return "reactive.limits.wz_max: must be positive";
  if (!(r.control_rate_hz > 0.0)) return "reactive.control_rate_hz: must be positive";
  if (!(r.r_stop >= 0.0)) return "reactive.r_stop: must be >= 0";
  const TrajectoryOptimizerParams& o = c.planner.optimizer;
  if (!(o.weight_time >= 0.0)) return "planner.optimizer.weight_time: must be >= 0";
  if (!(o.weight_obstacle > 0.0)) return "planner.optimizer.weight_obstacle: must be positive";
  if (!(o.weight_dynamics > 0.0)) return "planner.optimizer.weight_dynamics: must be positive";
  if (!(o.weight_terrain >= 0.0)) return "planner.optimizer.weight_terrain: must be >= 0";
  if (!(o.weight_energy >= 0.0)) return "planner.optimizer.weight_energy: must be >= 0";
  if (!(o.clearance_margin >= 0.0)) return "planner.optimizer.clearance_margin: must be >= 0";
  if (!(o.piece_length > 0.0)) return "planner.optimizer.piece_length: must be positive";
  if (!(o.tube_width > 0.0 && o.tube_width <= 5.0)) return "planner.optimizer.tube_width: must be in (0, 5] m";
  if (o.samples_per_piece < 1) return "planner.optimizer.samples_per_piece: must be >= 1";
  if (o.memory_size < 1) return "planner.optimizer.memory_size: must be >= 1";
  if (o.max_iterations < 0) return "planner.optimizer.max_iterations: must be >= 0 (0 = unlimited)";
  if (!(o.rel_cost_tol >= 0.0)) return "planner.optimizer.rel_cost_tol: must be >= 0";
  if (o.past < 0) return "planner.optimizer.past: must be >= 0";
  if (o.max_restarts < 0) return "planner.optimizer.max_restarts: must be >= 0";
  if (!(o.weight_growth >= 1.0)) return "planner.optimizer.weight_growth: must be >= 1";
  if (!(o.check_dt > 0.0 && o.check_dt <= 0.05)) return "planner.optimizer.check_dt: must be in (0, 0.05] s";
  if (!(o.limit_tolerance >= 0.0)) return "planner.optimizer.limit_tolerance: must be >= 0";
  const a1::A1LinkParams& lk = c.a1;
  if (!(lk.rate_hz >= 100.0 && lk.rate_hz <= 1000.0)) return "a1.rate_hz: must be in [100, 1000] Hz";
  if (!(lk.state_timeout_s > 0.0)) return "a1.state_timeout_s: must be positive";
  if (!(lk.link_lost_s > lk.state_timeout_s)) return "a1.link_lost_s: must be greater than a1.state_timeout_s";
  if (!(lk.connect_timeout_s > 0.0)) return "a1.connect_timeout_s: must be positive";
  if (!(lk.command_ttl_s > 0.0 && lk.command_ttl_s <= 0.25)) return "a1.command_ttl_s: must be in (0, 0.25] s";
  if (!(lk.roll_limit > 0.0) || !(lk.pitch_limit > 0.0)) return "a1.roll_limit/pitch_limit: must be positive";
  if (!(lk.vx_max > 0.0 && lk.vx_max <= 1.0)) return "a1.vx_max: must be in (0, 1] m/s";
  if (!(lk.vy_max > 0.0 && lk.vy_max <= 1.0)) return "a1.vy_max: must be in (0, 1] m/s";
  if (!(lk.yaw_speed_max > 0.0 && lk.yaw_speed_max <= 2.0)) return "a1.yaw_speed_max: must be in (0, 2] rad/s";
  if (!(lk.accel_max > 0.0) || !(lk.yaw_accel_max > 0.0)) return "a1.accel_max/yaw_accel_max: must be positive";
  if (!(lk.deadband_speed >= 0.0) || !(lk.deadband_yaw_speed >= 0.0)) return "a1.deadband_speed/deadband_yaw_speed: must be >= 0";
  if (lk.mismatch_rejects < 1) return "a1.mismatch_rejects: must be >= 1";
  if (!(lk.stop_burst_s >= 0.1)) return "a1.stop_burst_s: must be >= 0.1 s";
  if (!(lk.settle_stand_s >= 0.0) || !(lk.settle_down_s > 0.0)) return "a1.settle_stand_s/settle_down_s: must be >= 0 / positive";
  if (lk.gait_type < 0 || lk.gait_type > 3) return "a1.gait_type: must be 0..3";
  const std::string sim = physics::validate_sim_params(c.sim);
  if (!sim.empty()) return "sim." + sim;
  if (!(r.delta_hysteresis >= 0.0 && r.delta_hysteresis <= 1.5707963267948966)) {
    return "reactive.delta_hysteresis: must be in [0, pi/2]";
  }
  if (!(r.lag_compensation_s >= 0.0 && r.lag_compensation_s <= 1.0)) return "reactive.lag_compensation_s: must be in [0, 1] s";
  const MappingParams& m = c.mapping;
  if (!(m.resolution > 0.0 && m.resolution <= 1.0)) return "mapping.resolution: must be in (0, 1] m";
  if (!(m.robot_radius > 0.0)) return "mapping.robot_radius: must be positive";
  if (!(m.safety_margin >= 0.0)) return "mapping.safety_margin: must be >= 0";
  if (!(m.slope_critical > 0.0 && m.slope_critical < 1.5708)) return "mapping.slope_critical: must be in (0, pi/2) rad";
  if (!(m.step_critical > 0.0)) return "mapping.step_critical: must be positive";
  if (!(m.roughness_critical > 0.0)) return "mapping.roughness_critical: must be positive";
  if (!(m.footprint_radius >= 0.0)) return "mapping.footprint_radius: must be >= 0";
  if (!(m.body_height > 0.0)) return "mapping.body_height: must be positive";
  if (!(m.sensor_max_range > 0.0)) return "mapping.sensor_max_range: must be positive";
  const PlannerParams& p = c.planner;
  if (!(p.limits.v_max > 0.0)) return "planner.limits.v_max: must be positive";
  if (!(p.limits.a_max > 0.0)) return "planner.limits.a_max: must be positive";
  if (!(p.limits.j_max > 0.0)) return "planner.limits.j_max: must be positive";
  const KinodynamicAstarParams& a = p.astar;
  if (a.m_u < 2) return "planner.astar.m_u: must be >= 2";
  if (a.m_t < 1) return "planner.astar.m_t: must be >= 1";
  if (!(a.tau > 0.0)) return "planner.astar.tau: must be positive";
  if (!(a.w_t > 0.0)) return "planner.astar.w_t: must be positive (T* is finite only with a time term)";
  if (!(a.w_e > 0.0)) return "planner.astar.w_e: must be positive";
  if (!(a.w_o >= 0.0)) return "planner.astar.w_o: must be >= 0";
  if (!(a.w_te >= 0.0)) return "planner.astar.w_te: must be >= 0";
  if (!(a.d_s > 0.0)) return "planner.astar.d_s: must be positive";
  if (!(a.lambda_heu > 0.0)) return "planner.astar.lambda_heu: must be positive";
  if (!(a.w_tb >= 0.0)) return "planner.astar.w_tb: must be >= 0";
  if (!(a.tb_velocity_weight >= 0.0)) return "planner.astar.tb_velocity_weight: must be >= 0";
  if (!(a.shot_radius > 0.0)) return "planner.astar.shot_radius: must be positive";
  if (a.max_expansions < 1) return "planner.astar.max_expansions: must be >= 1";
  if (!(a.start_speed_tolerance >= 0.0)) return "planner.astar.start_speed_tolerance: must be >= 0";
  if (!(p.ompl.sst_selection_radius > 0.0)) return "planner.ompl.sst_selection_radius: must be positive";
  if (!(p.ompl.sst_pruning_radius > 0.0)) return "planner.ompl.sst_pruning_radius: must be positive";
  if (!(p.ompl.sst_goal_bias >= 0.0 && p.ompl.sst_goal_bias <= 1.0)) return "planner.ompl.sst_goal_bias: must be in [0, 1]";
  if (p.ompl.seed < 0) return "planner.ompl.seed: must be >= 0 (0 = OMPL's time-based seeds)";
  if (!(p.ompl.solve_fraction > 0.0 && p.ompl.solve_fraction <= 1.0)) return "planner.ompl.solve_fraction: must be in (0, 1]";
  if (!(p.ompl.goal_radius > 0.0)) return "planner.ompl.goal_radius: must be positive";
  if (!(p.ompl.propagation_step > 0.0)) return "planner.ompl.propagation_step: must be positive";
  if (p.ompl.max_control_steps < 1) return "planner.ompl.max_control_steps: must be >= 1";
  if (!(p.budget_s > 0.0)) return "planner.budget_s: must be positive";
  if (!(p.warm_start_distance >= 0.0)) return "planner.warm_start_distance: must be >= 0 m";
  if (!(p.check_dt > 0.0 && p.check_dt <= 0.05)) return "planner.check_dt: must be in (0, 0.05] s";
  const LocalTargetParams& l = c.local_target;
  if (!(l.look_ahead > 0.0)) return "local_target.look_ahead: must be positive";
  if (!(l.min_time > 0.0)) return "local_target.min_time: must be positive";
  if (!(l.reach_radius >= 0.0)) return "local_target.reach_radius: must be >= 0";
  if (!(l.check_horizon > 0.0)) return "local_target.check_horizon: must be positive";
  if (!(l.check_dt > 0.0)) return "local_target.check_dt: must be positive";
  if (!(l.max_deviation > 0.0)) return "local_target.max_deviation: must be positive";
  if (!(l.goal_tolerance >= 0.0)) return "local_target.goal_tolerance: must be >= 0";
  if (!(l.retime_deviation >= 0.0)) return "local_target.retime_deviation: must be >= 0";
  const NarrowTerrainParams& w = c.narrow_terrain;
  if (!(w.width > 0.0)) return "narrow_terrain.width: must be positive";
  if (!(w.search_half_width > 0.0)) return "narrow_terrain.search_half_width: must be positive";
  if (!(w.look_ahead > 0.0)) return "narrow_terrain.look_ahead: must be positive";
  if (!(w.hold_look_ahead > 0.0)) return "narrow_terrain.hold_look_ahead: must be positive";
  if (!(w.steer_gain >= 0.0)) return "narrow_terrain.steer_gain: must be >= 0";
  if (!(w.steer_max > 0.0 && w.steer_max < 1.5)) return "narrow_terrain.steer_max: must be in (0, 1.5) rad";
  if (!(w.speed > 0.0)) return "narrow_terrain.speed: must be positive";
  if (!(w.retarget_period_s > 0.0)) return "narrow_terrain.retarget_period_s: must be positive";
  if (!(w.line_up >= 0.0 && w.line_up <= 5.0)) return "narrow_terrain.line_up: must be in [0, 5] m";
  if (!(w.line_up_tolerance > 0.0)) return "narrow_terrain.line_up_tolerance: must be positive";
  if (!(w.line_up_range >= 0.0 && w.line_up_range <= 10.0)) return "narrow_terrain.line_up_range: must be in [0, 10] m";
  if (!(w.line_up_speed > 0.0)) return "narrow_terrain.line_up_speed: must be positive";
  if (!(w.shadow_radius >= 0.0)) return "narrow_terrain.shadow_radius: must be >= 0";
  const NavigatorParams& n = c.nav;
  if (!(n.planning_rate_hz > 0.0)) return "nav.planning_rate_hz: must be positive";
  if (!(n.planner_latency_s >= 0.0)) return "nav.planner_latency_s: must be >= 0";
  if (!(n.goal_tolerance > 0.0)) return "nav.goal_tolerance: must be positive";
  if (n.max_plan_failures < 1) return "nav.max_plan_failures: must be >= 1";
  if (!(n.arrival_tolerance > 0.0)) return "nav.arrival_tolerance: must be positive";
  if (!(n.viewer_rate_hz > 0.0)) return "nav.viewer_rate_hz: must be positive";
  if (!(n.field_grid_half_width > 0.0)) return "nav.field_grid_half_width: must be positive";
  if (n.field_grid_n < 2) return "nav.field_grid_n: must be >= 2";
  if (!(n.stuck_time_s >= 0.0 && n.stuck_time_s <= 3600.0)) return "nav.stuck_time_s: must be in [0, 3600] s";
  if (!(n.stuck_distance > 0.0 && n.stuck_distance <= 10.0)) return "nav.stuck_distance: must be in (0, 10] m";
  if (n.stuck_collisions < 1) return "nav.stuck_collisions: must be >= 1";
  const KinematicBackendParams& k = c.kinematic;
  if (!(k.lag_s >= 0.0)) return "kinematic.lag_s: must be >= 0";
  if (!(k.lag_compensation_s >= 0.0 && k.lag_compensation_s <= 1.0)) return "kinematic.lag_compensation_s: must be in [0, 1] s";
  if (!(k.mass > 0.0)) return "kinematic.mass: must be positive";
  if (!(k.body_radius >= 0.0)) return "kinematic.body_radius: must be >= 0";
  return {};
}

AppConfig parse_app_config(const std::string& text, const std::string& file) {
  const YAML::Node root = load_yaml_string(text, file);
  AppConfig config;
  MapReader top(root, file, "");
  Reader reader{&top};
  describe_fields(reader, &config);
  top.finish();
  const std::string problem = validate(config);
  if (!problem.empty()) {
    // Find the line of the offending key by walking the dotted path.
    const std::string key = problem.substr(0, problem.find(':'));
    YAML::Node node = root;
    int line = line_of(root);
    std::size_t pos = 0;
    while (pos <= key.size()) {
      const std::size_t dot = key.find('.', pos);
      const std::string part = key.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos);
      if (!node.IsMap() || !node[part].IsDefined()) break;
      node = node[part];
      if (line_of(node)) line = line_of(node);
      if (dot == std::string::npos) break;
      pos = dot + 1;
    }
    throw LoadError(file, line, key, problem.substr(problem.find(':') + 2));
  }
  return config;
}

AppConfig load_app_config(const std::string& path) {
  check_yaml_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, 0, "", std::filesystem::exists(path) ? "cannot be read" : "no such file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_app_config(text.str(), path);
}

std::string app_config_to_yaml(const AppConfig& config) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer w{&out};
  AppConfig copy = config;
  describe_fields(w, &copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::string> config_keys() {
  std::vector<std::string> keys;
  KeyLister lister{&keys, ""};
  AppConfig config;
  describe_fields(lister, &config);
  return keys;
}

void apply_override(AppConfig* config, const std::string& assignment) {
  // Errors name "--set" and the key, never a line: the override is not in a file.
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw LoadError("--set", 0, assignment, "expected KEY=VALUE, e.g. reactive.pt.k_r=0.05");
  }
  try {
    apply_override_checked(config, assignment.substr(0, eq), assignment.substr(eq + 1));
  } catch (const LoadError& e) {
    if (e.line() == 0) throw;
    throw LoadError("--set", 0, e.key().empty() ? assignment.substr(0, eq) : e.key(), e.reason());
  }
}

void apply_override_checked(AppConfig* config, const std::string& key, const std::string& text) {
  Setter s;
  s.text = text;
  std::size_t pos = 0;
  while (true) {
    const std::size_t dot = key.find('.', pos);
    s.parts.push_back(key.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos));
    if (dot == std::string::npos) break;
    pos = dot + 1;
  }
  // Apply to a copy, so a rejected override leaves the config as it was.
  AppConfig updated = *config;
  describe_fields(s, &updated);
  if (!s.done) throw LoadError("--set", 0, key, "unknown key" + did_you_mean(key, config_keys()));
  const std::string problem = validate(updated);
  if (!problem.empty()) throw LoadError("--set", 0, key, problem.substr(problem.find(':') + 2));
  *config = updated;
}

void apply_paper_literal(AppConfig* c) {
  if (!c->planner.literal) return;
  c->planner.astar.lambda_heu = 1.0;              // h_c = g_e + w_tb g_t, no inflation
  c->planner.astar.cost_per_duration = false;     // (12) as printed
  c->planner.astar.obstacle_count = true;         // m_o: "the number of the obstacle grids around the node"
  c->planner.astar.geodesic_heuristic = false;    // the OBVP heuristic on the straight line only
  c->planner.optimizer.waypoint_penalties = true; // J_o, J_d at the q_i with max{.}
  c->planner.optimizer.sv_pairs = true;           // the {s, v} pairs of [28]
  c->planner.optimizer.corridor_clearance = false; // J_o from the distance itself (also off with waypoint_penalties)
  c->planner.optimizer.guide_tube = false;         // (13) without the tube around the search path's narrow stretches
  c->planner.optimizer.weight_energy = 0.0;       // (13) has no J_e
  c->narrow_terrain.heading_hold = false;         // the law (6)/(7) unmodified on narrow terrain,
  c->narrow_terrain.look_ahead = 1.0;             // with targets far enough on that it turns (see narrow_terrain.hpp),
  c->narrow_terrain.steer_gain = 0.0;             // on the centre line itself (no steering), renewed at arrival
  c->narrow_terrain.line_up = 0.0;                // no staging target before narrow terrain (an addition)
  c->reactive.lag_compensation_s = 0.0;           // the law's output as it is (the lead is an addition),
  c->kinematic.lag_compensation_s = 0.0;          // on either body
  c->local_target.renew_at_T = true;              // each target held to its T (the law's promise),
  c->local_target.hold_plan_clock = false;        // the plan's clock the sim clock (the simplest reading),
  c->local_target.retime_deviation = 0.0;         // no new window after a push (an addition)
}

std::string default_config_path() { return source_path("config/ptnav.yaml"); }

}  // namespace ptnav::app
