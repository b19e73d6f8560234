// Planner benchmark (issue 5): ptnav (kinodynamic A* + MINCO optimisation) against OMPL RRT*,
// BIT* and SST under the same time budget, on the indoor scenario (start -> first goal) and on
// the fixed random set of core/DESIGN.md D17 (20 x 20 m, 0.1 m, 60 discs r in [0.3, 1.0] m,
// start (1, 1), goal (19, 19), seeds 1000…1019). One benchmark per (planner, map set), one
// iteration that plans every map; the counters are medians over the solved maps:
//   search_ms, opt_ms, total_ms (wall, the whole plan() call incl. its input checks) with their
//   _max over the maps, total_cpu_ms(_max) (the same on this thread's CPU clock: unaffected by
//   other processes, so comparable on a busy machine), opt_iters (L-BFGS iterations), duration_s, length_m, clearance_m (min map
//   clearance), success (fraction of the reachable maps), reachable (maps with a grid path at our
//   inflation), optimised (fraction of ptnav plans that kept the optimiser's trajectory).
// ptnav runs each map 5 times (median time); OMPL planners are anytime and use the whole budget
// (seeded per plan by PlannerParams::ompl.seed, so a run is repeatable up to the wall-clock budget).
// Tail latency (issue 14 item 4), all on this thread's CPU clock: cpu_{p50,p95,max} of the whole
// plan() call over the maps, and search_cpu_* / opt_cpu_* of its two phases (PlanBudget::cpu_now);
// tail = cpu_max / cpu_p50. BM_PlanTail does the same on 100 disc maps (seeds 1000…1099), and
// BM_Replan replans along each D17 map as a robot would (every 1 s, from the trajectory's state
// 0.1 s ahead with a seeded tracking offset, `previous` = the trajectory being followed), cold
// (warm_start off) and warm; quality: success, arrival time, clearance. PTNAV_BENCH_BASELINE=1: the
// planner without this tail measures, for before/after in one binary.
// Run: build/release/tests/planner_bench [--benchmark_filter=...]   (env PTNAV_BENCH_BUDGET_S, default 0.5)
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <numeric>
#include <string>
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

const std::vector<Query>& queries(bool random_set, int maps = 20) {
  static std::vector<Query> indoor, discs, discs100;
  std::vector<Query>& out = !random_set ? indoor : maps == 20 ? discs : discs100;
  if (!out.empty()) return out;
  const MappingParams mp;
  if (random_set) {
    for (std::uint64_t seed = kFirstDiscMapSeed; seed < kFirstDiscMapSeed + static_cast<std::uint64_t>(maps); ++seed) {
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

double wall_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Nearest-rank quantile of v (q in (0, 1]).
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
}

// name_p50, name_p95, name_max of v.
void tail_counters(benchmark::State& state, const std::string& name, const std::vector<double>& v) {
  state.counters[name + "_p50"] = quantile(v, 0.5);
  state.counters[name + "_p95"] = quantile(v, 0.95);
  state.counters[name + "_max"] = quantile(v, 1.0);
}

// The planner's parameters; PTNAV_BENCH_BASELINE=1 turns this session's tail measures off (the
// straight-line heuristic, no warm start: the planner as before issue 14 item 4) for before/after.
PlannerParams bench_params() {
  PlannerParams p;
  const char* e = std::getenv("PTNAV_BENCH_BASELINE");
  if (e && std::string(e) == "1") {
    p.astar.geodesic_heuristic = false;
    p.warm_start = false;
  }
  return p;
}

double budget_s() {
  const char* e = std::getenv("PTNAV_BENCH_BUDGET_S");
  return e ? std::atof(e) : 0.5;
}

void BM_Plan(benchmark::State& state, PlannerKind kind, bool random_set, int maps = 20) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const PlannerParams params = bench_params();
  using Clock = std::chrono::steady_clock;
  std::vector<double> search_ms, opt_ms, total_ms, cpu_ms, duration, length, clearance, iterations;
  std::vector<double> search_cpu, opt_cpu, expansions;
  int reachable = 0, solved = 0, optimised = 0;
  for (auto _ : state) {
    for (const Query& q : queries(random_set, maps)) {
      if (!grid_reachable(q.map, q.start, q.goal)) continue;
      ++reachable;
      const int repeats = kind == PlannerKind::kPtnav ? 5 : 1;
      std::vector<double> tot, se, op, cpu, sec, opc;
      PlanResult r;
      for (int k = 0; k < repeats; ++k) {
        PlanRequest req;
        req.start = q.start;
        req.goal = q.goal;
        const auto t0 = Clock::now();
        const double c0 = thread_cpu_s();
        PlanBudget budget{budget_s(), wall_s, thread_cpu_s};
        r = plan(q.map, req, kind, params, budget);
        tot.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t0).count());
        cpu.push_back(1e3 * (thread_cpu_s() - c0));
        se.push_back(1e3 * r.stats.search_time_s);
        op.push_back(1e3 * r.stats.optimisation_time_s);
        sec.push_back(1e3 * r.stats.search_cpu_s);
        opc.push_back(1e3 * r.stats.optimisation_cpu_s);
      }
      if (r.status != PlanStatus::kSuccess) continue;
      ++solved;
      optimised += r.stats.optimised ? 1 : 0;
      total_ms.push_back(median(tot));
      cpu_ms.push_back(median(cpu));
      search_ms.push_back(median(se));
      opt_ms.push_back(median(op));
      expansions.push_back(r.stats.expansions);
      search_cpu.push_back(median(sec));
      opt_cpu.push_back(median(opc));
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
  state.counters["count"] = static_cast<double>(cpu_ms.size());
  tail_counters(state, "cpu_ms", cpu_ms);
  tail_counters(state, "search_cpu_ms", search_cpu);
  tail_counters(state, "opt_cpu_ms", opt_cpu);
  tail_counters(state, "expansions", expansions);
  state.counters["tail"] = quantile(cpu_ms, 0.5) > 0 ? quantile(cpu_ms, 1.0) / quantile(cpu_ms, 0.5) : 0.0;
}

// Replanning along each D17 map as the navigator does: plan once from the start, then every
// `period` s of the trajectory being followed plan again from its state `latency` s ahead (the
// position offset by a seeded tracking error of up to 0.15 m, the velocity by up to 0.05 m/s),
// with `previous` = that trajectory, until less than 2 s of it is left (or 40 replans). Counters
// over all replans (the first plan of each map excluded): cpu_ms_* of the whole plan() call,
// search/opt phases, success (fraction of replans that returned a trajectory), warm (fraction
// whose optimiser started from the previous trajectory), optimised, and per map the arrival time
// (sum of the kept stretches plus the last trajectory) and min clearance.
void BM_Replan(benchmark::State& state) {
  PlannerParams params = bench_params();
  params.warm_start = state.range(0) != 0;  // Arg(1): warm_start on (off by default)
  const double period = 1.0, latency = 0.1;
  std::vector<double> cpu_ms, search_cpu, opt_cpu, arrival, clearance, iterations, expansions;
  int replans = 0, solved = 0, warm = 0, optimised = 0, maps = 0;
  for (auto _ : state) {
    for (const Query& q : queries(true)) {
      if (!grid_reachable(q.map, q.start, q.goal)) continue;
      std::mt19937_64 rng(77);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      PlanRequest req;
      req.start = q.start;
      req.goal = q.goal;
      PlanResult first = plan(q.map, req, PlannerKind::kPtnav, params, PlanBudget{budget_s(), wall_s, thread_cpu_s});
      if (first.status != PlanStatus::kSuccess) continue;
      ++maps;
      Trajectory current = first.trajectory;
      double travelled = 0.0, clear = 1e9;
      for (int k = 0; k < 40 && current.duration() > period + latency + 2.0; ++k) {
        const double ts = period + latency;
        const Eigen::Vector2d off(0.15 * unit(rng), 0.15 * unit(rng)), dv(0.05 * unit(rng), 0.05 * unit(rng));
        req = PlanRequest{};
        req.start = current.position(ts) + off;
        req.start_velocity = current.velocity(ts) + dv;
        if (req.start_velocity.norm() > params.limits.v_max) req.start_velocity *= params.limits.v_max / req.start_velocity.norm();
        req.start_acceleration = current.acceleration(ts);
        req.goal = q.goal;
        req.previous = &current;
        req.previous_time = ts;
        if (q.map.in_collision(req.start)) req.start = current.position(ts);  // the offset is a tracking error, not a crash
        ++replans;
        const double c0 = thread_cpu_s();
        PlanResult r = plan(q.map, req, PlannerKind::kPtnav, params, PlanBudget{budget_s(), wall_s, thread_cpu_s});
        const double c = 1e3 * (thread_cpu_s() - c0);
        if (r.status != PlanStatus::kSuccess) break;  // the robot follows `current` on to the goal
        for (double t = 0.0; t <= ts; t += 0.01) clear = std::min(clear, q.map.clearance(current.position(t)));
        travelled += ts;
        ++solved;
        cpu_ms.push_back(c);  // successful replans only, as the navigator's replan_cpu
        search_cpu.push_back(1e3 * r.stats.search_cpu_s);
        opt_cpu.push_back(1e3 * r.stats.optimisation_cpu_s);
        iterations.push_back(r.stats.optimiser_iterations);
        expansions.push_back(r.stats.expansions);
        warm += r.stats.warm_started ? 1 : 0;
        optimised += r.stats.optimised ? 1 : 0;
        current = std::move(r.trajectory);
      }
      for (double t = 0.0; t <= current.duration(); t += 0.01) clear = std::min(clear, q.map.clearance(current.position(t)));
      arrival.push_back(travelled + current.duration());
      clearance.push_back(clear);
    }
  }
  state.counters["maps"] = maps;
  state.counters["count"] = replans;
  state.counters["success"] = replans ? static_cast<double>(solved) / replans : 0.0;
  state.counters["warm"] = solved ? static_cast<double>(warm) / solved : 0.0;
  state.counters["optimised"] = solved ? static_cast<double>(optimised) / solved : 0.0;
  state.counters["opt_iters"] = median(iterations);
  state.counters["arrival_s_mean"] = arrival.empty() ? 0.0 : std::accumulate(arrival.begin(), arrival.end(), 0.0) / arrival.size();
  state.counters["clearance_m_min"] = clearance.empty() ? 0.0 : *std::min_element(clearance.begin(), clearance.end());
  state.counters["clearance_m"] = median(clearance);
  tail_counters(state, "cpu_ms", cpu_ms);
  tail_counters(state, "search_cpu_ms", search_cpu);
  tail_counters(state, "opt_cpu_ms", opt_cpu);
  tail_counters(state, "expansions", expansions);
  state.counters["tail"] = quantile(cpu_ms, 0.5) > 0 ? quantile(cpu_ms, 1.0) / quantile(cpu_ms, 0.5) : 0.0;
}

// Same maps, ptnav only: per-map duration ratio against each baseline is in the table above;
// this one reports λ_heu's effect (core/DESIGN.md D10: expansions and cost for λ_heu in {1, 2, 5}).
void BM_AstarLambda(benchmark::State& state) {
  PlannerParams params = bench_params();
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
BENCHMARK_CAPTURE(BM_Plan, ptnav_discs100, PlannerKind::kPtnav, true, 100)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Replan)->ArgName("warm")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AstarLambda)->Arg(1)->Arg(2)->Arg(3)->Arg(5)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ptnav

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
