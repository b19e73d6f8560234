#pragma once
// The .rrd stream layer (app/rerun/README.md §1–§4): 12-byte stream header, 16-byte
// message headers, the protobuf payloads (our own rrd.proto, Debian's libprotobuf), optional LZ4
// of the Arrow IPC payload, and the end marker + StreamFooter for files.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "app/rerun/chunk.hpp"

namespace ptnav::app::rerun {

// Message kinds of the 16-byte message header.
enum class MessageKind : std::uint64_t { kEnd = 0, kSetStoreInfo = 1, kArrowMsg = 2, kBlueprintActivation = 3 };

// Which store a message belongs to.
enum class StoreKind : std::uint8_t { kRecording = 1, kBlueprint = 2 };

// A store (recording or blueprint) of an application.
struct StoreId {
  StoreKind kind{StoreKind::kRecording};
  std::string recording_id;
  std::string application_id;
  bool operator==(const StoreId&) const = default;
};

// How long a live viewer page needs a message (what a late-joining page must be sent).
enum class Retention : std::uint8_t {
  kAlways,   // store info, blueprint, static chunks: every page needs them
  kHistory,  // temporal chunks: recent ones are replayed to late joiners, old ones may be dropped
};

// One framed message: the 16-byte header followed by its payload.
struct EncodedMessage {
  MessageKind kind{MessageKind::kArrowMsg};
  Retention retention{Retention::kHistory};
  std::vector<std::uint8_t> bytes;  // header + payload
};

// Version 0.33.0 as the 4 header bytes read as a little-endian int32 (StoreVersion).
inline constexpr std::int32_t kCrateVersionBits = 0x00002100;

// The 12-byte stream header: "RRF2", version 0.33.0, compression flag, protobuf serializer.
std::array<std::uint8_t, 12> stream_header(bool lz4);

// SetStoreInfo for `store` (source: C SDK, version 0.33.0).
EncodedMessage encode_set_store_info(const StoreId& store, const Tuid& row_id);

// ArrowMsg carrying the IPC stream `ipc` of one chunk; compressed as one LZ4 block if `lz4`.
EncodedMessage encode_arrow_msg(const StoreId& store, const Tuid& chunk_id, bool is_static,
                                std::span<const std::uint8_t> ipc, bool lz4);

// Encodes `chunk` (Arrow IPC) and wraps it in an ArrowMsg.
EncodedMessage encode_chunk(const StoreId& store, const ChunkBuilder& chunk, const Tuid& chunk_id, bool lz4);
// Same, consuming the chunk's data (no copy of the columns); `chunk` is empty afterwards.
EncodedMessage encode_chunk_consuming(const StoreId& store, ChunkBuilder* chunk, const Tuid& chunk_id, bool lz4);

// BlueprintActivationCommand making `blueprint` active and default.
EncodedMessage encode_blueprint_activation(const StoreId& blueprint);

// End message (empty RrdFooter) + 32-byte StreamFooter; `end_header_offset` is the byte offset
// of the End message header from the start of the stream (its "RRF2").
std::vector<std::uint8_t> encode_stream_end(std::uint64_t end_header_offset);

// Decodes the raw LZ4 block of an ArrowMsg payload; throws std::runtime_error on bad data.
std::vector<std::uint8_t> lz4_decompress(std::span<const std::uint8_t> block, std::size_t uncompressed_size);

}  // namespace ptnav::app::rerun
