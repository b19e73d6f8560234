// `ptnav walk [SCENARIO] --cmd VX,VY,WZ | --cmds "T:VX,VY,WZ;..." --duration S [--json FILE]`:
// walks the simulated A1 (physics/simulation.hpp) on constant or timed body-frame commands and
// reports what it achieved (mean body velocity over the last 80 % of the run, tilt, falls, ...).
// With --rrd/--serve it records the world, the animated A1, its trunk path and commanded vs
// achieved velocities and roll/pitch (25 Hz of sim time) for the Rerun viewer.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/cli/cli.hpp"
#include "app/config/asset_paths.hpp"
#include "app/rerun/entities.hpp"
#include "app/rerun/sink_options.hpp"
#include "app/viz/rerun_nav_viewer.hpp"
#include "app/config/scenario_io.hpp"
#include "physics/simulation.hpp"
#include "physics/walk_metrics.hpp"

namespace ptnav::app {
namespace {

// One timed command: from time t on, walk with (vx, vy, wz).
struct TimedCommand {
  double t{0.0};
  Eigen::Vector3d cmd{0.0, 0.0, 0.0};
};

// Parses "VX,VY,WZ"; `option` names the flag in errors.
Eigen::Vector3d parse_triple(const std::string& text, const std::string& option) {
  Eigen::Vector3d v;
  std::stringstream in(text);
  std::string part;
  int i = 0;
  while (std::getline(in, part, ',')) {
    if (i >= 3) throw LoadError(option, 0, text, "expected three numbers VX,VY,WZ");
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || part.find_first_not_of(" \t", used) != std::string::npos) {
      throw LoadError(option, 0, text, "component " + std::to_string(i + 1) + " is not a number: '" + part + "'");
    }
    if (!std::isfinite(x)) {
      throw LoadError(option, 0, text, "component " + std::to_string(i + 1) + " is not finite: '" + part + "'");
    }
    v[i++] = x;
  }
  if (i != 3) throw LoadError(option, 0, text, "expected three numbers VX,VY,WZ");
  return v;
}

std::vector<TimedCommand> parse_schedule(const std::string& text) {
  std::vector<TimedCommand> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    if (item.find_first_not_of(" \t") == std::string::npos) continue;
    const auto colon = item.find(':');
    if (colon == std::string::npos) throw LoadError("--cmds", 0, item, "expected T:VX,VY,WZ");
    TimedCommand c;
    try {
      std::size_t used = 0;
      c.t = std::stod(item.substr(0, colon), &used);
    } catch (const std::exception&) {
      throw LoadError("--cmds", 0, item, "time is not a number");
    }
    if (!std::isfinite(c.t) || c.t < 0.0) throw LoadError("--cmds", 0, item, "time must be finite and >= 0");
    if (!out.empty() && c.t < out.back().t) throw LoadError("--cmds", 0, item, "times must not decrease");
    c.cmd = parse_triple(item.substr(colon + 1), "--cmds");
    out.push_back(c);
  }
  if (out.empty()) throw LoadError("--cmds", 0, text, "no commands");
  return out;
}

Scenario flat_scenario() {
  Scenario s;
  s.name = "flat";
  s.description = "flat open ground";
  s.bounds.min = Eigen::Vector2d(-50, -50);
  s.bounds.max = Eigen::Vector2d(50, 50);
  return s;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

namespace rr = rerun;
namespace ent = rerun::entities;
namespace col = rerun::colors;

// One logged sample every this many seconds of simulated time (25 Hz).
constexpr double kWalkLogPeriodS = 0.04;
// The trunk path gets a point every this many seconds.
constexpr double kWalkPathPeriodS = 0.2;

rr::Vec3f v3(const Eigen::Vector3d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())}; }

// What `ptnav walk` shows: the world, the A1's links, series styling (static).
void log_walk_static(rr::RecordingStream* rec, const Scenario& scenario, const physics::Simulation& sim,
                     const std::vector<TimedCommand>& schedule) {
  std::string cmds;
  for (const TimedCommand& c : schedule) cmds += fmt::format("\n* t = {} s: ({}, {}, {})", c.t, c.cmd.x(), c.cmd.y(), c.cmd.z());
  rec->log_static(ent::kAbout, rr::TextDocument(fmt::format(
                                   "# ptnav walk: {}\n\nThe simulated A1 walking on body-frame velocity commands "
                                   "(v_x, v_y, omega):{}\n\nLight blue: the trunk path. Time series: commanded "
                                   "(plots/cmd/vx, vy, wz) vs achieved (*_achieved, body frame) velocities; trunk "
                                   "roll and pitch under plots/attitude.",
                                   scenario.name, cmds)));
  log_scenario_world(rec, scenario);
  log_robot_visuals(rec, sim.model());
  rec->log_static(ent::kRobotHeading, rr::Arrows3D({{0.4f, 0.0f, 0.0f}}).with_origins({{0.0f, 0.0f, 0.08f}})
                                          .with_colors({col::kRobot})
                                          .with_radii({0.015f}));
  rec->log_static(ent::kPlotCmdVx, rr::SeriesLines().with_colors({col::kCmdVx}).with_names({"cmd v_x [m/s]"}));
  rec->log_static(ent::kPlotCmdVy, rr::SeriesLines().with_colors({col::kCmdVy}).with_names({"cmd v_y [m/s]"}));
  rec->log_static(ent::kPlotCmdWz, rr::SeriesLines().with_colors({col::kCmdWz}).with_names({"cmd omega [rad/s]"}));
  rec->log_static(ent::kPlotVelVx, rr::SeriesLines().with_colors({col::kCmdVx}).with_names({"v_x [m/s]"}));
  rec->log_static(ent::kPlotVelVy, rr::SeriesLines().with_colors({col::kCmdVy}).with_names({"v_y [m/s]"}));
  rec->log_static(ent::kPlotVelWz, rr::SeriesLines().with_colors({col::kCmdWz}).with_names({"omega [rad/s]"}));
  rec->log_static(ent::kPlotRoll, rr::SeriesLines().with_colors({col::kRoll}).with_names({"roll [rad]"}));
  rec->log_static(ent::kPlotPitch, rr::SeriesLines().with_colors({col::kPitch}).with_names({"pitch [rad]"}));
}

// One frame of the walk at the simulation's current time.
void log_walk_frame(rr::RecordingStream* rec, const physics::Simulation& sim, std::int64_t step) {
  const physics::RobotState& s = sim.state();
  rec->set_time_sequence(rr::timelines::kStep, step);
  rec->set_time_duration_secs(rr::timelines::kSimTime, s.time);
  rec->log(ent::kRobot, rr::Transform3D(v3(s.p_WB), {static_cast<float>(s.q_WB.x()), static_cast<float>(s.q_WB.y()),
                                                    static_cast<float>(s.q_WB.z()), static_cast<float>(s.q_WB.w())}));
  log_link_poses(rec, link_poses(sim));
  rec->log(ent::kPlotCmdVx, rr::Scalars(s.command.x()));
  rec->log(ent::kPlotCmdVy, rr::Scalars(s.command.y()));
  rec->log(ent::kPlotCmdWz, rr::Scalars(s.command.z()));
  rec->log(ent::kPlotVelVx, rr::Scalars(s.v_B.x()));
  rec->log(ent::kPlotVelVy, rr::Scalars(s.v_B.y()));
  rec->log(ent::kPlotVelWz, rr::Scalars(s.w_B.z()));
  rec->log(ent::kPlotRoll, rr::Scalars(s.roll));
  rec->log(ent::kPlotPitch, rr::Scalars(s.pitch));
}

}  // namespace

void add_walk_command(CLI::App* app, CliContext* ctx) {
  struct Options {
    std::string scenario;
    std::string cmd{"0,0,0"};
    std::string cmds;
    double duration{10.0};
    std::string json;
    std::uint64_t seed{1};
    std::string urdf;
  };
  static Options o;
  static rerun::SinkOptions sinks;
  CLI::App* cmd = app->add_subcommand("walk", "walk the simulated A1 on velocity commands and report what it achieved");
  cmd->add_option("SCENARIO", o.scenario, "scenario file or built-in name (default: flat open ground)");
  cmd->add_option("--cmd", o.cmd, "constant body-frame command VX,VY,WZ [m/s, m/s, rad/s]");
  cmd->add_option("--cmds", o.cmds, "timed commands \"T:VX,VY,WZ;T:...\" (T in s, each holds until the next)");
  cmd->add_option("--duration", o.duration, "simulated time [s]")->check(CLI::PositiveNumber);
  cmd->add_option("--json", o.json, "write the report as JSON to FILE ('-' for stdout)");
  cmd->add_option("--seed", o.seed, "seed of the noise model");
  cmd->add_option("--urdf", o.urdf, "robot URDF (default: assets/a1/a1.urdf)");
  rerun::add_sink_options(cmd, &sinks);
  cmd->callback([ctx] {
    guarded(ctx, [ctx] {
      const AppConfig& config = ctx->config();
      std::vector<TimedCommand> schedule = o.cmds.empty() ? std::vector<TimedCommand>{{0.0, parse_triple(o.cmd, "--cmd")}}
                                                          : parse_schedule(o.cmds);
      if (o.json == "-" && sinks.rrd_path == "-") {
        throw LoadError("--json", 0, "-", "stdout already carries the recording of --rrd -; write the report to a file");
      }
      Scenario scenario = flat_scenario();
      physics::SimPaths paths;
      paths.urdf_file = o.urdf.empty() ? source_path("assets/a1/a1.urdf") : o.urdf;
      if (!o.scenario.empty()) {
        paths.scenario_file = resolve_scenario_path(o.scenario);
        scenario = load_scenario(paths.scenario_file);
      }
      paths.resolve_mesh = scenario_file_resolver(paths.scenario_file);
      // Open the viewer outputs first: a bad --rrd path or a busy port fails before the walk.
      auto session = rerun::RecordingSession::open(sinks, fmt::format("walk {} (seed {})", scenario.name, o.seed));
      physics::Simulation sim(scenario, config.sim, o.seed, paths);
      rr::RecordingStream* rec = session ? &session->rec() : nullptr;
      std::vector<rr::Vec3f> path;
      double next_log_t = 0.0, next_path_t = 0.0;
      if (rec) {
        log_walk_static(rec, scenario, sim, schedule);
        log_walk_frame(rec, sim, 0);
        next_log_t = kWalkLogPeriodS;
      }
      physics::WalkRecorder recorder(0.2 * o.duration);
      const double h = config.sim.physics.step_s;
      const long steps = std::lround(o.duration / h);
      std::size_t next = 0;
      const auto wall0 = std::chrono::steady_clock::now();
      for (long i = 0; i < steps; ++i) {
        while (next < schedule.size() && schedule[next].t <= sim.time() + 0.5 * h) {
          const Eigen::Vector3d& c = schedule[next].cmd;
          if (sim.set_command(c.x(), c.y(), c.z()) == physics::CommandStatus::kClamped) {
            const Eigen::Vector3d& a = sim.state().command;
            spdlog::warn("command ({}, {}, {}) clamped to ({}, {}, {})", c.x(), c.y(), c.z(), a.x(), a.y(), a.z());
          }
          ++next;
        }
        sim.step(h);
        (void)sim.lidar_scan();
        const physics::RobotState& s = sim.state();
        recorder.add(s, terrain_height(scenario, s.p_WB.x(), s.p_WB.y()));
        if (rec && s.time + 0.5 * h >= next_log_t) {
          log_walk_frame(rec, sim, i + 1);
          next_log_t += kWalkLogPeriodS;
          if (s.time + 0.5 * h >= next_path_t || i + 1 == steps) {
            path.push_back(v3(s.p_WB));
            if (path.size() >= 2)
              rec->log(ent::kRobotPath, rr::LineStrips3D({path}).with_colors({col::kRobotPath}).with_radii({0.02f}));
            next_path_t += kWalkPathPeriodS;
          }
        }
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const physics::WalkMetrics& m = recorder.metrics();
      const physics::RobotState& s = sim.state();
      nlohmann::json j;
      j["scenario"] = scenario.name;
      j["duration"] = m.duration;
      j["mean_velocity"] = vec(m.mean_velocity);
      j["commands"] = nlohmann::json::array();
      for (const TimedCommand& c : schedule) j["commands"].push_back({{"t", c.t}, {"cmd", vec(c.cmd)}});
      j["max_roll"] = m.max_roll;
      j["max_pitch"] = m.max_pitch;
      j["max_roll_deg"] = m.max_roll * 180.0 / M_PI;
      j["max_pitch_deg"] = m.max_pitch * 180.0 / M_PI;
      j["min_height"] = m.min_height;
      j["max_height"] = m.max_height;
      j["fallen"] = m.fallen;
      j["distance"] = m.distance;
      j["final_position"] = vec(s.p_WB);
      j["final_yaw"] = s.yaw;
      j["collisions"] = s.collisions;
      j["commands_clamped"] = s.commands_clamped;
      j["commands_rejected"] = s.commands_rejected;
      j["torque_saturations"] = s.torque_saturations;
      j["lidar"] = config.sim.lidar.enabled;
      j["wall_time"] = wall;
      j["real_time_factor"] = wall > 0.0 ? m.duration / wall : 0.0;
      const std::string text = j.dump(2) + "\n";
      if (o.json == "-") {
        std::cout << text;
      } else if (!o.json.empty()) {
        std::ofstream out(o.json);
        if (!out || !(out << text)) {
          spdlog::error("{}: cannot write the report", o.json);
          return static_cast<int>(kExitIoError);
        }
      }
      spdlog::info("walk: {:.1f} s, mean v = ({:.3f}, {:.3f}, {:.3f}), max roll {:.1f} deg, pitch {:.1f} deg, {}fallen, {:.2f} m, {:.1f}x real time",
                   m.duration, m.mean_velocity.x(), m.mean_velocity.y(), m.mean_velocity.z(), j["max_roll_deg"].get<double>(),
                   j["max_pitch_deg"].get<double>(), m.fallen ? "" : "not ", m.distance, j["real_time_factor"].get<double>());
      if (rec) {
        rec->log(ent::kLog, rr::TextLog(fmt::format("walk: {:.1f} s, mean v = ({:.3f}, {:.3f}, {:.3f}), max roll {:.1f} deg, "
                                                    "pitch {:.1f} deg, {}fallen, {:.2f} m",
                                                    m.duration, m.mean_velocity.x(), m.mean_velocity.y(), m.mean_velocity.z(),
                                                    j["max_roll_deg"].get<double>(), j["max_pitch_deg"].get<double>(),
                                                    m.fallen ? "" : "not ", m.distance),
                                        m.fallen ? "WARN" : "INFO"));
      }
      if (session) session->finish();
      return static_cast<int>(m.fallen ? kExitRobotFault : kExitOk);
    });
  });
}

}  // namespace ptnav::app
