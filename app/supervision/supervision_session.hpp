#pragma once
// Tele-supervision of one run over the control channel (app/net/PROTOCOL.md, "Supervising a
// robot"): the operator rules (operator_supervisor.hpp) behind the ops estop, reset_stop, arm,
// disarm, heartbeat, lease_take, lease_release, and the telemetry pushed to every page at 10 Hz
// (link health, robot mode, gait, attitude, foot forces, commanded vs measured velocity).
//
// Threads: handle() runs on the channel's threads (any number at once), the observer on the
// navigator's control thread, and the session's own watchdog thread (50 Hz: heartbeat timeout,
// telemetry). Every change of the rules is written into the backend's gate at once, so an e-stop
// reaches the robot command on the backend's next command cycle, not the navigator's next tick.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/backends/backend.hpp"
#include "app/nav/nav_viewer.hpp"
#include "app/net/control_channel.hpp"
#include "app/supervision/operator_supervisor.hpp"

namespace ptnav::app::supervision {

// The ops this session answers.
bool is_supervision_op(std::string_view op);
// Their names (to register them with ControlChannel::add_op).
std::vector<std::string> supervision_ops();

class SupervisionSession final {
 public:
  // `backend` must offer Supervisable (sim and a1 do) and outlive the session; `broadcast` pushes
  // one event to every page. Starts the watchdog thread.
  SupervisionSession(const OperatorParams& params, RobotBackend* backend,
                     std::function<void(nlohmann::json)> broadcast);
  ~SupervisionSession();
  SupervisionSession(const SupervisionSession&) = delete;
  SupervisionSession& operator=(const SupervisionSession&) = delete;

  // Answers one message of ours (a JSON object with "v": 1 and "op"); nullopt when the op is not
  // a supervision op (the channel tries its other handlers).
  std::optional<net::ControlReply> handle(const nlohmann::json& message);
  // Registers the supervision ops on `channel` (which must not outlive the session's use: the run
  // destroys the channel first). They are OpLane::kConcurrent: an e-stop, a heartbeat or an arm is
  // answered at once on its connection's thread, never after an edit or a save still running.
  void add_ops_to(net::ControlChannel& channel);
  // Feeds the robot's telemetry from the run (pass to the navigator as an observer).
  std::unique_ptr<NavViewer> make_observer();
  // The rules now, as pushed to pages ({"type": "supervision", …}).
  nlohmann::json status_json() const;
  // One telemetry message ({"type": "telemetry", …}).
  nlohmann::json telemetry_json() const;
  // Stops the watchdog and the pushes (before the channel goes); handle() still answers. Idempotent.
  void shutdown();
  // What the gate says now.
  GateLevel gate_level() const { return gate_->get(); }

  struct Robot;  // the newest frame's values (in the .cpp)

 private:
  double now() const;
  void publish_locked();  // writes the gate and pushes the rules when they changed (mutex_ held)
  void watchdog();

  std::shared_ptr<OperatorGate> gate_;
  Supervisable* backend_;
  std::function<void(nlohmann::json)> broadcast_;
  std::chrono::steady_clock::time_point t0_{std::chrono::steady_clock::now()};

  mutable std::mutex mutex_;  // guards the supervisor and the robot values
  OperatorSupervisor supervisor_;
  std::int64_t published_generation_{-1};
  std::shared_ptr<Robot> robot_;

  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace ptnav::app::supervision
