#include "app/rerun/recording.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include <spdlog/spdlog.h>

#include "app/rerun/blueprint.hpp"

namespace ptnav::app::rerun {
namespace {

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

TuidGenerator make_ids(const RecordingOptions& o) {
  if (o.fixed_id_time_ns != 0) return TuidGenerator(o.fixed_id_time_ns, o.fixed_id_first_inc);
  // Like Rerun: the wall clock, and a random 63-bit counter start.
  std::random_device rd;
  const std::uint64_t inc = ((std::uint64_t{rd()} << 32) | rd()) >> 1;
  return TuidGenerator(wall_ns(), inc);
}

}  // namespace

RecordingStream::RecordingStream(std::string application_id, std::string recording_id, RecordingOptions options)
    : options_(options),
      store_{StoreKind::kRecording, std::move(recording_id), std::move(application_id)},
      ids_(make_ids(options_)) {
  if (store_.application_id.empty()) throw std::invalid_argument("recording: application id is empty");
  if (store_.recording_id.empty()) throw std::invalid_argument("recording: recording id is empty");
  if (options_.flush_interval_s < 0.0) {
    throw std::invalid_argument("recording: flush_interval_s = " + std::to_string(options_.flush_interval_s) +
                                ", expected >= 0");
  }
  preamble_.push_back(encode_set_store_info(store_, ids_.next()));
}

RecordingStream::~RecordingStream() { close(); }

void RecordingStream::add_sink(std::unique_ptr<RrdSink> sink) {
  for (const EncodedMessage& m : preamble_) sink->write(m);
  sinks_.push_back(std::move(sink));
}

void RecordingStream::set_time(std::string_view timeline, TimelineKind kind, std::int64_t value) {
  for (std::size_t i = 0; i < timelines_.size(); ++i) {
    if (timelines_[i].name == timeline) {
      if (timelines_[i].kind != kind) {
        throw std::invalid_argument("timeline '" + std::string(timeline) + "' was used with another type");
      }
      times_[i] = value;
      return;
    }
  }
  timelines_.push_back(Timeline{std::string(timeline), kind});
  times_.push_back(value);
}

void RecordingStream::set_time_sequence(std::string_view timeline, std::int64_t value) {
  set_time(timeline, TimelineKind::kSequence, value);
}

void RecordingStream::set_time_duration_secs(std::string_view timeline, double seconds) {
  set_time_duration(timeline, std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(seconds * 1e9))));
}

void RecordingStream::set_time_duration(std::string_view timeline, std::chrono::nanoseconds value) {
  set_time(timeline, TimelineKind::kDuration, value.count());
  if (options_.realtime_factor > 0.0 && timeline == timelines::kSimTime) pace(value.count());
}

void RecordingStream::reset_time() {
  timelines_.clear();
  times_.clear();
}

void RecordingStream::pace(std::int64_t sim_time_ns) {
  const auto now = std::chrono::steady_clock::now();
  if (!pace_started_) {
    pace_started_ = true;
    pace_sim0_ns_ = sim_time_ns;
    pace_wall0_ = now;
    return;
  }
  const double ahead_s = static_cast<double>(sim_time_ns - pace_sim0_ns_) * 1e-9 / options_.realtime_factor -
                         std::chrono::duration<double>(now - pace_wall0_).count();
  if (ahead_s > 0.0) {
    // Send what is due (not everything: a chunk per entity per tick would flood a live page).
    flush_due(now);
    std::this_thread::sleep_for(std::chrono::duration<double>(ahead_s));
  }
}

void RecordingStream::log_components(std::string_view entity_path, const std::vector<ComponentBatch>& batches,
                                     bool is_static) {
  if (closed_) return;
  std::string path = normalize_entity_path(entity_path);
  std::string key = path;
  static const std::vector<Timeline> kNoTimelines;
  static const std::vector<std::int64_t> kNoTimes;
  if (!is_static) {
    for (const Timeline& t : timelines_) {
      key += '\x1f';
      key += t.name;
    }
  }
  const auto now = std::chrono::steady_clock::now();
  auto it = pending_.find(key);
  if (it == pending_.end()) {
    if (pending_.empty()) oldest_pending_ = now;
    it = pending_.emplace(std::move(key), Pending{ChunkBuilder(std::move(path), is_static ? kNoTimelines : timelines_), now})
             .first;
  }
  it->second.builder.add_row(ids_.next(), is_static ? kNoTimes : times_, batches);
  ++stats_.rows;
  if (it->second.builder.approx_bytes() >= options_.flush_bytes) {
    flush_pending(&it->second);
    pending_.erase(it);
  }
  flush_due(now);
}

void RecordingStream::flush_due(std::chrono::steady_clock::time_point now) {
  if (pending_.empty()) return;
  if (std::chrono::duration<double>(now - oldest_pending_).count() < options_.flush_interval_s) return;
  for (auto& [key, p] : pending_) flush_pending(&p);
  pending_.clear();
  for (auto& s : sinks_) s->flush();
}

void RecordingStream::send(const EncodedMessage& m) {
  for (auto& s : sinks_) s->write(m);
  stats_.bytes += static_cast<std::int64_t>(m.bytes.size());
}

void RecordingStream::flush_pending(Pending* p) {
  if (p->builder.num_rows() == 0) return;
  send(encode_chunk_consuming(store_, &p->builder, ids_.next(), options_.lz4));
  ++stats_.chunks;
}

void RecordingStream::send_blueprint(const std::string& blueprint_id,
                                     const std::function<std::vector<ChunkBuilder>(TuidGenerator*)>& make) {
  const StoreId bp{StoreKind::kBlueprint, blueprint_id, store_.application_id};
  std::vector<EncodedMessage> msgs;
  msgs.push_back(encode_set_store_info(bp, ids_.next()));
  const std::vector<ChunkBuilder> chunks = make(&ids_);
  for (const ChunkBuilder& c : chunks) msgs.push_back(encode_chunk(bp, c, ids_.next(), options_.lz4));
  msgs.push_back(encode_blueprint_activation(bp));
  for (const EncodedMessage& m : msgs) {
    send(m);
    preamble_.push_back(m);
  }
}

void RecordingStream::send_default_blueprint() {
  send_blueprint(store_.recording_id + "-blueprint",
                 [&](TuidGenerator* ids) { return default_blueprint_chunks(store_.recording_id, ids); });
}

void RecordingStream::flush() {
  for (auto& [key, p] : pending_) flush_pending(&p);
  pending_.clear();
  for (auto& s : sinks_) s->flush();
}

void RecordingStream::close() {
  if (closed_) return;
  flush();
  closed_ = true;
  for (auto& s : sinks_) s->close();
}

}  // namespace ptnav::app::rerun
