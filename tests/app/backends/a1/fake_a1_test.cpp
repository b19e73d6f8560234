// Tests app/backends/a1/fake_a1.hpp's fault injection that the loopback runs do not cover, each
// asserting its figure, with a plain UDP client of our own on 127.0.0.1 (the fake in a thread):
// --delay-ms delays every HighState by that much; --reorder swaps about that fraction of them
// with their successor; --restart-at goes silent for 0.5 s and starts the odometry from zero.
#include "app/backends/a1/fake_a1.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "app/backends/a1/a1_protocol.hpp"
#include "app/backends/a1/udp_socket.hpp"

namespace ptnav::app::a1 {
namespace {

using Clock = std::chrono::steady_clock;

// One HighState as the client saw it.
struct Arrival {
  double t{0.0};            // since the client's first HighCmd [s]
  std::uint32_t seq{0};     // the fake's number (reserve)
  std::uint8_t mode{0};
  float x{0.0f};            // odometry [m]
};

// The fake on a free port in a thread, and a client sending `mode_at(t)` every 2 ms for `seconds`.
class FakeRun {
 public:
  explicit FakeRun(FakeA1Options o) {
    {
      UdpSocket probe("127.0.0.1", 0);  // a free port (released at once; the race is acceptable in a test)
      port_ = probe.local_port();
    }
    o.port = port_;
    options_ = o;
  }
  std::vector<Arrival> run(double seconds, const std::function<HighCmd(double)>& cmd_at) {
    std::atomic<bool> stop{false};
    std::thread fake([&] { (void)run_fake_a1(fake_a1_default_world(), "", AppConfig{}, options_, [&] { return stop.load(); }); });
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the simulation is built before it listens
    UdpSocket sock("127.0.0.1", 0);
    const UdpEndpoint to = parse_endpoint("127.0.0.1:" + std::to_string(port_), "fake");
    std::vector<Arrival> out;
    std::vector<std::uint8_t> buf(2048);
    const auto t0 = Clock::now();
    auto next = t0;
    while (true) {
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      if (t > seconds) break;
      (void)sock.send_to(to, encode_high_cmd(cmd_at(t)));
      for (int spin = 0; spin < 20; ++spin) {  // receive for ~2 ms in 0.1 ms steps (arrival times to 0.1 ms)
        while (auto r = sock.receive(buf)) {
          const StateDecode d = decode_high_state(std::span<const std::uint8_t>(buf.data(), r->size));
          if (d.status != DecodeStatus::kOk) continue;
          out.push_back({std::chrono::duration<double>(Clock::now() - t0).count(), d.state.reserve, d.state.mode,
                         d.state.position[0]});
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
      next += std::chrono::milliseconds(2);
      std::this_thread::sleep_until(next);
    }
    stop = true;
    fake.join();
    return out;
  }

 private:
  FakeA1Options options_;
  int port_{0};
};

HighCmd mode(std::uint8_t m, float vx = 0.0f) {
  HighCmd c;
  c.mode = m;
  c.gait_type = m == 2 ? 1 : 0;
  c.velocity = {vx, 0.0f};
  return c;
}

// From the command switching to mode 1 at t = 0.5 s to the first HighState that reports it [s].
double mode_echo_latency(const std::vector<Arrival>& a) {
  for (const Arrival& x : a)
    if (x.t >= 0.5 && x.mode == 1) return x.t - 0.5;
  return -1.0;
}

TEST(FakeA1, DelayMsDelaysEveryHighStateByThatMuch) {
  const auto switch_at = [](double t) { return mode(t < 0.5 ? 0 : 1); };
  FakeA1Options plain;
  const double base = mode_echo_latency(FakeRun(plain).run(1.0, switch_at));
  FakeA1Options delayed;
  delayed.delay_s = 0.040;
  const std::vector<Arrival> a = FakeRun(delayed).run(1.0, switch_at);
  const double lag = mode_echo_latency(a);
  std::printf("mode echo: %.1f ms plain, %.1f ms with --delay-ms 40\n", base * 1e3, lag * 1e3);
  ASSERT_GE(base, 0.0);
  ASSERT_GE(lag, 0.0);
  EXPECT_LT(base, 0.025);                   // a cycle each way, on a busy machine
  EXPECT_GE(lag, 0.040);                    // never early
  EXPECT_NEAR(lag - base, 0.040, 0.010);    // late by the delay
  // the stream itself keeps its rate (late, not thinned): ~500 Hz over the last half second
  int late = 0;
  for (const Arrival& x : a) late += x.t >= 0.5 ? 1 : 0;
  EXPECT_GT(late, 200);
}

TEST(FakeA1, ReorderSwapsAboutThatFractionWithTheirSuccessor) {
  FakeA1Options o;
  o.reorder = 0.2;
  const std::vector<Arrival> a = FakeRun(o).run(2.0, [](double) { return mode(0); });
  ASSERT_GT(a.size(), 500u);
  // a held datagram arrives right after its successor: seq one below the newest so far
  std::uint32_t newest = 0;
  int late = 0, other = 0;
  for (const Arrival& x : a) {
    if (x.seq > newest) {
      newest = x.seq;
    } else if (x.seq + 1 == newest) {
      ++late;
    } else {
      ++other;
    }
  }
  const double fraction = static_cast<double>(late) / static_cast<double>(a.size());
  std::printf("reordered: %d of %zu (%.3f; expected 0.2 / 1.2 = 0.167)\n", late, a.size(), fraction);
  EXPECT_EQ(other, 0);
  EXPECT_GT(fraction, 0.12);
  EXPECT_LT(fraction, 0.22);
}

TEST(FakeA1, RestartAtGoesSilentForHalfASecondAndZeroesTheOdometry) {
  FakeA1Options o;
  o.restart_at_s = 3.0;
  const std::vector<Arrival> a = FakeRun(o).run(4.5, [](double) { return mode(2, 0.3f); });
  ASSERT_GT(a.size(), 100u);
  // the longest gap between HighStates, and the odometry either side of it
  std::size_t gap_at = 1;
  for (std::size_t i = 1; i < a.size(); ++i)
    if (a[i].t - a[i - 1].t > a[gap_at].t - a[gap_at - 1].t) gap_at = i;
  const double gap = a[gap_at].t - a[gap_at - 1].t;
  std::printf("restart: silent %.1f ms from t = %.3f s; odometry x %.3f m before, %.3f m after\n", gap * 1e3,
              a[gap_at - 1].t, a[gap_at - 1].x, a[gap_at].x);
  EXPECT_NEAR(a[gap_at - 1].t, 3.0, 0.02);  // times count from the first HighCmd (the client's first)
  EXPECT_GE(gap, 0.495);
  EXPECT_LT(gap, 0.530);
  EXPECT_GT(a[gap_at - 1].x, 0.2);            // it had walked
  EXPECT_LT(std::abs(a[gap_at].x), 0.02);     // and starts from zero after the reboot
}

}  // namespace
}  // namespace ptnav::app::a1
