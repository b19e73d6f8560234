// Benchmarks of the reactive planner's tick (core/control/reactive_controller.hpp): one control
// step with the PT law (7) vs the CLF baseline (9), side by side in the same run, plus the pieces
// (allocation (6) alone, the integrated-gain law step) and the planner's feasible-T helper.
// Run: build/release/tests/reactive_bench
#include <numbers>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/control/closed_loop_sim.hpp"
#include "core/control/reactive_controller.hpp"
#include "core/control/reactive_laws.hpp"

namespace ptnav {
namespace {

constexpr int kN = 1024;  // distinct inputs cycled through (power of two)

std::vector<Pose2> random_poses() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> pos(-5, 5), ang(-std::numbers::pi, std::numbers::pi);
  std::vector<Pose2> v(kN);
  for (Pose2& p : v) p = {pos(rng), pos(rng), ang(rng)};
  return v;
}

std::vector<PolarState> random_states() {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> r(0.1, 10), d(-std::numbers::pi, std::numbers::pi);
  std::vector<PolarState> v(kN);
  for (PolarState& s : v) s = {r(rng), d(rng)};
  return v;
}

void step(benchmark::State& state, ReactiveController controller, bool limits) {
  ReactiveParams p;
  p.controller = controller;
  p.limits.enabled = limits;
  const std::vector<Pose2> poses = random_poses();
  ReactiveState st;
  set_reactive_target({0.5, -0.25}, 0.0, 4.0, &st);
  std::size_t i = 0;
  for (auto _ : state) {
    // t sweeps [0, T) so the PT step sees every part of its clock, including near T.
    const double t = static_cast<double>(i % 2000) * 0.002;
    ReactiveOutput out = step_reactive(p, poses[i & (kN - 1)], t, &st);
    benchmark::DoNotOptimize(out);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_StepPt(benchmark::State& s) { step(s, ReactiveController::kPtc, true); }
void BM_StepClf(benchmark::State& s) { step(s, ReactiveController::kClf, true); }
void BM_StepPtNoLimits(benchmark::State& s) { step(s, ReactiveController::kPtc, false); }
void BM_StepClfNoLimits(benchmark::State& s) { step(s, ReactiveController::kClf, false); }
BENCHMARK(BM_StepPt);
BENCHMARK(BM_StepClf);
BENCHMARK(BM_StepPtNoLimits);
BENCHMARK(BM_StepClfNoLimits);

void BM_Allocation(benchmark::State& state) {
  const std::vector<PolarState> s = random_states();
  std::size_t i = 0;
  for (auto _ : state) {
    const PolarState& x = s[i & (kN - 1)];
    BodyTwist u = allocate_twist(1.0, x, {-0.5 * x.r, -0.5 * x.delta});
    benchmark::DoNotOptimize(u);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Allocation);

void BM_PtLawStep(benchmark::State& state) {
  const PtLawParams p;
  const std::vector<PolarState> s = random_states();
  std::size_t i = 0;
  for (auto _ : state) {
    PolarRates v = pt_law_step(p, 4.0, s[i & (kN - 1)], static_cast<double>(i % 2000) * 0.002, 0.002);
    benchmark::DoNotOptimize(v);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PtLawStep);

void BM_ClfLawStep(benchmark::State& state) {
  const ClfLawParams p;
  const std::vector<PolarState> s = random_states();
  std::size_t i = 0;
  for (auto _ : state) {
    PolarRates v = clf_law_step(p, s[i & (kN - 1)], 0.002);
    benchmark::DoNotOptimize(v);
    ++i;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClfLawStep);

void BM_ChoosePrescribedTime(benchmark::State& state) {
  const ReactiveParams p;
  const std::vector<PolarState> s = random_states();
  std::size_t i = 0;
  for (auto _ : state) {
    PrescribedTimeChoice c = choose_prescribed_time(p, s[i & (kN - 1)], 0.5);
    benchmark::DoNotOptimize(c);
    ++i;
  }
}
BENCHMARK(BM_ChoosePrescribedTime)->Unit(benchmark::kMicrosecond);

// One whole Fig. 4(b) run: 15 s at 500 Hz on the nonlinear model (7501 ticks).
void BM_ClosedLoopFig4bRun(benchmark::State& state) {
  ReactiveParams p;
  p.limits.enabled = false;
  p.r_stop = 1e-5;
  ClosedLoopSetup setup;
  setup.start = {1.41421356, -1.41421356, 0.0};
  setup.duration_s = 15.0;
  for (auto _ : state) {
    ClosedLoopResult r = simulate_closed_loop(p, setup);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ClosedLoopFig4bRun)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ptnav

BENCHMARK_MAIN();
