#pragma once
// The JSON report of `ptnav run --report FILE`. Its format is app/nav/run_report.schema.json (JSON
// Schema, every field explained); a change of a key or its meaning bumps kRunReportSchemaVersion.
#include <string>

#include <nlohmann/json.hpp>

#include "app/nav/navigator.hpp"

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
};

// The report as JSON.
nlohmann::json run_report_json(const RunInfo& info, const RunResult& result, int exit_code);
// Writes it atomically (temp file + rename); throws std::runtime_error naming the path on failure.
void write_run_report(const std::string& path, const nlohmann::json& report);

}  // namespace ptnav::app
