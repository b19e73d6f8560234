// Benchmarks of app/rerun: Arrow/.rrd encoding throughput and the cost of logging one typical
// ptnav frame (robot transforms, a 200-point trajectory, 1000 map points, 10 scalars).
// Target: logging at 50 Hz takes < 2 % of one core, i.e. < 400 µs per frame.
// Baseline in the same run: BM_FrameDataCopy copies the frame's raw data once (what any logger
// must at least touch).
//   build/release/tests/rerun_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>

#include "app/rerun/entities.hpp"
#include "app/rerun/recording.hpp"

namespace {

using namespace ptnav::app::rerun;

// Discards the bytes, counting them.
class NullSink final : public RrdSink {
 public:
  explicit NullSink(std::int64_t* bytes) : bytes_(bytes) {}
  void write(const EncodedMessage& m) override { *bytes_ += static_cast<std::int64_t>(m.bytes.size()); }
 private:
  std::int64_t* bytes_;
};

struct Frame {
  std::vector<Vec3f> trajectory;  // 200 points
  std::vector<Vec3f> map;         // 1000 points
  double scalars[10];
};

Frame make_frame(int k) {
  Frame f;
  for (int i = 0; i < 200; ++i) f.trajectory.push_back({0.01f * static_cast<float>(i + k), std::sin(0.05f * static_cast<float>(i)), 0.1f});
  for (int i = 0; i < 1000; ++i) f.map.push_back({static_cast<float>(i % 40) * 0.1f, static_cast<float>(i / 40) * 0.1f, 0.05f});
  for (int i = 0; i < 10; ++i) f.scalars[i] = std::sin(0.1 * (k + i));
  return f;
}

const char* const kScalarPaths[10] = {"plots/r", "plots/delta", "plots/cmd/vx", "plots/cmd/vy", "plots/cmd/wz",
                                      "plots/v", "plots/yaw", "plots/clf", "plots/margin", "plots/tick_ms"};
const char* const kLegPaths[4] = {"world/robot/leg_fl", "world/robot/leg_fr", "world/robot/leg_rl", "world/robot/leg_rr"};

// Logs one frame at step k: base + 4 leg transforms, trajectory, map points, 10 scalars.
void log_frame(RecordingStream* rec, const Frame& f, int k) {
  rec->set_time_sequence(timelines::kStep, k);
  rec->set_time_duration_secs(timelines::kSimTime, 0.02 * k);
  rec->log(entities::kRobot, Transform3D({0.01f * static_cast<float>(k), 0.0f, 0.3f}, Quaternion{0, 0, 0.1f, 0.995f}));
  for (const char* leg : kLegPaths) rec->log(leg, Transform3D({0.18f, 0.05f, -0.1f}, Quaternion{0, 0.2f, 0, 0.98f}));
  rec->log(entities::kPlanTrajectory, LineStrips3D({f.trajectory}).with_colors({colors::kTrajectory}));
  rec->log(entities::kMapOccupied, Points3D(f.map).with_radii({0.03f}));
  for (int i = 0; i < 10; ++i) rec->log(kScalarPaths[i], Scalars(f.scalars[i]));
}

// Logging cost per frame, chunks flushed every 10 frames (0.2 s at 50 Hz, Rerun's default tick).
void BM_LogTypicalFrame(benchmark::State& state) {
  RecordingOptions o;
  o.flush_interval_s = 3600.0;  // flushed explicitly below, deterministically
  o.lz4 = state.range(0) != 0;
  std::int64_t bytes = 0;
  RecordingStream rec("bench", "frame", o);
  rec.add_sink(std::make_unique<NullSink>(&bytes));
  const Frame f = make_frame(0);
  int k = 0;
  for (auto _ : state) {
    log_frame(&rec, f, k);
    if (++k % 10 == 0) rec.flush();
  }
  rec.flush();
  state.counters["bytes_per_frame"] = benchmark::Counter(static_cast<double>(bytes) / static_cast<double>(k));
  // % of one core when logging at 50 Hz = CPU seconds per frame x 50 x 100.
  state.counters["core_pct_at_50Hz"] = benchmark::Counter(
      static_cast<double>(k) / 5000.0, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(k);
}
BENCHMARK(BM_LogTypicalFrame)->Arg(0)->Arg(1)->ArgName("lz4")->Unit(benchmark::kMicrosecond);

// Baseline: copy the frame's raw data once.
void BM_FrameDataCopy(benchmark::State& state) {
  const Frame f = make_frame(0);
  std::vector<std::uint8_t> out(sizeof(Vec3f) * 1200 + 80 + 5 * 28);
  for (auto _ : state) {
    std::memcpy(out.data(), f.trajectory.data(), f.trajectory.size() * sizeof(Vec3f));
    std::memcpy(out.data() + 2400, f.map.data(), f.map.size() * sizeof(Vec3f));
    std::memcpy(out.data() + 14400, f.scalars, sizeof(f.scalars));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FrameDataCopy)->Unit(benchmark::kMicrosecond);

// Encoding throughput: one chunk of `rows` rows of 1000 points each to a framed ArrowMsg.
void BM_EncodeChunk(benchmark::State& state) {
  const auto rows = state.range(0);
  const bool lz4 = state.range(1) != 0;
  ChunkBuilder c("world/map/occupied", {Timeline{"step", TimelineKind::kSequence}});
  const Frame f = make_frame(0);
  for (std::int64_t i = 0; i < rows; ++i) c.add_row(Tuid{1, static_cast<std::uint64_t>(i + 1)}, {i}, Points3D(f.map).as_components());
  const StoreId store{StoreKind::kRecording, "rec", "app"};
  std::size_t bytes = 0;
  for (auto _ : state) {
    const EncodedMessage m = encode_chunk(store, c, Tuid{2, 1}, lz4);
    bytes = m.bytes.size();
    benchmark::DoNotOptimize(m.bytes.data());
  }
  // Throughput in terms of the Arrow data encoded (12 B per point + row overhead).
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(c.approx_bytes()));
  state.SetItemsProcessed(state.iterations() * rows);
  state.counters["message_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_EncodeChunk)->Args({10, 0})->Args({100, 0})->Args({100, 1})->ArgNames({"rows", "lz4"})
    ->Unit(benchmark::kMicrosecond);

// Row accumulation throughput: add_row of a 1000-point batch (the per-log work before encoding).
void BM_AddRow(benchmark::State& state) {
  const Frame f = make_frame(0);
  const auto batches = Points3D(f.map).as_components();
  std::int64_t n = 0;
  for (auto _ : state) {
    ChunkBuilder c("world/map/occupied", {Timeline{"step", TimelineKind::kSequence}});
    for (int i = 0; i < 100; ++i) c.add_row(Tuid{1, static_cast<std::uint64_t>(i + 1)}, {i}, batches);
    benchmark::DoNotOptimize(c.approx_bytes());
    n += 100;
  }
  state.SetItemsProcessed(n);
  state.SetBytesProcessed(n * 12000);
}
BENCHMARK(BM_AddRow)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
