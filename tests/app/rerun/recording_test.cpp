// Tests app/rerun/recording.hpp (with sinks.hpp, archetypes.hpp, blueprint.hpp): batching,
// ids, static vs temporal data, the golden bytes of a tiny recording, and an independent decode
// (npm apache-arrow) of what was logged.
//
// Golden file testdata/tiny.rrd; regenerate on purpose with
//   UPDATE_GOLDEN=1 ctest --preset release -R rrd_recording_test
#include "app/rerun/recording.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "app/rerun/entities.hpp"
#include "tests/app/rerun/independent_decode.hpp"
#include "tests/app/rerun/rrd_reader.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app::rerun {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "ptnav_rrd_tests";
  fs::create_directories(dir);
  return dir / name;
}

RecordingOptions fixed_ids(double flush_s = 0.0) {
  RecordingOptions o;
  o.fixed_id_time_ns = 0x18F0000000000000ull;
  o.flush_interval_s = flush_s;
  return o;
}

// The tiny recording of the golden test: one static point, one temporal scalar, two steps.
void log_tiny(RecordingStream* rec) {
  rec->log_static("pts", Points3D({{1.0f, 2.0f, 3.0f}}).with_colors({Color{255, 0, 0, 255}}));
  for (int i = 0; i < 2; ++i) {
    rec->set_time_sequence(timelines::kStep, i);
    rec->set_time_duration_secs(timelines::kSimTime, 0.5 * i);
    rec->log("plots/x", Scalars(1.5 * i));
  }
}

TEST(Recording, TinyRecordingMatchesGoldenBytes) {
  std::vector<std::uint8_t> bytes;
  {
    RecordingStream rec("app", "rec", fixed_ids());
    auto sink = std::make_unique<MemorySink>();
    MemorySink* mem = sink.get();
    rec.add_sink(std::move(sink));
    log_tiny(&rec);
    rec.close();
    bytes = mem->bytes();
  }
  const std::string golden = "tests/app/rerun/testdata/tiny.rrd";
  if (std::getenv("UPDATE_GOLDEN") != nullptr) {
    std::ofstream(golden, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                  static_cast<std::streamsize>(bytes.size()));
  }
  EXPECT_EQ(bytes, testing::rrd::read_file(golden)) << "regenerate: UPDATE_GOLDEN=1 ctest --preset release -R rrd_recording_test";
  // The golden file itself decodes independently, with the values logged.
  const json doc = testing::rrd::independent_decode(golden);
  ASSERT_TRUE(doc.contains("messages"));
  EXPECT_TRUE(doc["footer"].get<bool>());
  EXPECT_EQ(doc["messages"][0]["kind"], "SetStoreInfo");
  const auto pts = testing::rrd::chunks_of(doc, "/pts");
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_EQ(pts[0]["columns"]["Points3D:positions"], json::parse("[[[1,2,3]]]"));
  EXPECT_EQ(pts[0]["columns"]["Points3D:colors"], json::parse("[[4278190335]]"));  // 0xFF0000FF
  const auto x = testing::rrd::chunks_of(doc, "/plots/x");
  ASSERT_EQ(x.size(), 2u);  // flush interval 0: one chunk per row
  EXPECT_EQ(x[1]["columns"]["Scalars:scalars"], json::parse("[[1.5]]"));
  EXPECT_EQ(x[1]["columns"]["step"], json::parse("[1]"));
  EXPECT_EQ(testing::rrd::field_of(x[1], "sim_time")["type"], "Duration<NANOSECOND>");
}

TEST(Recording, EveryArchetypeDecodesIndependentlyWithTheLoggedValues) {
  const fs::path path = scratch("all_archetypes.rrd");
  RecordingOptions o;
  o.lz4 = true;
  o.flush_interval_s = 60.0;  // batch everything until close
  {
    RecordingStream rec("ptnav-test", "all", o);
    rec.add_sink(std::make_unique<FileSink>(path.string(), true));
    rec.send_default_blueprint();
    rec.log_static(entities::kWorld, ViewCoordinates::right_hand_z_up());
    rec.log_static(entities::kObstacles, Boxes3D({{0.5f, 0.5f, 1.0f}}).with_centers({{2, 0, 1}}).with_colors({colors::kObstacle})
                                             .with_fill_mode({FillMode::kSolid}).with_labels({"pillar"}));
    rec.log_static(entities::kTerrain, Mesh3D({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).with_triangle_indices({{0, 1, 2}})
                                           .with_albedo_factor({colors::kTerrain}));
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    rec.log_static("world/asset", Asset3D(std::vector<std::uint8_t>(obj.begin(), obj.end()), "model/obj"));
    rec.log_static(entities::kPlotR, SeriesLines().with_colors({colors::kR}).with_names({"r [m]"}).with_widths({2.0f}));
    rec.log_static(entities::kAbout, TextDocument("# ptnav\nhello"));
    for (int i = 0; i < 3; ++i) {
      rec.set_time_sequence(timelines::kStep, i);
      rec.set_time_duration_secs(timelines::kSimTime, 0.02 * i);
      rec.log(entities::kRobot, Transform3D({static_cast<float>(i), 0, 0}, Quaternion{0, 0, 0.7071068f, 0.7071068f}));
      rec.log(entities::kPlanTrajectory, LineStrips3D({{{0, 0, 0}, {1, 1, 0}, {2, 1, 0}}}).with_radii({0.02f}));
      rec.log(entities::kField, Arrows3D({{0.1f, 0, 0}, {0, 0.1f, 0}}).with_origins({{0, 0, 0}, {1, 0, 0}}));
      rec.log(entities::kPlotR, Scalars(10.0 - i));
      rec.log(entities::kLog, TextLog("tick " + std::to_string(i), "INFO"));
    }
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  const json doc = testing::rrd::independent_decode(path.string());
  ASSERT_TRUE(doc.contains("messages"));
  EXPECT_EQ(doc["header"]["compression"], 1);

  // Blueprint store first (same application id), then activation.
  int bp_chunks = 0;
  bool activated = false;
  for (const auto& m : doc["messages"]) {
    if (m["store"]["kind"] == 2 && m["kind"] == "ArrowMsg") ++bp_chunks;
    if (m["kind"] == "BlueprintActivationCommand") activated = m["make_active"].get<bool>() && m["make_default"].get<bool>();
    EXPECT_EQ(m["store"]["application_id"], "ptnav-test");
    if (m["kind"] == "ArrowMsg") {
      EXPECT_EQ(m["compression"], 2);
    }
  }
  EXPECT_GE(bp_chunks, 10);
  EXPECT_TRUE(activated);

  // Types exactly as the spec requires (app/rerun/README.md §7.1), values as logged.
  const auto robot = testing::rrd::chunks_of(doc, "/world/robot");
  ASSERT_EQ(robot.size(), 1u);
  EXPECT_EQ(robot[0]["num_rows"], 3);
  EXPECT_EQ(testing::rrd::field_of(robot[0], "Transform3D:translation")["type"], "List<FixedSizeList[3]<Float32>>");
  EXPECT_EQ(testing::rrd::field_of(robot[0], "Transform3D:quaternion")["type"], "List<FixedSizeList[4]<Float32>>");
  EXPECT_EQ(robot[0]["columns"]["Transform3D:translation"][2], json::parse("[[2,0,0]]"));
  EXPECT_EQ(robot[0]["columns"]["step"], json::parse("[0,1,2]"));
  EXPECT_EQ(robot[0]["columns"]["sim_time"], json::parse("[0,20000000,40000000]"));
  const json inner = testing::rrd::field_of(robot[0], "Transform3D:translation")["children"][0]["children"][0];
  EXPECT_EQ(inner["name"], "item");
  EXPECT_FALSE(inner["nullable"].get<bool>());

  const auto traj = testing::rrd::chunks_of(doc, "/world/plan/trajectory");
  ASSERT_EQ(traj.size(), 1u);
  EXPECT_EQ(testing::rrd::field_of(traj[0], "LineStrips3D:strips")["type"], "List<List<FixedSizeList[3]<Float32>>>");
  EXPECT_EQ(traj[0]["columns"]["LineStrips3D:strips"][0], json::parse("[[[0,0,0],[1,1,0],[2,1,0]]]"));

  const auto r = testing::rrd::chunks_of(doc, "/plots/r");
  ASSERT_EQ(r.size(), 2u);  // static styling + temporal values
  bool saw_values = false;
  for (const auto& c : r) {
    if (!c["columns"].contains("Scalars:scalars")) continue;
    saw_values = true;
    EXPECT_EQ(testing::rrd::field_of(c, "Scalars:scalars")["type"], "List<Float64>");
    EXPECT_EQ(c["columns"]["Scalars:scalars"], json::parse("[[10],[9],[8]]"));
    EXPECT_EQ(testing::rrd::field_of(c, "Scalars:scalars")["metadata"]["rerun:component_type"], "rerun.components.Scalar");
  }
  EXPECT_TRUE(saw_values);

  const auto asset = testing::rrd::chunks_of(doc, "/world/asset");
  ASSERT_EQ(asset.size(), 1u);
  EXPECT_EQ(testing::rrd::field_of(asset[0], "Asset3D:blob")["type"], "List<List<Uint8>>");
  EXPECT_EQ(asset[0]["columns"]["Asset3D:media_type"], json::parse(R"([["model/obj"]])"));
  const auto log = testing::rrd::chunks_of(doc, "/log");
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0]["columns"]["TextLog:text"], json::parse(R"([["tick 0"],["tick 1"],["tick 2"]])"));
  const auto obstacles = testing::rrd::chunks_of(doc, "/world/obstacles");
  ASSERT_EQ(obstacles.size(), 1u);
  EXPECT_EQ(obstacles[0]["columns"]["Boxes3D:fill_mode"], json::parse("[[3]]"));
  EXPECT_EQ(testing::rrd::field_of(obstacles[0], "Boxes3D:fill_mode")["type"], "List<Uint8>");
}

TEST(Recording, ChunkAndRowIdsAreUniqueAndIncreasing) {
  RecordingStream rec("app", "ids", fixed_ids(0.0));
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  rec.add_sink(std::move(sink));
  for (int i = 0; i < 20; ++i) {
    rec.set_time_sequence(timelines::kStep, i);
    rec.log(i % 2 ? "a" : "b", Scalars(i));
  }
  rec.close();
  const auto stream = testing::rrd::read_stream(mem->bytes());
  std::set<std::string> chunk_ids;
  std::string last_row;
  for (const auto& m : stream.messages) {
    if (m.kind != 2) continue;
    ptnav::rrd::ArrowMsg msg;
    ASSERT_TRUE(msg.ParseFromArray(m.payload.data(), static_cast<int>(m.payload.size())));
    const auto ipc = testing::rrd::read_ipc(testing::rrd::ipc_of(msg));
    EXPECT_TRUE(chunk_ids.insert(ipc.schema_meta("rerun:id")).second) << "duplicate chunk id";
    const std::string row(ipc.body.begin() + ipc.buffers[1].first, ipc.body.begin() + ipc.buffers[1].first + 16);
    EXPECT_GT(row, last_row);  // big-endian bytes sort like the ids
    last_row = row;
  }
  EXPECT_EQ(chunk_ids.size(), 20u);
  EXPECT_TRUE(stream.has_footer);
}

TEST(Recording, RowsOfOneEntityAreBatchedUntilFlush) {
  RecordingStream rec("app", "batch", fixed_ids(3600.0));
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  rec.add_sink(std::move(sink));
  rec.log_static("world", ViewCoordinates::right_hand_z_up());
  for (int i = 0; i < 100; ++i) {
    rec.set_time_sequence(timelines::kStep, i);
    rec.log("plots/a", Scalars(i));
  }
  EXPECT_EQ(rec.stats().chunks, 0);  // nothing sent before the interval or a flush
  rec.flush();
  EXPECT_EQ(rec.stats().chunks, 2);  // one static chunk, one temporal chunk of 100 rows
  EXPECT_EQ(rec.stats().rows, 101);
  rec.close();
  const auto stream = testing::rrd::read_stream(mem->bytes());
  ASSERT_EQ(stream.messages.size(), 3u);
}

TEST(Recording, LargeChunksAreFlushedBySize) {
  RecordingOptions o = fixed_ids(3600.0);
  o.flush_bytes = 64 * 1024;
  RecordingStream rec("app", "size", o);
  rec.add_sink(std::make_unique<MemorySink>());
  std::vector<Vec3f> cloud(1000, Vec3f{1, 2, 3});  // 12 kB per row
  for (int i = 0; i < 20; ++i) {
    rec.set_time_sequence(timelines::kStep, i);
    rec.log("world/map/occupied", Points3D(cloud));
  }
  EXPECT_GE(rec.stats().chunks, 3);
  EXPECT_LE(rec.stats().chunks, 4);
}

TEST(Recording, MisuseIsRejected) {
  EXPECT_THROW(RecordingStream("", "x"), std::invalid_argument);
  RecordingStream rec("app", "x", fixed_ids());
  rec.set_time_sequence("t", 1);
  EXPECT_THROW(rec.set_time_duration_secs("t", 1.0), std::invalid_argument);
}

TEST(FileSink, UnwritablePathIsAClearError) {
  try {
    FileSink sink("/nonexistent-dir/x/run.rrd", false);
    FAIL() << "expected SinkError";
  } catch (const SinkError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x/run.rrd"), std::string::npos) << e.what();
  }
}

TEST(FileSink, ExistingFileSurvivesUntilTheNewOneIsComplete) {
  const fs::path path = scratch("keep.rrd");
  std::ofstream(path) << "old";
  {
    FileSink sink(path.string(), false);
    EXPECT_EQ(testing::rrd::read_file(path.string()).size(), 3u);  // still the old file
    sink.close();
  }
  EXPECT_GT(testing::rrd::read_file(path.string()).size(), 12u);
}

}  // namespace
}  // namespace ptnav::app::rerun
