#include "app/rerun/rrd_encoder.hpp"

#include <cstring>
#include <stdexcept>

#include <lz4.h>

#include "app/rerun/rrd.pb.h"

namespace ptnav::app::rerun {
namespace {

void set_store_id(const StoreId& s, ptnav::rrd::StoreId* out) {
  out->set_kind(s.kind == StoreKind::kBlueprint ? ptnav::rrd::STORE_KIND_BLUEPRINT : ptnav::rrd::STORE_KIND_RECORDING);
  out->set_recording_id(s.recording_id);
  out->mutable_application_id()->set_id(s.application_id);  // always (README.md §4.1)
}

void set_tuid(const Tuid& t, ptnav::rrd::Tuid* out) {
  out->set_time_ns(t.time_ns);
  out->set_inc(t.inc);
}

void put_le64(std::uint64_t v, std::uint8_t* out) { std::memcpy(out, &v, 8); }

EncodedMessage frame(MessageKind kind, Retention retention, const google::protobuf::MessageLite& msg) {
  EncodedMessage m;
  m.kind = kind;
  m.retention = retention;
  const std::size_t n = msg.ByteSizeLong();
  m.bytes.resize(16 + n);
  put_le64(static_cast<std::uint64_t>(kind), m.bytes.data());
  put_le64(n, m.bytes.data() + 8);
  if (!msg.SerializeToArray(m.bytes.data() + 16, static_cast<int>(n))) {
    throw std::runtime_error("rrd: protobuf serialisation failed");
  }
  return m;
}

}  // namespace

std::array<std::uint8_t, 12> stream_header(bool lz4) {
  return {'R', 'R', 'F', '2', 0x00, 0x21, 0x00, 0x00, static_cast<std::uint8_t>(lz4 ? 1 : 0), 0x02, 0x00, 0x00};
}

EncodedMessage encode_set_store_info(const StoreId& store, const Tuid& row_id) {
  ptnav::rrd::SetStoreInfo msg;
  set_tuid(row_id, msg.mutable_row_id());
  auto* info = msg.mutable_info();
  set_store_id(store, info->mutable_store_id());
  info->mutable_store_source()->set_kind(ptnav::rrd::STORE_SOURCE_KIND_C_SDK);
  info->mutable_store_source()->mutable_extra();  // present, empty (as the SDK writes it)
  info->mutable_store_version()->set_crate_version_bits(kCrateVersionBits);
  return frame(MessageKind::kSetStoreInfo, Retention::kAlways, msg);
}

EncodedMessage encode_arrow_msg(const StoreId& store, const Tuid& chunk_id, bool is_static,
                                std::span<const std::uint8_t> ipc, bool lz4) {
  // Fields 1-4 and 6-7 are encoded by libprotobuf; field 5 (the payload, by far the largest) is
  // appended between them by hand (tag 0x2a, varint length, bytes), so it is copied only once.
  ptnav::rrd::ArrowMsg head;
  set_store_id(store, head.mutable_store_id());
  head.set_compression(lz4 ? ptnav::rrd::COMPRESSION_LZ4 : ptnav::rrd::COMPRESSION_NONE);
  head.set_uncompressed_size(ipc.size());
  head.set_encoding(ptnav::rrd::ENCODING_ARROW_IPC);
  ptnav::rrd::ArrowMsg tail;
  set_tuid(chunk_id, tail.mutable_chunk_id());
  tail.set_is_static(is_static);

  std::string compressed;
  std::span<const std::uint8_t> payload = ipc;
  if (lz4) {
    // One raw LZ4 block, no frame (README.md §4.3).
    const int bound = LZ4_compressBound(static_cast<int>(ipc.size()));
    compressed.resize(static_cast<std::size_t>(bound));
    const int n = LZ4_compress_default(reinterpret_cast<const char*>(ipc.data()), compressed.data(),
                                       static_cast<int>(ipc.size()), bound);
    if (n <= 0) throw std::runtime_error("rrd: LZ4 compression failed");
    payload = {reinterpret_cast<const std::uint8_t*>(compressed.data()), static_cast<std::size_t>(n)};
  }
  std::uint8_t tag_len[11];
  std::size_t tl = 0;
  tag_len[tl++] = 0x2a;  // field 5, length-delimited
  for (std::uint64_t v = payload.size();; v >>= 7) {
    tag_len[tl++] = static_cast<std::uint8_t>((v & 0x7F) | (v >= 0x80 ? 0x80 : 0));
    if (v < 0x80) break;
  }
  const std::size_t n_head = head.ByteSizeLong();
  const std::size_t n_tail = tail.ByteSizeLong();
  const std::size_t n = n_head + tl + payload.size() + n_tail;

  EncodedMessage m;
  m.kind = MessageKind::kArrowMsg;
  m.retention = (is_static || store.kind == StoreKind::kBlueprint) ? Retention::kAlways : Retention::kHistory;
  m.bytes.resize(16 + n);
  std::uint8_t* p = m.bytes.data();
  put_le64(static_cast<std::uint64_t>(MessageKind::kArrowMsg), p);
  put_le64(n, p + 8);
  p += 16;
  if (!head.SerializeToArray(p, static_cast<int>(n_head))) throw std::runtime_error("rrd: protobuf serialisation failed");
  p += n_head;
  std::memcpy(p, tag_len, tl);
  p += tl;
  if (!payload.empty()) std::memcpy(p, payload.data(), payload.size());
  p += payload.size();
  if (!tail.SerializeToArray(p, static_cast<int>(n_tail))) throw std::runtime_error("rrd: protobuf serialisation failed");
  return m;
}

EncodedMessage encode_chunk(const StoreId& store, const ChunkBuilder& chunk, const Tuid& chunk_id, bool lz4) {
  ChunkBuilder copy = chunk;
  return encode_chunk_consuming(store, &copy, chunk_id, lz4);
}

EncodedMessage encode_chunk_consuming(const StoreId& store, ChunkBuilder* chunk, const Tuid& chunk_id, bool lz4) {
  const bool is_static = chunk->is_static();
  std::vector<std::uint8_t> ipc;
  ipc.reserve(chunk->approx_bytes() + 4096);
  write_ipc_stream(chunk->take(chunk_id), &ipc);
  return encode_arrow_msg(store, chunk_id, is_static, ipc, lz4);
}

EncodedMessage encode_blueprint_activation(const StoreId& blueprint) {
  ptnav::rrd::BlueprintActivationCommand msg;
  set_store_id(blueprint, msg.mutable_blueprint_id());
  msg.set_make_active(true);
  msg.set_make_default(true);
  return frame(MessageKind::kBlueprintActivation, Retention::kAlways, msg);
}

std::vector<std::uint8_t> encode_stream_end(std::uint64_t end_header_offset) {
  std::vector<std::uint8_t> out(16 + 32, 0);
  // End header: kind 0, length 0 (empty RrdFooter).
  // StreamFooter: payload offset, payload length, xxh32 (seed 7850921) of the empty payload.
  put_le64(end_header_offset + 16, out.data() + 16);
  put_le64(0, out.data() + 24);
  const std::uint32_t xxh32_empty = 0x2A973671u;
  std::memcpy(out.data() + 32, &xxh32_empty, 4);
  std::memcpy(out.data() + 36, "RRF2", 4);
  std::memcpy(out.data() + 40, "FOOT", 4);
  const std::uint32_t entries = 1;
  std::memcpy(out.data() + 44, &entries, 4);
  return out;
}

std::vector<std::uint8_t> lz4_decompress(std::span<const std::uint8_t> block, std::size_t uncompressed_size) {
  std::vector<std::uint8_t> out(uncompressed_size);
  const int n = LZ4_decompress_safe(reinterpret_cast<const char*>(block.data()), reinterpret_cast<char*>(out.data()),
                                    static_cast<int>(block.size()), static_cast<int>(uncompressed_size));
  if (n < 0 || static_cast<std::size_t>(n) != uncompressed_size) {
    throw std::runtime_error("rrd: LZ4 block does not decompress to " + std::to_string(uncompressed_size) + " bytes");
  }
  return out;
}

}  // namespace ptnav::app::rerun
