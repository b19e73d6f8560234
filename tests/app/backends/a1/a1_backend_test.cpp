// Tests app/backends/a1/a1_backend.hpp end to end over real UDP on 127.0.0.1: `ptnav run
// --backend a1` against `ptnav fake-a1` (app/backends/a1/fake_a1.hpp), asserting on what the
// fake received (its --log JSON lines): the goal is reached with no collision, every HighCmd is
// 113 B with a valid checksum and levelFlag 0 at >= 400 Hz and |v| <= 1 m/s, the stop burst ends
// every run; silence stops the robot within 50 ms + one tick and ends the run as a robot fault;
// corrupt and short datagrams are ignored and counted; a version mismatch never walks.
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.hpp"

extern char** environ;

namespace ptnav::app {
namespace {

namespace fs = std::filesystem;

std::string ptnav_bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

// A free UDP port on loopback (bound and released; the race is acceptable for a test).
int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  socklen_t len = sizeof(a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// `ptnav fake-a1` in the background, stopped (SIGTERM) by stop().
class FakeA1 {
 public:
  FakeA1(int port, const std::vector<std::string>& extra, const fs::path& log) {
    std::vector<std::string> args{ptnav_bin(), "--log-level", "warn", "fake-a1", "--port", std::to_string(port),
                                  "--log", log.string(), "--duration", "90"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the simulation is built before it listens
  }
  ~FakeA1() { stop(); }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  bool started() const { return pid_ > 0; }

 private:
  pid_t pid_{-1};
};

struct Received {
  double t;
  int size;
  bool crc_ok;
  int level_flag;
  int mode{-1};
  double vx{0}, vy{0}, yaw_speed{0};
  bool moving() const { return vx != 0 || vy != 0 || yaw_speed != 0; }
};

struct FakeLog {
  std::vector<Received> cmds;
  nlohmann::json summary;
};

FakeLog read_log(const fs::path& p) {
  FakeLog out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.contains("summary")) {
      out.summary = j["summary"];
      continue;
    }
    Received r{j["t"], j["size"], j["crc_ok"], j["level_flag"]};
    if (j.contains("mode")) {
      r.mode = j["mode"];
      r.vx = j["vx"];
      r.vy = j["vy"];
      r.yaw_speed = j["yaw_speed"];
    }
    out.cmds.push_back(r);
  }
  return out;
}

struct LoopbackRun {
  int status{-1};
  std::string output;
  nlohmann::json report;
  FakeLog log;
};

LoopbackRun run_against_fake(const std::string& name, const std::vector<std::string>& fake_args, const std::string& extra = "") {
  const fs::path dir = fs::temp_directory_path() / ("ptnav_a1_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const int fake_port = free_udp_port();
  const int local_port = free_udp_port();
  FakeA1 fake(fake_port, fake_args, dir / "fake.jsonl");
  EXPECT_TRUE(fake.started());
  LoopbackRun r;
  const testing::CommandResult c = testing::run_command(
      ptnav_bin() + " --set a1.connect_timeout_s=10 run tests/app/backends/a1/testdata/a1_short.yaml --backend a1 --a1-address 127.0.0.1:" +
      std::to_string(fake_port) + " --a1-local-port " + std::to_string(local_port) +
      " --map exact --headless --timeout 60 --report " + (dir / "report.json").string() + " " + extra);
  fake.stop();
  r.status = c.status;
  r.output = c.output;
  std::ifstream rep(dir / "report.json");
  if (rep) r.report = nlohmann::json::parse(rep);
  r.log = read_log(dir / "fake.jsonl");
  return r;
}

// Every HighCmd well-formed; at least 400 Hz; never faster than 1 m/s; the stop burst at the end.
void expect_well_formed_stream(const FakeLog& log) {
  ASSERT_GT(log.cmds.size(), 100u);
  for (const Received& c : log.cmds) {
    ASSERT_EQ(c.size, 113) << "t=" << c.t;
    ASSERT_TRUE(c.crc_ok) << "t=" << c.t;
    ASSERT_EQ(c.level_flag, 0) << "t=" << c.t;
    ASSERT_LE(std::hypot(c.vx, c.vy), 1.0) << "t=" << c.t;
  }
  const double span = log.cmds.back().t - log.cmds.front().t;
  EXPECT_GE(static_cast<double>(log.cmds.size() - 1) / span, 400.0);
  std::size_t i = log.cmds.size();
  while (i > 0 && log.cmds[i - 1].mode == 0 && !log.cmds[i - 1].moving()) --i;
  ASSERT_LT(i + 1, log.cmds.size());
  // >= 100 ms at 500 Hz: >= 51 datagrams (the backend sends 120 ms by default, 100 ms plus a margin: the fake stamps a
  // datagram when its 2 ms loop drains it, so the span it sees can be a few ms shorter)
  EXPECT_GE(log.cmds.size() - i, 51u) << "stop burst too short";
  EXPECT_GE(log.cmds.back().t - log.cmds[i].t, 0.100) << "stop burst too short";
}

TEST(A1Backend, ReachesTheGoalAgainstTheFakeRobot) {
  const LoopbackRun r = run_against_fake("e2e", {"tests/app/backends/a1/testdata/a1_short.yaml"});
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(r.report["goals"][0]["reached"].get<bool>());
  EXPECT_EQ(r.log.summary["collisions"].get<int>(), 0);
  EXPECT_FALSE(r.log.summary["fallen"].get<bool>());
  expect_well_formed_stream(r.log);
  // it walked (mode 2) and the fake's robot is at the goal in the fake's world
  EXPECT_GT(r.log.summary["walking"].get<int>(), 100);
  EXPECT_NEAR(r.log.summary["x"].get<double>(), 2.0, 0.5);
  EXPECT_NEAR(r.log.summary["y"].get<double>(), -0.2, 0.5);
  EXPECT_EQ(r.report["a1_link"]["layout_bytes"].get<std::string>(), "265");
  EXPECT_EQ(r.report["a1_link"]["rejected_crc"].get<int>(), 0);
  std::printf("time to goal %.2f s; send period p50 %.3f ms p99 %.3f ms; jitter p50 %.3f ms p99 %.3f ms\n",
              r.report["goals"][0]["time_s"].get<double>(), r.report["a1_link"]["send_period_p50_ms"].get<double>(),
              r.report["a1_link"]["send_period_p99_ms"].get<double>(),
              r.report["a1_link"]["send_jitter_p50_ms"].get<double>(),
              r.report["a1_link"]["send_jitter_p99_ms"].get<double>());
}

TEST(A1Backend, SilenceStopsWithin50msPlusOneTickAndEndsTheRun) {
  const double silent_at = 2.5;
  const LoopbackRun r = run_against_fake("silence", {"tests/app/backends/a1/testdata/a1_short.yaml", "--silent-at",
                                             std::to_string(silent_at)});
  EXPECT_EQ(r.status, 4) << r.output;  // robot fault
  expect_well_formed_stream(r.log);
  // walking when the robot fell silent
  bool walking_before = false;
  double first_zero = -1;
  for (const Received& c : r.log.cmds) {
    if (c.t < silent_at && c.t > silent_at - 0.1 && c.mode == 2 && c.moving()) walking_before = true;
    if (c.t >= silent_at && first_zero < 0 && !c.moving()) first_zero = c.t;
    if (first_zero >= 0) EXPECT_FALSE(c.moving()) << "moving command at t=" << c.t << " after the stop";
  }
  ASSERT_TRUE(walking_before);
  ASSERT_GE(first_zero, 0);
  // 50 ms timeout + one 2 ms tick, plus up to one 2 ms cycle of the fake's own receive loop
  EXPECT_LE(first_zero - silent_at, 0.050 + 0.002 + 0.002 + 0.002);
  std::printf("silence -> first zero-velocity command: %.1f ms\n", (first_zero - silent_at) * 1e3);
  EXPECT_NE(r.output.find("link lost"), std::string::npos) << r.output;
}

TEST(A1Backend, CorruptAndShortDatagramsAreIgnoredAndCounted) {
  const LoopbackRun r = run_against_fake("corrupt", {"tests/app/backends/a1/testdata/a1_short.yaml", "--layout", "1025",
                                             "--corrupt-crc", "0.2", "--short", "0.1"});
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(r.report["goals"][0]["reached"].get<bool>());
  EXPECT_EQ(r.log.summary["collisions"].get<int>(), 0);
  expect_well_formed_stream(r.log);
  EXPECT_EQ(r.report["a1_link"]["layout_bytes"].get<std::string>(), "1025");
  EXPECT_GT(r.report["a1_link"]["rejected_crc"].get<int>(), 100);
  EXPECT_GT(r.report["a1_link"]["rejected_length"].get<int>(), 50);
}

TEST(A1Backend, VersionMismatchNeverWalks) {
  const LoopbackRun r = run_against_fake("mismatch", {"tests/app/backends/a1/testdata/a1_short.yaml", "--layout", "256"});
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("protocol/version mismatch"), std::string::npos) << r.output;
  expect_well_formed_stream(r.log);
  for (const Received& c : r.log.cmds) ASSERT_NE(c.mode, 2) << "mode 2 at t=" << c.t;
  EXPECT_GT(r.report["a1_link"]["rejected_length"].get<int>(), 0);
}

TEST(A1Backend, NeedsTheExactMap) {
  const testing::CommandResult c = testing::run_command(
      ptnav_bin() + " run tests/app/backends/a1/testdata/a1_short.yaml --backend a1 --map sensed --headless");
  EXPECT_EQ(c.status, 2) << c.output;
  EXPECT_NE(c.output.find("--backend a1 needs --map exact"), std::string::npos) << c.output;
}

}  // namespace
}  // namespace ptnav::app
