#include "app/rerun/arrow_ipc.hpp"

#include <cstring>
#include <stdexcept>

#include <flatbuffers/flatbuffers.h>

namespace ptnav::app::rerun {
namespace {

// Arrow's flatbuffer schema (Schema.fbs / Message.fbs, metadata V5): union tags of Type.
enum TypeTag : std::uint8_t {
  kTagInt = 2,
  kTagFloatingPoint = 3,
  kTagUtf8 = 5,
  kTagBool = 6,
  kTagList = 12,
  kTagStruct = 13,
  kTagFixedSizeBinary = 15,
  kTagFixedSizeList = 16,
  kTagDuration = 18,
};
constexpr std::uint8_t kHeaderSchema = 1;
constexpr std::uint8_t kHeaderRecordBatch = 3;
constexpr std::int16_t kMetadataV5 = 4;
constexpr std::int16_t kTimeUnitNanosecond = 3;

// vtable offset of field slot `slot` (flatbuffers: 4 + 2 * slot).
constexpr flatbuffers::voffset_t slot(int s) { return static_cast<flatbuffers::voffset_t>(4 + 2 * s); }

// FieldNode and Buffer are flatbuffer structs of two int64 each.
struct FbPair {
  std::int64_t a;
  std::int64_t b;
};

using Builder = flatbuffers::FlatBufferBuilder;

flatbuffers::Offset<flatbuffers::Vector<flatbuffers::Offset<void>>> write_metadata(
    Builder* fbb, const ArrowMetadata& md) {
  std::vector<flatbuffers::Offset<void>> kvs;
  kvs.reserve(md.size());
  for (const auto& [k, v] : md) {
    const auto ko = fbb->CreateString(k);
    const auto vo = fbb->CreateString(v);
    const auto start = fbb->StartTable();
    fbb->AddOffset(slot(0), ko);
    fbb->AddOffset(slot(1), vo);
    kvs.push_back(flatbuffers::Offset<void>(fbb->EndTable(start)));
  }
  return fbb->CreateVector(kvs);
}

// Writes the type table of `t`; returns its union tag and offset.
std::pair<std::uint8_t, flatbuffers::Offset<void>> write_type(Builder* fbb, const ArrowType& t) {
  auto int_table = [&](std::int32_t bits, bool is_signed) {
    const auto start = fbb->StartTable();
    fbb->AddElement<std::int32_t>(slot(0), bits, 0);
    fbb->AddElement<std::uint8_t>(slot(1), is_signed ? 1 : 0, 0);
    return flatbuffers::Offset<void>(fbb->EndTable(start));
  };
  auto short_table = [&](std::int16_t v) {
    const auto start = fbb->StartTable();
    fbb->AddElement<std::int16_t>(slot(0), v, 0);
    return flatbuffers::Offset<void>(fbb->EndTable(start));
  };
  auto int32_table = [&](std::int32_t v) {
    const auto start = fbb->StartTable();
    fbb->AddElement<std::int32_t>(slot(0), v, 0);
    return flatbuffers::Offset<void>(fbb->EndTable(start));
  };
  auto empty_table = [&] { return flatbuffers::Offset<void>(fbb->EndTable(fbb->StartTable())); };
  switch (t.kind) {
    case ArrowKind::kBool: return {kTagBool, empty_table()};
    case ArrowKind::kUInt8: return {kTagInt, int_table(8, false)};
    case ArrowKind::kUInt16: return {kTagInt, int_table(16, false)};
    case ArrowKind::kUInt32: return {kTagInt, int_table(32, false)};
    case ArrowKind::kInt64: return {kTagInt, int_table(64, true)};
    case ArrowKind::kFloat32: return {kTagFloatingPoint, short_table(1)};  // SINGLE
    case ArrowKind::kFloat64: return {kTagFloatingPoint, short_table(2)};  // DOUBLE
    case ArrowKind::kUtf8: return {kTagUtf8, empty_table()};
    case ArrowKind::kFixedSizeBinary: return {kTagFixedSizeBinary, int32_table(t.width)};
    case ArrowKind::kFixedSizeList: return {kTagFixedSizeList, int32_table(t.width)};
    case ArrowKind::kList: return {kTagList, empty_table()};
    case ArrowKind::kStruct: return {kTagStruct, empty_table()};
    case ArrowKind::kDurationNs: return {kTagDuration, short_table(kTimeUnitNanosecond)};
  }
  throw std::invalid_argument("arrow: unknown type kind");
}

flatbuffers::Offset<void> write_field(Builder* fbb, const ArrowField& f) {
  const auto name = fbb->CreateString(f.name);
  const auto [tag, type] = write_type(fbb, f.type);
  std::vector<flatbuffers::Offset<void>> kids;
  kids.reserve(f.type.children.size());
  for (const ArrowField& c : f.type.children) kids.push_back(write_field(fbb, c));
  const auto children = fbb->CreateVector(kids);
  flatbuffers::Offset<flatbuffers::Vector<flatbuffers::Offset<void>>> md;
  if (!f.metadata.empty()) md = write_metadata(fbb, f.metadata);
  const auto start = fbb->StartTable();
  fbb->AddOffset(slot(0), name);
  fbb->AddElement<std::uint8_t>(slot(1), f.nullable ? 1 : 0, 0);
  fbb->AddElement<std::uint8_t>(slot(2), tag, 0);
  fbb->AddOffset(slot(3), type);
  fbb->AddOffset(slot(5), children);
  if (!f.metadata.empty()) fbb->AddOffset(slot(6), md);
  return flatbuffers::Offset<void>(fbb->EndTable(start));
}

// Finishes a Message table around `header` and appends the encapsulated message (continuation
// marker, padded metadata length, flatbuffer padded to 8 bytes).
void finish_message(Builder* fbb, std::uint8_t header_type, flatbuffers::Offset<void> header,
                    std::int64_t body_length, std::vector<std::uint8_t>* out) {
  const auto start = fbb->StartTable();
  fbb->AddElement<std::int64_t>(slot(3), body_length, 0);
  fbb->AddOffset(slot(2), header);
  fbb->AddElement<std::int16_t>(slot(0), kMetadataV5, 0);
  fbb->AddElement<std::uint8_t>(slot(1), header_type, 0);
  fbb->Finish(flatbuffers::Offset<void>(fbb->EndTable(start)));
  const std::size_t size = fbb->GetSize();
  const std::size_t padded = (size + 7) & ~std::size_t{7};
  const std::uint32_t cont = 0xFFFFFFFFu;
  const auto len = static_cast<std::int32_t>(padded);
  const std::size_t at = out->size();
  out->resize(at + 8 + padded, 0);
  std::memcpy(out->data() + at, &cont, 4);
  std::memcpy(out->data() + at + 4, &len, 4);
  std::memcpy(out->data() + at + 8, fbb->GetBufferPointer(), size);
}

// Body layout of one record batch: nodes, buffers (offsets into the body) and where each
// buffer's bytes are, so that the body can be copied once, straight into the output.
struct BodyWriter {
  std::vector<FbPair> nodes;
  std::vector<FbPair> buffers;
  std::vector<std::pair<const std::uint8_t*, std::size_t>> sources;  // per buffer
  std::size_t size{0};                                                 // body length so far

  void add_buffer(const void* data, std::size_t n) {
    buffers.push_back({static_cast<std::int64_t>(size), static_cast<std::int64_t>(n)});
    sources.emplace_back(static_cast<const std::uint8_t*>(data), n);
    size += (n + 7) & ~std::size_t{7};  // every buffer starts 8-byte aligned
  }
  void add_array(const ArrowType& t, const ArrowArray& a) {
    nodes.push_back({a.length, a.null_count});
    if (a.null_count > 0) {
      add_buffer(a.validity.data(), a.validity.size());
    } else {
      add_buffer(nullptr, 0);
    }
    switch (t.kind) {
      case ArrowKind::kUtf8:
        add_buffer(a.offsets.data(), a.offsets.size() * sizeof(std::int32_t));
        add_buffer(a.values.data(), a.values.size());
        break;
      case ArrowKind::kList:
        add_buffer(a.offsets.data(), a.offsets.size() * sizeof(std::int32_t));
        add_array(t.children[0].type, a.children[0]);
        break;
      case ArrowKind::kFixedSizeList: add_array(t.children[0].type, a.children[0]); break;
      case ArrowKind::kStruct:
        for (std::size_t i = 0; i < t.children.size(); ++i) add_array(t.children[i].type, a.children[i]);
        break;
      default: add_buffer(a.values.data(), a.values.size()); break;
    }
  }
  // Appends the body (buffers, zero padding) to *out.
  void write(std::vector<std::uint8_t>* out) const {
    const std::size_t at = out->size();
    out->resize(at + size, 0);
    for (std::size_t i = 0; i < buffers.size(); ++i) {
      if (sources[i].second > 0) {
        std::memcpy(out->data() + at + static_cast<std::size_t>(buffers[i].a), sources[i].first, sources[i].second);
      }
    }
  }
};

}  // namespace

int fixed_width_bytes(const ArrowType& type) {
  switch (type.kind) {
    case ArrowKind::kUInt8: return 1;
    case ArrowKind::kUInt16: return 2;
    case ArrowKind::kUInt32: return 4;
    case ArrowKind::kFloat32: return 4;
    case ArrowKind::kInt64:
    case ArrowKind::kFloat64:
    case ArrowKind::kDurationNs: return 8;
    case ArrowKind::kFixedSizeBinary: return type.width;
    default: return 0;
  }
}

void validate_array(const ArrowType& t, const ArrowArray& a, const std::string& where) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("arrow array '" + where + "': " + what);
  };
  if (a.length < 0 || a.null_count < 0 || a.null_count > a.length) fail("bad length or null_count");
  if (a.null_count > 0 && static_cast<std::int64_t>(a.validity.size()) < (a.length + 7) / 8) {
    fail("validity bitmap too short");
  }
  const int w = fixed_width_bytes(t);
  if (w > 0 && static_cast<std::int64_t>(a.values.size()) != a.length * w) {
    fail("values hold " + std::to_string(a.values.size()) + " bytes, expected " +
         std::to_string(a.length * w));
  }
  if (t.kind == ArrowKind::kBool && static_cast<std::int64_t>(a.values.size()) < (a.length + 7) / 8) {
    fail("bool bitmap too short");
  }
  if (t.kind == ArrowKind::kUtf8 || t.kind == ArrowKind::kList) {
    if (static_cast<std::int64_t>(a.offsets.size()) != a.length + 1) fail("offsets need length + 1 entries");
    if (a.offsets.front() != 0) fail("first offset must be 0");
    for (std::size_t i = 1; i < a.offsets.size(); ++i) {
      if (a.offsets[i] < a.offsets[i - 1]) fail("offsets decrease");
    }
    const std::int64_t end = a.offsets.back();
    if (t.kind == ArrowKind::kUtf8 && end != static_cast<std::int64_t>(a.values.size())) fail("last offset != byte length");
    if (t.kind == ArrowKind::kList) {
      if (a.children.size() != 1) fail("list needs one child");
      if (a.children[0].length != end) fail("last offset != child length");
    }
  }
  if (t.kind == ArrowKind::kFixedSizeList) {
    if (a.children.size() != 1) fail("fixed-size list needs one child");
    if (a.children[0].length != a.length * t.width) fail("child length != length * list size");
  }
  if (t.kind == ArrowKind::kStruct) {
    if (a.children.size() != t.children.size()) fail("struct child count");
    for (const ArrowArray& c : a.children) {
      if (c.length != a.length) fail("struct member length != struct length");
    }
  }
  for (std::size_t i = 0; i < a.children.size() && i < t.children.size(); ++i) {
    validate_array(t.children[i].type, a.children[i], where + "." + t.children[i].name);
  }
}

void write_ipc_stream(const ArrowRecordBatch& batch, std::vector<std::uint8_t>* out) {
  if (batch.fields.size() != batch.columns.size()) {
    throw std::invalid_argument("arrow: " + std::to_string(batch.fields.size()) + " fields but " +
                                std::to_string(batch.columns.size()) + " columns");
  }
  // 1. Schema message.
  {
    Builder fbb(1024);
    fbb.ForceDefaults(true);  // Duration.unit etc. must be explicit (README.md §11.3)
    std::vector<flatbuffers::Offset<void>> fields;
    fields.reserve(batch.fields.size());
    for (const ArrowField& f : batch.fields) fields.push_back(write_field(&fbb, f));
    const auto fv = fbb.CreateVector(fields);
    const auto md = write_metadata(&fbb, batch.schema_metadata);
    const auto start = fbb.StartTable();
    fbb.AddElement<std::int16_t>(slot(0), 0, 0);  // Little endian
    fbb.AddOffset(slot(1), fv);
    fbb.AddOffset(slot(2), md);
    finish_message(&fbb, kHeaderSchema, flatbuffers::Offset<void>(fbb.EndTable(start)), 0, out);
  }
  // 2. RecordBatch message and body.
  BodyWriter body;
  for (std::size_t i = 0; i < batch.columns.size(); ++i) {
    if (batch.columns[i].length != batch.num_rows) {
      throw std::invalid_argument("arrow: column '" + batch.fields[i].name + "' has " +
                                  std::to_string(batch.columns[i].length) + " rows, batch has " +
                                  std::to_string(batch.num_rows));
    }
    body.add_array(batch.fields[i].type, batch.columns[i]);
  }
  {
    Builder fbb(256 + 32 * (body.nodes.size() + body.buffers.size()));
    fbb.ForceDefaults(true);
    const auto buffers = fbb.CreateVectorOfStructs(body.buffers.data(), body.buffers.size());
    const auto nodes = fbb.CreateVectorOfStructs(body.nodes.data(), body.nodes.size());
    const auto start = fbb.StartTable();
    fbb.AddElement<std::int64_t>(slot(0), batch.num_rows, 0);
    fbb.AddOffset(slot(1), nodes);
    fbb.AddOffset(slot(2), buffers);
    finish_message(&fbb, kHeaderRecordBatch, flatbuffers::Offset<void>(fbb.EndTable(start)),
                   static_cast<std::int64_t>(body.size), out);
  }
  out->reserve(out->size() + body.size + 8);
  body.write(out);
  // 3. End of stream.
  static constexpr std::uint8_t kEos[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0, 0, 0, 0};
  out->insert(out->end(), kEos, kEos + 8);
}

void append_array(const ArrowType& t, const ArrowArray& src, ArrowArray* dst) {
  if (src.null_count != 0) throw std::invalid_argument("arrow: append_array of an array with nulls");
  switch (t.kind) {
    case ArrowKind::kBool: {
      // Bit-packed: append bit by bit.
      for (std::int64_t i = 0; i < src.length; ++i) {
        const bool bit = (src.values[static_cast<std::size_t>(i / 8)] >> (i % 8)) & 1;
        const std::int64_t j = dst->length + i;
        if (static_cast<std::size_t>(j / 8) >= dst->values.size()) dst->values.push_back(0);
        if (bit) dst->values[static_cast<std::size_t>(j / 8)] |= static_cast<std::uint8_t>(1u << (j % 8));
      }
      break;
    }
    case ArrowKind::kUtf8:
    case ArrowKind::kList: {
      if (dst->offsets.empty()) dst->offsets.push_back(0);
      const std::int32_t base = dst->offsets.back();
      for (std::size_t i = 1; i < src.offsets.size(); ++i) dst->offsets.push_back(base + src.offsets[i]);
      if (t.kind == ArrowKind::kUtf8) {
        dst->values.insert(dst->values.end(), src.values.begin(), src.values.end());
      } else {
        if (dst->children.empty()) dst->children.resize(1);
        append_array(t.children[0].type, src.children[0], &dst->children[0]);
      }
      break;
    }
    case ArrowKind::kFixedSizeList:
      if (dst->children.empty()) dst->children.resize(1);
      append_array(t.children[0].type, src.children[0], &dst->children[0]);
      break;
    case ArrowKind::kStruct:
      if (dst->children.empty()) dst->children.resize(t.children.size());
      for (std::size_t i = 0; i < t.children.size(); ++i) {
        append_array(t.children[i].type, src.children[i], &dst->children[i]);
      }
      break;
    default: dst->values.insert(dst->values.end(), src.values.begin(), src.values.end()); break;
  }
  dst->length += src.length;
}

}  // namespace ptnav::app::rerun
