// Benchmarks of the simulated A1 (physics/simulation.hpp): real-time factor trotting at 0.5 m/s in
// the indoor scenario with the LiDAR off and on, and the cost of one LiDAR revolution.
// Run: build/release/tests/physics_bench   (counters: rtf = simulated seconds per CPU second)
#include <benchmark/benchmark.h>

#include "app/scenario_io.hpp"
#include "physics/simulation.hpp"

namespace {

using ptnav::physics::SimParams;
using ptnav::physics::SimPaths;
using ptnav::physics::Simulation;

SimPaths paths() {
  SimPaths p;
  p.urdf_file = std::string(PTNAV_SOURCE_DIR) + "/assets/a1/a1.urdf";
  p.source_root = PTNAV_SOURCE_DIR;
  p.scenario_file = ptnav::app::resolve_scenario_path("indoor");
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

// One 16 x 360 LiDAR revolution in the indoor scenario.
void BM_LidarScanIndoor(benchmark::State& state) {
  const SimPaths p = paths();
  const ptnav::Scenario scenario = ptnav::app::load_scenario(p.scenario_file);
  Simulation sim(scenario, SimParams{}, 1, p);
  std::size_t points = 0;
  for (auto _ : state) {
    const auto scan = sim.scan_now();
    points = scan.points.size();
    benchmark::DoNotOptimize(scan.points.data());
  }
  state.counters["rays"] = static_cast<double>(sim.params().lidar.beams * sim.params().lidar.samples_per_rev);
  state.counters["points"] = static_cast<double>(points);
}

BENCHMARK(BM_TrotIndoorLidarOff)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->MinTime(3.0);
BENCHMARK(BM_TrotIndoorLidarOn)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->MinTime(3.0);
BENCHMARK(BM_LidarScanIndoor)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
