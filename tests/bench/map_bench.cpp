// The live map update (issue 14): the incremental (dirty-region) update of GridPlanningMap against
// the full rebuild it replaces, side by side on the same LiDAR sweeps. The sweeps are real: the
// simulated A1 walks the indoor and grassland scenarios (0.4 m/s forward, 8 s, 10 Hz LiDAR), and
// every benchmark iteration feeds all of them into a fresh map; the counter is per sweep.
//   ./build/release/tests/map_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "app/config/app_config.hpp"
#include "app/config/asset_paths.hpp"
#include "app/config/scenario_io.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "physics/simulation.hpp"

namespace ptnav::app {
namespace {

struct Recorded {
  Scenario scenario;
  std::vector<std::vector<Eigen::Vector3d>> sweeps;
};

// The sweeps of an 8 s walk (computed once per scenario).
const Recorded& sweeps(const std::string& name) {
  static std::map<std::string, Recorded> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Recorded r;
  physics::SimPaths paths;
  paths.urdf_file = source_path("assets/a1/a1.urdf");
  paths.scenario_file = resolve_scenario_path(name);
  r.scenario = load_scenario(paths.scenario_file);
  paths.resolve_mesh = scenario_file_resolver(paths.scenario_file);
  const AppConfig config = load_app_config(default_config_path());
  physics::Simulation sim(r.scenario, config.sim, 1, paths);
  (void)sim.set_command(0.4, 0.0, 0.1);
  while (sim.time() < 8.0) {
    sim.step(0.02);
    if (auto scan = sim.lidar_scan()) {
      r.sweeps.push_back(scan->points_W);
    }
  }
  return cache.emplace(name, std::move(r)).first->second;
}

// arg 0: the incremental update; arg 1: the same update followed by a full rebuild of every
// derived layer and field (what every sweep cost before).
void BM_MapUpdate(benchmark::State& state, const std::string& name) {
  const Recorded& rec = sweeps(name);
  const bool full = state.range(0) == 1;
  const AppConfig config = load_app_config(default_config_path());
  double total = 0.0, first = 0.0, worst = 0.0;
  std::int64_t n = 0;
  for (auto _ : state) {
    GridPlanningMap map(ElevationMap(rec.scenario.bounds.min, rec.scenario.bounds.max, config.mapping));
    for (std::size_t k = 0; k < rec.sweeps.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      map.insert_point_cloud(rec.sweeps[k]);
      if (full) map.rebuild();
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      total += dt;
      if (k == 0) first += dt;
      else worst = std::max(worst, dt);
      ++n;
    }
    benchmark::DoNotOptimize(map.clearance(rec.scenario.robot.start.head<2>()));
  }
  state.counters["sweeps"] = static_cast<double>(rec.sweeps.size());
  state.counters["mean_ms"] = 1e3 * total / static_cast<double>(std::max<std::int64_t>(1, n));
  state.counters["first_ms"] = 1e3 * first / static_cast<double>(state.iterations());
  state.counters["max_later_ms"] = 1e3 * worst;
}
BENCHMARK_CAPTURE(BM_MapUpdate, indoor, std::string("indoor"))->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_MapUpdate, grassland, std::string("grassland"))->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace ptnav::app

BENCHMARK_MAIN();
