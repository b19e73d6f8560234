// Tests app/cli/commands/study_command.cpp: `ptnav study ptc --out DIR` writes summary.json in the
// issue's shape with the expected values, one CSV per run and the PNG figures; missing gnuplot is a
// clear failure that keeps the data.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

namespace fs = std::filesystem;

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

void expect_metrics_shape(const nlohmann::json& m) {
  const std::set<std::string> keys = {"r_at_T", "delta_at_T", "t_conv", "peak_vx", "peak_vy", "peak_wz", "int_vy2", "int_wz2"};
  std::set<std::string> got;
  for (auto it = m.begin(); it != m.end(); ++it) got.insert(it.key());
  EXPECT_EQ(got, keys);
  for (const std::string& k : keys) {
    if (k == "t_conv") EXPECT_TRUE(m[k].is_number() || m[k].is_null());
    else EXPECT_TRUE(m[k].is_number()) << k;
  }
}

void expect_start(const nlohmann::json& s) {
  ASSERT_TRUE(s.is_array());
  ASSERT_EQ(s.size(), 3u);
  for (const auto& v : s) EXPECT_TRUE(v.is_number());
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && fs::file_size(p) > 5000;
}

TEST(StudyCommand, PtcWritesSummaryCsvsAndFigures) {
  const fs::path dir = fresh_dir("ptnav_study_ptc");
  const CommandResult r = run_command(bin() + " study ptc --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("fig4bc_clf"), std::string::npos) << r.output;  // progress lines

  const nlohmann::json j = read_json(dir / "summary.json");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.size(), 2u);
  ASSERT_TRUE(j["fig4a"].is_array());
  ASSERT_EQ(j["fig4a"].size(), 8u);
  for (const auto& e : j["fig4a"]) {
    EXPECT_EQ(e.size(), 2u);
    expect_start(e["start"]);
    expect_metrics_shape(e["ptc"]);
    EXPECT_LT(e["ptc"]["r_at_T"].get<double>(), 1e-3);
    EXPECT_LT(std::abs(e["ptc"]["delta_at_T"].get<double>()), 1e-3);
    EXPECT_LE(e["ptc"]["t_conv"].get<double>(), 4.0);
    const double x = e["start"][0], y = e["start"][1];
    EXPECT_NEAR(std::hypot(x, y), 2.0, 1e-9);
  }
  const nlohmann::json& bc = j["fig4bc"];
  EXPECT_EQ(bc.size(), 3u);
  expect_start(bc["start"]);
  EXPECT_NEAR(bc["start"][0].get<double>(), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(bc["start"][1].get<double>(), -std::sqrt(2.0), 1e-12);
  expect_metrics_shape(bc["ptc"]);
  expect_metrics_shape(bc["clf"]);
  EXPECT_LT(bc["ptc"]["r_at_T"].get<double>(), 0.01);
  EXPECT_GT(bc["clf"]["r_at_T"].get<double>(), 0.01);
  EXPECT_LE(bc["ptc"]["t_conv"].get<double>(), 4.0);
  EXPECT_GT(bc["clf"]["t_conv"].get<double>(), 4.0);

  for (int i = 1; i <= 8; ++i) EXPECT_TRUE(fs::exists(dir / ("fig4a_" + std::to_string(i) + "_ptc.csv"))) << i;
  std::ifstream csv(dir / "fig4bc_ptc.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "# t,x,y,yaw,r,delta,v_x,v_y,omega,v_r,v_delta,phase,scale");
  for (const char* f : {"fig4a.png", "fig4b.png", "fig4c.png", "fig4_commands.png"}) {
    EXPECT_TRUE(is_png(dir / f)) << f;
  }
  // What a reader sees: Fig. 4(a)'s legend names each start by its initial delta and distance (not
  // a file), Fig. 4(b)'s disturbance arrows have a legend entry, and its axes are fitted to the paths.
  std::ifstream gp_in(dir / "plots.gp");
  std::stringstream gp;
  gp << gp_in.rdbuf();
  const std::string plots = gp.str();
  for (const char* title : {"title 'δ0 = 0 (0°), r0 = 2 m'", "title 'δ0 = π/6 (30°), r0 = 2 m'",
                            "title 'δ0 = -3π/4 (-135°), r0 = 2 m'", "title 'δ0 = 0.9π (162°), r0 = 2 m'",
                            "title 'disturbance: pose jump at t = 2 s'", "title 'start, arrow = heading'"})
    EXPECT_NE(plots.find(title), std::string::npos) << title;
  EXPECT_EQ(plots.find("title 'fig4a_"), std::string::npos) << "a legend names a file";
  EXPECT_NE(plots.find("set xrange [-0."), std::string::npos) << "Fig. 4(b) axes not fitted to the paths";
  fs::remove_all(dir);
}

TEST(StudyCommand, MissingGnuplotFailsClearlyAndKeepsTheData) {
  const fs::path dir = fresh_dir("ptnav_study_nognuplot");
  const CommandResult r = run_command(bin() + " study ptc --out " + dir.string() + " --gnuplot /nonexistent/gnuplot");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("gnuplot not found ('/nonexistent/gnuplot')"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "fig4a.png"));
  fs::remove_all(dir);
}

TEST(StudyCommand, BadOptionsAreUsageErrors) {
  EXPECT_EQ(run_command(bin() + " study ptc --controller pid --no-plots --out /tmp/x").status, 2);
  EXPECT_EQ(run_command(bin() + " study ptc --r-stop 0.03 --no-plots --out /tmp/x").status, 2);
}

}  // namespace
}  // namespace ptnav::testing
