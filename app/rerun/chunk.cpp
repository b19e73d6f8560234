#include "app/rerun/chunk.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace ptnav::app::rerun {
namespace {

void put_be64(std::uint64_t v, std::uint8_t* out) {
  for (int i = 7; i >= 0; --i) {
    out[i] = static_cast<std::uint8_t>(v & 0xFF);
    v >>= 8;
  }
}

bool sorted_ids(const std::vector<Tuid>& ids) { return std::is_sorted(ids.begin(), ids.end()); }

void set_bit(std::vector<std::uint8_t>* bits, std::int64_t i, bool v) {
  const auto byte = static_cast<std::size_t>(i / 8);
  if (bits->size() <= byte) bits->resize(byte + 1, 0);
  if (v) (*bits)[byte] |= static_cast<std::uint8_t>(1u << (i % 8));
}

}  // namespace

std::string chunk_id_string(const Tuid& id) {
  return fmt::format("chunk_{:016X}{:016x}", id.time_ns, id.inc);
}

std::string normalize_entity_path(std::string_view path) {
  std::string out;
  std::size_t i = 0;
  while (i < path.size()) {
    while (i < path.size() && path[i] == '/') ++i;
    const std::size_t j = path.find('/', i);
    const std::size_t end = j == std::string_view::npos ? path.size() : j;
    if (end > i) {
      out += '/';
      out.append(path.substr(i, end - i));
    }
    i = end;
  }
  if (out.empty()) throw std::invalid_argument("entity path '" + std::string(path) + "' is empty");
  return out;
}

ChunkBuilder::ChunkBuilder(std::string entity_path, std::vector<Timeline> timelines)
    : entity_path_(normalize_entity_path(entity_path)), timelines_(std::move(timelines)),
      times_(timelines_.size()) {}

void ChunkBuilder::add_row(const Tuid& row_id, const std::vector<std::int64_t>& times,
                           const std::vector<ComponentBatch>& components) {
  if (times.size() != timelines_.size()) {
    throw std::invalid_argument(fmt::format("chunk {}: row has {} times, chunk has {} timelines",
                                            entity_path_, times.size(), timelines_.size()));
  }
  const std::int64_t row = num_rows();
  row_ids_.push_back(row_id);
  for (std::size_t t = 0; t < times.size(); ++t) times_[t].push_back(times[t]);
  approx_bytes_ += 16 + 8 * times.size();
  std::vector<bool> seen(columns_.size(), false);
  for (const ComponentBatch& b : components) {
    auto it = std::find_if(columns_.begin(), columns_.end(), [&](const Column& c) {
      return c.descriptor == b.descriptor || *c.descriptor == *b.descriptor;
    });
    if (it == columns_.end()) {
      // New column: back-fill nulls for the earlier rows.
      Column c{b.descriptor, b.type, {}};
      c.list.offsets.assign(static_cast<std::size_t>(row) + 1, 0);
      c.list.length = row;
      c.list.null_count = row;
      c.list.validity.assign(static_cast<std::size_t>((row + 7) / 8), 0);
      c.list.children.resize(1);
      columns_.push_back(std::move(c));
      seen.push_back(false);
      it = columns_.end() - 1;
    } else if (it->type != b.type) {
      throw std::invalid_argument(fmt::format("chunk {}: component {} changed its type", entity_path_,
                                              b.descriptor->component));
    }
    const auto idx = static_cast<std::size_t>(it - columns_.begin());
    if (seen[idx]) {
      throw std::invalid_argument(fmt::format("chunk {}: component {} twice in one row", entity_path_,
                                              b.descriptor->component));
    }
    seen[idx] = true;
    Column& c = *it;
    append_array(*c.type, b.array, &c.list.children[0]);
    c.list.offsets.push_back(static_cast<std::int32_t>(c.list.children[0].length));
    set_bit(&c.list.validity, row, true);
    c.list.length += 1;
    approx_bytes_ += b.array.values.size() + b.array.offsets.size() * 4 + 8;
    for (const ArrowArray& ch : b.array.children) approx_bytes_ += ch.values.size() + ch.offsets.size() * 4;
  }
  // Columns not in this row: a null entry.
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (seen[i]) continue;
    Column& c = columns_[i];
    c.list.offsets.push_back(c.list.offsets.back());
    set_bit(&c.list.validity, row, false);
    c.list.length += 1;
    c.list.null_count += 1;
  }
}

ArrowRecordBatch ChunkBuilder::build(const Tuid& chunk_id) const {
  ChunkBuilder copy = *this;
  return copy.take(chunk_id);
}

ArrowRecordBatch ChunkBuilder::take(const Tuid& chunk_id) {
  ArrowRecordBatch rb;
  rb.num_rows = num_rows();
  rb.schema_metadata = {{"rerun:entity_path", entity_path_},
                        {"rerun:id", chunk_id_string(chunk_id)},
                        {"sorbet:version", "0.1.3"}};
  // Row ids: FixedSizeBinary(16), big-endian time_ns then inc (README.md §6.2).
  {
    ArrowField f{"rerun.controls.RowId", false, ArrowType{ArrowKind::kFixedSizeBinary, 16, {}},
                 {{"ARROW:extension:metadata", R"({"namespace":"row"})"},
                  {"ARROW:extension:name", "rerun.datatypes.TUID"}}};
    if (sorted_ids(row_ids_)) f.metadata.emplace_back("rerun:is_sorted", "true");
    f.metadata.emplace_back("rerun:kind", "control");
    ArrowArray a;
    a.length = rb.num_rows;
    a.values.resize(row_ids_.size() * 16);
    for (std::size_t i = 0; i < row_ids_.size(); ++i) {
      put_be64(row_ids_[i].time_ns, a.values.data() + 16 * i);
      put_be64(row_ids_[i].inc, a.values.data() + 16 * i + 8);
    }
    rb.fields.push_back(std::move(f));
    rb.columns.push_back(std::move(a));
  }
  // Index columns (README.md §6.3).
  for (std::size_t t = 0; t < timelines_.size(); ++t) {
    const Timeline& tl = timelines_[t];
    ArrowField f{tl.name, true,
                 ArrowType{tl.kind == TimelineKind::kSequence ? ArrowKind::kInt64 : ArrowKind::kDurationNs, 0, {}},
                 {{"rerun:index_name", tl.name}}};
    if (std::is_sorted(times_[t].begin(), times_[t].end())) f.metadata.emplace_back("rerun:is_sorted", "true");
    f.metadata.emplace_back("rerun:kind", "index");
    ArrowArray a;
    a.length = rb.num_rows;
    a.values.resize(times_[t].size() * 8);
    std::memcpy(a.values.data(), times_[t].data(), a.values.size());
    rb.fields.push_back(std::move(f));
    rb.columns.push_back(std::move(a));
  }
  // Component columns: List<inner>, outer child "item" nullable (README.md §6.4).
  for (Column& c : columns_) {
    ArrowField inner{"item", true, *c.type, {}};
    ArrowField f{c.descriptor->component, true, ArrowType{ArrowKind::kList, 0, {std::move(inner)}},
                 {{"rerun:archetype", c.descriptor->archetype},
                  {"rerun:component", c.descriptor->component},
                  {"rerun:component_type", c.descriptor->component_type},
                  {"rerun:kind", "data"}}};
    ArrowArray a = std::move(c.list);
    if (a.null_count == 0) a.validity.clear();
    if (c.type->kind == ArrowKind::kUtf8 || c.type->kind == ArrowKind::kList) {
      if (a.children[0].offsets.empty()) a.children[0].offsets.push_back(0);
    }
    rb.fields.push_back(std::move(f));
    rb.columns.push_back(std::move(a));
  }
  columns_.clear();
  row_ids_.clear();
  for (auto& t : times_) t.clear();
  approx_bytes_ = 0;
  return rb;
}

}  // namespace ptnav::app::rerun
