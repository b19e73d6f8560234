#pragma once
// The simulated A1 (physics::Simulation, Bullet) as a RobotBackend: ground-truth state, foot
// contacts, robot–obstacle contacts, `fallen`, LiDAR sweeps; commands clamped by the simulation.
#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/config/app_config.hpp"
#include "app/backends/backend.hpp"
#include "core/navigation/clearance.hpp"
#include "physics/simulation.hpp"

namespace ptnav::app {

class SimBackend final : public RobotBackend, public ArticulatedRobot, public EditableWorld, public Supervisable {
 public:
  // Builds the world of `scenario` (loaded from `scenario_file`) with the A1 at its start.
  SimBackend(const Scenario& scenario, const std::string& scenario_file, const physics::SimParams& params,
             std::uint64_t seed);
  BackendCapabilities capabilities() const override;
  const BackendState& state() const override { return state_; }
  void send(const VelocityCommand& command) override;
  void advance(double dt_s) override;
  const ArticulatedRobot* articulated() const override { return this; }
  std::vector<LinkPose> link_poses() const override;
  const physics::RobotModel& robot_model() const override { return sim_->model(); }
  EditableWorld* editable_world() override { return this; }
  int set_obstacles(const std::vector<Obstacle>& obstacles, const std::vector<std::string>& ids) override;
  // The simulation.
  const physics::Simulation& simulation() const { return *sim_; }
  // Supervisable: send() and every advance() read the gate; held, the simulated robot gets a zero
  // command before the next physics step.
  Supervisable* supervisable() override { return this; }
  void set_operator_gate(std::shared_ptr<OperatorGate> gate) override;
  LinkHealth link_health() const override;

 private:
  void refresh();
  void apply_command();  // the navigator's command through the gate, to the simulation
  std::unique_ptr<physics::Simulation> sim_;
  bool lidar_{false};
  std::vector<Obstacle> obstacles_;  // the world's obstacles now (set_obstacles)
  std::vector<std::string> obstacle_ids_;  // their ids ("" until the first set_obstacles)
  std::vector<int> obstacle_handles_;      // their physics::Simulation handles
  BackendState state_;

  std::shared_ptr<OperatorGate> gate_;          // null: no operator
  VelocityCommand wanted_;                      // the navigator's newest command
  mutable std::mutex health_m_;                 // guards what link_health() reads
  std::int64_t stop_seen_{0};                   // the gate stop the zero command was stamped for
  std::int64_t first_zero_epoch_us_{0};
  VelocityCommand applied_;                     // what the simulation walks on
  bool trotting_{false};
  std::chrono::steady_clock::time_point last_advance_{};
  std::deque<std::pair<double, double>> advances_;  // (wall time [s], |period - dt| [s]) of the last ~2 s
  std::chrono::steady_clock::time_point t0_{std::chrono::steady_clock::now()};
};

// Makes the sim backend for `ptnav run`.
std::unique_ptr<RobotBackend> make_sim_backend(const Scenario& scenario, const std::string& scenario_file,
                                               const AppConfig& config, std::uint64_t seed);

// The link poses of a simulated robot in W (its model's links, in model order).
std::vector<LinkPose> link_poses(const physics::Simulation& sim);

// Footprint discs of the scenario's mesh obstacles (vertices below 0.6 m, i.e. what the body can
// hit; scaled, rotated, placed), in scenario order; meshes that fail to load get radius 0.
std::vector<FootprintDisc> mesh_footprints(const Scenario& scenario, const std::string& scenario_file);

}  // namespace ptnav::app
