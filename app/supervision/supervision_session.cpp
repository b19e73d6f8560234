#include "app/supervision/supervision_session.hpp"

#include <array>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace ptnav::app::supervision {

struct SupervisionSession::Robot {
  bool valid{false};
  std::chrono::steady_clock::time_point at{};  // when the frame arrived (wall)
  double t{0.0};                               // run time of the frame [s]
  double roll{0.0}, pitch{0.0}, yaw{0.0};      // [rad]
  std::array<double, 3> measured{};            // v_x, v_y in B [m/s], yaw rate [rad/s]
  std::array<double, 3> commanded{};           // the navigator's command (before the gate) [m/s, rad/s]
  std::array<double, 2> position{};            // (x, y) in W [m]
  std::array<bool, 4> contacts{};              // FR, FL, RR, RL
  std::string fault;
};

namespace {

using json = nlohmann::json;

const std::set<std::string, std::less<>> kOps{"estop", "reset_stop", "arm", "disarm", "heartbeat", "lease_take",
                                              "lease_release"};

// The NavViewer that copies the newest frame's robot values into the session.
class Observer final : public NavViewer {
 public:
  Observer(std::mutex* m, std::shared_ptr<SupervisionSession::Robot> robot) : m_(m), robot_(std::move(robot)) {}
  void begin(const Scenario&) override {}
  void frame(const NavFrame& f) override {
    if (f.state == nullptr) return;
    const BackendState& s = *f.state;
    const Eigen::Matrix3d R = s.R_WB.toRotationMatrix();
    const Eigen::Vector3d v_B = R.transpose() * s.v_WB_W;
    std::lock_guard lock(*m_);
    SupervisionSession::Robot& r = *robot_;
    r.valid = true;
    r.at = std::chrono::steady_clock::now();
    r.t = f.t;
    r.roll = std::atan2(R(2, 1), R(2, 2));
    r.pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    r.yaw = std::atan2(R(1, 0), R(0, 0));
    r.measured = {v_B.x(), v_B.y(), s.w_WB_W.z()};
    r.commanded = {f.command.v_x, f.command.v_y, f.command.omega};
    r.position = {s.p_WB.x(), s.p_WB.y()};
    for (std::size_t i = 0; i < 4 && i < s.foot_contacts.size(); ++i) r.contacts[i] = s.foot_contacts[i];
    r.fault = s.fault;
  }
  void plan(double, const HighLevelResult&) override {}
  void map(double, const HighLevelResult&) override {}
  void event(double, const std::string&, const std::string&) override {}
  void finish() override {}

 private:
  std::mutex* m_;
  std::shared_ptr<SupervisionSession::Robot> robot_;
};

net::ControlReply answer(int status, json body) {
  net::ControlReply r;
  r.http_status = status;
  r.answer = std::move(body);
  return r;
}
net::ControlReply refused(int status, const std::string& error) {
  return answer(status, json{{"ok", false}, {"error", error}});
}

// The fields each op takes besides v, op and req.
std::set<std::string, std::less<>> fields_of(std::string_view op) {
  if (op == "estop") return {"level", "lease", "t_page_ms"};
  if (op == "lease_take") return {"page", "force"};
  return {"lease"};
}

}  // namespace

bool is_supervision_op(std::string_view op) { return kOps.count(op) > 0; }

std::vector<std::string> supervision_ops() { return {kOps.begin(), kOps.end()}; }

SupervisionSession::SupervisionSession(const OperatorParams& params, RobotBackend* backend,
                                       std::function<void(nlohmann::json)> broadcast)
    : gate_(std::make_shared<OperatorGate>()),
      backend_(backend != nullptr ? backend->supervisable() : nullptr),
      broadcast_(std::move(broadcast)),
      supervisor_(params, 0.0),
      robot_(std::make_shared<Robot>()) {
  if (backend_ == nullptr)
    throw std::invalid_argument(fmt::format("supervision: backend '{}' cannot be supervised (use sim or a1)",
                                            backend ? backend->capabilities().name : "none"));
  gate_->set(supervisor_.gate());
  backend_->set_operator_gate(gate_);
  published_generation_ = supervisor_.state().generation;
  thread_ = std::thread([this] { watchdog(); });
}

SupervisionSession::~SupervisionSession() { shutdown(); }

void SupervisionSession::shutdown() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  broadcast_ = nullptr;
}

double SupervisionSession::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void SupervisionSession::add_ops_to(net::ControlChannel& channel) {
  for (const std::string& name : supervision_ops())
    channel.add_op(name, [this](const json& m) { return handle(m).value(); }, net::OpLane::kConcurrent);
}

std::unique_ptr<NavViewer> SupervisionSession::make_observer() { return std::make_unique<Observer>(&mutex_, robot_); }

void SupervisionSession::publish_locked() {
  // the gate first (the robot's command path reads it), then the pages
  const OperatorState& s = supervisor_.state();
  if (s.generation == published_generation_) return;
  gate_->set(supervisor_.gate());
  published_generation_ = s.generation;
  if (broadcast_) broadcast_(status_json());
}

json SupervisionSession::status_json() const {
  const OperatorState& s = supervisor_.state();
  const double t = now();
  json lease{{"held", !s.holder.empty()}, {"page", s.holder}, {"stale", s.stale}};
  lease["heartbeat_age_ms"] = s.holder.empty() ? json(nullptr) : json(std::round((t - s.last_heartbeat_t) * 1e3));
  return json{{"v", net::kProtocolVersion},
              {"type", "supervision"},
              {"gate", std::string(gate_name(supervisor_.gate()))},
              {"armed", s.armed},
              {"stop", s.stop == GateLevel::kWalk ? "none" : std::string(gate_name(s.stop))},
              {"stop_cause", s.stop_cause},
              {"lease", lease},
              {"heartbeat_period_s", supervisor_.params().heartbeat_period_s},
              {"heartbeat_timeout_s", supervisor_.params().heartbeat_timeout_s},
              {"resets", s.resets}};
}

json SupervisionSession::telemetry_json() const {
  const LinkHealth h = backend_->link_health();
  json link{{"backend", h.backend},
            {"state_rate_hz", h.state_rate_hz},
            {"state_age_ms", h.state_age_ms < 0 ? json(nullptr) : json(h.state_age_ms)},
            {"rejected_crc", h.rejected_crc},
            {"rejected_length", h.rejected_length},
            {"rejected_level_flag", h.rejected_level},
            {"lost_cycles", h.lost_cycles},
            {"send_jitter_p50_ms", h.send_jitter_p50_ms},
            {"send_jitter_p99_ms", h.send_jitter_p99_ms},
            {"stops", h.stops},
            {"walking_allowed", h.walking_allowed},
            {"first_zero_after_stop_epoch_ms",
             h.first_zero_after_stop_epoch_us > 0 ? json(static_cast<double>(h.first_zero_after_stop_epoch_us) / 1e3)
                                                  : json(nullptr)}};
  json robot{{"mode_sent", h.mode_sent},
             {"mode_reported", h.mode_reported},
             {"gait", h.gait},
             {"foot_force", h.foot_force ? json(*h.foot_force) : json(nullptr)},
             {"sent", {h.commanded_vx, h.commanded_vy, h.commanded_yaw_speed}}};
  std::lock_guard lock(mutex_);
  const Robot& r = *robot_;
  if (r.valid) {
    robot["age_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r.at).count();
    robot["t"] = r.t;
    robot["roll"] = r.roll;
    robot["pitch"] = r.pitch;
    robot["yaw"] = r.yaw;
    robot["commanded"] = r.commanded;
    robot["measured"] = r.measured;
    robot["position"] = r.position;
    robot["foot_contacts"] = r.contacts;
    robot["fault"] = r.fault;
  } else {
    robot["age_ms"] = nullptr;  // no frame yet: the page shows every value STALE
  }
  json out{{"v", net::kProtocolVersion}, {"type", "telemetry"}, {"link", link}, {"robot", robot},
           {"server_epoch_ms", static_cast<double>(epoch_us_now()) / 1e3}};
  out["supervision"] = status_json();
  return out;
}

void SupervisionSession::watchdog() {
  // 50 Hz: the heartbeat timeout is seen within 20 ms; telemetry every fifth pass (10 Hz)
  int pass = 0;
  auto next = std::chrono::steady_clock::now();
  while (running_) {
    {
      std::lock_guard lock(mutex_);
      if (supervisor_.tick(now())) {
        spdlog::warn("supervision: {}", supervisor_.state().stop_cause);
      }
      publish_locked();
    }
    if (++pass % 5 == 0) {
      const nlohmann::json t = telemetry_json();
      std::lock_guard lock(mutex_);
      if (broadcast_) broadcast_(t);
    }
    next += std::chrono::milliseconds(20);
    std::this_thread::sleep_until(next);
  }
}

std::optional<net::ControlReply> SupervisionSession::handle(const json& m) {
  if (!m.is_object() || !m.contains("op") || !m["op"].is_string()) return std::nullopt;
  const std::string op = m["op"].get<std::string>();
  if (!is_supervision_op(op)) return std::nullopt;

  // the message's fields
  const std::set<std::string, std::less<>> allowed = fields_of(op);
  for (const auto& [k, v] : m.items()) {
    if (k == "v" || k == "op" || k == "req") continue;
    if (!allowed.count(k)) return refused(400, fmt::format("{}: not a field of op '{}'", k, op));
  }
  if (!m.contains("v") || m["v"] != net::kProtocolVersion)
    return refused(400, fmt::format("v: must be {}", net::kProtocolVersion));
  auto string_field = [&](const char* k, bool required, std::string* out) -> std::optional<std::string> {
    if (!m.contains(k)) return required ? std::optional<std::string>(fmt::format("{}: missing", k)) : std::nullopt;
    if (!m[k].is_string()) return fmt::format("{}: must be a string", k);
    *out = m[k].get<std::string>();
    return std::nullopt;
  };
  std::string lease, page, level = "stop";
  if (op == "lease_take") {
    if (auto e = string_field("page", true, &page)) return refused(400, *e);
    if (m.contains("force") && !m["force"].is_boolean()) return refused(400, "force: must be true or false");
  } else if (op == "estop") {
    if (auto e = string_field("lease", false, &lease)) return refused(400, *e);
    if (auto e = string_field("level", false, &level)) return refused(400, *e);
    if (level != "stop" && level != "settle") return refused(400, fmt::format("level: '{}' is not stop or settle", level));
    if (m.contains("t_page_ms") && !(m["t_page_ms"].is_number() && std::isfinite(m["t_page_ms"].get<double>())))
      return refused(400, "t_page_ms: must be a finite number");
  } else {
    if (auto e = string_field("lease", true, &lease)) return refused(400, *e);
  }

  // apply it (the gate is written before the answer goes out)
  std::lock_guard lock(mutex_);
  const double t = now();
  OperatorResult r;
  if (op == "estop") {
    r = supervisor_.estop(t, level == "settle" ? GateLevel::kSettle : GateLevel::kStop,
                          fmt::format("e-stop from {}", lease.empty() ? std::string("a watching page")
                                                                      : std::string("the controlling page")));
  } else if (op == "lease_take") {
    r = supervisor_.lease_take(t, page, m.value("force", false));
  } else if (op == "lease_release") {
    r = supervisor_.lease_release(t, lease);
  } else if (op == "heartbeat") {
    r = supervisor_.heartbeat(t, lease);
  } else if (op == "arm") {
    r = supervisor_.arm(t, lease);
  } else if (op == "disarm") {
    r = supervisor_.disarm(t, lease);
  } else if (op == "reset_stop") {
    r = supervisor_.reset_stop(t, lease);
  }
  publish_locked();
  // after the gate reads stand: the backend clears its own latched stops too (in this order, so
  // that it never sees the reset while the gate still says stop)
  if (op == "reset_stop" && r.ok()) gate_->reset_seq.fetch_add(1, std::memory_order_acq_rel);
  if (!r.ok()) return refused(r.status == OperatorStatus::kNoLease ? 403 : 409, r.error);
  json body{{"ok", true}, {"gate", std::string(gate_name(supervisor_.gate()))}};
  if (!r.lease.empty()) body["lease"] = r.lease;
  if (op == "heartbeat") body["server_epoch_ms"] = static_cast<double>(epoch_us_now()) / 1e3;  // when it counted
  if (op == "estop") {
    body["server_epoch_ms"] = static_cast<double>(gate_->stop_epoch_us.load()) / 1e3;
    if (m.contains("t_page_ms")) body["t_page_ms"] = m["t_page_ms"];
  }
  return answer(200, body);
}

}  // namespace ptnav::app::supervision
