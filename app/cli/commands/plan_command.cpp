// `ptnav plan SCENARIO [--planner ptnav|rrtstar|bitstar|sst] [--budget SECONDS] [--json FILE]`:
// plans from the robot start to the first goal on the scenario's exact map and reports the result.
// With --rrd/--serve it records the world, the kinodynamic path, the trajectory (coloured by
// speed), start and goal markers and a log line with the status and stats.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/rerun/entities.hpp"
#include "app/rerun/sink_options.hpp"
#include "app/viz/rerun_nav_viewer.hpp"
#include "app/config/scenario_meshes.hpp"
#include "app/viz/terrain_layer.hpp"
#include "app/config/scenario_checks.hpp"
#include "app/config/scenario_io.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "core/planning/planner.hpp"

namespace ptnav::app {
namespace {

// Version of the `plan --json` format, app/cli/commands/plan.schema.json (every field explained there).
constexpr int kPlanReportSchemaVersion = 1;

struct PlanOptions {
  std::string scenario;
  std::string planner{"ptnav"};
  double budget_s{-1.0};
  bool deterministic{false};
  std::string json_file;
  std::vector<double> start, goal;
  int goal_index{0};
  rerun::SinkOptions sinks;
};

// Logs the plan for the viewer: start and goal markers, the kinodynamic path (ptnav planner: the
// facade's PlanResult::search_trajectory), the trajectory coloured by speed, a status line.
void log_plan_result(rerun::RecordingStream* rec, const Scenario& scenario, const PlanRequest& request, PlannerKind kind, const PlannerParams& params, const PlanResult& result,
                     const GridPlanningMap& map, const std::string& summary) {
  namespace ent = rerun::entities;
  namespace col = rerun::colors;
  rec->log_static(ent::kAbout, rerun::TextDocument(fmt::format(
                                   "# ptnav plan: {}\n\nPlanner {} from the start (blue) to the goal (green) on the "
                                   "scenario's exact map.\n\nYellow: the kinodynamic search path. The trajectory is "
                                   "coloured by speed (blue slow, red at v_max = {} m/s).",
                                   scenario.name, to_string(kind), params.limits.v_max)));
  log_scenario_world(rec, scenario);
  TerrainCostLayer().log(rec, snapshot_terrain(map.elevation()), /*is_static=*/true);
  rec->set_time_sequence(rerun::timelines::kStep, 0);
  rec->set_time_duration_secs(rerun::timelines::kSimTime, 0.0);
  const auto marker = [&](const Eigen::Vector2d& p) {
    return rerun::Vec3f{static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(terrain_height(scenario, p.x(), p.y()) + 0.1)};
  };
  rec->log(ent::kStart, rerun::Points3D({marker(request.start)}).with_radii({0.15f}).with_colors({col::kStart}).with_labels({"start"}));
  rec->log(ent::child(ent::kGoals, "target"),
           rerun::Points3D({marker(request.goal)}).with_radii({0.18f}).with_colors({col::kGoal}).with_labels({"goal"}));
  if (!result.search_trajectory.empty()) {
    const Trajectory& k = result.search_trajectory;
    std::vector<Eigen::Vector2d> kino;
    for (double t = 0; t <= k.duration() + 1e-9; t += 0.1) kino.push_back(k.position(t));
    log_kinodynamic_path(rec, kino);
  }
  log_trajectory(rec, result.trajectory, params.limits.v_max);
  rec->log(ent::kLog, rerun::TextLog(summary, result.status == PlanStatus::kSuccess ? "INFO" : "ERROR"));
}

// Measurements of a trajectory, sampled every dt, against the map and the limits.
nlohmann::json measure(const Trajectory& traj, const GridPlanningMap& map, const PlanningLimits& limits, double tolerance,
                       double dt) {
  nlohmann::json j;
  const double T = traj.duration();
  double vmax = 0, amax = 0, jmax = 0, clear = 1e9, terrain = 0, length = 0;
  Eigen::Vector2d prev = traj.position(0.0);
  for (double t = 0.0;; t += dt) {
    const double tc = std::min(t, T);
    const Eigen::Vector2d p = traj.position(tc);
    vmax = std::max(vmax, traj.velocity(tc).norm());
    amax = std::max(amax, traj.acceleration(tc).norm());
    jmax = std::max(jmax, traj.jerk(tc).norm());
    clear = std::min(clear, map.clearance(p));
    const double ds = (p - prev).norm();
    length += ds;
    terrain += map.terrain_cost(0.5 * (p + prev)) * ds;
    prev = p;
    if (tc >= T) break;
  }
  // Acceleration jumps at piece joints (constant-acceleration pieces have them; jerk is then unbounded there).
  double jump = 0.0, t = 0.0;
  for (std::size_t k = 0; k + 1 < traj.pieces.size(); ++k) {
    t += traj.pieces[k].duration;
    const PolyPiece& a = traj.pieces[k];
    const PolyPiece& b = traj.pieces[k + 1];
    Eigen::Vector2d acc_end = Eigen::Vector2d::Zero();
    for (int c = 2; c <= 5; ++c) acc_end += c * (c - 1) * a.coeffs.col(c) * std::pow(a.duration, c - 2);
    jump = std::max(jump, (acc_end - 2.0 * b.coeffs.col(2)).norm());
  }
  j["duration_s"] = T;
  j["length_m"] = length;
  j["min_clearance_m"] = clear;
  j["max_speed_m_s"] = vmax;
  j["max_acceleration_m_s2"] = amax;
  j["max_jerk_m_s3"] = jmax;
  j["max_acceleration_jump_m_s2"] = jump;
  const double tol = 1.0 + tolerance;  // the optimiser's limit_tolerance
  j["within_limits"] = {{"speed", vmax <= limits.v_max * tol}, {"acceleration", amax <= limits.a_max * tol},
                        {"jerk", jmax <= limits.j_max * tol && jump < 1e-9}};
  j["terrain_cost_integral_m"] = terrain;
  return j;
}

int run_plan(CliContext* ctx, const PlanOptions& o) {
  const AppConfig& config = ctx->config();
  const std::string scenario_file = resolve_scenario_path(o.scenario);
  const Scenario scenario = load_scenario(scenario_file);
  if (is_stdout(o.json_file) && is_stdout(o.sinks.rrd_path)) {
    throw LoadError("--json", 0, "-", "stdout already carries the recording of --rrd -; write the result to a file");
  }
  if (o.start.size() == 3) throw LoadError("--start", 0, "start", "expected X Y or X Y VX VY, got 3 numbers");
  // Refuse a start or goal in collision, or a mesh that does not load, before any work (the same
  // rules as `scenario check`); an overridden --start/--goal is left to the planner's own checks.
  if (o.start.empty() && o.goal.empty()) check_scenario_ready(scenario, scenario_file, config.mapping);
  // Open the viewer outputs first: a bad --rrd path or a busy port fails before the work.
  auto session = rerun::RecordingSession::open(o.sinks, "plan " + scenario.name);
  PlannerKind kind;
  try {
    kind = planner_kind_from_string(o.planner);
  } catch (const std::invalid_argument& e) {
    throw LoadError("--planner", 0, "planner", e.what());
  }
  PlanRequest request;
  request.start = scenario.robot.start.head<2>();
  if (scenario.goals.empty()) throw LoadError(o.scenario, 0, "goals", "the scenario has no goal to plan to");
  if (o.goal_index < 0 || o.goal_index >= static_cast<int>(scenario.goals.size())) {
    throw LoadError("--goal-index", 0, "goal-index", "must be in [0, " + std::to_string(scenario.goals.size() - 1) + "]");
  }
  request.goal = scenario.goals[static_cast<std::size_t>(o.goal_index)].position;
  if (o.start.size() == 2) request.start = Eigen::Vector2d(o.start[0], o.start[1]);
  if (o.start.size() == 4) {
    request.start = Eigen::Vector2d(o.start[0], o.start[1]);
    request.start_velocity = Eigen::Vector2d(o.start[2], o.start[3]);
  }
  if (o.goal.size() == 2) request.goal = Eigen::Vector2d(o.goal[0], o.goal[1]);

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // OMPL info lines and the harmless BIT* name warning
  using Clock = std::chrono::steady_clock;
  const auto t_map = Clock::now();
  const GridPlanningMap map = GridPlanningMap::from_scenario(scenario, load_scenario_meshes(scenario, scenario_file), config.mapping);
  const double map_s = std::chrono::duration<double>(Clock::now() - t_map).count();
  PlanBudget budget;
  budget.seconds = o.budget_s > 0.0 ? o.budget_s : config.planner.budget_s;
  budget.now = [] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); };
  budget.enforce_time = !o.deterministic;
  const auto t0 = Clock::now();
  const PlanResult result = plan(map, request, kind, config.planner, budget);
  const double total_s = std::chrono::duration<double>(Clock::now() - t0).count();

  nlohmann::json j;
  j["schema_version"] = kPlanReportSchemaVersion;
  j["scenario"] = scenario.name;
  j["planner"] = to_string(kind);
  j["status"] = to_string(result.status);
  j["success"] = result.status == PlanStatus::kSuccess;
  j["detail"] = result.detail;
  j["start_m"] = {request.start.x(), request.start.y()};
  j["start_velocity_m_s"] = {request.start_velocity.x(), request.start_velocity.y()};
  j["goal_m"] = {request.goal.x(), request.goal.y()};
  j["budget_s"] = budget.seconds;
  j["time_budget_enforced"] = budget.enforce_time;
  const PlanningLimits& limits = config.planner.limits;
  j["limits"] = {{"v_max_m_s", limits.v_max}, {"a_max_m_s2", limits.a_max}, {"j_max_m_s3", limits.j_max}};
  j["limit_tolerance"] = config.planner.optimizer.limit_tolerance;
  j["compute_time"] = {{"map_s", map_s}, {"search_s", result.stats.search_time_s},
                       {"optimisation_s", result.stats.optimisation_time_s}, {"total_s", total_s}};
  j["search"] = {{"expansions", result.stats.expansions}, {"nodes", result.stats.nodes}, {"cost", result.stats.search_cost}};
  j["optimised"] = result.stats.optimised;
  j["optimiser"] = {{"iterations", result.stats.optimiser_iterations}, {"detail", result.stats.optimiser_detail}};
  // The measurements exist only for a plan; without one they are null and the trajectory has no rows.
  for (const char* key : {"duration_s", "length_m", "min_clearance_m", "max_speed_m_s", "max_acceleration_m_s2",
                          "max_jerk_m_s3", "max_acceleration_jump_m_s2", "within_limits", "terrain_cost_integral_m"})
    j[key] = nullptr;
  j["trajectory_columns"] = {"t_s", "x_m", "y_m", "vx_m_s", "vy_m_s"};
  j["trajectory"] = nlohmann::json::array();
  if (result.status == PlanStatus::kSuccess) {
    j.update(measure(result.trajectory, map, config.planner.limits, config.planner.optimizer.limit_tolerance, 0.01));
    nlohmann::json rows = nlohmann::json::array();
    const double T = result.trajectory.duration();
    for (int k = 0;; ++k) {
      const double t = std::min(0.05 * k, T);
      const Eigen::Vector2d p = result.trajectory.position(t), v = result.trajectory.velocity(t);
      rows.push_back({t, p.x(), p.y(), v.x(), v.y()});
      if (t >= T) break;
    }
    j["trajectory"] = rows;
  }
  if (session) {
    std::string summary = fmt::format("{} on {}: {}: {} (search {:.1f} ms, {} expansions, optimisation {:.1f} ms, {})",
                                      to_string(kind), scenario.name, to_string(result.status), result.detail,
                                      1e3 * result.stats.search_time_s, result.stats.expansions,
                                      1e3 * result.stats.optimisation_time_s,
                                      result.stats.optimised ? "optimised" : "not optimised: " + result.stats.optimiser_detail);
    if (result.status == PlanStatus::kSuccess) {
      summary += fmt::format("; duration {:.2f} s, length {:.2f} m, min clearance {:.2f} m, max speed {:.3f} m/s",
                             j["duration_s"].get<double>(), j["length_m"].get<double>(), j["min_clearance_m"].get<double>(),
                             j["max_speed_m_s"].get<double>());
    }
    log_plan_result(&session->rec(), scenario, request, kind, config.planner, result, map, summary);
    session->finish();
  }
  if (is_stdout(o.json_file)) {
    std::cout << j.dump(1) << "\n" << std::flush;
    if (!std::cout) {
      spdlog::error("cannot write the result to stdout");
      return kExitIoError;
    }
  } else if (!o.json_file.empty()) {
    try {
      write_file_atomically(o.json_file, j.dump(1) + "\n");  // never a half-written file
    } catch (const std::runtime_error& e) {
      spdlog::error("{}", e.what());
      return kExitIoError;
    }
  }
  if (result.status == PlanStatus::kSuccess) {
    spdlog::info("{} on {}: {} in {:.1f} ms (search {:.1f} ms, optimisation {:.1f} ms): duration {:.2f} s, length {:.2f} m, "
                 "min clearance {:.2f} m, max speed {:.3f} m/s",
                 to_string(kind), scenario.name, result.detail, 1e3 * total_s, 1e3 * result.stats.search_time_s,
                 1e3 * result.stats.optimisation_time_s, j["duration_s"].get<double>(), j["length_m"].get<double>(),
                 j["min_clearance_m"].get<double>(), j["max_speed_m_s"].get<double>());
    if (!result.stats.optimised && kind == PlannerKind::kPtnav) spdlog::info("not optimised: {}", result.stats.optimiser_detail);
    return kExitOk;
  }
  spdlog::error("{} on {}: {}: {}", to_string(kind), scenario.name, to_string(result.status), result.detail);
  switch (result.status) {
    case PlanStatus::kStartOutOfBounds:
    case PlanStatus::kGoalOutOfBounds:
    case PlanStatus::kStartInCollision:
    case PlanStatus::kGoalInCollision:
    case PlanStatus::kStartTooFast: return kExitBadInput;
    case PlanStatus::kInternalError: return kExitPlannerFault;
    default: return kExitFailure;
  }
}

}  // namespace

void add_plan_command(CLI::App* app, CliContext* ctx) {
  static PlanOptions o;
  CLI::App* cmd = app->add_subcommand("plan", "plan from the robot start to a goal of a scenario (exact map) and report it");
  cmd->add_option("SCENARIO", o.scenario, "scenario file or built-in name")->required();
  cmd->add_option("--planner", o.planner, "ptnav | rrtstar | bitstar | sst")->check(CLI::IsMember({"ptnav", "rrtstar", "bitstar", "sst"}));
  cmd->add_option("--budget", o.budget_s, "time budget [s] (default planner.budget_s)")->check(CLI::PositiveNumber);
  cmd->add_flag("--deterministic", o.deterministic,
                "do not enforce the time budget, only the node and iteration budgets: the result does not depend on "
                "the machine's speed or load (as in `run --fast`)");
  cmd->add_option("--json", o.json_file, "write the result as JSON to FILE ('-' for stdout)");
  cmd->add_option("--start", o.start, "override the start: X Y [m] or X Y VX VY [m, m/s]")
      ->expected(2, 4)
      ->option_text("X Y [VX VY]");
  cmd->add_option("--goal", o.goal, "override the goal: X Y [m]")->expected(2)->option_text("X Y");
  cmd->add_option("--goal-index", o.goal_index, "which scenario goal, 0-based");
  rerun::add_sink_options(cmd, &o.sinks);
  cmd->callback([ctx] { guarded(ctx, [ctx] { return run_plan(ctx, o); }); });
}

}  // namespace ptnav::app
