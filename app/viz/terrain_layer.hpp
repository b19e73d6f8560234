#pragma once
// The elevation map's terrain cost h(x) and traversable mask in the viewer (issue 6 item 5).
//
// The planner side copies the layers it plans on into a TerrainSnapshot (a few hundred kB for the
// 20 × 20 m indoor hall at 0.1 m); the viewer draws it at world/map/terrain_cost as a heat map of
// flat coloured squares laid on the map's ground, split into tiles of 32 × 32 cells at
// world/map/terrain_cost/<i>_<j> (Boxes3D: one flat square per cell, 16 bytes a cell). Only cells that cost something are drawn (h >= kMinDrawnCost
// or not traversable): free flat ground shows the terrain below. A later snapshot re-logs only
// the tiles whose drawing changed, so a sensed map that grows as the robot explores costs bytes
// only where it changed, and an exact map costs them once.
//
// Colours: traversable cells from pale yellow (h = 0) to deep orange (h = 1); cells that are not
// traversable (slope or step past its critical value) crimson.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "app/rerun/recording.hpp"
#include "core/mapping/terrain_snapshot.hpp"

namespace ptnav::app {


// Cells cheaper than this and traversable are not drawn.
inline constexpr double kMinDrawnCost = 0.05;
// Drawn cost levels (h is shown rounded to a multiple of 1/kCostLevels).
inline constexpr double kCostLevels = 10.0;
// Drawn height step: a cell is drawn at its ground height rounded to this [m].
inline constexpr double kHeightStep = 0.02;
// The colour of a cell of cost h (clamped to [0, 1]) or of a non-traversable cell.
rerun::Color terrain_cost_color(double h, bool traversable);

// Draws snapshots at world/map/terrain_cost, re-logging only the tiles that changed visibly: a
// drawn cell is redrawn when it appears, disappears, becomes (non-)traversable, or its cost level
// moves by kLevelHysteresis or its height by more than kHeightHysteresis; smaller changes (LiDAR
// noise over already-seen ground) keep what is drawn. A tile with only such redraws pending waits
// a little (kMinChangedCells, kMaxPendingSnapshots) so that edge flicker does not re-log it every time. Maps larger than kMaxDrawnCells are drawn
// on coarser cells (each the worst of a k × k block). Not thread-safe.
class TerrainCostLayer final {
 public:
  static constexpr int kTileCells = 32;          // tile edge in drawn cells
  static constexpr long kMaxDrawnCells = 250000; // drawn cells at most (500 × 500)
  static constexpr int kLevelHysteresis = 2;     // cost levels (of kCostLevels) a drawn cell must move
  static constexpr double kHeightHysteresis = 0.1;  // height change a drawn cell must exceed [m]
  // A tile whose changes are all of already-drawn cells (a cost level, a mask flip at an edge) waits
  // until this many of its cells changed or kMaxPendingSnapshots snapshots passed; newly costly
  // cells go out at once. Static logging (one snapshot) never waits.
  static constexpr int kMinChangedCells = 16;
  static constexpr std::int64_t kMaxPendingSnapshots = 5;

  // Logs the changed tiles of `snapshot` at the stream's current time (static: as static data).
  // Returns the number of tiles logged.
  int log(rerun::RecordingStream* rec, const TerrainSnapshot& snapshot, bool is_static = false);

  // What was logged so far.
  struct Stats {
    std::int64_t snapshots{0};  // calls of log()
    std::int64_t tiles{0};      // tiles logged
    std::int64_t cells{0};      // drawn cells logged
    std::int64_t bytes{0};      // payload bytes of the logged cells (centre and colour)
  };
  const Stats& stats() const { return stats_; }

 private:
  static constexpr std::uint8_t kBlocked = 255;  // Cell::level of a non-traversable cell
  struct Cell {
    std::uint8_t level{0};  // 0: not drawn; 1..kCostLevels: cost level; kBlocked: not traversable
    std::int16_t z_cm{0};   // drawn ground height [cm]
  };
  void log_tile(rerun::RecordingStream* rec, int ti, int tj, std::vector<rerun::Vec3f> centers,
                std::vector<rerun::Color> colors, double edge, bool is_static);

  // Layout of the drawn grid (k map cells per drawn cell, dx × dy drawn cells, tx × ty tiles).
  int k_{0}, dx_{0}, dy_{0}, tx_{0}, ty_{0};
  Eigen::Vector2d origin_{0, 0};
  double resolution_{0.0};
  std::vector<Cell> cells_;              // what is drawn, dx × dy
  std::vector<std::uint8_t> tile_drawn_; // tile holds at least one drawn cell, tx × ty
  struct Pending {
    int cells{0};             // cells changed since the tile was last logged
    std::int64_t since{0};    // snapshot of the first of them
    bool urgent{false};       // one of them is newly drawn
  };
  std::vector<Pending> pending_;          // per tile, tx × ty
  Stats stats_;
};

}  // namespace ptnav::app
