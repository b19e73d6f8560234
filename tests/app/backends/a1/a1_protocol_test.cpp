// Tests app/backends/a1/a1_protocol.hpp: the checksum against the published vectors, every field
// of HighCmd and both HighState layouts at its documented offset (bytes written by hand here,
// independent of the codec's own offset table), and the rejections.
#include "app/backends/a1/a1_protocol.hpp"

#include <bit>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace ptnav::app::a1 {
namespace {

// Little-endian helpers of the test's own (they do not use the codec).
std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
float lef(const std::uint8_t* p) { return std::bit_cast<float>(le32(p)); }
void put32(std::vector<std::uint8_t>* b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*b)[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
}
void putf(std::vector<std::uint8_t>* b, std::size_t at, float v) { put32(b, at, std::bit_cast<std::uint32_t>(v)); }
void put16(std::vector<std::uint8_t>* b, std::size_t at, std::int16_t v) {
  (*b)[at] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v));
  (*b)[at + 1] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
}
void seal(std::vector<std::uint8_t>* b) { put32(b, b->size() - 4, a1_crc(*b)); }

TEST(A1Crc, PublishedVectors) {
  const std::vector<std::uint32_t> z27(27, 0), z65(65, 0), z255(255, 0);
  EXPECT_EQ(a1_crc_words(z27), 0x3040C10Fu);
  EXPECT_EQ(a1_crc_words(z65), 0x27F16A76u);
  EXPECT_EQ(a1_crc_words(z255), 0x9E0A2219u);
  EXPECT_EQ(a1_crc_words(std::vector<std::uint32_t>{0x00000000u}), 0xC704DD7Bu);
  EXPECT_EQ(a1_crc_words(std::vector<std::uint32_t>{0x00000001u}), 0xC3C5C0CCu);
  EXPECT_EQ(a1_crc_words(std::vector<std::uint32_t>{0x12345678u}), 0xDF8A8A2Bu);
  // bytes 0x00, 0x01, ..., 0x6B as 27 little-endian words
  std::vector<std::uint8_t> ramp(113, 0);
  for (std::size_t i = 0; i < 108; ++i) ramp[i] = static_cast<std::uint8_t>(i);
  EXPECT_EQ(a1_crc(ramp), 0xCD8DD4E2u);
  // whole-datagram form: the crc covers floor(n/4)-1 words
  EXPECT_EQ(a1_crc(std::vector<std::uint8_t>(113, 0)), 0x3040C10Fu);
  EXPECT_EQ(a1_crc(std::vector<std::uint8_t>(265, 0)), 0x27F16A76u);
  EXPECT_EQ(a1_crc(std::vector<std::uint8_t>(1025, 0)), 0x9E0A2219u);
}

TEST(A1Crc, UncoveredTailBytesDoNotChangeIt) {
  std::vector<std::uint8_t> d(113, 0);
  d[108] = 0xAB;  // between the last covered word and the crc field
  EXPECT_EQ(a1_crc(d), 0x3040C10Fu);
  d[107] = 1;
  EXPECT_NE(a1_crc(d), 0x3040C10Fu);
}

TEST(A1HighCmd, PublishedWalkVector) {
  HighCmd c;
  c.mode = 2;
  c.velocity = {0.4f, 0.0f};
  const auto b = encode_high_cmd(c);
  ASSERT_EQ(b.size(), 113u);
  EXPECT_EQ(b[109], 0xEF);
  EXPECT_EQ(b[110], 0xA5);
  EXPECT_EQ(b[111], 0x21);
  EXPECT_EQ(b[112], 0xF9);
  const auto zero = encode_high_cmd(HighCmd{});
  EXPECT_EQ(le32(&zero[109]), 0x3040C10Fu);
}

TEST(A1HighCmd, EveryFieldAtItsOffset) {
  HighCmd c;
  c.mode = 2;
  c.gait_type = 1;
  c.speed_level = 2;
  c.foot_raise_height = 0.01f;
  c.body_height = -0.02f;
  c.position = {1.5f, -2.5f};
  c.euler = {0.1f, 0.2f, 0.3f};
  c.velocity = {0.35f, -0.25f};
  c.yaw_speed = 0.45f;
  for (std::size_t i = 0; i < 12; ++i) c.led[i] = static_cast<std::uint8_t>(100 + i);
  for (std::size_t i = 0; i < 40; ++i) c.wireless_remote[i] = static_cast<std::uint8_t>(200 + i);
  c.reserve = 0xA1B2C3D4u;
  const auto b = encode_high_cmd(c);
  EXPECT_EQ(b[0], 0x00);  // levelFlag
  for (std::size_t i = 1; i <= 9; ++i) EXPECT_EQ(b[i], 0) << "reserved header byte " << i;
  EXPECT_EQ(b[10], 2);
  EXPECT_EQ(b[11], 1);
  EXPECT_EQ(b[12], 2);
  EXPECT_FLOAT_EQ(lef(&b[13]), 0.01f);
  EXPECT_FLOAT_EQ(lef(&b[17]), -0.02f);
  EXPECT_FLOAT_EQ(lef(&b[21]), 1.5f);
  EXPECT_FLOAT_EQ(lef(&b[25]), -2.5f);
  EXPECT_FLOAT_EQ(lef(&b[29]), 0.1f);
  EXPECT_FLOAT_EQ(lef(&b[33]), 0.2f);
  EXPECT_FLOAT_EQ(lef(&b[37]), 0.3f);
  EXPECT_FLOAT_EQ(lef(&b[41]), 0.35f);
  EXPECT_FLOAT_EQ(lef(&b[45]), -0.25f);
  EXPECT_FLOAT_EQ(lef(&b[49]), 0.45f);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(b[53 + i], 100 + i);
  for (std::size_t i = 0; i < 40; ++i) EXPECT_EQ(b[65 + i], 200 + i);
  EXPECT_EQ(le32(&b[105]), 0xA1B2C3D4u);
  EXPECT_EQ(le32(&b[109]), a1_crc(b));
  // and back
  const CmdDecode d = decode_high_cmd(b);
  ASSERT_EQ(d.status, DecodeStatus::kOk);
  EXPECT_EQ(d.cmd, c);
}

// A 265-byte HighState built by hand at the documented offsets.
std::vector<std::uint8_t> hand_v331() {
  std::vector<std::uint8_t> b(265, 0);
  b[1] = 0x34;
  b[2] = 0x12;  // commVersion 0x1234
  put32(&b, 5, 0xCAFEBABEu);  // SN
  b[10] = 2;                  // mode
  putf(&b, 11, 0.5f);         // progress
  putf(&b, 15, 0.9f);         // quaternion w
  putf(&b, 19, 0.1f);         // x
  putf(&b, 23, 0.2f);         // y
  putf(&b, 27, 0.3f);         // z
  putf(&b, 31, 1.1f);         // gyro[0]
  putf(&b, 43, 9.8f);         // acc[0]
  putf(&b, 55, 0.01f);        // rpy[0]
  putf(&b, 63, 0.03f);        // rpy[2]
  b[67] = static_cast<std::uint8_t>(-5);  // temperature
  b[68] = 1;                  // gaitType
  putf(&b, 69, 0.08f);        // footRaiseHeight
  putf(&b, 73, 1.25f);        // position x
  putf(&b, 77, -0.75f);       // position y
  putf(&b, 81, 0.02f);        // position z
  putf(&b, 85, 0.28f);        // bodyHeight
  putf(&b, 89, 0.4f);         // velocity forward
  putf(&b, 93, -0.1f);        // velocity side
  putf(&b, 101, 0.33f);       // yawSpeed
  putf(&b, 105, 0.18f);       // foot 0 x (FR)
  putf(&b, 105 + 12 * 3 + 8, -0.3f);  // foot 3 z (RL)
  putf(&b, 153 + 4, 0.05f);   // footSpeed 0 y
  put16(&b, 201, 123);        // footForce[0]
  put16(&b, 207, -7);         // footForce[3]
  put16(&b, 209 + 2, 456);    // footForceEst[1]
  b[217] = 0x55;              // wirelessRemote[0]
  b[256] = 0x66;              // wirelessRemote[39]
  put32(&b, 257, 77u);        // reserve
  seal(&b);
  return b;
}

TEST(A1HighState, V331FieldsAtTheirOffsets) {
  const StateDecode d = decode_high_state(hand_v331());
  ASSERT_EQ(d.status, DecodeStatus::kOk);
  EXPECT_EQ(d.layout, StateLayout::kV331);
  const HighState& s = d.state;
  EXPECT_EQ(s.comm_version, 0x1234);
  EXPECT_EQ(s.sn, 0xCAFEBABEu);
  EXPECT_EQ(s.mode, 2);
  EXPECT_FLOAT_EQ(s.progress, 0.5f);
  EXPECT_FLOAT_EQ(s.imu.quaternion[0], 0.9f);
  EXPECT_FLOAT_EQ(s.imu.quaternion[1], 0.1f);
  EXPECT_FLOAT_EQ(s.imu.quaternion[2], 0.2f);
  EXPECT_FLOAT_EQ(s.imu.quaternion[3], 0.3f);
  EXPECT_FLOAT_EQ(s.imu.gyroscope[0], 1.1f);
  EXPECT_FLOAT_EQ(s.imu.accelerometer[0], 9.8f);
  EXPECT_FLOAT_EQ(s.imu.rpy[0], 0.01f);
  EXPECT_FLOAT_EQ(s.imu.rpy[2], 0.03f);
  EXPECT_EQ(s.imu.temperature, -5);
  EXPECT_EQ(s.gait_type, 1);
  EXPECT_FLOAT_EQ(s.foot_raise_height, 0.08f);
  EXPECT_FLOAT_EQ(s.position[0], 1.25f);
  EXPECT_FLOAT_EQ(s.position[1], -0.75f);
  EXPECT_FLOAT_EQ(s.position[2], 0.02f);
  EXPECT_FLOAT_EQ(s.body_height, 0.28f);
  EXPECT_FLOAT_EQ(s.velocity[0], 0.4f);
  EXPECT_FLOAT_EQ(s.velocity[1], -0.1f);
  EXPECT_FLOAT_EQ(s.yaw_speed, 0.33f);
  EXPECT_FLOAT_EQ(s.foot_position_body[0][0], 0.18f);
  EXPECT_FLOAT_EQ(s.foot_position_body[3][2], -0.3f);
  EXPECT_FLOAT_EQ(s.foot_speed_body[0][1], 0.05f);
  EXPECT_EQ(s.foot_force[0], 123);
  EXPECT_EQ(s.foot_force[3], -7);
  EXPECT_EQ(s.foot_force_est[1], 456);
  EXPECT_EQ(s.wireless_remote[0], 0x55);
  EXPECT_EQ(s.wireless_remote[39], 0x66);
  EXPECT_EQ(s.reserve, 77u);
}

// A 1025-byte HighState built by hand at the documented (reordered) offsets.
std::vector<std::uint8_t> hand_v334() {
  std::vector<std::uint8_t> b(1025, 0);
  putf(&b, 10, 0.8f);         // quaternion w
  putf(&b, 22, 0.6f);         // quaternion z
  putf(&b, 50, -0.02f);       // rpy[0]
  b[63 + 38 * 0] = 10;        // motor 0 mode
  putf(&b, 63 + 1, 0.67f);    // motor 0 q
  putf(&b, 63 + 38 * 11 + 5, -2.0f);  // motor 11 dq
  putf(&b, 63 + 38 * 11 + 13, 3.5f);  // motor 11 tauEst
  b[63 + 38 * 11 + 29] = 40;  // motor 11 temperature
  put16(&b, 823, 321);        // footForce[0]
  put16(&b, 831 + 6, -9);     // footForceEst[3]
  b[839] = 1;                 // mode
  putf(&b, 840, 0.25f);       // progress
  b[844] = 4;                 // gaitType
  putf(&b, 845, 0.09f);       // footRaiseHeight
  putf(&b, 849, 3.0f);        // position x
  putf(&b, 853, 4.0f);        // position y
  putf(&b, 861, 0.3f);        // bodyHeight
  putf(&b, 865, 0.2f);        // velocity forward
  putf(&b, 869, 0.1f);        // velocity side
  putf(&b, 877, -0.4f);       // yawSpeed
  putf(&b, 881 + 12, 0.17f);  // foot 1 x (FL)
  putf(&b, 929 + 12 * 2 + 8, 0.01f);  // foot speed 2 z
  b[977] = 0x12;              // wirelessRemote[0]
  put32(&b, 1017, 99u);       // reserve
  seal(&b);
  return b;
}

TEST(A1HighState, V334FieldsAtTheirOffsets) {
  const StateDecode d = decode_high_state(hand_v334());
  ASSERT_EQ(d.status, DecodeStatus::kOk);
  EXPECT_EQ(d.layout, StateLayout::kV334);
  const HighState& s = d.state;
  EXPECT_FLOAT_EQ(s.imu.quaternion[0], 0.8f);
  EXPECT_FLOAT_EQ(s.imu.quaternion[3], 0.6f);
  EXPECT_FLOAT_EQ(s.imu.rpy[0], -0.02f);
  EXPECT_EQ(s.motor_state[0].mode, 10);
  EXPECT_FLOAT_EQ(s.motor_state[0].q, 0.67f);
  EXPECT_FLOAT_EQ(s.motor_state[11].dq, -2.0f);
  EXPECT_FLOAT_EQ(s.motor_state[11].tau_est, 3.5f);
  EXPECT_EQ(s.motor_state[11].temperature, 40);
  EXPECT_EQ(s.foot_force[0], 321);
  EXPECT_EQ(s.foot_force_est[3], -9);
  EXPECT_EQ(s.mode, 1);
  EXPECT_FLOAT_EQ(s.progress, 0.25f);
  EXPECT_EQ(s.gait_type, 4);
  EXPECT_FLOAT_EQ(s.foot_raise_height, 0.09f);
  EXPECT_FLOAT_EQ(s.position[0], 3.0f);
  EXPECT_FLOAT_EQ(s.position[1], 4.0f);
  EXPECT_FLOAT_EQ(s.body_height, 0.3f);
  EXPECT_FLOAT_EQ(s.velocity[0], 0.2f);
  EXPECT_FLOAT_EQ(s.velocity[1], 0.1f);
  EXPECT_FLOAT_EQ(s.yaw_speed, -0.4f);
  EXPECT_FLOAT_EQ(s.foot_position_body[1][0], 0.17f);
  EXPECT_FLOAT_EQ(s.foot_speed_body[2][2], 0.01f);
  EXPECT_EQ(s.wireless_remote[0], 0x12);
  EXPECT_EQ(s.reserve, 99u);
}

TEST(A1HighState, EncodeMatchesTheHandBuiltBytes) {
  for (const auto& [bytes, layout] : {std::pair{hand_v331(), StateLayout::kV331}, std::pair{hand_v334(), StateLayout::kV334}}) {
    const StateDecode d = decode_high_state(bytes);
    ASSERT_EQ(d.status, DecodeStatus::kOk);
    EXPECT_EQ(encode_high_state(d.state, layout), bytes);
  }
}

TEST(A1HighState, RejectsOtherLengthsLevelFlagAndCrc) {
  // lengths: every length but 265 and 1025 (v3.2's 256, Go1's 1087, the command's 113, empty ...)
  for (std::size_t n : {0u, 1u, 4u, 113u, 256u, 264u, 266u, 1024u, 1026u, 1087u}) {
    std::vector<std::uint8_t> b(n, 0);
    if (n >= 8) seal(&b);
    EXPECT_EQ(decode_high_state(b).status, DecodeStatus::kBadLength) << n;
  }
  // levelFlag: low level (0xFF) with a valid crc
  std::vector<std::uint8_t> low = hand_v331();
  low[0] = kLowLevel;
  seal(&low);
  EXPECT_EQ(decode_high_state(low).status, DecodeStatus::kBadLevelFlag);
  // crc: one flipped bit anywhere in the covered part, or in the crc itself
  std::mt19937 rng(7);
  for (const std::vector<std::uint8_t>& good : {hand_v331(), hand_v334()}) {
    const std::size_t covered = (good.size() / 4 - 1) * 4;
    for (int k = 0; k < 200; ++k) {
      std::vector<std::uint8_t> bad = good;
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, covered - 1)(rng);
      bad[at] ^= static_cast<std::uint8_t>(1u << std::uniform_int_distribution<int>(0, 7)(rng));
      const StateDecode d = decode_high_state(bad);
      EXPECT_EQ(d.status, DecodeStatus::kBadCrc) << "byte " << at;
    }
    std::vector<std::uint8_t> bad = good;
    bad.back() ^= 0x01;
    EXPECT_EQ(decode_high_state(bad).status, DecodeStatus::kBadCrc);
  }
}

TEST(A1HighState, RandomBytesNeverDecodeAndNeverCrash) {
  std::mt19937 rng(11);
  for (int k = 0; k < 2000; ++k) {
    const std::size_t n = k % 3 == 0 ? 265 : (k % 3 == 1 ? 1025 : std::uniform_int_distribution<std::size_t>(0, 1100)(rng));
    std::vector<std::uint8_t> b(n);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    EXPECT_NE(decode_high_state(b).status, DecodeStatus::kOk);
  }
}

TEST(A1HighCmd, DecodeRejects) {
  auto b = encode_high_cmd(HighCmd{});
  std::vector<std::uint8_t> v(b.begin(), b.end());
  v[41] ^= 1;
  EXPECT_EQ(decode_high_cmd(v).status, DecodeStatus::kBadCrc);
  v.pop_back();
  EXPECT_EQ(decode_high_cmd(v).status, DecodeStatus::kBadLength);
  HighCmd low;
  low.level_flag = kLowLevel;
  EXPECT_EQ(decode_high_cmd(encode_high_cmd(low)).status, DecodeStatus::kBadLevelFlag);
}

}  // namespace
}  // namespace ptnav::app::a1
