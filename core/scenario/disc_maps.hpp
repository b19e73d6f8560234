#pragma once
// The random disc maps of the paper's Section IX planner comparison, as a seeded generator:
// 20 m x 20 m, start (1, 1), goal (19, 19), 60 cylinders of radius r in [0.3, 1.0] m (1.5 m tall)
// placed uniformly, none within r + 1 m of the start or the goal. Seed s gives the same map on
// every machine (std::mt19937_64 and the draws in a fixed order). Used by `ptnav experiments
// --ablation` (planner-only rows) and tests/bench/planner_bench (seeds 1000…1019).
#include <cstdint>

#include "core/scenario/scenario.hpp"

namespace ptnav {

constexpr std::uint64_t kFirstDiscMapSeed = 1000;  // the benchmark's and the ablation's first seed

// The disc map of `seed`, named "discs-<seed>".
Scenario disc_map(std::uint64_t seed);

}  // namespace ptnav
