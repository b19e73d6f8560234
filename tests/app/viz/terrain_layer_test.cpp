// Tests app/viz/terrain_layer.hpp: the snapshot copies the elevation map's layers; the layer draws
// only cells that cost, crimson where not traversable; a second identical snapshot logs nothing,
// a local change re-logs only its tile, an emptied tile is logged empty (after the flicker
// delay); large maps are drawn
// coarser; and the recording decodes (independent decoder) with the cells where they belong.
#include "app/viz/terrain_layer.hpp"

#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "app/rerun/entities.hpp"
#include "app/rerun/sinks.hpp"
#include "core/mapping/elevation_map.hpp"
#include "tests/app/rerun/independent_decode.hpp"

namespace ptnav::app {
namespace {

namespace rr = ptnav::app::rerun;

// A 10 × 6 m map with a raised plank along x (steep edges, flat top) and flat floor elsewhere.
ElevationMap plank_map() {
  Scenario s;
  s.name = "plank";
  s.bounds.min = Eigen::Vector2d(-5, -3);
  s.bounds.max = Eigen::Vector2d(5, 3);
  s.terrain.emplace_back(Plank{Eigen::Vector2d(-1.5, 0.0), Eigen::Vector2d(1.5, 0.0), 0.35, 0.3});
  ElevationMap map(s.bounds.min, s.bounds.max, MappingParams{});
  map.fill_from_scenario(s, {});
  return map;
}

std::unique_ptr<rr::RecordingStream> memory_stream() {
  auto rec = std::make_unique<rr::RecordingStream>("ptnav", "terrain-layer-test");
  rec->add_sink(std::make_unique<rr::MemorySink>());
  return rec;
}

TEST(TerrainLayer, SnapshotCopiesTheLayers) {
  const ElevationMap map = plank_map();
  const TerrainSnapshot s = snapshot_terrain(map);
  ASSERT_EQ(s.nx, map.nx());
  ASSERT_EQ(s.ny, map.ny());
  EXPECT_EQ(s.origin_W, map.origin());
  EXPECT_DOUBLE_EQ(s.resolution, map.resolution());
  int blocked = 0;
  for (int j = 0; j < map.ny(); ++j) {
    for (int i = 0; i < map.nx(); ++i) {
      const auto k = static_cast<std::size_t>(map.index(i, j));
      ASSERT_FLOAT_EQ(s.cost[k], static_cast<float>(map.terrain_cost(i, j)));
      ASSERT_FLOAT_EQ(s.ground[k], static_cast<float>(map.ground(i, j)));
      ASSERT_EQ(s.traversable[k] != 0, map.traversable(i, j));
      blocked += map.traversable(i, j) ? 0 : 1;
    }
  }
  EXPECT_GT(blocked, 0);  // the plank's edges
}

TEST(TerrainLayer, ColoursRiseWithCostAndBlockedCellsAreCrimson) {
  const rr::Color c0 = terrain_cost_color(0.0, true), c1 = terrain_cost_color(1.0, true);
  EXPECT_GT(c0.g, c1.g);  // pale yellow → deep orange: green and blue fall with h
  EXPECT_GT(c0.b, c1.b);
  EXPECT_EQ(terrain_cost_color(2.0, true), c1);   // clamped
  EXPECT_EQ(terrain_cost_color(-1.0, true), c0);
  const rr::Color blocked = terrain_cost_color(0.0, false);
  EXPECT_EQ(blocked, (rr::Color{200, 20, 60, 255}));
  EXPECT_EQ(terrain_cost_color(0.7, false), blocked);
}

TEST(TerrainLayer, LogsOnlyCostlyCellsAndOnlyChangedTiles) {
  const ElevationMap map = plank_map();
  TerrainSnapshot s = snapshot_terrain(map);
  auto rec = memory_stream();
  TerrainCostLayer layer;
  // Cells drawn: exactly those that cost at least kMinDrawnCost or are not traversable.
  long costly = 0;
  for (std::size_t k = 0; k < s.cost.size(); ++k) costly += (s.cost[k] >= kMinDrawnCost || !s.traversable[k]) ? 1 : 0;
  ASSERT_GT(costly, 0);
  const int first = layer.log(rec.get(), s);
  EXPECT_GT(first, 0);
  EXPECT_EQ(layer.stats().cells, costly);
  // The plank is 3 m long around the origin: with 3.2 m tiles it touches few of the 4 × 2 tiles.
  EXPECT_LT(first, 8);
  // The same snapshot again: nothing to log.
  EXPECT_EQ(layer.log(rec.get(), s), 0);
  // Noise below the hysteresis (one cost level, a few cm) changes nothing either.
  TerrainSnapshot noisy = s;
  for (std::size_t k = 0; k < noisy.cost.size(); ++k) {
    if (noisy.cost[k] >= kMinDrawnCost + 0.1 && noisy.cost[k] < 0.8) noisy.cost[k] += 0.04f;
    noisy.ground[k] += 0.03f;
  }
  EXPECT_EQ(layer.log(rec.get(), noisy), 0);
  // A new blocked cell far from the plank re-logs its tile only.
  TerrainSnapshot changed = s;
  const Eigen::Vector2i c = map.cell_of(Eigen::Vector2d(4.85, 2.85));
  changed.traversable[static_cast<std::size_t>(map.index(c.x(), c.y()))] = 0;
  const std::int64_t cells_before = layer.stats().cells;
  EXPECT_EQ(layer.log(rec.get(), changed), 1);
  EXPECT_EQ(layer.stats().cells - cells_before, 1);  // that tile held nothing else
  // Back to free ground: a lone redraw of an already-drawn cell waits (edge flicker) for
  // kMaxPendingSnapshots snapshots, then the tile is logged once more (empty), then never again.
  int waited = 0;
  while (layer.log(rec.get(), s) == 0 && waited < 100) ++waited;
  EXPECT_EQ(waited, TerrainCostLayer::kMaxPendingSnapshots);  // logged kMaxPendingSnapshots snapshots after the change
  EXPECT_EQ(layer.stats().cells - cells_before, 1);
  EXPECT_EQ(layer.log(rec.get(), s), 0);
}

TEST(TerrainLayer, LargeMapsAreDrawnOnCoarserCells) {
  // 120 × 120 m at 0.1 m: 1.44 M cells, all blocked; drawn at most kMaxDrawnCells.
  TerrainSnapshot s;
  s.origin_W = Eigen::Vector2d(-60, -60);
  s.resolution = 0.1;
  s.nx = s.ny = 1200;
  s.ground.assign(1200u * 1200u, 0.0f);
  s.cost.assign(1200u * 1200u, 1.0f);
  s.traversable.assign(1200u * 1200u, 0);
  auto rec = memory_stream();
  TerrainCostLayer layer;
  EXPECT_GT(layer.log(rec.get(), s), 0);
  EXPECT_LE(layer.stats().cells, TerrainCostLayer::kMaxDrawnCells);
  EXPECT_GE(layer.stats().cells, TerrainCostLayer::kMaxDrawnCells / 4);
}

TEST(TerrainLayer, RecordingDecodesWithTheCellsInPlace) {
  const ElevationMap map = plank_map();
  const auto file = std::filesystem::temp_directory_path() / "ptnav_terrain_layer_test.rrd";
  {
    rr::RecordingStream rec("ptnav", "terrain-layer-test");
    rec.add_sink(std::make_unique<rr::FileSink>(file.string(), false));
    rec.set_time_duration_secs(rr::timelines::kSimTime, 1.0);
    TerrainCostLayer layer;
    ASSERT_GT(layer.log(&rec, snapshot_terrain(map)), 0);
  }
  const nlohmann::json doc = testing::rrd::independent_decode(file.string());
  ASSERT_TRUE(doc.contains("messages"));
  int boxes = 0, crimson = 0;
  for (const auto& m : doc["messages"]) {
    if (m["kind"] != "ArrowMsg") continue;
    const std::string path = m["chunk"]["entity_path"].get<std::string>();
    if (path.rfind("/" + std::string(rr::entities::kMapTerrainCost) + "/", 0) != 0) continue;
    const auto& cols = m["chunk"]["columns"];
    ASSERT_TRUE(cols.contains("Boxes3D:centers")) << path;
    ASSERT_TRUE(cols.contains("Boxes3D:colors")) << path;
    for (std::size_t row = 0; row < cols["Boxes3D:centers"].size(); ++row) {
      const auto& centers = cols["Boxes3D:centers"][row];
      const auto& colors = cols["Boxes3D:colors"][row];
      ASSERT_EQ(centers.size(), colors.size());
      for (std::size_t k = 0; k < centers.size(); ++k) {
        const double x = centers[k][0].get<double>(), y = centers[k][1].get<double>();
        // Everything that costs lies within the footprint disc (0.3 m) plus a window of the plank.
        EXPECT_LE(std::abs(x), 1.5 + 0.3 + 0.25) << x;
        EXPECT_LE(std::abs(y), 0.175 + 0.3 + 0.25) << y;
        ++boxes;
        if (colors[k].get<std::uint32_t>() == 0xC8143CFFu) ++crimson;  // 200, 20, 60 as 0xRRGGBBAA
      }
    }
  }
  EXPECT_GT(boxes, 0);
  EXPECT_GT(crimson, 0);  // the plank's steep sides
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace ptnav::app
