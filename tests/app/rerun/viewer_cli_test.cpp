// Tests the viewer options of the CLI (app/rerun/sink_options.hpp, app/cli/commands/view_command.cpp,
// app/cli/commands/rrd_demo_command.cpp) through the real `ptnav` binary: each bad input is a clear
// error with its own exit code, and `--rrd -` writes a decodable stream to stdout.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "app/cli/cli.hpp"
#include "tests/app/rerun/independent_decode.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

std::string ptnav() {
  const char* bin = std::getenv("PTNAV_BIN");
  return bin ? bin : "build/release/app/ptnav";
}

TEST(ViewerCli, ViewOfANonRrdFileIsBadInput) {
  const auto r = testing::run_command(ptnav() + " view README.md --port 0 --seconds 0");
  EXPECT_EQ(r.status, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("'README.md' is not an .rrd recording"), std::string::npos) << r.output;
}

TEST(ViewerCli, PortInUseHasItsOwnExitCode) {
  // Hold a port, then ask ptnav to serve on it.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  ASSERT_EQ(::listen(fd, 1), 0);
  socklen_t len = sizeof(a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  const int port = ntohs(a.sin_port);
  const auto view = testing::run_command(ptnav() + " view tests/app/rerun/testdata/minimal.rrd --seconds 0 --port " +
                                         std::to_string(port));
  EXPECT_EQ(view.status, kExitPortInUse) << view.output;
  EXPECT_NE(view.output.find("cannot serve the viewer on 127.0.0.1:" + std::to_string(port)), std::string::npos)
      << view.output;
  const auto live = testing::run_command(ptnav() + " rrd-demo --duration 1 --serve-linger 0 --serve " + std::to_string(port));
  EXPECT_EQ(live.status, kExitPortInUse) << live.output;
  ::close(fd);
}

TEST(ViewerCli, UnwritableOutputIsAnIoError) {
  const auto r = testing::run_command(ptnav() + " rrd-demo --duration 1 --rrd /nonexistent-dir/run.rrd");
  EXPECT_EQ(r.status, kExitIoError) << r.output;
  EXPECT_NE(r.output.find("cannot write recording '/nonexistent-dir/run.rrd'"), std::string::npos) << r.output;
}

TEST(ViewerCli, BadServePortIsRejectedByTheParser) {
  const auto r = testing::run_command(ptnav() + " rrd-demo --serve 70000");
  EXPECT_EQ(r.status, kExitBadInput) << r.output;
}

TEST(ViewerCli, StdoutStreamDecodesIndependently) {
  const std::string out = (std::filesystem::temp_directory_path() / "ptnav_stdout.rrd").string();
  const auto r = testing::run_command(ptnav() + " rrd-demo --duration 1 --rrd - > " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto doc = testing::rrd::independent_decode(out);
  ASSERT_TRUE(doc.contains("messages"));
  EXPECT_FALSE(testing::rrd::chunks_of(doc, "/world/obstacles").empty());
  const auto robot = testing::rrd::chunks_of(doc, "/world/robot");
  ASSERT_FALSE(robot.empty());
  std::size_t rows = 0;
  for (const auto& c : robot) rows += c["num_rows"].get<std::size_t>();
  EXPECT_EQ(rows, 51u);  // 1 s at 50 Hz, both ends
}

TEST(ViewerCli, RrdFileAppearsOnlyWhenComplete) {
  const std::string out = (std::filesystem::temp_directory_path() / "ptnav_demo_file.rrd").string();
  std::filesystem::remove(out);
  const auto r = testing::run_command(ptnav() + " rrd-demo --duration 2 --rrd-lz4 --rrd " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  const auto doc = testing::rrd::independent_decode(out);
  ASSERT_TRUE(doc.contains("footer"));
  EXPECT_TRUE(doc["footer"].get<bool>());
  EXPECT_EQ(doc["header"]["compression"], 1);
}

TEST(ViewerCli, StudyPtcRecordsTrajectoriesComparisonAndSeries) {
  const auto dir = std::filesystem::temp_directory_path() / "ptnav_study_rrd";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "study.rrd").string();
  const auto r = testing::run_command(ptnav() + " study ptc --no-plots --out " + (dir / "out").string() + " --rrd " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto doc = testing::rrd::independent_decode(out);
  ASSERT_TRUE(doc.contains("messages"));
  // Eight Fig. 4(a) paths and the PT/CLF comparison, each a line strip; the target pads.
  int fig4a_paths = 0;
  std::set<std::string> paths;
  for (const auto& m : doc["messages"]) {
    if (m["kind"] != "ArrowMsg" || m["store"]["kind"] != 1) continue;
    const std::string p = m["chunk"]["entity_path"];
    paths.insert(p);
    if (p.rfind("/world/study/fig4a/", 0) == 0 && p.size() > 5 && p.substr(p.size() - 5) == "/path") ++fig4a_paths;
  }
  EXPECT_EQ(fig4a_paths, 8);
  EXPECT_TRUE(paths.count("/world/study/fig4bc/ptc/path"));
  EXPECT_TRUE(paths.count("/world/study/fig4bc/clf/path"));
  EXPECT_TRUE(paths.count("/world/study/target"));
  EXPECT_TRUE(paths.count("/world/study/fig4bc/clf/robot"));
  // r of the CLF run: starts at 2 m (start (sqrt 2, -sqrt 2)), logged at 25 Hz over its 15 s.
  std::vector<double> r_clf;
  for (const auto& c : testing::rrd::chunks_of(doc, "/plots/r/fig4bc_clf")) {
    if (!c["columns"].contains("Scalars:scalars")) continue;
    for (const auto& row : c["columns"]["Scalars:scalars"]) r_clf.push_back(row[0].get<double>());
  }
  ASSERT_GT(r_clf.size(), 300u);
  EXPECT_NEAR(r_clf.front(), 2.0, 1e-6);
  EXPECT_LT(r_clf.back(), 0.05);
  for (const char* series : {"/plots/delta/fig4a_1_ptc", "/plots/cmd/vx/fig4a_1_ptc", "/plots/cmd/wz/fig4bc_ptc"}) {
    EXPECT_TRUE(paths.count(series)) << series;
  }
}

}  // namespace
}  // namespace ptnav::app
