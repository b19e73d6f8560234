#include "app/backends/a1/fake_a1.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <random>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/backends/a1/a1_backend.hpp"
#include "app/backends/sim/sim_backend.hpp"
#include "app/backends/a1/udp_socket.hpp"

namespace ptnav::app::a1 {

namespace {

using Clock = std::chrono::steady_clock;

// The robot's own odometry frame O: where it booted, heading 0 there.
struct Odometry {
  Eigen::Vector3d p0{0, 0, 0};
  double yaw0{0.0};
};

HighState to_high_state(const BackendState& s, const Odometry& odo, std::uint8_t mode, std::uint8_t gait) {
  HighState h;
  const Eigen::Quaterniond q_OW(Eigen::AngleAxisd(-odo.yaw0, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q_OB = (q_OW * s.R_WB).normalized();
  const Eigen::Vector3d p_O = q_OW * (s.p_WB - odo.p0);
  const Eigen::Vector3d v_B = s.R_WB.conjugate() * s.v_WB_W;
  const Eigen::Vector3d w_B = s.R_WB.conjugate() * s.w_WB_W;
  h.mode = mode;
  h.gait_type = gait;
  h.imu.quaternion = {static_cast<float>(q_OB.w()), static_cast<float>(q_OB.x()), static_cast<float>(q_OB.y()),
                      static_cast<float>(q_OB.z())};
  h.imu.gyroscope = {static_cast<float>(w_B.x()), static_cast<float>(w_B.y()), static_cast<float>(w_B.z())};
  h.imu.accelerometer = {0.0f, 0.0f, 9.81f};
  const Eigen::Vector3d e = q_OB.toRotationMatrix().eulerAngles(2, 1, 0);  // yaw, pitch, roll
  h.imu.rpy = {static_cast<float>(e[2]), static_cast<float>(e[1]), static_cast<float>(e[0])};
  h.imu.temperature = 35;
  h.position = {static_cast<float>(p_O.x()), static_cast<float>(p_O.y()), static_cast<float>(p_O.z())};
  h.body_height = static_cast<float>(s.p_WB.z());
  h.velocity = {static_cast<float>(v_B.x()), static_cast<float>(v_B.y()), 0.0f};
  h.yaw_speed = static_cast<float>(s.w_WB_W.z());
  h.foot_raise_height = 0.08f;
  for (std::size_t i = 0; i < 4 && i < s.foot_contacts.size(); ++i)
    h.foot_force[i] = h.foot_force_est[i] = static_cast<std::int16_t>(s.foot_contacts[i] ? 120 : 0);
  return h;
}

// A datagram of v3.2's HighState length (256 B) with a valid checksum: what an older robot sends.
std::vector<std::uint8_t> v32_datagram(std::uint8_t mode) {
  std::vector<std::uint8_t> d(kHighStateSizeV32, 0);
  d[10] = mode;
  const std::uint32_t crc = a1_crc(d);
  for (std::size_t i = 0; i < 4; ++i) d[252 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  return d;
}

}  // namespace

Scenario fake_a1_default_world() {
  Scenario s;
  s.name = "fake-a1 flat ground";
  s.bounds.min = Eigen::Vector2d(-50, -50);
  s.bounds.max = Eigen::Vector2d(50, 50);
  return s;
}

FakeA1Summary run_fake_a1(const Scenario& scenario, const std::string& scenario_file, const AppConfig& config,
                          const FakeA1Options& o, const std::function<bool()>& stop) {
  if (o.layout_bytes != 265 && o.layout_bytes != 1025 && o.layout_bytes != 256)
    throw std::invalid_argument(fmt::format("--layout {}: expected 265, 1025 or 256", o.layout_bytes));
  if (!(o.rate_hz > 0)) throw std::invalid_argument(fmt::format("--rate {}: must be positive", o.rate_hz));
  for (const auto& [name, f] : {std::pair{"--drop", o.drop}, std::pair{"--corrupt-crc", o.corrupt_crc},
                                std::pair{"--short", o.short_datagrams}, std::pair{"--reorder", o.reorder}})
    if (!(f >= 0.0 && f <= 1.0)) throw std::invalid_argument(fmt::format("{} {}: must be a fraction in [0, 1]", name, f));
  UdpSocket sock(o.bind_address, o.port);
  std::ofstream log;
  if (!o.log_file.empty()) {
    log.open(o.log_file);
    if (!log) throw std::invalid_argument(fmt::format("--log '{}': cannot open for writing", o.log_file));
  }
  AppConfig cfg = config;
  cfg.sim.lidar.enabled = false;  // the A1's high-level state has no LiDAR
  std::unique_ptr<RobotBackend> sim = make_sim_backend(scenario, scenario_file, cfg, o.seed);
  spdlog::info("fake-a1: listening on {}:{} (HighState {} B at {:.0f} Hz), world '{}'", o.bind_address,
               sock.local_port(), o.layout_bytes, o.rate_hz, scenario.name);

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  FakeA1Summary sum;
  Odometry odo{sim->state().p_WB, sim->state().yaw()};
  std::optional<UdpEndpoint> client;
  HighCmd cmd;  // the newest valid command (all zero: idle stand)
  std::vector<std::uint8_t> buf(2048);
  struct Pending {
    Clock::time_point at;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Pending> out_queue;
  std::optional<std::vector<std::uint8_t>> held;  // reordering: sent after the next one
  const double dt = 1.0 / o.rate_hz;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt));
  const auto wall0 = Clock::now();
  std::optional<Clock::time_point> first_cmd;
  std::uint64_t sequence = 0;  // HighStates numbered (in `reserve`), from 1
  bool restarted = false;  // the reboot began
  bool rebooted = false;   // ... and ended
  auto next = wall0;
  auto rel = [&](Clock::time_point at) {
    return first_cmd ? std::chrono::duration<double>(at - *first_cmd).count() : 0.0;
  };

  (void)request_realtime_priority();
  while (!(stop && stop())) {
    const auto now = Clock::now();
    const double t = rel(now);
    if (o.duration_s >= 0 && std::chrono::duration<double>(now - wall0).count() > o.duration_s) break;
    // 1. everything received since the last cycle: learn the client, keep the newest valid command
    while (auto r = sock.receive(buf)) {
      const auto at = Clock::now();
      if (!first_cmd) first_cmd = at;
      ++sum.received;
      client = r->from;
      const CmdDecode d = decode_high_cmd(std::span<const std::uint8_t>(buf.data(), std::min(r->size, buf.size())));
      const bool ok = d.status == DecodeStatus::kOk;
      if (ok) {
        ++sum.valid;
        cmd = d.cmd;
        if (cmd.mode == 2 && (cmd.velocity[0] != 0.0f || cmd.velocity[1] != 0.0f || cmd.yaw_speed != 0.0f))
          ++sum.walking;
      }
      if (log) {
        const double wall_ms =
            std::chrono::duration<double, std::milli>(std::chrono::system_clock::now().time_since_epoch()).count();
        nlohmann::json j{{"t", rel(at)}, {"wall_ms", wall_ms}, {"size", r->size}, {"crc_ok", ok || d.status == DecodeStatus::kBadLevelFlag},
                         {"level_flag", r->size > 0 ? buf[0] : -1}};
        if (ok) {
          j["mode"] = d.cmd.mode;
          j["vx"] = d.cmd.velocity[0];
          j["vy"] = d.cmd.velocity[1];
          j["yaw_speed"] = d.cmd.yaw_speed;
        } else {
          j["status"] = to_string(d.status);
        }
        log << j.dump() << '\n';
      }
    }
    // 2. the robot walks on mode 2 and stands otherwise
    if (cmd.mode == static_cast<std::uint8_t>(Mode::kWalk))
      sim->send(VelocityCommand{cmd.velocity[0], cmd.velocity[1], cmd.yaw_speed});
    else
      sim->send(VelocityCommand{});
    sim->advance(dt);
    // 3. a reboot: odometry back to zero where it stands now
    const bool rebooting = o.restart_at_s >= 0 && first_cmd && t >= o.restart_at_s && t < o.restart_at_s + 0.5;
    if (rebooting && !restarted) {
      restarted = true;
      spdlog::info("fake-a1: restarting at t = {:.3f} s", t);
    }
    if (restarted && !rebooted && !rebooting) {
      odo = Odometry{sim->state().p_WB, sim->state().yaw()};
      cmd = HighCmd{};  // a fresh server holds no command until the client speaks again
      rebooted = true;
    }
    // 4. the HighState of this cycle, with the injected faults
    const bool silent = first_cmd && o.silent_at_s >= 0 && t >= o.silent_at_s &&
                        (o.silent_for_s < 0 || t < o.silent_at_s + o.silent_for_s);
    if (client && !silent && !rebooting) {
      std::vector<std::uint8_t> d;
      if (o.layout_bytes == 256) {
        d = v32_datagram(cmd.mode);
      } else {
        HighState h = to_high_state(sim->state(), odo, cmd.mode, cmd.gait_type);
        h.reserve = static_cast<std::uint32_t>(++sequence);  // the fake numbers its HighStates (tests: order)
        d = encode_high_state(h, o.layout_bytes == 265 ? StateLayout::kV331 : StateLayout::kV334);
      }
      if (o.corrupt_crc > 0 && u01(rng) < o.corrupt_crc) d.back() ^= 0x5A;
      if (o.short_datagrams > 0 && u01(rng) < o.short_datagrams)
        d.resize(std::uniform_int_distribution<std::size_t>(1, d.size() - 1)(rng));
      if (!(o.drop > 0 && u01(rng) < o.drop)) {
        if (o.reorder > 0 && !held && u01(rng) < o.reorder) {
          held = std::move(d);
        } else {
          const auto at = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.delay_s));
          out_queue.push_back({at, std::move(d)});
          if (held) {
            out_queue.push_back({at, std::move(*held)});
            held.reset();
          }
        }
      }
    }
    while (client && !out_queue.empty() && out_queue.front().at <= Clock::now()) {
      (void)sock.send_to(*client, out_queue.front().bytes);
      ++sum.states_sent;
      out_queue.pop_front();
    }
    next += period;
    const auto wake = Clock::now();
    if (next < wake - 10 * period) next = wake;  // the simulation fell behind: do not race to catch up
    std::this_thread::sleep_until(next);
  }
  const BackendState& s = sim->state();
  sum.collisions = s.collision_events;
  sum.fallen = s.fallen;
  sum.sim_time = s.time;
  if (log) {
    log << nlohmann::json{{"summary",
                           {{"received", sum.received},
                            {"valid", sum.valid},
                            {"walking", sum.walking},
                            {"states_sent", sum.states_sent},
                            {"collisions", sum.collisions},
                            {"fallen", sum.fallen},
                            {"sim_time", sum.sim_time},
                            {"x", s.p_WB.x()},
                            {"y", s.p_WB.y()}}}}
               .dump()
        << '\n';
  }
  return sum;
}

}  // namespace ptnav::app::a1
