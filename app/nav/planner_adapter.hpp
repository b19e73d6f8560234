#pragma once
// HighLevelPlanner over core/mapping and core/planning: the maps (exact from the scenario, or
// sensed: LiDAR sweeps into the OctoMap occupancy record and the 2.5-D elevation / terrain-cost
// map), the replanning policy and the local-target rule (core/planning/local_target.hpp), and the
// planner itself (kinodynamic A* then the MINCO optimisation of eq. (13)).
#include <memory>
#include <string>

#include "app/config/app_config.hpp"
#include "app/nav/nav_ports.hpp"
#include "core/navigation/clearance.hpp"
#include "core/scenario/scenario.hpp"

namespace ptnav::app {

// How the high level is set up for one run.
struct PlannerSetup {
  bool sensed{true};             // maps from the LiDAR (else the exact scenario map)
  double fault_after_s{-1.0};    // fault injection: every cycle from this sim time on fails (< 0: never)
  double octomap_range{6.0};     // rays inserted into the OctoMap up to this range [m] (viewer/record)
  // The plan's time budget (planner.budget_s) is enforced; false (--fast): only the work budgets
  // bound a plan, so the result does not depend on how fast or loaded the machine is.
  bool time_budget{true};
  bool viewer{false};            // a viewer is attached: also produce the kinodynamic path and map visuals
};

std::unique_ptr<HighLevelPlanner> make_high_level_planner(const Scenario& scenario, const std::string& scenario_file,
                                                          const AppConfig& config, const ClearanceModel& truth,
                                                          const PlannerSetup& setup);

}  // namespace ptnav::app
