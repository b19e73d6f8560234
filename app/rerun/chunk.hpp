#pragma once
// Rerun chunks ("sorbet" 0.1.3, app/rerun/README.md §6): rows of component data for one
// entity, turned into one Arrow record batch (row-id column, index columns, component columns).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/rerun/arrow_ipc.hpp"

namespace ptnav::app::rerun {

// A 128-bit time-ordered id (row ids, chunk ids, store-info row id).
struct Tuid {
  std::uint64_t time_ns{0};  // ns since the Unix epoch
  std::uint64_t inc{0};      // counter
  bool operator==(const Tuid&) const = default;
  auto operator<=>(const Tuid&) const = default;
};

// "chunk_" + 32 hex digits, as Rerun prints chunk ids (first half upper case, second lower case).
std::string chunk_id_string(const Tuid& id);

// Issues unique, strictly increasing Tuids: a fixed time (the recording's start) and a counter.
// Not thread-safe (owned by one RecordingStream).
class TuidGenerator {
 public:
  TuidGenerator(std::uint64_t time_ns, std::uint64_t first_inc) : time_ns_(time_ns), next_inc_(first_inc) {}
  Tuid next() { return Tuid{time_ns_, next_inc_++}; }
 private:
  std::uint64_t time_ns_;
  std::uint64_t next_inc_;
};

// Which kind of timeline an index column is.
enum class TimelineKind : std::uint8_t {
  kSequence,  // Int64 (frame numbers, steps)
  kDuration,  // Duration(ns), shown as seconds
};

// A timeline: name and kind.
struct Timeline {
  std::string name;
  TimelineKind kind{TimelineKind::kSequence};
  bool operator==(const Timeline&) const = default;
};

// Identifies a component column: its three metadata names (all needed, README.md §6.4).
struct ComponentDescriptor {
  std::string archetype;       // e.g. rerun.archetypes.Points3D
  std::string component;       // column name, e.g. Points3D:positions
  std::string component_type;  // e.g. rerun.components.Position3D
  bool operator==(const ComponentDescriptor&) const = default;
};

// The instances of one component logged in one row: descriptor, inner Arrow type and values.
// `descriptor` and `type` point to objects with static lifetime (see components.hpp).
struct ComponentBatch {
  const ComponentDescriptor* descriptor{nullptr};
  const ArrowType* type{nullptr};
  ArrowArray array;  // `array.length` instances, no nulls
};

// Accumulates rows for one entity and one set of timelines, then encodes them as one chunk.
// Each component column is List<inner>; rows that lack a component hold a null entry.
class ChunkBuilder {
 public:
  ChunkBuilder(std::string entity_path, std::vector<Timeline> timelines);

  // Adds one row. `times` has one value per timeline (ns for durations). Throws
  // std::invalid_argument if `times` has the wrong size or a component changes its type.
  void add_row(const Tuid& row_id, const std::vector<std::int64_t>& times,
               const std::vector<ComponentBatch>& components);

  // Rows added so far.
  std::int64_t num_rows() const { return static_cast<std::int64_t>(row_ids_.size()); }
  // Approximate payload bytes accumulated so far.
  std::size_t approx_bytes() const { return approx_bytes_; }
  // True if the chunk has no timelines (static data).
  bool is_static() const { return timelines_.empty(); }
  const std::string& entity_path() const { return entity_path_; }
  const std::vector<Timeline>& timelines() const { return timelines_; }

  // Builds the record batch (schema + columns) of the chunk with id `chunk_id`.
  ArrowRecordBatch build(const Tuid& chunk_id) const;
  // Same, moving the accumulated columns out (the builder is empty afterwards): no copy.
  ArrowRecordBatch take(const Tuid& chunk_id);

 private:
  struct Column {
    const ComponentDescriptor* descriptor;
    const ArrowType* type;
    ArrowArray list;  // List<inner>: validity, offsets, child = concatenated instances
  };
  std::string entity_path_;
  std::vector<Timeline> timelines_;
  std::vector<Tuid> row_ids_;
  std::vector<std::vector<std::int64_t>> times_;  // [timeline][row]
  std::vector<Column> columns_;
  std::size_t approx_bytes_{0};
};

// Normalises an entity path to Rerun's form: leading '/', no trailing or doubled '/'.
// Throws std::invalid_argument for an empty path.
std::string normalize_entity_path(std::string_view path);

}  // namespace ptnav::app::rerun
