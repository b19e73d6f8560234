#include "app/backends/a1/a1_protocol.hpp"

#include <bit>

namespace ptnav::app::a1 {

namespace {

// Little-endian writes and reads at explicit offsets. Callers stay inside the buffer (the
// layouts below are fixed and the lengths checked first).
struct Writer {
  std::uint8_t* p;
  void u8(std::size_t at, std::uint8_t v) { p[at] = v; }
  void u16(std::size_t at, std::uint16_t v) {
    p[at] = static_cast<std::uint8_t>(v);
    p[at + 1] = static_cast<std::uint8_t>(v >> 8);
  }
  void u32(std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) p[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  void i8(std::size_t at, std::int8_t v) { p[at] = static_cast<std::uint8_t>(v); }
  void i16(std::size_t at, std::int16_t v) { u16(at, static_cast<std::uint16_t>(v)); }
  void f32(std::size_t at, float v) { u32(at, std::bit_cast<std::uint32_t>(v)); }
  template <std::size_t N> void f32s(std::size_t at, const std::array<float, N>& v) {
    for (std::size_t i = 0; i < N; ++i) f32(at + 4 * i, v[i]);
  }
  template <std::size_t N> void bytes(std::size_t at, const std::array<std::uint8_t, N>& v) {
    for (std::size_t i = 0; i < N; ++i) p[at + i] = v[i];
  }
};

struct Reader {
  const std::uint8_t* p;
  std::uint8_t u8(std::size_t at) const { return p[at]; }
  std::uint16_t u16(std::size_t at) const {
    return static_cast<std::uint16_t>(p[at] | (static_cast<unsigned>(p[at + 1]) << 8));
  }
  std::uint32_t u32(std::size_t at) const {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[at + i]) << (8 * i);
    return v;
  }
  std::int8_t i8(std::size_t at) const { return static_cast<std::int8_t>(p[at]); }
  std::int16_t i16(std::size_t at) const { return static_cast<std::int16_t>(u16(at)); }
  float f32(std::size_t at) const { return std::bit_cast<float>(u32(at)); }
  template <std::size_t N> void f32s(std::size_t at, std::array<float, N>* v) const {
    for (std::size_t i = 0; i < N; ++i) (*v)[i] = f32(at + 4 * i);
  }
  template <std::size_t N> void bytes(std::size_t at, std::array<std::uint8_t, N>* v) const {
    for (std::size_t i = 0; i < N; ++i) (*v)[i] = p[at + i];
  }
};

constexpr std::uint32_t kPoly = 0x04C11DB7u;

std::uint32_t crc_step(std::uint32_t reg, std::uint32_t word) {
  for (int bit = 31; bit >= 0; --bit) {
    const bool out = (reg & 0x80000000u) != 0;
    reg <<= 1;
    if (out) reg ^= kPoly;
    if ((word >> bit) & 1u) reg ^= kPoly;
  }
  return reg;
}

// The header common to both directions (bytes 0..9).
void write_header(Writer w, std::uint8_t level_flag, std::uint16_t comm_version, std::uint16_t robot_id,
                  std::uint32_t sn, std::uint8_t band_width) {
  w.u8(0, level_flag);
  w.u16(1, comm_version);
  w.u16(3, robot_id);
  w.u32(5, sn);
  w.u8(9, band_width);
}

void write_imu(Writer w, std::size_t at, const Imu& imu) {
  w.f32s(at + 0, imu.quaternion);
  w.f32s(at + 16, imu.gyroscope);
  w.f32s(at + 28, imu.accelerometer);
  w.f32s(at + 40, imu.rpy);
  w.i8(at + 52, imu.temperature);
}
Imu read_imu(Reader r, std::size_t at) {
  Imu imu;
  r.f32s(at + 0, &imu.quaternion);
  r.f32s(at + 16, &imu.gyroscope);
  r.f32s(at + 28, &imu.accelerometer);
  r.f32s(at + 40, &imu.rpy);
  imu.temperature = r.i8(at + 52);
  return imu;
}

void write_motor(Writer w, std::size_t at, const MotorState& m) {
  w.u8(at + 0, m.mode);
  w.f32(at + 1, m.q);
  w.f32(at + 5, m.dq);
  w.f32(at + 9, m.ddq);
  w.f32(at + 13, m.tau_est);
  w.f32(at + 17, m.q_raw);
  w.f32(at + 21, m.dq_raw);
  w.f32(at + 25, m.ddq_raw);
  w.i8(at + 29, m.temperature);
  w.u32(at + 30, m.reserve[0]);
  w.u32(at + 34, m.reserve[1]);
}
MotorState read_motor(Reader r, std::size_t at) {
  MotorState m;
  m.mode = r.u8(at + 0);
  m.q = r.f32(at + 1);
  m.dq = r.f32(at + 5);
  m.ddq = r.f32(at + 9);
  m.tau_est = r.f32(at + 13);
  m.q_raw = r.f32(at + 17);
  m.dq_raw = r.f32(at + 21);
  m.ddq_raw = r.f32(at + 25);
  m.temperature = r.i8(at + 29);
  m.reserve[0] = r.u32(at + 30);
  m.reserve[1] = r.u32(at + 34);
  return m;
}

// Offsets of the fields after the header, per HighState layout.
struct StateOffsets {
  std::size_t mode, progress, imu, gait_type, foot_raise_height, position, body_height, velocity, yaw_speed,
      foot_position, foot_speed, foot_force, foot_force_est, wireless_remote, reserve, crc;
  std::size_t motors;  // 0 = none
};
constexpr StateOffsets kV331{10, 11, 15, 68, 69, 73, 85, 89, 101, 105, 153, 201, 209, 217, 257, 261, 0};
constexpr StateOffsets kV334{839, 840, 10, 844, 845, 849, 861, 865, 877, 881, 929, 823, 831, 977, 1017, 1021, 63};

const StateOffsets& offsets(StateLayout layout) { return layout == StateLayout::kV331 ? kV331 : kV334; }

}  // namespace

std::uint32_t a1_crc_words(std::span<const std::uint32_t> words) {
  std::uint32_t reg = 0xFFFFFFFFu;
  for (const std::uint32_t w : words) reg = crc_step(reg, w);
  return reg;
}

std::uint32_t a1_crc(std::span<const std::uint8_t> datagram) {
  const std::size_t n_words = datagram.size() / 4 == 0 ? 0 : datagram.size() / 4 - 1;
  const Reader r{datagram.data()};
  std::uint32_t reg = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n_words; ++i) reg = crc_step(reg, r.u32(4 * i));
  return reg;
}

std::array<std::uint8_t, kHighCmdSize> encode_high_cmd(const HighCmd& c) {
  std::array<std::uint8_t, kHighCmdSize> out{};
  Writer w{out.data()};
  write_header(w, c.level_flag, 0, 0, 0, 0);
  w.u8(10, c.mode);
  w.u8(11, c.gait_type);
  w.u8(12, c.speed_level);
  w.f32(13, c.foot_raise_height);
  w.f32(17, c.body_height);
  w.f32s(21, c.position);
  w.f32s(29, c.euler);
  w.f32s(41, c.velocity);
  w.f32(49, c.yaw_speed);
  w.bytes(53, c.led);
  w.bytes(65, c.wireless_remote);
  w.u32(105, c.reserve);
  w.u32(109, a1_crc(out));
  return out;
}

CmdDecode decode_high_cmd(std::span<const std::uint8_t> d) {
  CmdDecode out;
  if (d.size() != kHighCmdSize) return out;
  const Reader r{d.data()};
  if (r.u32(109) != a1_crc(d)) {
    out.status = DecodeStatus::kBadCrc;
    return out;
  }
  if (r.u8(0) != kHighLevel) {
    out.status = DecodeStatus::kBadLevelFlag;
    return out;
  }
  HighCmd& c = out.cmd;
  c.level_flag = r.u8(0);
  c.mode = r.u8(10);
  c.gait_type = r.u8(11);
  c.speed_level = r.u8(12);
  c.foot_raise_height = r.f32(13);
  c.body_height = r.f32(17);
  r.f32s(21, &c.position);
  r.f32s(29, &c.euler);
  r.f32s(41, &c.velocity);
  c.yaw_speed = r.f32(49);
  r.bytes(53, &c.led);
  r.bytes(65, &c.wireless_remote);
  c.reserve = r.u32(105);
  out.status = DecodeStatus::kOk;
  return out;
}

std::vector<std::uint8_t> encode_high_state(const HighState& s, StateLayout layout) {
  const StateOffsets& o = offsets(layout);
  std::vector<std::uint8_t> out(layout == StateLayout::kV331 ? kHighStateSizeV331 : kHighStateSizeV334, 0);
  Writer w{out.data()};
  write_header(w, s.level_flag, s.comm_version, s.robot_id, s.sn, s.band_width);
  w.u8(o.mode, s.mode);
  w.f32(o.progress, s.progress);
  write_imu(w, o.imu, s.imu);
  w.u8(o.gait_type, s.gait_type);
  w.f32(o.foot_raise_height, s.foot_raise_height);
  w.f32s(o.position, s.position);
  w.f32(o.body_height, s.body_height);
  w.f32s(o.velocity, s.velocity);
  w.f32(o.yaw_speed, s.yaw_speed);
  for (std::size_t i = 0; i < 4; ++i) {
    w.f32s(o.foot_position + 12 * i, s.foot_position_body[i]);
    w.f32s(o.foot_speed + 12 * i, s.foot_speed_body[i]);
    w.i16(o.foot_force + 2 * i, s.foot_force[i]);
    w.i16(o.foot_force_est + 2 * i, s.foot_force_est[i]);
  }
  w.bytes(o.wireless_remote, s.wireless_remote);
  w.u32(o.reserve, s.reserve);
  if (o.motors)
    for (std::size_t i = 0; i < kMotorCount; ++i) write_motor(w, o.motors + 38 * i, s.motor_state[i]);
  w.u32(o.crc, a1_crc(out));
  return out;
}

StateDecode decode_high_state(std::span<const std::uint8_t> d) {
  StateDecode out;
  if (d.size() == kHighStateSizeV331) {
    out.layout = StateLayout::kV331;
  } else if (d.size() == kHighStateSizeV334) {
    out.layout = StateLayout::kV334;
  } else {
    out.status = DecodeStatus::kBadLength;
    return out;
  }
  const StateOffsets& o = offsets(out.layout);
  const Reader r{d.data()};
  out.crc_received = r.u32(o.crc);
  out.crc_computed = a1_crc(d);
  if (out.crc_received != out.crc_computed) {
    out.status = DecodeStatus::kBadCrc;
    return out;
  }
  if (r.u8(0) != kHighLevel) {
    out.status = DecodeStatus::kBadLevelFlag;
    return out;
  }
  HighState& s = out.state;
  s.level_flag = r.u8(0);
  s.comm_version = r.u16(1);
  s.robot_id = r.u16(3);
  s.sn = r.u32(5);
  s.band_width = r.u8(9);
  s.mode = r.u8(o.mode);
  s.progress = r.f32(o.progress);
  s.imu = read_imu(r, o.imu);
  s.gait_type = r.u8(o.gait_type);
  s.foot_raise_height = r.f32(o.foot_raise_height);
  r.f32s(o.position, &s.position);
  s.body_height = r.f32(o.body_height);
  r.f32s(o.velocity, &s.velocity);
  s.yaw_speed = r.f32(o.yaw_speed);
  for (std::size_t i = 0; i < 4; ++i) {
    r.f32s(o.foot_position + 12 * i, &s.foot_position_body[i]);
    r.f32s(o.foot_speed + 12 * i, &s.foot_speed_body[i]);
    s.foot_force[i] = r.i16(o.foot_force + 2 * i);
    s.foot_force_est[i] = r.i16(o.foot_force_est + 2 * i);
  }
  r.bytes(o.wireless_remote, &s.wireless_remote);
  s.reserve = r.u32(o.reserve);
  if (o.motors)
    for (std::size_t i = 0; i < kMotorCount; ++i) s.motor_state[i] = read_motor(r, o.motors + 38 * i);
  out.status = DecodeStatus::kOk;
  return out;
}

std::string to_string(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kBadLength: return "bad length";
    case DecodeStatus::kBadLevelFlag: return "bad levelFlag";
    case DecodeStatus::kBadCrc: return "bad crc";
  }
  return "?";
}

}  // namespace ptnav::app::a1
