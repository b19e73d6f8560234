// Tests `ptnav render` (app/cli/commands/render_command.cpp over app/render/): what the issue's
// "must show" asks (a top view where every obstacle's centre pixel differs from free ground by an
// RGB distance of at least 40, at the pixel the linear mapping gives; identical pixels on a second
// render; a non-trivial default view), standard output, bad input, the exit status without EGL,
// and that a moved obstacle fails the golden comparison with the three pictures saved.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"
#include "app/config/scenario_meshes.hpp"
#include "app/render/camera.hpp"
#include "app/render/image.hpp"
#include "tests/app/render/golden_support.hpp"
#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

namespace fs = std::filesystem;
using namespace app::render;

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("ptnav_render_test_" + name); }

double rgb_distance(const std::uint8_t* a, const std::uint8_t* b) {
  const double dr = a[0] - b[0], dg = a[1] - b[1], db = a[2] - b[2];
  return std::sqrt(dr * dr + dg * dg + db * db);
}

// The most common colour of the image (the free ground in a top view).
std::array<std::uint8_t, 3> modal_colour(const Image& img) {
  std::map<std::array<std::uint8_t, 3>, long> count;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3) ++count[{img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]}];
  return std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
}

const char* kScenarios[] = {"indoor", "disturbances", "bridge", "bridge-detour", "grassland"};

TEST(RenderCommand, TopViewShowsEveryObstacleAtItsCentrePixel) {
  for (const char* name : kScenarios) {
    const fs::path out = tmp(std::string(name) + "_top.png");
    const CommandResult r = run_command(bin() + " render " + name + " --camera top --size 600x400 --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const Image img = read_png(out.string());
    ASSERT_EQ(img.width, 600);
    ASSERT_EQ(img.height, 400);
    const std::array<std::uint8_t, 3> ground = modal_colour(img);
    const Scenario sc = app::load_scenario(app::resolve_scenario_path(name));
    int checked = 0;
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
      Eigen::Vector2d c;
      if (const auto* b = std::get_if<BoxObstacle>(&sc.obstacles[i])) c = b->center.head<2>();
      else if (const auto* y = std::get_if<CylinderObstacle>(&sc.obstacles[i])) c = y->center;
      else c = std::get<MeshObstacle>(sc.obstacles[i]).position.head<2>();
      const Eigen::Vector2d px = top_pixel(sc.bounds, 600, 400, c.x(), c.y());
      const int col = std::clamp(static_cast<int>(std::floor(px.x())), 0, 599);
      const int row = std::clamp(static_cast<int>(std::floor(px.y())), 0, 399);
      const double d = rgb_distance(img.at(col, row), ground.data());
      EXPECT_GE(d, 40.0) << name << " obstacles[" << i << "] at (" << c.transpose() << ") -> pixel (" << col << ", "
                         << row << "): RGB distance " << d << " from the free ground";
      ++checked;
    }
    EXPECT_GT(checked, 0) << name;
  }
}

TEST(RenderCommand, TheTopViewMapsWorldToPixelsLinearly) {
  // indoor: the outer walls are 0.2 m thick along the bounds, so the outermost pixel columns and
  // rows are wall, and the pixel one wall-thickness in is ground
  const fs::path out = tmp("indoor_map.png");
  ASSERT_EQ(run_command(bin() + " render indoor --camera top --size 600x400 --out " + out.string()).status, 0);
  const Image img = read_png(out.string());
  const std::array<std::uint8_t, 3> ground = modal_colour(img);
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 200}, {599, 200}, {300, 0}, {450, 399}})
    EXPECT_GE(rgb_distance(img.at(x, y), ground.data()), 40.0) << x << "," << y;
  // 0.3 m in from the west wall (0.2 m thick) is free ground: x = -9.7 -> column 9
  const Eigen::Vector2d p = top_pixel(app::load_scenario(app::resolve_scenario_path("indoor")).bounds, 600, 400, -9.65, -5.5);
  EXPECT_LT(rgb_distance(img.at(static_cast<int>(p.x()), static_cast<int>(p.y())), ground.data()), 40.0);
}

TEST(RenderCommand, RenderingTwiceGivesIdenticalPixels) {
  const fs::path a = tmp("twice_a.png"), b = tmp("twice_b.png");
  for (const fs::path& p : {a, b})
    ASSERT_EQ(run_command(bin() + " render grassland --camera top --size 600x400 --out " + p.string()).status, 0);
  EXPECT_EQ(read_png(a.string()), read_png(b.string()));
}

TEST(RenderCommand, TheDefaultCameraGivesANonTrivialImage) {
  const fs::path out = tmp("default.png");
  const CommandResult r = run_command(bin() + " render bridge --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const Image img = read_png(out.string());
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 480);
  std::map<std::array<std::uint8_t, 3>, long> colours;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3) ++colours[{img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]}];
  EXPECT_GT(colours.size(), 50u);
  const std::array<std::uint8_t, 3> corner{img.rgb[0], img.rgb[1], img.rgb[2]};  // the background
  EXPECT_LT(colours[corner], static_cast<long>(0.8 * img.width * img.height)) << "mostly background";
}

TEST(RenderCommand, WritesThePngToStandardOutput) {
  const fs::path out = tmp("stdout.png");
  const CommandResult r =
      run_command(bin() + " render indoor --size 64x48 --msaa 4 --out - > " + out.string() + " 2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.output;
  const Image img = read_png(out.string());
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
}

TEST(RenderCommand, BadInputExitsWithTwoSayingWhy) {
  struct Case {
    std::string args, words;
  };
  for (const Case& c : std::vector<Case>{{"indoor --out x.png --camera sideways", "--camera 'sideways'"},
                                         {"indoor --out x.png --camera 1,2,3", "six numbers"},
                                         {"indoor --out x.png --size 0x10", "--size '0x10'"},
                                         {"indoor --out x.png --msaa 99", "--msaa 99"},
                                         {"indoor", "--out"},
                                         {"indoor --out x.png --time 3", "need --run"},
                                         {"no_such_scenario --out x.png", "no_such_scenario"}}) {
    const CommandResult r = run_command(bin() + " render " + c.args);
    EXPECT_EQ(r.status, app::kExitBadInput) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.words), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST(RenderCommand, NoEglDisplayHasItsOwnExitStatusNamingTheError) {
  // GLVND finds no EGL vendor library: no display can be made
  const CommandResult r = run_command("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json " + bin() +
                                      " render indoor --out " + tmp("noegl.png").string());
  EXPECT_EQ(r.status, app::kExitRenderError) << r.output;
  EXPECT_NE(r.output.find("EGL_"), std::string::npos) << r.output;
}

TEST(RenderCommand, AMomentOfARunIsTheSameForTheSameSeed) {
  const fs::path a = tmp("run_a.png"), b = tmp("run_b.png");
  for (const fs::path& p : {a, b}) {
    const CommandResult r = run_command(bin() + " render bridge --run --fast --time 3 --camera chase --size 320x240 --out " + p.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("t = 3.00 s"), std::string::npos) << r.output;
  }
  EXPECT_EQ(read_png(a.string()), read_png(b.string()));
}

TEST(RenderCommand, RunWritesSnapshotsOffTheControlThread) {
  const fs::path dir = tmp("snapshots");
  fs::remove_all(dir);
  const CommandResult r = run_command(bin() + " run bridge --headless --fast --timeout 4.5 --snapshot-every 2 --snapshot-dir " +
                                      dir.string());
  EXPECT_EQ(r.status, app::kExitTimeout) << r.output;  // the run times out; the snapshots are there
  for (const char* f : {"t00000.00.png", "t00002.00.png", "t00004.00.png"}) {
    ASSERT_TRUE(fs::exists(dir / f)) << f << "\n" << r.output;
    EXPECT_EQ(read_png((dir / f).string()).width, 640);
  }
  EXPECT_NE(r.output.find("snapshots: 3 written"), std::string::npos) << r.output;
  // a second run with the same seed gives the same pictures
  const fs::path again = tmp("snapshots_again");
  fs::remove_all(again);
  ASSERT_EQ(run_command(bin() + " run bridge --headless --fast --timeout 4.5 --snapshot-every 2 --snapshot-dir " +
                        again.string()).status, app::kExitTimeout);
  EXPECT_EQ(read_png((dir / "t00004.00.png").string()), read_png((again / "t00004.00.png").string()));
}

TEST(RenderCommand, AMovedObstacleFailsTheComparisonWithThreePicturesSaved) {
  const std::string path = app::resolve_scenario_path("indoor");
  Scenario sc = app::load_scenario(path);
  OffscreenRenderer renderer;
  const RenderTarget t{320, 240, 0};
  const auto draw = [&](const Scenario& s) {
    const Scene scene = build_scene(s, {}, &a1_model());
    return renderer.render(scene, view_projection(parse_camera("top"), scene, t.width, t.height), t);
  };
  const fs::path golden = tmp("moved_golden"), failures = tmp("moved_failures");
  fs::remove_all(golden);
  fs::remove_all(failures);
  fs::create_directories(golden);
  write_png(draw(sc), (golden / "indoor_top.png").string());
  EXPECT_TRUE(matches_golden("indoor_top", draw(sc), renderer, golden, failures));  // unchanged: passes
  // the west hallway wall (0.3 x 11 m), 1 m east. Note: Drake's 99.5 % lets a small change pass:
  // moving a 1.2 x 0.8 m clutter box of this 20 x 20 m hall by 1 m changes about 0.4 % of the values.
  std::get<BoxObstacle>(sc.obstacles.at(4)).center.x() += 1.0;
  const ::testing::AssertionResult r = matches_golden("indoor_top", draw(sc), renderer, golden, failures);
  ASSERT_FALSE(r);
  const std::string msg = r.message();
  for (const char* f : {"indoor_top.actual.png", "indoor_top.expected.png", "indoor_top.diff.png"}) {
    EXPECT_TRUE(fs::exists(failures / f)) << f;
    EXPECT_NE(msg.find((failures / f).string()), std::string::npos) << msg;
  }
  for (const char* w : {"max delta", "channel values", "RMS", "GL_RENDERER", "GL_VERSION"})
    EXPECT_NE(msg.find(w), std::string::npos) << w << "\n" << msg;
  std::printf("%s\n", msg.c_str());
}

}  // namespace
}  // namespace ptnav::testing
