// Planner benchmark (issue 5): ptnav (kinodynamic A* + MINCO optimisation) against OMPL RRT*,
// BIT* and SST under the same time budget, on the indoor scenario (start -> first goal) and on
// the fixed random set of planning-anchors §9 (20 x 20 m, 0.1 m, 60 discs r in [0.3, 1.0] m,
// start (1, 1), goal (19, 19), seeds 1000…1019). One benchmark per (planner, map set), one
// iteration that plans every map; the counters are medians over the solved maps:
//   search_ms, opt_ms, total_ms (wall, the whole plan() call incl. its input checks) with their
//   _max over the maps, total_cpu_ms(_max) (the same on this thread's CPU clock: unaffected by
//   other processes, so comparable on a busy machine), opt_iters (L-BFGS iterations), duration_s, length_m, clearance_m (min map
//   clearance), success (fraction of the reachable maps), reachable (maps with a grid path at our
//   inflation), optimised (fraction of ptnav plans that kept the optimiser's trajectory).
// ptnav runs each map 5 times (median time); OMPL planners are anytime and use the whole budget
// (seeded per plan by PlannerParams::ompl.seed, so a run is repeatable up to the wall-clock budget).
// Run: build/release/tests/planner_bench [--benchmark_filter=...]   (env PTNAV_BENCH_BUDGET_S, default 0.5)
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include "app/config/scenario_io.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "core/planning/planner.hpp"
#include "core/scenario/disc_maps.hpp"

namespace ptnav {
namespace {

struct Query {
  std::string name;
  GridPlanningMap map;
  Eigen::Vector2d start, goal;
};

const std::vector<Query>& queries(bool random_set) {
  static std::vector<Query> indoor, discs;
  std::vector<Query>& out = random_set ? discs : indoor;
  if (!out.empty()) return out;
  const MappingParams mp;
  if (random_set) {
    for (std::uint64_t seed = kFirstDiscMapSeed; seed < kFirstDiscMapSeed + 20; ++seed) {
      const Scenario s = disc_map(seed);
      out.push_back({s.name, GridPlanningMap::from_scenario(s, {}, mp), s.robot.start.head<2>(), s.goals[0].position});
    }
  } else {
    const Scenario s = app::load_scenario(app::resolve_scenario_path("indoor"));
    out.push_back({"indoor", GridPlanningMap::from_scenario(s, {}, mp), s.robot.start.head<2>(), s.goals[0].position});
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// This thread's CPU time [s]: total_cpu_ms is what the plan cost, whatever else the machine runs.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double budget_s() {
  const char* e = std::getenv("PTNAV_BENCH_BUDGET_S");
  return e ? std::atof(e) : 0.5;
}

void BM_Plan(benchmark::State& state, PlannerKind kind, bool random_set) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const PlannerParams params;
  using Clock = std::chrono::steady_clock;
  std::vector<double> search_ms, opt_ms, total_ms, cpu_ms, duration, length, clearance, iterations;
  int reachable = 0, solved = 0, optimised = 0;
  for (auto _ : state) {
    for (const Query& q : queries(random_set)) {
      if (!grid_reachable(q.map, q.start, q.goal)) continue;
      ++reachable;
      const int repeats = kind == PlannerKind::kPtnav ? 5 : 1;
      std::vector<double> tot, se, op, cpu;
      PlanResult r;
      for (int k = 0; k < repeats; ++k) {
        PlanRequest req;
        req.start = q.start;
        req.goal = q.goal;
        const auto t0 = Clock::now();
        const double c0 = thread_cpu_s();
        PlanBudget budget{budget_s(), [] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }};
        r = plan(q.map, req, kind, params, budget);
        tot.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
        cpu.push_back(1e3 * (thread_cpu_s() - c0));
        se.push_back(1e3 * r.stats.search_time_s);
        op.push_back(1e3 * r.stats.optimisation_time_s);
      }
      if (r.status != PlanStatus::kSuccess) continue;
      ++solved;
      optimised += r.stats.optimised ? 1 : 0;
      total_ms.push_back(median(tot));
      cpu_ms.push_back(median(cpu));
      search_ms.push_back(median(se));
      opt_ms.push_back(median(op));
      iterations.push_back(r.stats.optimiser_iterations);
      duration.push_back(r.trajectory.duration());
      length.push_back(r.trajectory.length());
      double c = 1e9;
      for (double t = 0.0; t <= r.trajectory.duration(); t += 0.01) c = std::min(c, q.map.clearance(r.trajectory.position(t)));
      clearance.push_back(c);
    }
  }
  state.counters["reachable"] = reachable;
  state.counters["success"] = reachable ? static_cast<double>(solved) / reachable : 0.0;
  state.counters["optimised"] = solved ? static_cast<double>(optimised) / solved : 0.0;
  const auto max_of = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
  state.counters["search_ms"] = median(search_ms);
  state.counters["search_ms_max"] = max_of(search_ms);
  state.counters["opt_ms"] = median(opt_ms);
  state.counters["opt_ms_max"] = max_of(opt_ms);
  state.counters["opt_iters"] = median(iterations);
  state.counters["total_ms"] = median(total_ms);
  state.counters["total_ms_max"] = max_of(total_ms);
  state.counters["total_cpu_ms"] = median(cpu_ms);
  state.counters["total_cpu_ms_max"] = max_of(cpu_ms);
  state.counters["duration_s"] = median(duration);
  state.counters["length_m"] = median(length);
  state.counters["clearance_m"] = median(clearance);
}

// Same maps, ptnav only: per-map duration ratio against each baseline is in the table above;
// this one reports λ_heu's effect (§10.10: expansions and cost for λ_heu in {1, 2, 5}).
void BM_AstarLambda(benchmark::State& state) {
  PlannerParams params;
  params.astar.lambda_heu = static_cast<double>(state.range(0));
  params.optimise = false;
  std::vector<double> expansions, cost, ms, duration;
  int solved = 0, reachable = 0;
  for (auto _ : state) {
    for (const Query& q : queries(true)) {
      if (!grid_reachable(q.map, q.start, q.goal)) continue;
      ++reachable;
      PlanRequest req;
      req.start = q.start;
      req.goal = q.goal;
      const auto t0 = std::chrono::steady_clock::now();
      const PlanResult r = plan(q.map, req, PlannerKind::kPtnav, params, PlanBudget{});
      ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (r.status != PlanStatus::kSuccess) continue;
      ++solved;
      expansions.push_back(r.stats.expansions);
      cost.push_back(r.stats.search_cost);
      duration.push_back(r.trajectory.duration());
    }
  }
  state.counters["success"] = reachable ? static_cast<double>(solved) / reachable : 0.0;
  state.counters["expansions"] = median(expansions);
  state.counters["cost"] = median(cost);
  state.counters["search_ms"] = median(ms);
  state.counters["duration_s"] = median(duration);
}

BENCHMARK_CAPTURE(BM_Plan, ptnav_indoor, PlannerKind::kPtnav, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, rrtstar_indoor, PlannerKind::kRrtStar, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, bitstar_indoor, PlannerKind::kBitStar, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, sst_indoor, PlannerKind::kSst, false)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, ptnav_discs, PlannerKind::kPtnav, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, rrtstar_discs, PlannerKind::kRrtStar, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, bitstar_discs, PlannerKind::kBitStar, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, sst_discs, PlannerKind::kSst, true)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AstarLambda)->Arg(1)->Arg(2)->Arg(3)->Arg(5)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ptnav

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
