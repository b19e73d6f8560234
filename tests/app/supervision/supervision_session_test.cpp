// Tests app/supervision/supervision_session.hpp over the simulated A1 (no page, no sockets: the
// messages go straight to handle()): the ops' fields and answers, the gate the backend obeys (an
// e-stop zeroes the next simulation step's command), the heartbeat stop on the real clock, the
// telemetry's shape and its STALE markers (null before any frame).
#include "app/supervision/supervision_session.hpp"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "app/backends/sim/sim_backend.hpp"
#include "app/backends/a1/fake_a1.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app::supervision {
namespace {

using json = nlohmann::json;

struct Fixture {
  Fixture() {
    AppConfig cfg;
    cfg.sim.lidar.enabled = false;
    backend = make_sim_backend(a1::fake_a1_default_world(), "", cfg, 1);
    session = std::make_unique<SupervisionSession>(OperatorParams{}, backend.get(), [this](json e) {
      std::lock_guard lock(m);
      events.push_back(std::move(e));
    });
  }
  json ask(json message) {
    message["v"] = 1;
    const std::optional<net::ControlReply> r = session->handle(message);
    if (!r) return json{{"not_ours", true}};
    json a = r->answer;
    a["status"] = r->http_status;
    return a;
  }
  std::unique_ptr<RobotBackend> backend;
  std::mutex m;
  std::vector<json> events;
  std::unique_ptr<SupervisionSession> session;
};

TEST(SupervisionSession, AnswersItsOpsAndLeavesOthersToTheEditor) {
  Fixture f;
  EXPECT_TRUE(f.ask({{"op", "add"}}).contains("not_ours"));
  EXPECT_EQ(f.ask({{"op", "arm"}})["status"], 400);  // lease missing
  const json bad = f.ask({{"op", "estop"}, {"level", "now"}});
  EXPECT_EQ(bad["status"], 400);
  EXPECT_EQ(bad["error"], "level: 'now' is not stop or settle");
  EXPECT_EQ(f.ask({{"op", "heartbeat"}, {"lease", "x"}, {"extra", 1}})["error"], "extra: not a field of op 'heartbeat'");
  EXPECT_EQ(f.ask({{"op", "arm"}, {"lease", "x"}})["status"], 403);
  const json take = f.ask({{"op", "lease_take"}, {"page", "tab-a"}});
  ASSERT_EQ(take["ok"], true) << take.dump();
  const json other = f.ask({{"op", "lease_take"}, {"page", "tab-b"}});
  EXPECT_EQ(other["status"], 409);
  EXPECT_EQ(f.ask({{"op", "arm"}, {"lease", take["lease"]}})["gate"], "walk");
  EXPECT_EQ(f.session->gate_level(), GateLevel::kWalk);
}

TEST(SupervisionSession, EstopZeroesTheNextSimulationStepsCommand) {
  Fixture f;
  const std::string lease = f.ask({{"op", "lease_take"}, {"page", "tab-a"}})["lease"];
  ASSERT_EQ(f.ask({{"op", "arm"}, {"lease", lease}})["ok"], true);
  Supervisable* sup = f.backend->supervisable();
  f.backend->send(VelocityCommand{0.3, 0.0, 0.0});
  for (int i = 0; i < 50; ++i) f.backend->advance(0.002);
  EXPECT_DOUBLE_EQ(sup->link_health().commanded_vx, 0.3);
  // the stop, between two steps; the navigator has not sent anything new
  const json a = f.ask({{"op", "estop"}});
  ASSERT_EQ(a["gate"], "stop");
  f.backend->advance(0.002);
  const LinkHealth h = sup->link_health();
  EXPECT_EQ(h.commanded_vx, 0.0);
  EXPECT_FALSE(h.walking_allowed);
  EXPECT_GT(h.first_zero_after_stop_epoch_us, 0);
  // the navigator's next command stays zero: latched
  f.backend->send(VelocityCommand{0.3, 0.0, 0.0});
  f.backend->advance(0.002);
  EXPECT_EQ(sup->link_health().commanded_vx, 0.0);
  EXPECT_EQ(f.ask({{"op", "arm"}, {"lease", lease}})["status"], 409);
  EXPECT_EQ(f.ask({{"op", "reset_stop"}, {"lease", lease}})["gate"], "stand");
  EXPECT_EQ(f.ask({{"op", "arm"}, {"lease", lease}})["gate"], "walk");
  f.backend->send(VelocityCommand{0.3, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(sup->link_health().commanded_vx, 0.3);
}

TEST(SupervisionSession, AQuietPageStopsTheRobotAfterOneSecond) {
  const testing::AllowLogWarnings expected;  // the heartbeat stop is logged as a warning
  Fixture f;
  const std::string lease = f.ask({{"op", "lease_take"}, {"page", "tab-a"}})["lease"];
  ASSERT_EQ(f.ask({{"op", "arm"}, {"lease", lease}})["ok"], true);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 4; ++i) {  // checks in for a second
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    ASSERT_EQ(f.ask({{"op", "heartbeat"}, {"lease", lease}})["ok"], true);
  }
  const auto last = std::chrono::steady_clock::now();
  EXPECT_EQ(f.session->gate_level(), GateLevel::kWalk);
  while (f.session->gate_level() == GateLevel::kWalk &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count();
  std::printf("last check-in -> STOP: %.1f ms\n", after * 1e3);
  EXPECT_EQ(f.session->gate_level(), GateLevel::kStop);
  EXPECT_GE(after, 1.0);
  EXPECT_LT(after, 1.0 + 0.1);  // the 50 Hz watchdog, on a loaded machine
  const json s = f.session->status_json();
  EXPECT_EQ(s["stop"], "stop");
  EXPECT_NE(s["stop_cause"].get<std::string>().find("heartbeat"), std::string::npos);
  EXPECT_EQ(s["lease"]["stale"], true);
}

TEST(SupervisionSession, TelemetryHasEveryFieldAndNullBeforeAFrame) {
  Fixture f;
  const json t = f.session->telemetry_json();
  EXPECT_EQ(t["type"], "telemetry");
  for (const char* k : {"backend", "state_rate_hz", "state_age_ms", "rejected_crc", "rejected_length", "lost_cycles",
                        "send_jitter_p50_ms", "send_jitter_p99_ms"})
    EXPECT_TRUE(t["link"].contains(k)) << k;
  EXPECT_TRUE(t["robot"]["age_ms"].is_null());  // no frame yet: STALE on the page, not a zero
  EXPECT_TRUE(t["link"]["state_age_ms"].is_null());
  EXPECT_EQ(t["link"]["backend"], "sim-a1");
  // pushes come at 10 Hz
  std::this_thread::sleep_for(std::chrono::milliseconds(1050));
  std::lock_guard lock(f.m);
  int telemetry = 0;
  for (const json& e : f.events) telemetry += e["type"] == "telemetry" ? 1 : 0;
  EXPECT_GE(telemetry, 8);
  EXPECT_LE(telemetry, 12);
}

}  // namespace
}  // namespace ptnav::app::supervision
