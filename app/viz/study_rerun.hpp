#pragma once
// Logs `ptnav study ptc` (core/control/ptc_study.hpp) for the Rerun viewer: the eight Fig. 4(a)
// trajectories around the target and the Fig. 4(b, c) PT-vs-CLF comparison (shifted +6 m in x)
// in 3D with animated robots, and r, delta and the commands of every run as time series.
#include "app/rerun/recording.hpp"
#include "core/control/ptc_study.hpp"

namespace ptnav::app {

// Where the comparison of Fig. 4(b, c) is drawn, relative to the world origin [m].
inline constexpr float kStudyComparisonOffsetX = 6.0f;
// Decimation: one logged sample every this many seconds of simulated time (25 Hz; the web
// viewer under software rendering ingests a heavier recording slowly).
inline constexpr double kStudyLogPeriodS = 0.04;

// Logs the whole study, time-major (all runs at t, then t + 20 ms …) so that sim_time only grows
// and --realtime pacing works.
void log_ptc_study(rerun::RecordingStream* rec, const PtcStudyResult& study);

}  // namespace ptnav::app
