#pragma once
// Test-side reader of .rrd streams: framing, protobuf (via our rrd.proto) and the Arrow IPC
// flatbuffers read slot by slot with flatbuffers' generic Table API, so the tests can check the
// layout the spec requires (app/rerun/README.md §1–§6).
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <flatbuffers/flatbuffers.h>

#include "app/rerun/rrd.pb.h"
#include "app/rerun/rrd_encoder.hpp"

namespace ptnav::testing::rrd {

inline std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::uint64_t le64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

// One framed message.
struct Message {
  std::uint64_t kind{0};
  std::vector<std::uint8_t> payload;
};

// A stream: its 12-byte header, messages, and whether an End + StreamFooter closed it.
struct Stream {
  std::vector<std::uint8_t> header;
  std::vector<Message> messages;
  bool has_footer{false};
};

// Splits `bytes` into messages; throws on any framing error.
inline Stream read_stream(const std::vector<std::uint8_t>& bytes) {
  Stream s;
  if (bytes.size() < 12) throw std::runtime_error("shorter than a stream header");
  s.header.assign(bytes.begin(), bytes.begin() + 12);
  std::size_t at = 12;
  while (at < bytes.size()) {
    if (bytes.size() - at < 16) throw std::runtime_error("truncated message header");
    Message m;
    m.kind = le64(&bytes[at]);
    const std::uint64_t len = le64(&bytes[at + 8]);
    if (bytes.size() - at - 16 < len) throw std::runtime_error("truncated payload");
    m.payload.assign(bytes.begin() + static_cast<long>(at + 16), bytes.begin() + static_cast<long>(at + 16 + len));
    at += 16 + len;
    if (m.kind == 0) {
      if (bytes.size() - at != 32) throw std::runtime_error("End not followed by exactly a StreamFooter");
      if (std::memcmp(&bytes[at + 20], "RRF2FOOT", 8) != 0) throw std::runtime_error("bad footer FourCC");
      if (le64(&bytes[at]) != at - len) throw std::runtime_error("footer offset wrong");
      s.has_footer = true;
      break;
    }
    if (m.kind > 3) throw std::runtime_error("unknown message kind " + std::to_string(m.kind));
    s.messages.push_back(std::move(m));
  }
  return s;
}

// The Arrow IPC payload of an ArrowMsg (decompressed if needed).
inline std::vector<std::uint8_t> ipc_of(const ptnav::rrd::ArrowMsg& msg) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(msg.payload().data());
  if (msg.compression() == ptnav::rrd::COMPRESSION_LZ4) {
    return app::rerun::lz4_decompress({p, msg.payload().size()}, msg.uncompressed_size());
  }
  return {p, p + msg.payload().size()};
}

// A field as read back from the Schema flatbuffer.
struct Field {
  std::string name;
  bool nullable{false};
  std::uint8_t type_tag{0};
  std::int64_t type_param{-1};  // bitWidth / precision / byteWidth / listSize / unit, -1 if none
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<Field> children;
  std::string meta(const std::string& key) const {
    for (const auto& [k, v] : metadata) if (k == key) return v;
    return "";
  }
};

// One IPC stream read back: schema, record batch nodes/buffers, body.
struct Ipc {
  std::vector<Field> fields;
  std::vector<std::pair<std::string, std::string>> schema_metadata;
  std::int64_t length{0};
  std::vector<std::pair<std::int64_t, std::int64_t>> nodes;    // (length, null_count)
  std::vector<std::pair<std::int64_t, std::int64_t>> buffers;  // (offset, length)
  std::vector<std::uint8_t> body;
  std::vector<std::int32_t> metadata_sizes;  // of the Schema and RecordBatch messages
  bool has_eos{false};
  std::string schema_meta(const std::string& key) const {
    for (const auto& [k, v] : schema_metadata) if (k == key) return v;
    return "";
  }
};

namespace detail {
inline constexpr flatbuffers::voffset_t slot(int s) { return static_cast<flatbuffers::voffset_t>(4 + 2 * s); }
inline std::vector<std::pair<std::string, std::string>> kvs(const flatbuffers::Table* t, int s) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto* v = t->GetPointer<const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::Table>>*>(slot(s));
  if (v == nullptr) return out;
  for (flatbuffers::uoffset_t i = 0; i < v->size(); ++i) {
    const flatbuffers::Table* kv = v->Get(i);
    const auto* k = kv->GetPointer<const flatbuffers::String*>(slot(0));
    const auto* val = kv->GetPointer<const flatbuffers::String*>(slot(1));
    out.emplace_back(k ? k->str() : "", val ? val->str() : "");
  }
  return out;
}
inline Field field(const flatbuffers::Table* t) {
  Field f;
  const auto* n = t->GetPointer<const flatbuffers::String*>(slot(0));
  f.name = n ? n->str() : "";
  f.nullable = t->GetField<std::uint8_t>(slot(1), 0) != 0;
  f.type_tag = t->GetField<std::uint8_t>(slot(2), 0);
  const auto* type = t->GetPointer<const flatbuffers::Table*>(slot(3));
  if (type != nullptr) {
    switch (f.type_tag) {
      case 2: case 15: case 16: f.type_param = type->GetField<std::int32_t>(slot(0), -1); break;
      case 3: case 10: case 18: f.type_param = type->GetField<std::int16_t>(slot(0), -1); break;
      default: break;
    }
  }
  const auto* kids = t->GetPointer<const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::Table>>*>(slot(5));
  if (kids) for (flatbuffers::uoffset_t i = 0; i < kids->size(); ++i) f.children.push_back(field(kids->Get(i)));
  f.metadata = kvs(t, 6);
  return f;
}
}  // namespace detail

// Reads an IPC stream (Schema, RecordBatch, optional EOS); throws on malformed input.
inline Ipc read_ipc(const std::vector<std::uint8_t>& b) {
  using detail::slot;
  Ipc out;
  std::size_t at = 0;
  for (int msg = 0; msg < 2; ++msg) {
    if (b.size() < at + 8 || le64(&b[at]) << 32 >> 32 != 0xFFFFFFFFu) throw std::runtime_error("no continuation marker");
    std::int32_t meta_len;
    std::memcpy(&meta_len, &b[at + 4], 4);
    out.metadata_sizes.push_back(meta_len);
    const std::uint8_t* fb = &b[at + 8];
    flatbuffers::Verifier v(fb, static_cast<std::size_t>(meta_len));
    const auto* m = flatbuffers::GetRoot<flatbuffers::Table>(fb);
    if (!m->VerifyTableStart(v)) throw std::runtime_error("flatbuffer root table does not verify");
    if (m->GetField<std::int16_t>(slot(0), 0) != 4) throw std::runtime_error("not metadata V5");
    const std::uint8_t header_type = m->GetField<std::uint8_t>(slot(1), 0);
    const auto* h = m->GetPointer<const flatbuffers::Table*>(slot(2));
    const std::int64_t body_len = m->GetField<std::int64_t>(slot(3), 0);
    at += 8 + static_cast<std::size_t>(meta_len);
    if (msg == 0) {
      if (header_type != 1) throw std::runtime_error("first message is not a Schema");
      const auto* fields = h->GetPointer<const flatbuffers::Vector<flatbuffers::Offset<flatbuffers::Table>>*>(slot(1));
      for (flatbuffers::uoffset_t i = 0; i < fields->size(); ++i) out.fields.push_back(detail::field(fields->Get(i)));
      out.schema_metadata = detail::kvs(h, 2);
    } else {
      if (header_type != 3) throw std::runtime_error("second message is not a RecordBatch");
      out.length = h->GetField<std::int64_t>(slot(0), 0);
      for (int which = 1; which <= 2; ++which) {
        const auto* vec = h->GetPointer<const flatbuffers::Vector<std::uint8_t>*>(slot(which));
        // Vectors of 16-byte structs: read raw.
        const auto* raw = reinterpret_cast<const std::uint8_t*>(vec) + 4;
        const std::uint32_t n = flatbuffers::ReadScalar<std::uint32_t>(vec);
        for (std::uint32_t i = 0; i < n; ++i) {
          std::pair<std::int64_t, std::int64_t> p;
          std::memcpy(&p.first, raw + 16 * i, 8);
          std::memcpy(&p.second, raw + 16 * i + 8, 8);
          (which == 1 ? out.nodes : out.buffers).push_back(p);
        }
      }
      out.body.assign(b.begin() + static_cast<long>(at), b.begin() + static_cast<long>(at + static_cast<std::size_t>(body_len)));
      at += static_cast<std::size_t>(body_len);
    }
  }
  out.has_eos = b.size() >= at + 8 && le64(&b[at]) == 0xFFFFFFFFu;
  return out;
}

}  // namespace ptnav::testing::rrd
