#include "app/backends/a1/a1_backend.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace ptnav::app::a1 {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFootContactCounts = 20;  // raw footForce above this counts as contact (motion_imitation's threshold)

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

Eigen::Quaterniond imu_quaternion(const Imu& imu) {
  Eigen::Quaterniond q(imu.quaternion[0], imu.quaternion[1], imu.quaternion[2], imu.quaternion[3]);
  if (!(q.norm() > 0.5 && q.norm() < 2.0)) {  // not a rotation: fall back to the rpy angles
    q = Eigen::AngleAxisd(imu.rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(imu.rpy[1], Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(imu.rpy[0], Eigen::Vector3d::UnitX());
  }
  return q.normalized();
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}
double roll_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.x() + q.y() * q.z()), 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y()));
}
double pitch_of(const Eigen::Quaterniond& q) {
  return std::asin(std::clamp(2.0 * (q.w() * q.y() - q.z() * q.x()), -1.0, 1.0));
}

}  // namespace

A1Backend::A1Backend(const Scenario& scenario, const A1LinkParams& params, const A1BackendOptions& options)
    : params_(params),
      options_(options),
      start_(scenario.robot.start),
      robot_(parse_endpoint(options.address, "--a1-address")),
      socket_(std::make_unique<UdpSocket>("0.0.0.0", options.local_port)),
      t0_(Clock::now()),
      supervisor_(params, 0.0) {
  if (!(params.rate_hz > 0)) throw std::invalid_argument(fmt::format("a1.rate_hz {}: must be positive", params.rate_hz));
  shared_.foot_contacts.assign(4, false);
  shared_.p_WB = Eigen::Vector3d(start_.x(), start_.y(), 0.3);
  shared_.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(start_.z(), Eigen::Vector3d::UnitZ()));
  send_periods_.reserve(1 << 16);
  spdlog::info("a1: UDP {} -> {} at {:.0f} Hz; waiting for HighState", socket_->local_port(), robot_.text(),
               params.rate_hz);
  io_ = std::thread([this] { io_loop(); });
  // wait for the first valid state (or the connect timeout: the supervisor latches link lost)
  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (aligned_ || (supervisor_.status().latched & kStopLinkLost)) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  advance(0.0);
  if (state_.fault.empty())
    spdlog::info("a1: HighState {} B from {}; odometry aligned to the scenario start ({:.2f}, {:.2f}, {:.2f} rad)",
                 link_stats().layout, robot_.text(), start_.x(), start_.y(), start_.z());
}

A1Backend::~A1Backend() {
  running_ = false;
  if (io_.joinable()) io_.join();
  const A1LinkStats s = link_stats();
  spdlog::info("a1: link closed: {} HighState ok, rejected {} length / {} levelFlag / {} crc, {} lost cycles, "
               "{} HighCmd sent, send period p50 {:.3f} ms p99 {:.3f} ms (jitter p50 {:.3f} ms, p99 {:.3f} ms)",
               s.states_ok, s.rejected_length, s.rejected_level, s.rejected_crc, s.lost_cycles, s.commands_sent,
               s.send_period_p50_ms, s.send_period_p99_ms, s.send_jitter_p50_ms, s.send_jitter_p99_ms);
}

BackendCapabilities A1Backend::capabilities() const {
  BackendCapabilities c;
  c.has_lidar = false;
  c.has_ground_truth_map = false;
  c.simulated = false;
  c.has_contacts = false;
  c.name = "a1-udp";
  return c;
}

double A1Backend::now() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

void A1Backend::send(const VelocityCommand& command) {
  const double t = now();
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_.set_command(t, command);
}

void A1Backend::stop() { send(VelocityCommand{}); }

void A1Backend::advance(double dt_s) {
  // a live robot: time passes on its own; wait out what the caller asked for
  const double until = last_advance_t_ + std::max(0.0, dt_s);
  while (now() < until) std::this_thread::sleep_for(std::chrono::microseconds(200));
  const double t = now();
  last_advance_t_ = t;
  std::lock_guard<std::mutex> lock(mutex_);
  state_ = shared_;
  state_.time = t;
  // faults that end a run: link lost, protocol mismatch, tilt always; any latched stop when no
  // operator page can reset it
  const std::uint32_t latched = supervisor_.status().latched;
  const std::uint32_t severe = latched & (kStopLinkLost | kStopMismatch | kStopTilt);
  if (severe) {
    state_.fault = describe_stops(latched, params_);
  } else if (options_.auto_arm && !gate_ && latched &&
             !(latched == kStopStateTimeout && t - supervisor_.status().last_state_t > params_.state_timeout_s)) {
    // (a silence alone waits for link loss or the state's return; held at zero meanwhile)
    state_.fault = describe_stops(latched, params_) + " (latched; no supervision page to reset it)";
  } else {
    state_.fault.clear();
  }
}

void A1Backend::arm() {
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_.arm(now());
}
void A1Backend::disarm() {
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_.disarm(now());
}
void A1Backend::estop(EstopLevel level) {
  std::lock_guard<std::mutex> lock(mutex_);
  supervisor_.estop(now(), level);
}
bool A1Backend::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  return supervisor_.reset(now());
}

void A1Backend::handle_state(double t, const HighState& s, StateLayout layout) {
  const Eigen::Quaterniond q_OB = imu_quaternion(s.imu);
  const Eigen::Vector2d p_O(s.position[0], s.position[1]);
  if (!aligned_) {
    odom_p0_ = p_O;
    odom_yaw0_ = yaw_of(q_OB);
    aligned_ = true;
  }
  // X_WO: rotate the odometry about z so that the first pose lands on the scenario's start
  const Eigen::Rotation2Dd R_WO(start_.z() - odom_yaw0_);
  const Eigen::Quaterniond q_WO(Eigen::AngleAxisd(start_.z() - odom_yaw0_, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector2d p_W = start_.head<2>() + R_WO * (p_O - odom_p0_);
  shared_.p_WB = Eigen::Vector3d(p_W.x(), p_W.y(), s.body_height > 0.05f ? s.body_height : 0.3);
  shared_.R_WB = (q_WO * q_OB).normalized();
  shared_.v_WB_W = shared_.R_WB * Eigen::Vector3d(s.velocity[0], s.velocity[1], 0.0);
  shared_.v_WB_W.z() = 0.0;
  shared_.w_WB_W = Eigen::Vector3d(0.0, 0.0, s.yaw_speed);
  for (std::size_t i = 0; i < 4; ++i) shared_.foot_contacts[i] = s.foot_force[i] > kFootContactCounts;
  stats_.layout = layout == StateLayout::kV331 ? "265" : "1025";
  stats_.mode_reported = s.mode;
  for (std::size_t i = 0; i < 4; ++i) foot_force_[i] = s.foot_force[i];
  supervisor_.on_state(t, roll_of(q_OB), pitch_of(q_OB));
}

bool request_realtime_priority() {
  // A real-time priority when the process may have one (root, CAP_SYS_NICE, rtprio limit): the
  // 2 ms cycle then survives a loaded machine. Otherwise the thread runs at normal priority.
  sched_param sp{};
  sp.sched_priority = 40;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
}

void A1Backend::io_loop() {
  if (!request_realtime_priority()) spdlog::debug("a1: no real-time priority for the I/O thread (normal scheduling)");
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / params_.rate_hz));
  std::vector<std::uint8_t> buf(2048);
  auto next = Clock::now();
  Clock::time_point last_send{};
  auto send_cmd = [&](const LinkOutput& o) {
    HighCmd c;
    c.mode = o.mode;
    c.gait_type = o.gait_type;
    c.velocity = {static_cast<float>(o.v_x), static_cast<float>(o.v_y)};
    c.yaw_speed = static_cast<float>(o.yaw_speed);
    const auto bytes = encode_high_cmd(c);
    const bool ok = socket_->send_to(robot_, bytes);
    const auto sent = Clock::now();
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.commands_sent;
    if (!ok) ++stats_.send_failures;
    stats_.mode_sent = o.mode;
    if (last_send != Clock::time_point{}) send_periods_.push_back(std::chrono::duration<double>(sent - last_send).count());
    last_send = sent;
  };

  while (running_) {
    // 1. drain the socket; the newest valid HighState wins
    const double t = now();
    bool got = false;
    StateDecode best;
    while (auto r = socket_->receive(buf)) {
      // a truncated (oversized) datagram has the buffer's length: rejected as a bad length
      StateDecode dec = decode_high_state(std::span<const std::uint8_t>(buf.data(), std::min(r->size, buf.size())));
      std::lock_guard<std::mutex> lock(mutex_);
      switch (dec.status) {
        case DecodeStatus::kOk:
          ++stats_.states_ok;
          best = std::move(dec);
          got = true;
          break;
        case DecodeStatus::kBadLength: ++stats_.rejected_length; supervisor_.on_reject(t); break;
        case DecodeStatus::kBadLevelFlag: ++stats_.rejected_level; supervisor_.on_reject(t); break;
        case DecodeStatus::kBadCrc: ++stats_.rejected_crc; supervisor_.on_reject(t); break;
      }
    }
    LinkOutput out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (got) {
        handle_state(t, best.state, best.layout);
        state_times_.push_back(t);
      } else {
        ++stats_.lost_cycles;
      }
      // 2. the operator's gate (read every cycle: a stop goes out in this very cycle)
      if (gate_) {
        const std::uint32_t rs = gate_->reset_seq.load(std::memory_order_acquire);
        if (rs != reset_seen_) {
          reset_seen_ = rs;
          (void)supervisor_.reset(t);  // what is still wrong stays latched (shown on the page)
          gate_seen_ = GateLevel::kStand;
        }
        const GateLevel g = gate_->get();
        if (g != gate_seen_) {
          switch (g) {
            case GateLevel::kWalk: supervisor_.arm(t); break;
            case GateLevel::kStand: supervisor_.disarm(t); break;
            case GateLevel::kStop: supervisor_.estop(t, EstopLevel::kStop); zero_pending_ = true; break;
            case GateLevel::kSettle: supervisor_.estop(t, EstopLevel::kSettle); zero_pending_ = true; break;
          }
          gate_seen_ = g;
        }
      }
      // 3. the supervisor decides what goes out this cycle
      if (options_.auto_arm && !gate_ && supervisor_.status().have_state && !supervisor_.status().armed &&
          supervisor_.status().latched == kStopNone && !ever_armed_) {
        supervisor_.arm(t);
        ever_armed_ = true;
      }
      out = supervisor_.tick(t);
    }
    // 4. exactly one HighCmd per cycle
    send_cmd(out);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      last_out_ = out;
      if (zero_pending_ && !out.moving()) {
        zero_pending_ = false;
        first_zero_epoch_us_ = epoch_us_now();
      }
    }
    next += period;
    const auto wake = Clock::now();
    // late by a few cycles (scheduling): catch up, so the rate holds; suspended for longer: resume
    if (next < wake - 10 * period) next = wake;
    std::this_thread::sleep_until(next);
  }
  // 5. the stop burst: mode 0, zero velocity, for stop_burst_s, then the socket may close
  //    (at least that many cycles' worth of datagrams, and that long plus a 20 ms margin on the
  //    clock, so a receiver that stamps late still sees >= stop_burst_s of them)
  const int n = static_cast<int>(std::ceil(params_.stop_burst_s * params_.rate_hz)) + 1;
  next = Clock::now();
  const auto burst_end =
      next + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(params_.stop_burst_s + 0.02));
  for (int i = 0; i < n || Clock::now() < burst_end; ++i) {
    send_cmd(LinkOutput{});
    next += period;
    std::this_thread::sleep_until(next);
  }
}

A1LinkStats A1Backend::link_stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  A1LinkStats s = stats_;
  const double t = now();
  const LinkStatus& st = supervisor_.status();
  s.state_age_ms = st.have_state ? (t - st.last_state_t) * 1e3 : -1.0;
  s.state_rate_hz = static_cast<double>(std::count_if(state_times_.begin(), state_times_.end(),
                                                      [&](double x) { return x >= t - 1.0; }));
  s.send_period_p50_ms = percentile(send_periods_, 0.5) * 1e3;
  s.send_period_p99_ms = percentile(send_periods_, 0.99) * 1e3;
  std::vector<double> jitter(send_periods_.size());
  const double nominal = 1.0 / params_.rate_hz;
  for (std::size_t i = 0; i < jitter.size(); ++i) jitter[i] = std::abs(send_periods_[i] - nominal);
  s.send_jitter_p50_ms = percentile(jitter, 0.5) * 1e3;
  s.send_jitter_p99_ms = percentile(jitter, 0.99) * 1e3;
  s.latched = st.latched;
  s.stops = describe_stops(st.latched, params_);
  s.armed = st.armed;
  return s;
}

nlohmann::json A1Backend::link_stats_json() const {
  const A1LinkStats s = link_stats();
  return nlohmann::json{{"address", robot_.text()},
                        {"states_ok", s.states_ok},
                        {"rejected_length", s.rejected_length},
                        {"rejected_level_flag", s.rejected_level},
                        {"rejected_crc", s.rejected_crc},
                        {"lost_cycles", s.lost_cycles},
                        {"commands_sent", s.commands_sent},
                        {"send_failures", s.send_failures},
                        {"layout_bytes", s.layout},
                        {"state_rate_hz", s.state_rate_hz},
                        {"state_age_ms", s.state_age_ms},
                        {"send_period_p50_ms", s.send_period_p50_ms},
                        {"send_period_p99_ms", s.send_period_p99_ms},
                        {"send_jitter_p50_ms", s.send_jitter_p50_ms},
                        {"send_jitter_p99_ms", s.send_jitter_p99_ms},
                        {"stops", s.stops}};
}

}  // namespace ptnav::app::a1

namespace ptnav::app::a1 {

void A1Backend::set_operator_gate(std::shared_ptr<OperatorGate> gate) {
  std::lock_guard<std::mutex> lock(mutex_);
  gate_ = std::move(gate);
  gate_seen_ = GateLevel::kStand;
  if (gate_) {
    reset_seen_ = gate_->reset_seq.load();
    supervisor_.disarm(now());  // from now on only the gate arms
  }
}

LinkHealth A1Backend::link_health() const {
  const A1LinkStats s = link_stats();
  LinkHealth h;
  h.backend = "a1-udp";
  h.state_rate_hz = s.state_rate_hz;
  h.state_age_ms = s.state_age_ms;
  h.rejected_crc = s.rejected_crc;
  h.rejected_length = s.rejected_length;
  h.rejected_level = s.rejected_level;
  h.lost_cycles = s.lost_cycles;
  h.send_jitter_p50_ms = s.send_jitter_p50_ms;
  h.send_jitter_p99_ms = s.send_jitter_p99_ms;
  h.mode_sent = s.mode_sent;
  h.mode_reported = s.mode_reported;
  h.stops = s.stops;
  std::lock_guard<std::mutex> lock(mutex_);
  h.gait = last_out_.gait_type;
  if (supervisor_.status().have_state) h.foot_force = foot_force_;
  h.walking_allowed = supervisor_.status().armed && supervisor_.status().latched == kStopNone;
  h.first_zero_after_stop_epoch_us = first_zero_epoch_us_;
  h.commanded_vx = last_out_.v_x;
  h.commanded_vy = last_out_.v_y;
  h.commanded_yaw_speed = last_out_.yaw_speed;
  return h;
}

}  // namespace ptnav::app::a1
