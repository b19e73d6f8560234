#include "app/backends/sim/sim_backend.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/config/asset_paths.hpp"
#include "physics/mesh_io.hpp"

namespace ptnav::app {

SimBackend::SimBackend(const Scenario& scenario, const std::string& scenario_file, const physics::SimParams& params,
                       std::uint64_t seed) {
  physics::SimPaths paths;
  paths.urdf_file = source_path("assets/a1/a1.urdf");
  paths.scenario_file = scenario_file;
  paths.resolve_mesh = scenario_file_resolver(scenario_file);
  sim_ = std::make_unique<physics::Simulation>(scenario, params, seed, paths);
  lidar_ = params.lidar.enabled;
  obstacles_ = scenario.obstacles;
  obstacle_handles_ = sim_->obstacle_handles();
  state_.foot_contacts.assign(4, false);
  refresh();
}

BackendCapabilities SimBackend::capabilities() const { return BackendCapabilities{lidar_, true, true, true, "sim-a1"}; }

int SimBackend::set_obstacles(const std::vector<Obstacle>& obstacles, const std::vector<std::string>& ids) {
  if (obstacles.size() != ids.size())
    throw std::invalid_argument(fmt::format("SimBackend::set_obstacles: {} obstacles but {} ids", obstacles.size(), ids.size()));
  // The first call names the obstacles the world was built with.
  if (obstacle_ids_.empty() && !obstacles_.empty()) {
    if (ids.size() != obstacles_.size())
      throw std::invalid_argument(fmt::format("SimBackend::set_obstacles: the first call names the {} obstacles of the "
                                              "scenario, got {}", obstacles_.size(), ids.size()));
    obstacle_ids_ = ids;
  }
  std::map<std::string, std::size_t> now;  // id -> index in obstacles_
  for (std::size_t i = 0; i < obstacle_ids_.size(); ++i) now[obstacle_ids_[i]] = i;
  std::vector<int> handles(ids.size(), -1);
  int changed = 0;
  // kept (moved or rebuilt) and new ones
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const auto it = now.find(ids[i]);
    if (it == now.end()) {
      handles[i] = sim_->add_obstacle(obstacles[i]);
      ++changed;
      continue;
    }
    const std::size_t j = it->second;
    now.erase(it);
    handles[i] = obstacle_handles_[j];
    const Obstacle& before = obstacles_[j];
    if (before == obstacles[i]) continue;
    ++changed;
    // Only the placement changed: move the body; otherwise rebuild it.
    const bool same_shape = before.index() == obstacles[i].index() && std::visit([&](const auto& a) {
      using T = std::decay_t<decltype(a)>;
      const T& b = std::get<T>(obstacles[i]);
      if constexpr (std::is_same_v<T, BoxObstacle>) return a.size == b.size;
      else if constexpr (std::is_same_v<T, CylinderObstacle>) return a.radius == b.radius && a.height == b.height;
      else return a.file == b.file && a.scale == b.scale;
    }, before);
    if (same_shape) {
      sim_->move_obstacle(handles[i], obstacles[i]);
    } else {
      sim_->remove_obstacle(handles[i]);
      handles[i] = sim_->add_obstacle(obstacles[i]);
    }
  }
  // ids no longer listed
  for (const auto& [id, j] : now) {
    sim_->remove_obstacle(obstacle_handles_[j]);
    ++changed;
  }
  obstacles_ = obstacles;
  obstacle_ids_ = ids;
  obstacle_handles_ = std::move(handles);
  return changed;
}


void SimBackend::send(const VelocityCommand& c) {
  wanted_ = c;
  apply_command();
}

void SimBackend::apply_command() {
  const GateLevel g = gate_ ? gate_->get() : GateLevel::kWalk;
  const VelocityCommand c = g != GateLevel::kWalk ? VelocityCommand{} : wanted_;
  (void)sim_->set_command(c.v_x, c.v_y, c.omega);
  std::lock_guard lock(health_m_);
  applied_ = c;
  if (g >= GateLevel::kStop) {
    const std::int64_t stop = gate_->stop_epoch_us.load();
    if (stop != stop_seen_) {  // the first zero command under this stop
      stop_seen_ = stop;
      first_zero_epoch_us_ = epoch_us_now();
    }
  }
}

void SimBackend::advance(double dt_s) {
  if (gate_) apply_command();  // the gate as it is now, before the physics step
  sim_->step(dt_s);
  refresh();
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(health_m_);
  const double t = std::chrono::duration<double>(now - t0_).count();
  if (last_advance_ != std::chrono::steady_clock::time_point{})
    advances_.emplace_back(t, std::abs(std::chrono::duration<double>(now - last_advance_).count() - dt_s));
  while (!advances_.empty() && advances_.front().first < t - 2.0) advances_.pop_front();
  last_advance_ = now;
  trotting_ = sim_->state().trotting;
}

void SimBackend::set_operator_gate(std::shared_ptr<OperatorGate> gate) { gate_ = std::move(gate); }

LinkHealth SimBackend::link_health() const {
  LinkHealth h;
  h.backend = "sim-a1";
  std::lock_guard lock(health_m_);
  const auto now = std::chrono::steady_clock::now();
  const double t = std::chrono::duration<double>(now - t0_).count();
  std::vector<double> jitter;
  for (const auto& [at, j] : advances_) {
    if (at >= t - 1.0) {
      h.state_rate_hz += 1.0;
      jitter.push_back(j);
    }
  }
  if (last_advance_ != std::chrono::steady_clock::time_point{})
    h.state_age_ms = std::chrono::duration<double, std::milli>(now - last_advance_).count();
  std::sort(jitter.begin(), jitter.end());
  if (!jitter.empty()) {
    h.send_jitter_p50_ms = jitter[jitter.size() / 2] * 1e3;
    h.send_jitter_p99_ms = jitter[std::min(jitter.size() - 1, jitter.size() * 99 / 100)] * 1e3;
  }
  h.mode_sent = applied_ == VelocityCommand{} ? 1 : 2;
  h.mode_reported = trotting_ ? 2 : 1;
  h.gait = trotting_ ? 1 : 0;
  h.walking_allowed = !gate_ || gate_->get() == GateLevel::kWalk;
  h.first_zero_after_stop_epoch_us = first_zero_epoch_us_;
  h.commanded_vx = applied_.v_x;
  h.commanded_vy = applied_.v_y;
  h.commanded_yaw_speed = applied_.omega;
  return h;
}

void SimBackend::refresh() {
  const physics::RobotState& s = sim_->state();
  state_.time = s.time;
  state_.p_WB = s.p_WB;
  state_.R_WB = s.q_WB;
  state_.v_WB_W = s.v_WB;
  state_.w_WB_W = s.w_WB;
  for (std::size_t i = 0; i < 4; ++i) state_.foot_contacts[i] = s.foot_contact[i];
  state_.obstacle_contacts = s.obstacle_contact ? 1 : 0;
  state_.collision_events = s.collisions;
  state_.fallen = s.fallen;
  if (auto scan = sim_->lidar_scan()) state_.scan = std::move(*scan);  // sequence: the revolution's number (from 1)
}

std::unique_ptr<RobotBackend> make_sim_backend(const Scenario& scenario, const std::string& scenario_file,
                                               const AppConfig& config, std::uint64_t seed) {
  return std::make_unique<SimBackend>(scenario, scenario_file, config.sim, seed);
}

std::vector<LinkPose> SimBackend::link_poses() const { return app::link_poses(*sim_); }

std::vector<LinkPose> link_poses(const physics::Simulation& sim) {
  const physics::RobotModel& model = sim.model();
  const std::vector<Eigen::Isometry3d> X = sim.link_transforms();
  std::vector<LinkPose> out;
  for (std::size_t i = 0; i < model.links.size() && i < X.size(); ++i) {
    LinkPose l;
    l.name = model.links[i].name;
    l.p_W = X[i].translation();
    l.R_W = Eigen::Quaterniond(X[i].rotation());
    out.push_back(l);
  }
  return out;
}

std::vector<FootprintDisc> mesh_footprints(const Scenario& scenario, const std::string& scenario_file) {
  std::vector<FootprintDisc> out;
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i) {
    const auto* m = std::get_if<MeshObstacle>(&scenario.obstacles[i]);
    if (!m) continue;
    FootprintDisc d;
    d.center = m->position.head<2>();
    try {
      const std::string field = "obstacles[" + std::to_string(i) + "].mesh.file";
      const TriangleMesh mesh = physics::load_mesh(resolve_scenario_file(m->file, scenario_file, field), field);
      double r = 0.0;
      for (const Eigen::Vector3d& v : mesh.vertices) {
        if (m->position.z() + m->scale * v.z() > 0.6) continue;  // above the body: cannot be hit
        r = std::max(r, m->scale * std::hypot(v.x(), v.y()));
      }
      d.radius = r;
    } catch (const std::exception& e) {
      spdlog::debug("mesh footprint of '{}' unknown: {}", m->file, e.what());
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace ptnav::app
