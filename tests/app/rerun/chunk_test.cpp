// Tests app/rerun/chunk.hpp and app/rerun/arrow_ipc.hpp: the Arrow IPC layout of chunks
// (alignment, buffer offsets, validity bitmaps, nested names and nullability), checked against
// the spec's known-good vector (testdata/minimal.rrd, see testdata/README.md).
#include "app/rerun/chunk.hpp"

#include <gtest/gtest.h>

#include "app/rerun/archetypes.hpp"
#include "tests/app/rerun/rrd_reader.hpp"

namespace ptnav::app::rerun {
namespace {

using testing::rrd::Field;
using testing::rrd::Ipc;

std::string dump(const Field& f, int depth = 0) {
  std::string s = std::string(static_cast<std::size_t>(2 * depth), ' ') + f.name + " nullable=" +
                  std::to_string(f.nullable) + " tag=" + std::to_string(f.type_tag) + " p=" +
                  std::to_string(f.type_param) + " {";
  for (const auto& [k, v] : f.metadata) s += k + "=" + v + ";";
  s += "}\n";
  for (const Field& c : f.children) s += dump(c, depth + 1);
  return s;
}

std::string dump(const Ipc& ipc) {
  std::string s;
  for (const Field& f : ipc.fields) s += dump(f);
  return s;
}

Ipc ipc_of_message(const std::vector<std::uint8_t>& payload) {
  ptnav::rrd::ArrowMsg msg;
  if (!msg.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) throw std::runtime_error("bad ArrowMsg");
  return testing::rrd::read_ipc(testing::rrd::ipc_of(msg));
}

ChunkBuilder minimal_chunk() {
  ChunkBuilder c("pts", {});
  c.add_row(Tuid{0x18F0000000000000ull, 0x13}, {}, Points3D({{1.0f, 2.0f, 3.0f}}).as_components());
  return c;
}

TEST(Chunk, MinimalChunkHasTheSpecVectorsSchemaNodesBuffersAndBody) {
  const auto vec = testing::rrd::read_stream(testing::rrd::read_file("tests/app/rerun/testdata/minimal.rrd"));
  ASSERT_EQ(vec.messages.size(), 2u);
  const Ipc want = ipc_of_message(vec.messages[1].payload);

  std::vector<std::uint8_t> bytes;
  write_ipc_stream(minimal_chunk().build(Tuid{0x18F0000000000000ull, 0x12}), &bytes);
  const Ipc got = testing::rrd::read_ipc(bytes);

  EXPECT_EQ(dump(got), dump(want));
  EXPECT_EQ(got.schema_metadata, want.schema_metadata);
  EXPECT_EQ(got.schema_meta("rerun:id"), "chunk_18F00000000000000000000000000012");
  EXPECT_EQ(got.length, 1);
  EXPECT_EQ(got.nodes, want.nodes);
  EXPECT_EQ(got.buffers, want.buffers);
  EXPECT_EQ(got.body, want.body);
  EXPECT_TRUE(got.has_eos);
}

TEST(Chunk, WholeArrowMsgMatchesTheSpecVectorOutsideTheFlatbuffers) {
  const auto vec = testing::rrd::read_stream(testing::rrd::read_file("tests/app/rerun/testdata/minimal.rrd"));
  const EncodedMessage m =
      encode_chunk(StoreId{StoreKind::kRecording, "rec", "app"}, minimal_chunk(), Tuid{0x18F0000000000000ull, 0x12}, false);
  ptnav::rrd::ArrowMsg got, want;
  ASSERT_TRUE(got.ParseFromArray(m.bytes.data() + 16, static_cast<int>(m.bytes.size() - 16)));
  ASSERT_TRUE(want.ParseFromArray(vec.messages[1].payload.data(), static_cast<int>(vec.messages[1].payload.size())));
  EXPECT_EQ(got.store_id().SerializeAsString(), want.store_id().SerializeAsString());
  EXPECT_EQ(got.compression(), want.compression());
  EXPECT_EQ(got.encoding(), want.encoding());
  EXPECT_EQ(got.chunk_id().SerializeAsString(), want.chunk_id().SerializeAsString());
  EXPECT_EQ(got.is_static(), want.is_static());
  EXPECT_EQ(got.uncompressed_size(), got.payload().size());
}

TEST(Chunk, EveryBufferIsEightByteAlignedAndMetadataPadded) {
  ChunkBuilder c("world/things", {Timeline{"step", TimelineKind::kSequence}, Timeline{"sim_time", TimelineKind::kDuration}});
  for (int i = 0; i < 5; ++i) {
    std::vector<Vec3f> pts(static_cast<std::size_t>(i + 1), Vec3f{1.0f, 2.0f, 3.0f});
    c.add_row(Tuid{1, static_cast<std::uint64_t>(10 + i)}, {i, i * 1000000},
              Points3D(pts).with_labels({"x"}).with_radii({0.1f}).as_components());
  }
  std::vector<std::uint8_t> bytes;
  write_ipc_stream(c.build(Tuid{1, 100}), &bytes);
  const Ipc ipc = testing::rrd::read_ipc(bytes);
  for (std::int32_t s : ipc.metadata_sizes) EXPECT_EQ(s % 8, 0);
  std::int64_t end = 0;
  for (const auto& [off, len] : ipc.buffers) {
    EXPECT_EQ(off % 8, 0);
    EXPECT_GE(off, end);
    end = off + len;
  }
  EXPECT_LE(end, static_cast<std::int64_t>(ipc.body.size()));
  EXPECT_EQ(ipc.body.size() % 8, 0u);
  // Timelines: Int64 sequence (tag 2, 64 bits) and Duration(ns) (tag 18, unit 3), kind=index.
  ASSERT_GE(ipc.fields.size(), 3u);
  EXPECT_EQ(ipc.fields[1].name, "step");
  EXPECT_EQ(ipc.fields[1].type_tag, 2);
  EXPECT_EQ(ipc.fields[1].type_param, 64);
  EXPECT_EQ(ipc.fields[1].meta("rerun:kind"), "index");
  EXPECT_EQ(ipc.fields[2].name, "sim_time");
  EXPECT_EQ(ipc.fields[2].type_tag, 18);
  EXPECT_EQ(ipc.fields[2].type_param, 3);  // NANOSECOND, written although Arrow's default is ms
  EXPECT_EQ(ipc.fields[2].meta("rerun:is_sorted"), "true");
}

TEST(Chunk, MissingComponentGivesNullEntryAndValidityBitmap) {
  ChunkBuilder c("e", {Timeline{"step", TimelineKind::kSequence}});
  c.add_row(Tuid{1, 1}, {0}, Points3D({{0, 0, 0}}).with_radii({0.5f}).as_components());
  c.add_row(Tuid{1, 2}, {1}, Points3D({{1, 1, 1}, {2, 2, 2}}).as_components());  // no radii
  c.add_row(Tuid{1, 3}, {2}, Points3D({{3, 3, 3}}).with_radii({0.7f}).as_components());
  const ArrowRecordBatch rb = c.build(Tuid{1, 4});
  ASSERT_EQ(rb.fields.size(), 4u);  // row id, step, positions, radii
  EXPECT_EQ(rb.fields[3].name, "Points3D:radii");
  const ArrowArray& radii = rb.columns[3];
  EXPECT_EQ(radii.length, 3);
  EXPECT_EQ(radii.null_count, 1);
  ASSERT_EQ(radii.validity.size(), 1u);
  EXPECT_EQ(radii.validity[0], 0b101);
  EXPECT_EQ(radii.offsets, (std::vector<std::int32_t>{0, 1, 1, 2}));
  const ArrowArray& pos = rb.columns[2];
  EXPECT_EQ(pos.null_count, 0);
  EXPECT_TRUE(pos.validity.empty());
  EXPECT_EQ(pos.offsets, (std::vector<std::int32_t>{0, 1, 3, 4}));
  EXPECT_EQ(pos.children[0].length, 4);
  EXPECT_EQ(pos.children[0].children[0].length, 12);
  for (std::size_t i = 0; i < rb.fields.size(); ++i) validate_array(rb.fields[i].type, rb.columns[i], rb.fields[i].name);
  // On the wire: radii's validity buffer is 1 byte, node null_count 1.
  std::vector<std::uint8_t> bytes;
  write_ipc_stream(rb, &bytes);
  const Ipc ipc = testing::rrd::read_ipc(bytes);
  // Nodes: row id, step, positions (list, fsl, f32), radii (list, f32).
  ASSERT_EQ(ipc.nodes.size(), 7u);
  EXPECT_EQ(ipc.nodes[5], (std::pair<std::int64_t, std::int64_t>{3, 1}));
  EXPECT_EQ(ipc.nodes[6], (std::pair<std::int64_t, std::int64_t>{2, 0}));
  // Buffers: row id 2, step 2, positions 2 + 1 + 2, so radii's list validity is buffer 9.
  ASSERT_EQ(ipc.buffers.size(), 13u);
  EXPECT_EQ(ipc.buffers[9].second, 1);
  EXPECT_EQ(ipc.body[static_cast<std::size_t>(ipc.buffers[9].first)], 0b101);
}

TEST(Chunk, NestedFieldsAreNamedItemAndNotNullable) {
  // LineStrips3D: List<List<FixedSizeList<f32,3>>>; the inner list child must be "item", not nullable.
  ChunkBuilder c("e", {});
  c.add_row(Tuid{1, 1}, {}, LineStrips3D({{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}}}).as_components());
  std::vector<std::uint8_t> bytes;
  write_ipc_stream(c.build(Tuid{1, 2}), &bytes);
  const Ipc ipc = testing::rrd::read_ipc(bytes);
  ASSERT_EQ(ipc.fields.size(), 2u);
  const Field& col = ipc.fields[1];
  EXPECT_EQ(col.name, "LineStrips3D:strips");
  EXPECT_TRUE(col.nullable);
  EXPECT_EQ(col.meta("rerun:archetype"), "rerun.archetypes.LineStrips3D");
  EXPECT_EQ(col.meta("rerun:component_type"), "rerun.components.LineStrip3D");
  EXPECT_EQ(col.meta("rerun:component"), "LineStrips3D:strips");
  EXPECT_EQ(col.type_tag, 12);
  const Field& outer = col.children.at(0);
  EXPECT_EQ(outer.name, "item");
  EXPECT_TRUE(outer.nullable);
  EXPECT_EQ(outer.type_tag, 12);
  const Field& strip_item = outer.children.at(0);
  EXPECT_EQ(strip_item.name, "item");
  EXPECT_FALSE(strip_item.nullable);
  EXPECT_EQ(strip_item.type_tag, 16);
  EXPECT_EQ(strip_item.type_param, 3);
  const Field& flt = strip_item.children.at(0);
  EXPECT_EQ(flt.name, "item");
  EXPECT_FALSE(flt.nullable);
  EXPECT_EQ(flt.type_tag, 3);
  EXPECT_EQ(flt.type_param, 1);  // SINGLE
}

TEST(Chunk, ColorsAreRgbaValuesAndRowIdsBigEndian) {
  ChunkBuilder c("e", {});
  c.add_row(Tuid{0x0102030405060708ull, 0x1112131415161718ull}, {},
            Points3D({{0, 0, 0}}).with_colors({Color{0x11, 0x22, 0x33, 0x44}}).as_components());
  const ArrowRecordBatch rb = c.build(Tuid{1, 2});
  const std::vector<std::uint8_t> rowid(rb.columns[0].values.begin(), rb.columns[0].values.begin() + 16);
  EXPECT_EQ(rowid, (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 0x11, 0x12, 0x13, 0x14, 0x15, 0x16, 0x17, 0x18}));
  std::uint32_t rgba;
  std::memcpy(&rgba, rb.columns[2].children[0].values.data(), 4);
  EXPECT_EQ(rgba, 0x11223344u);
}

TEST(Chunk, BadUseIsRejectedWithTheValue) {
  EXPECT_THROW(normalize_entity_path("///"), std::invalid_argument);
  EXPECT_EQ(normalize_entity_path("world//robot/"), "/world/robot");
  ChunkBuilder c("e", {Timeline{"step", TimelineKind::kSequence}});
  try {
    c.add_row(Tuid{1, 1}, {}, {});
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("0 times"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ptnav::app::rerun
