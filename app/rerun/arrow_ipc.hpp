#pragma once
// A minimal Arrow IPC *stream* writer (Schema + one RecordBatch + EOS), enough for Rerun chunks
// (app/rerun/README.md §5). Written by us because Debian has no libarrow; the flatbuffer
// metadata is built with Debian's flatbuffers builder so that it is verifier-clean.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace ptnav::app::rerun {

// The Arrow types Rerun components use (Int = signed only for kInt64).
enum class ArrowKind : std::uint8_t {
  kBool,
  kUInt8,
  kUInt16,
  kUInt32,
  kInt64,
  kFloat32,
  kFloat64,
  kUtf8,             // 32-bit offsets (not LargeUtf8)
  kFixedSizeBinary,  // `width` bytes per value
  kFixedSizeList,    // `width` child values per value, one child
  kList,             // 32-bit offsets, one child
  kStruct,           // one child per field
  kDurationNs,       // Duration(NANOSECOND), int64 values
};

// Key/value metadata, in write order.
using ArrowMetadata = std::vector<std::pair<std::string, std::string>>;

struct ArrowField;

// An Arrow data type: a kind plus its parameters and child fields.
struct ArrowType {
  ArrowKind kind{ArrowKind::kUInt8};
  std::int32_t width{0};             // FixedSizeBinary byte width or FixedSizeList size
  std::vector<ArrowField> children;  // List/FixedSizeList: 1; Struct: one per member
};

// A named field of a schema or of a nested type.
struct ArrowField {
  std::string name;
  bool nullable{false};
  ArrowType type;
  ArrowMetadata metadata;
};

// One array (column or nested child) in Arrow's physical layout.
struct ArrowArray {
  std::int64_t length{0};              // number of slots
  std::int64_t null_count{0};          // nulls among them
  std::vector<std::uint8_t> validity;  // LSB-first bitmap, 1 = valid; empty when null_count == 0
  std::vector<std::uint8_t> values;    // fixed-width values (LE), Utf8 bytes, or bit-packed bools
  std::vector<std::int32_t> offsets;   // Utf8/List: length + 1 entries
  std::vector<ArrowArray> children;    // as the type's children
};

// Bytes of the (flat) fixed-width value of one slot, for kinds that have one; 0 otherwise.
int fixed_width_bytes(const ArrowType& type);

// Checks `array` against `type` (lengths, offsets, child lengths); throws std::invalid_argument
// naming the first mismatch.
void validate_array(const ArrowType& type, const ArrowArray& array, const std::string& where);

// A schema with its columns, ready to be written as one IPC stream.
struct ArrowRecordBatch {
  std::vector<ArrowField> fields;    // one per column
  ArrowMetadata schema_metadata;     // Schema.custom_metadata
  std::int64_t num_rows{0};          // RecordBatch.length
  std::vector<ArrowArray> columns;   // one per field, each of length num_rows
};

// Writes an Arrow IPC stream: encapsulated Schema, encapsulated RecordBatch with its body
// (every buffer 8-byte aligned), then the end-of-stream marker. Appends to *out.
void write_ipc_stream(const ArrowRecordBatch& batch, std::vector<std::uint8_t>* out);

// Appends `src` to `dst` (both of type `type`, no nulls inside `src`): values, shifted offsets
// and children. Used to concatenate per-row component batches into one column.
void append_array(const ArrowType& type, const ArrowArray& src, ArrowArray* dst);

}  // namespace ptnav::app::rerun
