// Measured runs of the whole navigator (issue 6): the end-to-end real-time factor of
// `ptnav run indoor --fast` (sensed map, simulated A1), and the control-loop period jitter in
// real-time mode while the planner replans, against a baseline of the same loop with the
// planner idle, in the same binary run; and the bare loop's period in real time with the simple
// stand-in planner and law on the ideal robot (the run of navigator_test's
// Navigator.RealTimeModeRunsAtTheControlRate, whose period is measured here, not asserted there).
// Each benchmark is one run (Iterations(1)); the figures
// are in the counters.
//   ./build/release/tests/nav_loop_bench
#include <benchmark/benchmark.h>

#include "app/backends/kinematic/kinematic_backend.hpp"
#include "app/cli/nav_session.hpp"
#include "tests/app/nav/nav_stand_ins.hpp"

namespace ptnav::app {
namespace {

void report(benchmark::State& state, const RunOutput& out) {
  const RunResult& r = out.result;
  state.counters["sim_s"] = r.sim_time;
  state.counters["wall_s"] = r.wall_time;
  state.counters["rtf"] = r.real_time_factor();
  state.counters["replans"] = static_cast<double>(r.replans);
  state.counters["cycles"] = static_cast<double>(r.planning_cycles);
  state.counters["plan_mean_ms"] = 1e3 * r.planner_total_s.mean();
  state.counters["plan_max_ms"] = r.planner_total_s.count ? 1e3 * r.planner_total_s.max : 0.0;
  state.counters["map_mean_ms"] = 1e3 * r.map_update_s.mean();
  state.counters["tick_mean_us"] = 1e6 * r.tick_compute_s.mean();
  state.counters["tick_max_us"] = r.tick_compute_s.count ? 1e6 * r.tick_compute_s.max : 0.0;
  state.counters["period_mean_us"] = 1e6 * r.loop_period_s.mean();
  state.counters["period_max_us"] = r.loop_period_s.count ? 1e6 * r.loop_period_s.max : 0.0;
  state.counters["period_std_us"] = 1e6 * r.loop_period_s.stddev();
  state.counters["misses"] = static_cast<double>(r.loop_misses);
  state.counters["goals_ok"] = r.outcome == RunOutcome::kAllGoalsReached ? 1 : 0;
}

void BM_IndoorFastRealTimeFactor(benchmark::State& state) {
  for (auto _ : state) {
    RunRequest req;
    req.scenario = "indoor";
    req.fast = true;
    req.headless = true;
    const RunOutput out = run_navigation(req, load_app_config(default_config_path()));
    report(state, out);
  }
}
BENCHMARK(BM_IndoorFastRealTimeFactor)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// Real time, 20 s of the disturbances run (kicks force replans); arg 0: the planner runs every
// 0.1 s (replans as the policy says); arg 1: baseline, planning cycles every 1000 s (idle).
void BM_ControlLoopJitter(benchmark::State& state) {
  for (auto _ : state) {
    RunRequest req;
    req.scenario = "disturbances";
    req.fast = false;
    req.headless = true;
    req.timeout_s = 20.0;
    AppConfig config = load_app_config(default_config_path());
    if (state.range(0) == 1) config.nav.planning_rate_hz = 0.001;
    const RunOutput out = run_navigation(req, config);
    report(state, out);
  }
}
BENCHMARK(BM_ControlLoopJitter)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// Real time, the bare loop: 0.5 m to one goal on the ideal robot with the stand-in planner and
// P law (about 1 s at 500 Hz). Counters: the wall period between ticks (mean, std, max) against
// the nominal 2000 us, and the late ticks (later than 1.5 periods).
void BM_NavigatorRealTimeLoopPeriod(benchmark::State& state) {
  for (auto _ : state) {
    Scenario s;
    s.name = "open";
    s.robot.start = {0, 0, 0};
    s.goals = {Goal{{0.5, 0}, std::nullopt}};
    KinematicBackend b(s, KinematicBackendParams{}, make_clearance_model(s));
    const NavigatorParams np;
    Navigator nav(s, np, &b, std::make_unique<testing_parts::LinePlanner>(),
                  std::make_unique<testing_parts::PController>(), nullptr);
    RunOptions o;
    o.fast = false;
    o.timeout_s = 3.0;
    const RunResult r = nav.run(o);
    state.counters["sim_s"] = r.sim_time;
    state.counters["wall_s"] = r.wall_time;
    state.counters["ticks"] = static_cast<double>(r.ticks);
    state.counters["period_nominal_us"] = 1e6 / np.control_rate_hz;
    state.counters["period_mean_us"] = 1e6 * r.loop_period_s.mean();
    state.counters["period_std_us"] = 1e6 * r.loop_period_s.stddev();
    state.counters["period_max_us"] = r.loop_period_s.count ? 1e6 * r.loop_period_s.max : 0.0;
    state.counters["late_ticks"] = static_cast<double>(r.loop_misses);
    state.counters["goals_ok"] = r.outcome == RunOutcome::kAllGoalsReached ? 1 : 0;
  }
}
BENCHMARK(BM_NavigatorRealTimeLoopPeriod)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace ptnav::app

BENCHMARK_MAIN();
