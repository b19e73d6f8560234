// Screenshot regression of the off-screen renderer (app/render/): every built-in scenario
// (config/scenarios/*.yaml) from the top and the isometric camera, and two moments each of the
// indoor and bridge runs (headless, --fast, seed 1), against tests/golden/render/*.png.
// Regenerate after a deliberate change (review the pictures, then commit them):
//   UPDATE_GOLDEN=1 ctest --preset release -R render_golden
#include <algorithm>
#include <filesystem>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "app/backends/sim/sim_backend.hpp"
#include "app/config/app_config.hpp"
#include "app/config/scenario_io.hpp"
#include "app/config/scenario_meshes.hpp"
#include "app/cli/nav_session.hpp"
#include "app/render/camera.hpp"
#include "app/render/run_capture.hpp"
#include "tests/app/render/golden_support.hpp"
#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

namespace fs = std::filesystem;
using namespace app::render;

constexpr RenderTarget kGoldenSize{320, 240, 0};

std::vector<std::string> builtin_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(PTNAV_SOURCE_DIR) / "config" / "scenarios"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

OffscreenRenderer& renderer() {
  static OffscreenRenderer r;
  return r;
}

TEST(RenderGolden, EveryBuiltInScenarioTopAndIso) {
  const std::vector<std::string> names = builtin_scenarios();
  ASSERT_GE(names.size(), 5u);
  for (const std::string& name : names) {
    const std::string path = app::resolve_scenario_path(name);
    const Scenario sc = app::load_scenario(path);
    const Scene scene = build_scene(sc, app::load_scenario_meshes(sc, path), &a1_model());
    for (const char* cam : {"top", "iso"}) {
      const Image img = renderer().render(scene, view_projection(parse_camera(cam), scene, kGoldenSize.width,
                                                                 kGoldenSize.height), kGoldenSize);
      EXPECT_TRUE(matches_golden("scenario_" + name + "_" + cam, img, renderer()));
    }
  }
}

// Renders the iso view of a run of `name` at sim times t1 < t2 (headless, --fast, seed 1); the
// run stops after the second picture.
std::vector<Image> run_moments(const std::string& name, double t1, double t2) {
  const std::string path = app::resolve_scenario_path(name);
  const Scenario sc = app::load_scenario(path);
  const std::vector<TriangleMesh> meshes = app::load_scenario_meshes(sc, path);
  std::vector<Image> out;
  app::RunRequest req;
  req.scenario = name;
  req.fast = true;
  req.headless = true;
  req.seed = 1;
  req.observer = [&](app::RobotBackend* backend) -> std::unique_ptr<app::NavViewer> {
    return std::make_unique<RunCapture>(CaptureTimes{t1, t2 - t1}, app::link_pose_source(backend),
                                        [&](double, const RunOverlay& overlay) {
                                          if (out.size() >= 2) return;
                                          const Scene scene = build_scene(sc, meshes, &a1_model(), {}, &overlay);
                                          out.push_back(renderer().render(
                                              scene, view_projection(parse_camera("iso"), scene, kGoldenSize.width, kGoldenSize.height),
                                              kGoldenSize));
                                        });
  };
  AllowLogWarnings allow;  // the run may log warnings (e.g. replans); they are not what is tested
  (void)app::run_navigation(req, app::load_app_config(app::default_config_path()), {}, [&] { return out.size() >= 2; });
  return out;
}

TEST(RenderGolden, TwoMomentsOfTheIndoorRun) {
  const std::vector<Image> m = run_moments("indoor", 6.0, 16.0);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_TRUE(matches_golden("run_indoor_t6", m[0], renderer()));
  EXPECT_TRUE(matches_golden("run_indoor_t16", m[1], renderer()));
}

TEST(RenderGolden, TwoMomentsOfTheBridgeRun) {
  const std::vector<Image> m = run_moments("bridge", 6.0, 16.0);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_TRUE(matches_golden("run_bridge_t6", m[0], renderer()));
  EXPECT_TRUE(matches_golden("run_bridge_t16", m[1], renderer()));
}

}  // namespace
}  // namespace ptnav::testing
