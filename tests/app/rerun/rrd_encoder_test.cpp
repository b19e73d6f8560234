// Tests app/rerun/rrd_encoder.hpp: stream header, message framing, protobuf fields, LZ4, footer.
#include "app/rerun/rrd_encoder.hpp"

#include <gtest/gtest.h>

#include "tests/app/rerun/rrd_reader.hpp"

namespace ptnav::app::rerun {
namespace {

std::vector<std::uint8_t> hex(const std::string& s) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i + 1 < s.size();) {
    if (s[i] == ' ') { ++i; continue; }
    out.push_back(static_cast<std::uint8_t>(std::stoi(s.substr(i, 2), nullptr, 16)));
    i += 2;
  }
  return out;
}

const StoreId kRec{StoreKind::kRecording, "rec", "app"};

TEST(RrdEncoder, StreamHeaderIsRrf2Version0330Protobuf) {
  const auto h = stream_header(false);
  EXPECT_EQ(std::vector<std::uint8_t>(h.begin(), h.end()),
            hex("52 52 46 32 00 21 00 00 00 02 00 00"));
  EXPECT_EQ(stream_header(true)[8], 1);  // the header's LZ4 flag is 1 (protobuf LZ4 is 2)
}

TEST(RrdEncoder, SetStoreInfoMatchesTheSpecBytes) {
  // testdata/minimal.rrd: message header + the 49-byte SetStoreInfo payload.
  const EncodedMessage m = encode_set_store_info(kRec, Tuid{0x18F0000000000000ull, 0x11});
  EXPECT_EQ(m.bytes, hex("01 00 00 00 00 00 00 00 31 00 00 00 00 00 00 00"
                         "0a 12 09 00 00 00 00 00 00 f0 18 11 11 00 00 00"
                         "00 00 00 00 12 1b 12 0e 08 01 12 03 72 65 63 1a"
                         "05 0a 03 61 70 70 2a 04 08 01 12 00 32 03 08 80 42"));
  EXPECT_EQ(m.retention, Retention::kAlways);
}

TEST(RrdEncoder, ZeroTuidFieldsAreStillWritten) {
  // proto3 presence (pitfall 16): inc = 0 must be on the wire, or the viewer rejects the Tuid.
  const EncodedMessage m = encode_set_store_info(kRec, Tuid{0, 0});
  ptnav::rrd::SetStoreInfo parsed;
  ASSERT_TRUE(parsed.ParseFromArray(m.bytes.data() + 16, static_cast<int>(m.bytes.size() - 16)));
  EXPECT_TRUE(parsed.row_id().has_time_ns());
  EXPECT_TRUE(parsed.row_id().has_inc());
}

TEST(RrdEncoder, ArrowMsgCarriesAllSevenFields) {
  const std::vector<std::uint8_t> ipc{1, 2, 3, 4, 5};
  const EncodedMessage m = encode_arrow_msg(kRec, Tuid{7, 9}, true, ipc, false);
  ASSERT_EQ(testing::rrd::le64(m.bytes.data()), 2u);
  ASSERT_EQ(testing::rrd::le64(m.bytes.data() + 8), m.bytes.size() - 16);
  // Field order and encoding as in Appendix A: 0a store_id, 10 01, 18 size, 20 01, 2a payload.
  const auto expected_prefix = hex("0a 0e 08 01 12 03 72 65 63 1a 05 0a 03 61 70 70 10 01 18 05 20 01 2a 05 01 02 03 04 05");
  ASSERT_GE(m.bytes.size(), 16 + expected_prefix.size());
  EXPECT_EQ(std::vector<std::uint8_t>(m.bytes.begin() + 16, m.bytes.begin() + 16 + static_cast<long>(expected_prefix.size())),
            expected_prefix);
  ptnav::rrd::ArrowMsg parsed;
  ASSERT_TRUE(parsed.ParseFromArray(m.bytes.data() + 16, static_cast<int>(m.bytes.size() - 16)));
  EXPECT_EQ(parsed.store_id().kind(), ptnav::rrd::STORE_KIND_RECORDING);
  EXPECT_EQ(parsed.store_id().application_id().id(), "app");
  EXPECT_EQ(parsed.compression(), ptnav::rrd::COMPRESSION_NONE);
  EXPECT_EQ(parsed.encoding(), ptnav::rrd::ENCODING_ARROW_IPC);
  EXPECT_EQ(parsed.uncompressed_size(), 5u);
  EXPECT_EQ(parsed.chunk_id().time_ns(), 7u);
  EXPECT_EQ(parsed.chunk_id().inc(), 9u);
  EXPECT_TRUE(parsed.has_is_static());
  EXPECT_TRUE(parsed.is_static());
  EXPECT_EQ(m.retention, Retention::kAlways);
  EXPECT_EQ(encode_arrow_msg(kRec, Tuid{7, 10}, false, ipc, false).retention, Retention::kHistory);
}

TEST(RrdEncoder, Lz4PayloadIsOneRawBlockThatRoundTrips) {
  std::vector<std::uint8_t> ipc(5000);
  for (std::size_t i = 0; i < ipc.size(); ++i) ipc[i] = static_cast<std::uint8_t>((i * 7) % 13);
  const EncodedMessage m = encode_arrow_msg(kRec, Tuid{1, 2}, false, ipc, true);
  ptnav::rrd::ArrowMsg parsed;
  ASSERT_TRUE(parsed.ParseFromArray(m.bytes.data() + 16, static_cast<int>(m.bytes.size() - 16)));
  EXPECT_EQ(parsed.compression(), ptnav::rrd::COMPRESSION_LZ4);
  EXPECT_EQ(parsed.uncompressed_size(), ipc.size());
  EXPECT_LT(parsed.payload().size(), ipc.size());
  EXPECT_EQ(testing::rrd::ipc_of(parsed), ipc);
  EXPECT_THROW(lz4_decompress(std::vector<std::uint8_t>{0xFF, 0xFF}, 100), std::runtime_error);
}

TEST(RrdEncoder, BlueprintActivationMakesActiveAndDefault) {
  const EncodedMessage m = encode_blueprint_activation(StoreId{StoreKind::kBlueprint, "bp", "app"});
  EXPECT_EQ(testing::rrd::le64(m.bytes.data()), 3u);
  ptnav::rrd::BlueprintActivationCommand parsed;
  ASSERT_TRUE(parsed.ParseFromArray(m.bytes.data() + 16, static_cast<int>(m.bytes.size() - 16)));
  EXPECT_EQ(parsed.blueprint_id().kind(), ptnav::rrd::STORE_KIND_BLUEPRINT);
  EXPECT_EQ(parsed.blueprint_id().application_id().id(), "app");
  EXPECT_TRUE(parsed.make_active());
  EXPECT_TRUE(parsed.make_default());
}

TEST(RrdEncoder, StreamEndIsEmptyEndPlusFooter) {
  const auto end = encode_stream_end(100);
  EXPECT_EQ(end, hex("00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00"
                     "74 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00"
                     "71 36 97 2a 52 52 46 32 46 4f 4f 54 01 00 00 00"));
}

}  // namespace
}  // namespace ptnav::app::rerun
