#include "app/viz/terrain_layer.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "app/rerun/entities.hpp"
#include "core/mapping/elevation_map.hpp"

namespace ptnav::app {

namespace rr = ptnav::app::rerun;

rr::Color terrain_cost_color(double h, bool traversable) {
  if (!traversable) return {200, 20, 60, 255};  // crimson
  h = std::clamp(h, 0.0, 1.0);
  const auto mix = [h](double a, double b) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * h)); };
  return {mix(250, 235), mix(235, 110), mix(120, 20), 255};  // pale yellow → deep orange
}

int TerrainCostLayer::log(rr::RecordingStream* rec, const TerrainSnapshot& s, bool is_static) {
  ++stats_.snapshots;
  if (s.nx <= 0 || s.ny <= 0) return 0;
  // Drawn cells: blocks of k × k map cells (k = 1 unless the map is very large).
  const double n_cells = static_cast<double>(s.nx) * s.ny;
  const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(n_cells / kMaxDrawnCells))));
  const int dx = (s.nx + k - 1) / k, dy = (s.ny + k - 1) / k;
  const int tx = (dx + kTileCells - 1) / kTileCells, ty = (dy + kTileCells - 1) / kTileCells;
  const double edge = k * s.resolution;
  // A new layout (first snapshot, another map): start from nothing drawn; tiles drawn in the old
  // layout are emptied.
  if (k != k_ || dx != dx_ || dy != dy_ || s.origin_W != origin_ || s.resolution != resolution_) {
    std::vector<std::pair<int, int>> old;
    for (int tj = 0; tj < ty_; ++tj)
      for (int ti = 0; ti < tx_; ++ti)
        if (tile_drawn_[static_cast<std::size_t>(tj * tx_ + ti)]) old.emplace_back(ti, tj);
    for (const auto& [ti, tj] : old) log_tile(rec, ti, tj, {}, {}, 0.0, is_static);
    k_ = k, dx_ = dx, dy_ = dy, tx_ = tx, ty_ = ty, origin_ = s.origin_W, resolution_ = s.resolution;
    cells_.assign(static_cast<std::size_t>(dx) * static_cast<std::size_t>(dy), Cell{});
    tile_drawn_.assign(static_cast<std::size_t>(tx) * static_cast<std::size_t>(ty), 0);
    pending_.assign(tile_drawn_.size(), Pending{});
  }
  // 1. the new state of every drawn cell, kept unless it changed visibly (hysteresis against the
  //    sensor noise of an already-seen region)
  for (int b = 0; b < dy; ++b) {
    for (int a = 0; a < dx; ++a) {
      // the worst of the block: highest cost, not traversable if any cell is not, highest ground
      double h = 0.0, z = -1e9;
      bool trav = true;
      for (int j = b * k; j < std::min(s.ny, (b + 1) * k); ++j) {
        for (int i = a * k; i < std::min(s.nx, (a + 1) * k); ++i) {
          const auto q = static_cast<std::size_t>(j) * static_cast<std::size_t>(s.nx) + static_cast<std::size_t>(i);
          h = std::max(h, static_cast<double>(s.cost[q]));
          z = std::max(z, static_cast<double>(s.ground[q]));
          trav = trav && s.traversable[q] != 0;
        }
      }
      Cell now;
      now.level = !trav ? kBlocked : h < kMinDrawnCost ? 0 : static_cast<std::uint8_t>(std::max(1L, std::lround(h * kCostLevels)));
      now.z_cm = static_cast<std::int16_t>(std::clamp(std::lround(100.0 * z), -30000L, 30000L));
      Cell& was = cells_[static_cast<std::size_t>(b * dx + a)];
      const bool drawn_was = was.level != 0, drawn_now = now.level != 0;
      bool change = drawn_was != drawn_now || (was.level == kBlocked) != (now.level == kBlocked);
      if (!change && drawn_now) {
        // (the height of a non-traversable cell is noise: a step edge's cell holds floor or wall)
        change = std::abs(now.level - was.level) >= kLevelHysteresis ||
                 (now.level != kBlocked && std::abs(now.z_cm - was.z_cm) > static_cast<int>(100.0 * kHeightHysteresis));
      }
      if (!change) continue;
      was = now;
      Pending& p = pending_[static_cast<std::size_t>((b / kTileCells) * tx + a / kTileCells)];
      if (p.cells == 0) p.since = stats_.snapshots;
      ++p.cells;
      p.urgent = p.urgent || !drawn_was;  // newly seen cost (e.g. an obstacle's edge) goes out at once
    }
  }
  // 2. the tiles due: something new in them, many changed cells, or changes pending for long
  int logged = 0;
  for (int tj = 0; tj < ty; ++tj) {
    for (int ti = 0; ti < tx; ++ti) {
      Pending& p = pending_[static_cast<std::size_t>(tj * tx + ti)];
      if (p.cells == 0) continue;
      if (!is_static && !p.urgent && p.cells < kMinChangedCells && stats_.snapshots - p.since < kMaxPendingSnapshots) continue;
      p = Pending{};
      std::vector<rr::Vec3f> centers;
      std::vector<rr::Color> colors;
      for (int b = tj * kTileCells; b < std::min(dy, (tj + 1) * kTileCells); ++b) {
        for (int a = ti * kTileCells; a < std::min(dx, (ti + 1) * kTileCells); ++a) {
          const Cell& c = cells_[static_cast<std::size_t>(b * dx + a)];
          if (c.level == 0) continue;
          // a flat square 1-3 cm above the ground (above the terrain mesh, below the robot's feet)
          const Eigen::Vector2d mid = s.origin_W + edge * Eigen::Vector2d(a + 0.5, b + 0.5);
          centers.push_back({static_cast<float>(mid.x()), static_cast<float>(mid.y()), static_cast<float>(0.01 * c.z_cm + 0.02)});
          colors.push_back(terrain_cost_color(c.level / kCostLevels, c.level != kBlocked));
        }
      }
      if (centers.empty() && !tile_drawn_[static_cast<std::size_t>(tj * tx + ti)]) continue;
      tile_drawn_[static_cast<std::size_t>(tj * tx + ti)] = centers.empty() ? 0 : 1;
      log_tile(rec, ti, tj, std::move(centers), std::move(colors), edge, is_static);
      ++logged;
    }
  }
  return logged;
}

void TerrainCostLayer::log_tile(rr::RecordingStream* rec, int ti, int tj, std::vector<rr::Vec3f> centers,
                                std::vector<rr::Color> colors, double edge, bool is_static) {
  ++stats_.tiles;
  stats_.cells += static_cast<std::int64_t>(centers.size());
  stats_.bytes += static_cast<std::int64_t>(centers.size() * (sizeof(rr::Vec3f) + sizeof(std::uint32_t)));
  const std::string path = rr::entities::child(rr::entities::kMapTerrainCost, fmt::format("{}_{}", ti, tj));
  rr::Boxes3D boxes;
  if (!centers.empty()) {
    const auto half = static_cast<float>(0.5 * edge);
    boxes = rr::Boxes3D({{half, half, 0.01f}})
                .with_centers(std::move(centers))
                .with_colors(std::move(colors))
                .with_fill_mode({rr::FillMode::kSolid});
  }
  if (is_static) rec->log_static(path, boxes);
  else rec->log(path, boxes);
}

}  // namespace ptnav::app
