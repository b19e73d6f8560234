// `ptnav walk [SCENARIO] --cmd VX,VY,WZ | --cmds "T:VX,VY,WZ;..." --duration S [--json FILE]`:
// walks the simulated A1 (physics/simulation.hpp) on constant or timed body-frame commands and
// reports what it achieved (mean body velocity over the last 80 % of the run, tilt, falls, ...).
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/cli.hpp"
#include "app/scenario_io.hpp"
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
  CLI::App* cmd = app->add_subcommand("walk", "walk the simulated A1 on velocity commands and report what it achieved");
  cmd->add_option("SCENARIO", o.scenario, "scenario file or built-in name (default: flat open ground)");
  cmd->add_option("--cmd", o.cmd, "constant body-frame command VX,VY,WZ [m/s, m/s, rad/s]");
  cmd->add_option("--cmds", o.cmds, "timed commands \"T:VX,VY,WZ;T:...\" (T in s, each holds until the next)");
  cmd->add_option("--duration", o.duration, "simulated time [s]")->check(CLI::PositiveNumber);
  cmd->add_option("--json", o.json, "write the report as JSON to FILE ('-' for stdout)");
  cmd->add_option("--seed", o.seed, "seed of the noise model");
  cmd->add_option("--urdf", o.urdf, "robot URDF (default: assets/a1/a1.urdf)");
  cmd->callback([ctx] {
    guarded(ctx, [ctx] {
      const AppConfig& config = ctx->config();
      std::vector<TimedCommand> schedule = o.cmds.empty() ? std::vector<TimedCommand>{{0.0, parse_triple(o.cmd, "--cmd")}}
                                                          : parse_schedule(o.cmds);
      Scenario scenario = flat_scenario();
      physics::SimPaths paths;
      paths.source_root = PTNAV_SOURCE_DIR;
      paths.urdf_file = o.urdf.empty() ? std::string(PTNAV_SOURCE_DIR) + "/assets/a1/a1.urdf" : o.urdf;
      if (!o.scenario.empty()) {
        paths.scenario_file = resolve_scenario_path(o.scenario);
        scenario = load_scenario(paths.scenario_file);
      }
      physics::Simulation sim(scenario, config.sim, o.seed, paths);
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
      return static_cast<int>(m.fallen ? kExitRobotFault : kExitOk);
    });
  });
}

}  // namespace ptnav::app
