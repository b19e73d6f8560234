// Benchmarks core/planning/minco.hpp and trajectory_optimizer.hpp (targets: core/DESIGN.md
// D17.2–3): MINCO energy + gradient propagation per piece (<= 1 us, linear in N) against a
// dense LU baseline of the same system; one full cost (13) + gradient evaluation per piece
// (<= 5 us); full optimisation wall time for N <= 20 (<= 5 ms) and N = 50 (<= 20 ms) on seeded
// random 20 m x 20 m disc maps.
//   build/release/tests/bench/minco_bench   (or the path cmake prints for the target)
#include <random>

#include <Eigen/Dense>
#include <benchmark/benchmark.h>

#include "core/planning/minco.hpp"
#include "core/planning/trajectory_optimizer.hpp"
#include "tests/core/planning/disc_map.hpp"

namespace ptnav {
namespace {

using Pva = Eigen::Matrix<double, 2, 3>;

struct Problem {
  Pva head{Pva::Zero()};
  Pva tail{Pva::Zero()};
  Eigen::Matrix2Xd q;
  Eigen::VectorXd t;
};

Problem wiggly_problem(int n) {
  std::mt19937 rng(static_cast<unsigned>(n));
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Problem p;
  p.q.resize(2, n - 1);
  for (int i = 0; i < n - 1; ++i) p.q.col(i) << 0.8 * (i + 1), u(rng);
  p.tail.col(0) << 0.8 * n, 0.0;
  p.t = Eigen::VectorXd::Constant(n, 0.8);
  for (int i = 0; i < n; ++i) p.t(i) += u(rng);
  return p;
}

// MINCO: set_parameters (band LU + solve), energy, its partial gradients, adjoint propagation.
void BM_MincoEnergyGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Problem p = wiggly_problem(n);
  MincoS3 minco(p.head, p.tail, n);
  Eigen::MatrixX2d gc(6 * n, 2);
  Eigen::VectorXd gt(n);
  Eigen::Matrix2Xd gq(2, n - 1);
  for (auto _ : state) {
    minco.set_parameters(p.q, p.t);
    double e = minco.energy();
    gc.setZero();
    gt.setZero();
    minco.add_energy_gradient(&gc, &gt);
    minco.propagate_gradient(&gc, &gt, &gq);
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(gq.data());
  }
  state.counters["us_per_piece"] = benchmark::Counter(static_cast<double>(n) * 1e-6,
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}
BENCHMARK(BM_MincoEnergyGradient)->Arg(5)->Arg(20)->Arg(100)->Arg(1000);

// Baseline: the same 6N x 6N system assembled densely and solved by Eigen's partial-pivot LU.
void BM_DenseLuBaseline(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Problem p = wiggly_problem(n);
  MincoS3 minco(p.head, p.tail, n);
  minco.set_parameters(p.q, p.t);
  // Recover A column by column from the band solver would be circular; assemble it directly.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6 * n, 6 * n);
  Eigen::MatrixX2d b = Eigen::MatrixX2d::Zero(6 * n, 2);
  a(0, 0) = 1.0;
  a(1, 1) = 1.0;
  a(2, 2) = 2.0;
  for (int i = 0; i < n; ++i) {
    const double t = p.t(i);
    const int c = 6 * i, r = 6 * i + 3;
    Eigen::Matrix<double, 6, 1> pos, vel, acc;
    pos << 1, t, t * t, t * t * t, t * t * t * t, t * t * t * t * t;
    vel << 0, 1, 2 * t, 3 * t * t, 4 * t * t * t, 5 * t * t * t * t;
    acc << 0, 0, 2, 6 * t, 12 * t * t, 20 * t * t * t;
    if (i + 1 < n) {
      a.block<1, 3>(r, c + 3) << 6, 24 * t, 60 * t * t;
      a(r, c + 9) = -6;
      a.block<1, 2>(r + 1, c + 4) << 24, 120 * t;
      a(r + 1, c + 10) = -24;
      a.block<1, 6>(r + 2, c) = pos.transpose();
      a.block<1, 6>(r + 3, c) = pos.transpose();
      a.block<1, 6>(r + 4, c) = vel.transpose();
      a.block<1, 6>(r + 5, c) = acc.transpose();
      a(r + 3, c + 6) = -1;
      a(r + 4, c + 7) = -1;
      a(r + 5, c + 8) = -2;
      b.row(r + 2) = p.q.col(i).transpose();
    } else {
      a.block<1, 6>(r, c) = pos.transpose();
      a.block<1, 6>(r + 1, c) = vel.transpose();
      a.block<1, 6>(r + 2, c) = acc.transpose();
      b.row(r) = p.tail.col(0).transpose();
    }
  }
  for (auto _ : state) {
    Eigen::MatrixX2d c = a.partialPivLu().solve(b);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["us_per_piece"] = benchmark::Counter(static_cast<double>(n) * 1e-6,
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}
BENCHMARK(BM_DenseLuBaseline)->Arg(5)->Arg(20)->Arg(100);

// A seeded random 20 m x 20 m map with 60 discs (core/DESIGN.md D17's benchmark spec:
// 60 discs, inflation 0.3 m), kept clear around the start (1, 1) and goal (19, 19).
testing::DiscMap random_map(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 20.0), ur(0.2, 0.6);
  testing::DiscMap map;
  map.lo = {0.0, 0.0};
  map.hi = {20.0, 20.0};
  while (map.discs.size() < 60) {
    const Eigen::Vector2d c(u(rng), u(rng));
    if ((c - Eigen::Vector2d(1, 1)).norm() < 2.0 || (c - Eigen::Vector2d(19, 19)).norm() < 2.0) continue;
    map.discs.push_back({c, ur(rng)});
  }
  return map;
}

struct Case {
  testing::DiscMap map;
  OptimizerInput input;
};

// Guess from the grid path, cut into n pieces; false when the map has no path.
bool make_case(unsigned seed, int n, Case* out) {
  out->map = random_map(seed);
  const std::vector<Eigen::Vector2d> path = testing::grid_path(out->map, {1, 1}, {19, 19});
  if (path.empty()) return false;
  const Trajectory guess = testing::polyline(path, 0.5);
  out->input = make_optimizer_input(guess, guess.length() / n);
  out->input.head.rightCols<2>().setZero();
  out->input.tail.rightCols<2>().setZero();
  return out->input.durations.size() == n;
}

// One cost (13) + gradient evaluation (60 discs; the disc map's nearest-obstacle query scans all
// 60, so this includes ~1000 disc distance evaluations per piece).
void BM_FullCostGradient(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Case c;
  unsigned seed = 1000;
  while (!make_case(seed, n, &c)) ++seed;
  TrajectoryCost cost(TrajectoryOptimizerParams{}, c.map, c.input);
  const Eigen::VectorXd x = cost.pack(c.input.waypoints, c.input.durations);
  Eigen::VectorXd g(x.size());
  for (auto _ : state) benchmark::DoNotOptimize(cost.evaluate_x(x, &g));
  state.counters["us_per_piece"] = benchmark::Counter(static_cast<double>(n) * 1e-6,
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}
BENCHMARK(BM_FullCostGradient)->Arg(5)->Arg(20)->Arg(50)->Arg(100);

// The same on an empty map: the optimiser's own cost without map queries.
void BM_FullCostGradientEmptyMap(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Case c;
  unsigned seed = 1000;
  while (!make_case(seed, n, &c)) ++seed;
  testing::DiscMap empty;
  TrajectoryCost cost(TrajectoryOptimizerParams{}, empty, c.input);
  const Eigen::VectorXd x = cost.pack(c.input.waypoints, c.input.durations);
  Eigen::VectorXd g(x.size());
  for (auto _ : state) benchmark::DoNotOptimize(cost.evaluate_x(x, &g));
  state.counters["us_per_piece"] = benchmark::Counter(static_cast<double>(n) * 1e-6,
                                                      benchmark::Counter::kIsIterationInvariantRate |
                                                          benchmark::Counter::kInvert);
}
BENCHMARK(BM_FullCostGradientEmptyMap)->Arg(5)->Arg(20)->Arg(50)->Arg(100);

// Full optimisation (all restarts and the post-check) over 10 seeded maps, cycling.
void BM_Optimize(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Case> cases;
  for (unsigned seed = 1000; cases.size() < 10 && seed < 1100; ++seed) {
    Case c;
    if (make_case(seed, n, &c)) cases.push_back(std::move(c));
  }
  const TrajectoryOptimizerParams params;
  std::size_t k = 0;
  int ok = 0, runs = 0, iterations = 0;
  double speedup = 0.0;
  for (auto _ : state) {
    const Case& c = cases[k++ % cases.size()];
    const OptimizeResult r = optimize_trajectory(params, c.map, c.input);
    ok += r.status == OptimizeStatus::kSuccess;
    iterations += r.iterations;
    speedup += c.input.durations.sum() / r.trajectory.duration();
    ++runs;
  }
  state.counters["success_rate"] = static_cast<double>(ok) / runs;
  state.counters["iterations"] = static_cast<double>(iterations) / runs;
  state.counters["guess_over_result_time"] = speedup / runs;
  state.counters["maps"] = static_cast<double>(cases.size());
}
BENCHMARK(BM_Optimize)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ptnav

BENCHMARK_MAIN();
