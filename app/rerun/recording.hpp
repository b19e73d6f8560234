#pragma once
// RecordingStream: ptnav's Rerun recording, in the spirit of Rerun's C++ SDK
// (rerun_cpp/src/rerun/recording_stream.hpp): set the time, log archetypes to entity paths,
// and the stream batches rows per entity into chunks that go to every sink.
//
//   RecordingStream rec("ptnav", "run-42");
//   rec.add_sink(std::make_unique<FileSink>("run.rrd", false));
//   rec.log_static(entities::kWorld, ViewCoordinates::right_hand_z_up());
//   rec.set_time_sequence(timelines::kStep, 7);
//   rec.set_time_duration_secs(timelines::kSimTime, 0.14);
//   rec.log(entities::kRobot, Transform3D({1, 2, 0}, {0, 0, 0, 1}));
//
// Not thread-safe: one thread logs. Logging is best-effort: a sink that fails logs once and
// drops further data; logging never throws except for misuse (std::invalid_argument).
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "app/rerun/archetypes.hpp"
#include "app/rerun/sinks.hpp"

namespace ptnav::app::rerun {

// Batching and encoding settings.
struct RecordingOptions {
  // Rows of one entity are collected for at most this long before they go out as a chunk
  // [s]; Rerun's SDK default flush tick is 0.2 s (docs "Micro Batching"). 0 = flush every row.
  double flush_interval_s{0.2};
  // A chunk is flushed once it holds this many payload bytes (Rerun's default: 1 MiB).
  std::size_t flush_bytes{1u << 20};
  // Compress each chunk's Arrow payload as an LZ4 block.
  bool lz4{false};
  // Pace logging so that sim_time advances no faster than wall-clock time × this factor
  // (0 = as fast as possible). For watching a run live.
  double realtime_factor{0.0};
  // Fixed ids for reproducible bytes (golden tests): Tuid time and the first counter value.
  // 0 = the wall clock and a random counter start, as Rerun does.
  std::uint64_t fixed_id_time_ns{0};
  std::uint64_t fixed_id_first_inc{1};
};

// Counters of what was produced.
struct RecordingStats {
  std::int64_t rows{0};            // log calls
  std::int64_t chunks{0};          // chunks sent
  std::int64_t bytes{0};           // message bytes sent (per sink)
};

// A recording (store) with application id and recording id, plus an optional blueprint.
class RecordingStream final {
 public:
  RecordingStream(std::string application_id, std::string recording_id, RecordingOptions options = {});
  ~RecordingStream();  // flushes and closes the sinks
  RecordingStream(const RecordingStream&) = delete;
  RecordingStream& operator=(const RecordingStream&) = delete;

  // Adds a sink; it first receives the store info and blueprint sent so far.
  void add_sink(std::unique_ptr<RrdSink> sink);
  // Number of sinks attached.
  std::size_t num_sinks() const { return sinks_.size(); }

  // Sets the current time on a sequence timeline (e.g. "step").
  void set_time_sequence(std::string_view timeline, std::int64_t value);
  // Sets the current time on a duration timeline (e.g. "sim_time") [s].
  void set_time_duration_secs(std::string_view timeline, double seconds);
  // Sets the current time on a duration timeline.
  void set_time_duration(std::string_view timeline, std::chrono::nanoseconds value);
  // Forgets the current time on every timeline.
  void reset_time();

  // Logs an archetype (anything with as_components()) at the current time.
  template <typename Archetype>
  void log(std::string_view entity_path, const Archetype& archetype) {
    log_components(entity_path, archetype.as_components(), false);
  }
  // Logs an archetype as static data (visible at all times; the latest static write wins).
  template <typename Archetype>
  void log_static(std::string_view entity_path, const Archetype& archetype) {
    log_components(entity_path, archetype.as_components(), true);
  }
  // Logs raw component batches as one row.
  void log_components(std::string_view entity_path, const std::vector<ComponentBatch>& batches, bool is_static);

  // Sends a blueprint store (id `blueprint_id`, chunks made by `make` with our row ids) and
  // activates it; replayed to sinks added later.
  void send_blueprint(const std::string& blueprint_id,
                      const std::function<std::vector<ChunkBuilder>(TuidGenerator*)>& make);
  // Sends ptnav's default layout (blueprint.hpp).
  void send_default_blueprint();

  // Sends every pending chunk and flushes the sinks.
  void flush();
  // Flushes and closes the sinks (the destructor does it too).
  void close();

  const std::string& application_id() const { return store_.application_id; }
  const std::string& recording_id() const { return store_.recording_id; }
  const RecordingStats& stats() const { return stats_; }

 private:
  struct Pending {
    ChunkBuilder builder;
    std::chrono::steady_clock::time_point started;
  };
  void set_time(std::string_view timeline, TimelineKind kind, std::int64_t value);
  void send(const EncodedMessage& m);
  void flush_pending(Pending* p);
  void flush_due(std::chrono::steady_clock::time_point now);
  void pace(std::int64_t sim_time_ns);

  RecordingOptions options_;
  StoreId store_;
  TuidGenerator ids_;
  std::vector<std::unique_ptr<RrdSink>> sinks_;
  std::vector<EncodedMessage> preamble_;  // store info + blueprint, replayed to late sinks
  std::vector<Timeline> timelines_;       // current timelines, in first-set order
  std::vector<std::int64_t> times_;       // current value per timeline
  std::map<std::string, Pending, std::less<>> pending_;  // key: entity + timeline set
  std::chrono::steady_clock::time_point oldest_pending_{};
  bool closed_{false};
  RecordingStats stats_;
  // Pacing state (realtime_factor > 0).
  bool pace_started_{false};
  std::int64_t pace_sim0_ns_{0};
  std::chrono::steady_clock::time_point pace_wall0_{};
};

// Timeline names used by ptnav (chosen once, here).
namespace timelines {
inline constexpr std::string_view kSimTime = "sim_time";  // duration timeline [s of simulated time]
inline constexpr std::string_view kStep = "step";         // sequence timeline: control tick / sample index
}  // namespace timelines

}  // namespace ptnav::app::rerun
