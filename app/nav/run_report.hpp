#pragma once
// The JSON report of `ptnav run --report FILE`. Its format is app/nav/run_report.schema.json (JSON
// Schema, every field explained); a change of a key or its meaning bumps kRunReportSchemaVersion.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/nav/navigator.hpp"
#include "core/navigation/narrow_terrain.hpp"

namespace ptnav::app {

// Version of the report format (`schema_version`; the schema's `const`).
inline constexpr int kRunReportSchemaVersion = 1;

// What the run was (echoed into the report).
struct RunInfo {
  std::string scenario;     // name
  std::string backend;      // "sim-a1" | "kinematic"
  std::string controller;   // "ptc" | "clf"
  std::string map;          // "exact" | "sensed"
  std::string planner;      // high-level planner name
  bool fast{false};
  std::uint64_t seed{0};
  std::string law;                  // the reactive law as run (describe_law())
  std::string narrow_terrain_rule;  // the narrow-terrain target rule as run (describe_narrow_rule())
  bool paper_literal{false};        // planner.literal (the paper-literal mode)
};

// What `law` and `narrow_terrain_rule` say: the law, whether narrow terrain modifies it, the rule's
// targets and T (issue 17: a report states which law crossed the bridge).
// lag_lead_s: the lead the controller applies to the law's output (0: none).
std::string describe_law(const std::string& controller, const NarrowTerrainParams& narrow, double lag_lead_s = 0.0);
std::string describe_narrow_rule(const NarrowTerrainParams& narrow);

// RunResult::trajectory keeps at most this many samples (plus the pose at the end), so that a
// long run's result and report stay bounded (about 0.6 MB in memory, 0.8 MB of report JSON): a
// sample every 0.05 s of sim time for the first 600 s; whenever the bound is reached, every other
// sample is dropped and the interval doubles (0.1 s up to 1200 s, 0.2 s up to 2400 s, ...).
// The schema states it (trajectory: maxItems).
inline constexpr std::size_t kMaxTrajectorySamples = 12000;
static_assert(kMaxTrajectorySamples % 2 == 0, "the halving keeps the spacing only for an even bound");
// Appends `sample` to `trajectory`, whose samples are taken every `*stride` x 0.05 s; at
// kMaxTrajectorySamples drops every other sample and doubles `*stride`.
void append_bounded(std::vector<PoseSample>* trajectory, int* stride, const PoseSample& sample);

// The report as JSON.
nlohmann::json run_report_json(const RunInfo& info, const RunResult& result, int exit_code);
// Writes it atomically (temp file + rename), or to stdout for "-"; throws rerun::SinkError (an
// output that cannot be written: exit 3) naming the path on failure.
void write_run_report(const std::string& path, const nlohmann::json& report);

// The fields of a report that measure the machine, not the run (wall time, real-time factor,
// planner and tick compute times, loop timing): everything else is the same for the same seed.
// Event texts carry no wall-clock figures for that reason. Paths are JSON pointers.
inline const char* const kWallClockReportFields[] = {"/wall_time_s", "/real_time_factor", "/planner_time_s",
                                                     "/control_loop/period_s", "/control_loop/misses",
                                                     "/control_loop/tick_compute_s"};
// The report without kWallClockReportFields: equal for two runs with the same inputs and seed.
nlohmann::json without_wall_clock(const nlohmann::json& report);

}  // namespace ptnav::app
