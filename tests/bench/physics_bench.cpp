// Benchmarks of the simulated A1 (physics/simulation.hpp): real-time factor trotting at 0.5 m/s in
// the indoor scenario with the LiDAR off and on, and the cost of one LiDAR revolution (indoor, grassland).
// Run: build/release/tests/physics_bench   (counters: rtf = simulated seconds per CPU second)
#include <benchmark/benchmark.h>

#include "app/config/asset_paths.hpp"
#include "app/config/scenario_io.hpp"
#include "physics/simulation.hpp"

namespace {

using ptnav::physics::SimParams;
using ptnav::physics::SimPaths;
using ptnav::physics::Simulation;

SimPaths paths(const char* scenario = "indoor") {
  SimPaths p;
  p.urdf_file = ptnav::app::source_path("assets/a1/a1.urdf");
  p.scenario_file = ptnav::app::resolve_scenario_path(scenario);
  p.resolve_mesh = ptnav::app::scenario_file_resolver(p.scenario_file);
  return p;
}

// One iteration = 1 s of simulated trotting at 0.5 m/s, 0.5 rad/s (after a 1 s warm-up outside the timing).
void trot(benchmark::State& state, bool lidar) {
  const SimPaths p = paths();
  const ptnav::Scenario scenario = ptnav::app::load_scenario(p.scenario_file);
  SimParams params;
  params.lidar.enabled = lidar;
  Simulation sim(scenario, params, 1, p);
  sim.set_command(0.5, 0.0, 0.5);  // a 1 m circle that stays clear of the clutter
  sim.step(1.0);
  long scans = 0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      sim.step(0.001);
      if (sim.lidar_scan()) ++scans;
    }
    benchmark::DoNotOptimize(sim.state().p_WB);
  }
  state.counters["rtf"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["scans"] = static_cast<double>(scans);
  state.counters["fallen"] = sim.state().fallen ? 1 : 0;
}
void BM_TrotIndoorLidarOff(benchmark::State& state) { trot(state, false); }
void BM_TrotIndoorLidarOn(benchmark::State& state) { trot(state, true); }

// One 16 x 360 LiDAR revolution at the robot's start in the indoor scenario (boxes and cylinders
// on flat ground) and in grassland standing in its rough band (x in [-4.5, -1]: heightfields
// around, furrow ramps, tree and rock meshes) and on the furrows (x = 2). Grassland side by side:
// arg 1 = the terrain's rays by our grid walk (physics/heightfield_ray.hpp, the default), arg 0 =
// Bullet's heightfield ray test (lidar.terrain_ray_walk=false); the scans are identical
// (heightfield_ray_test).
void lidar_scan(benchmark::State& state, const char* name, const Eigen::Vector3d* start = nullptr) {
  const SimPaths p = paths(name);
  ptnav::Scenario scenario = ptnav::app::load_scenario(p.scenario_file);
  if (start) scenario.robot.start = *start;
  SimParams params;
  params.lidar.terrain_ray_walk = state.range(0) == 1;
  Simulation sim(scenario, params, 1, p);
  std::size_t points = 0;
  for (auto _ : state) {
    const auto scan = sim.scan_now();
    points = scan.points_W.size();
    benchmark::DoNotOptimize(scan.points_W.data());
  }
  state.counters["rays"] = static_cast<double>(sim.params().lidar.beams * sim.params().lidar.samples_per_rev);
  state.counters["points"] = static_cast<double>(points);
}
void BM_LidarScanIndoor(benchmark::State& state) { lidar_scan(state, "indoor"); }
void BM_LidarScanGrassland(benchmark::State& state) {
  const Eigen::Vector3d in_rough_band(-3.0, 0.0, 0.0);
  lidar_scan(state, "grassland", &in_rough_band);
}
void BM_LidarScanGrasslandFurrows(benchmark::State& state) {
  const Eigen::Vector3d on_furrows(2.0, -1.0, 0.0);
  lidar_scan(state, "grassland", &on_furrows);
}

BENCHMARK(BM_TrotIndoorLidarOff)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->MinTime(3.0);
BENCHMARK(BM_TrotIndoorLidarOn)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->MinTime(3.0);
BENCHMARK(BM_LidarScanIndoor)->Arg(1)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_LidarScanGrassland)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();
BENCHMARK(BM_LidarScanGrasslandFurrows)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
