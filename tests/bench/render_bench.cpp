// Off-screen rendering speed (app/render/, EGL surfaceless on Mesa llvmpipe here): context
// creation, the first frame (shader and framebuffer set-up), and the steady 640x480 frame of the
// indoor hall with the robot and a plan, and of a rough-terrain scene of about 100k triangles;
// each frame with and without 4x MSAA. Target (issue 13, 2 cores): steady indoor frame <= 30 ms.
//   build/release/tests/render_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include "app/config/scenario_io.hpp"
#include "app/render/camera.hpp"
#include "app/render/offscreen_renderer.hpp"
#include "app/render/scene.hpp"

namespace {

using namespace ptnav;
using namespace ptnav::app::render;

// indoor with the robot standing at the start and a plan drawn along the S-shaped hallway
Scene indoor_scene() {
  const Scenario sc = app::load_scenario(app::resolve_scenario_path("indoor"));
  RunOverlay o;
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(-8, -8), Eigen::Vector2d(0, -8.5), Eigen::Vector2d(8, -8),
                                   Eigen::Vector2d(8.5, 0), Eigen::Vector2d(8, 8)})
    o.plan.emplace_back(p.x(), p.y(), 0.0);
  o.path = {Eigen::Vector3d(-8, -8, 0.3), Eigen::Vector3d(-6, -8.2, 0.3)};
  o.target = Eigen::Vector2d(-5.5, -8.2);
  o.links = standing_links(a1_model(), sc);
  return build_scene(sc, {}, &a1_model(), {}, &o);
}

// a 16 x 16 m rough patch sampled every 0.075 m: about 91k terrain triangles
Scene rough_scene() {
  Scenario sc;
  sc.name = "rough";
  sc.bounds.min = {-8, -8};
  sc.bounds.max = {8, 8};
  Rough r;
  r.min = {-8, -8};
  r.max = {8, 8};
  r.amplitude = 0.15;
  r.wavelength = 1.0;
  sc.terrain.push_back(r);
  SceneOptions opt;
  opt.terrain_cell = 0.075;
  opt.ground_tile = 0.6;
  return build_scene(sc, {}, &a1_model(), opt);
}

void BM_ContextCreation(benchmark::State& state) {
  for (auto _ : state) {
    OffscreenRenderer r;
    benchmark::DoNotOptimize(&r);
  }
}
BENCHMARK(BM_ContextCreation)->Unit(benchmark::kMillisecond);

void BM_FirstFrame(benchmark::State& state) {  // context + program + framebuffer + one indoor frame
  const Scene scene = indoor_scene();
  const RenderTarget t{640, 480, static_cast<int>(state.range(0))};
  const Eigen::Matrix4d vp = view_projection(parse_camera("iso"), scene, t.width, t.height);
  for (auto _ : state) {
    OffscreenRenderer r;
    benchmark::DoNotOptimize(r.render(scene, vp, t));
  }
}
BENCHMARK(BM_FirstFrame)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);

void steady(benchmark::State& state, const Scene& scene) {
  OffscreenRenderer r;
  const RenderTarget t{640, 480, static_cast<int>(state.range(0))};
  const Eigen::Matrix4d vp = view_projection(parse_camera("iso"), scene, t.width, t.height);
  r.set_scene(scene);
  (void)r.draw(vp, t);  // warm: program and framebuffers exist
  for (auto _ : state) benchmark::DoNotOptimize(r.draw(vp, t));
  state.counters["triangles"] = static_cast<double>(scene.triangles());
}

void BM_SteadyFrameIndoorRobotPlan(benchmark::State& state) { steady(state, indoor_scene()); }
BENCHMARK(BM_SteadyFrameIndoorRobotPlan)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_SteadyFrameRoughTerrain100k(benchmark::State& state) { steady(state, rough_scene()); }
BENCHMARK(BM_SteadyFrameRoughTerrain100k)->Arg(0)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_BuildSceneIndoor(benchmark::State& state) {  // the CPU side: scene from the scenario
  for (auto _ : state) benchmark::DoNotOptimize(indoor_scene());
}
BENCHMARK(BM_BuildSceneIndoor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
