#pragma once
// The Unitree A1 high-level UDP protocol (sport-mode firmware 1.19/1.20, the protocol of SDK
// releases v3.3 to 3.3.4), encoded and decoded byte by byte: every field is little-endian and
// read or written explicitly at its offset (no struct punning, no reliance on the host's layout).
// The layouts and the checksum are described in app/backends/a1/README.md.
//
//   HighCmd   (client -> robot): 113 bytes, the same in all those releases.
//   HighState (robot -> client): 265 bytes (v3.3, v3.3.1) or 1025 bytes (3.3.3, 3.3.4, which add
//             the motor states and reorder the fields); told apart by the datagram's length.
//
// A datagram of any other length, a levelFlag other than high level (0x00) or a wrong checksum is
// rejected with a status (never an exception): decode_high_state() is safe on arbitrary bytes and
// is the entry point a fuzzer drives.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ptnav::app::a1 {

inline constexpr std::size_t kHighCmdSize = 113;         // bytes of a HighCmd datagram
inline constexpr std::size_t kHighStateSizeV331 = 265;   // HighState of v3.3 / v3.3.1
inline constexpr std::size_t kHighStateSizeV334 = 1025;  // HighState of 3.3.3 / 3.3.4
inline constexpr std::size_t kHighStateSizeV32 = 256;    // the older v3.2 HighState (not spoken; recognised in messages)
inline constexpr std::uint8_t kHighLevel = 0x00;         // levelFlag of the high-level protocol
inline constexpr std::uint8_t kLowLevel = 0xFF;          // levelFlag of the low-level protocol

// The robot's modes (HighCmd.mode / HighState.mode) that ptnav uses.
enum class Mode : std::uint8_t {
  kIdle = 0,        // idle, default stand
  kForceStand = 1,  // stand, pose from euler/bodyHeight
  kWalk = 2,        // walk at (velocity, yawSpeed)
  kStandDown = 5,   // position stand down (lie down)
  kStandUp = 6,     // position stand up
  kDamping = 7,     // motors damped (only safe when lying down)
};

// Which HighState layout a datagram had.
enum class StateLayout { kV331, kV334 };

// The checksum of a datagram: CRC-32 (polynomial 0x04C11DB7, initial value 0xFFFFFFFF, no
// reflection, no final XOR) over the first N little-endian 32-bit words, each fed MSB first,
// with N = floor(size / 4) - 1. `datagram` is the whole datagram (the crc field included).
std::uint32_t a1_crc(std::span<const std::uint8_t> datagram);
// The same register over `words` (for the documented test vectors).
std::uint32_t a1_crc_words(std::span<const std::uint32_t> words);

// A HighCmd (what ptnav sends). The reserved header fields are always sent as 0.
struct HighCmd {
  std::uint8_t level_flag{kHighLevel};
  std::uint8_t mode{0};                  // Mode
  std::uint8_t gait_type{0};             // 0 idle, 1 trot, 2 trot running, 3 climb stair
  std::uint8_t speed_level{0};           // 0 low (only used in position mode)
  float foot_raise_height{0.0f};         // offset from the default swing height [m]
  float body_height{0.0f};               // offset from the default body height [m]
  std::array<float, 2> position{};       // target x, y in the robot's odometry frame (mode 3) [m]
  std::array<float, 3> euler{};          // roll, pitch, yaw of the standing pose (mode 1) [rad]
  std::array<float, 2> velocity{};       // forward, leftward speed in the body frame (mode 2) [m/s]
  float yaw_speed{0.0f};                 // yaw rate, CCW positive (mode 2) [rad/s]
  std::array<std::uint8_t, 12> led{};    // 4 x (r, g, b)
  std::array<std::uint8_t, 40> wireless_remote{};  // remote-control image (sent as 0)
  std::uint32_t reserve{0};
  bool operator==(const HighCmd&) const = default;
};

// The IMU block of HighState (53 bytes).
struct Imu {
  std::array<float, 4> quaternion{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z: trunk in the odometry frame
  std::array<float, 3> gyroscope{};      // body rates [rad/s]
  std::array<float, 3> accelerometer{};  // [m/s^2]
  std::array<float, 3> rpy{};            // roll, pitch, yaw [rad]
  std::int8_t temperature{0};            // [deg C]
  bool operator==(const Imu&) const = default;
};

// One motor's state (38 bytes, 1025-byte layout only).
struct MotorState {
  std::uint8_t mode{0};
  float q{0.0f};        // [rad]
  float dq{0.0f};       // [rad/s]
  float ddq{0.0f};      // [rad/s^2]
  float tau_est{0.0f};  // [N m]
  float q_raw{0.0f};
  float dq_raw{0.0f};
  float ddq_raw{0.0f};
  std::int8_t temperature{0};
  std::array<std::uint32_t, 2> reserve{};
  bool operator==(const MotorState&) const = default;
};

inline constexpr std::size_t kMotorCount = 20;  // entries in the 1025-byte layout (0..11 used)

// A decoded HighState (both layouts; `motor_state` is only filled by the 1025-byte one).
struct HighState {
  std::uint8_t level_flag{kHighLevel};
  std::uint16_t comm_version{0};
  std::uint16_t robot_id{0};
  std::uint32_t sn{0};
  std::uint8_t band_width{0};
  std::uint8_t mode{0};                  // the robot's current mode
  float progress{0.0f};                  // undocumented
  Imu imu;
  std::uint8_t gait_type{0};
  float foot_raise_height{0.0f};         // [m]
  std::array<float, 3> position{};       // the robot's own odometry (drifts) [m]
  float body_height{0.0f};               // [m]
  std::array<float, 3> velocity{};       // [0] forward, [1] leftward in the body frame [m/s]; [2] undefined
  float yaw_speed{0.0f};                 // [rad/s]
  std::array<std::array<float, 3>, 4> foot_position_body{};  // FR, FL, RR, RL relative to the trunk [m]
  std::array<std::array<float, 3>, 4> foot_speed_body{};     // [m/s]
  std::array<std::int16_t, 4> foot_force{};       // raw counts
  std::array<std::int16_t, 4> foot_force_est{};   // raw counts
  std::array<std::uint8_t, 40> wireless_remote{};
  std::uint32_t reserve{0};
  std::array<MotorState, kMotorCount> motor_state{};  // 1025-byte layout only
  bool operator==(const HighState&) const = default;
};

// Why a datagram was rejected (or not).
enum class DecodeStatus { kOk, kBadLength, kBadLevelFlag, kBadCrc };

// The outcome of decoding one HighState datagram.
struct [[nodiscard]] StateDecode {
  DecodeStatus status{DecodeStatus::kBadLength};
  StateLayout layout{StateLayout::kV331};  // valid when the length was one of the two
  HighState state;                         // valid when kOk
  std::uint32_t crc_received{0};           // the datagram's crc field (when the length was right)
  std::uint32_t crc_computed{0};           // what it should have been
};

// The outcome of decoding one HighCmd datagram (used by the fake robot).
struct [[nodiscard]] CmdDecode {
  DecodeStatus status{DecodeStatus::kBadLength};
  HighCmd cmd;
};

// Encodes a HighCmd: 113 bytes, crc filled in.
std::array<std::uint8_t, kHighCmdSize> encode_high_cmd(const HighCmd& cmd);
// Decodes a HighState of 265 or 1025 bytes. Never throws; any byte string is accepted as input.
StateDecode decode_high_state(std::span<const std::uint8_t> datagram);
// Encodes a HighState in `layout` (crc filled in); for the fake robot and the tests.
std::vector<std::uint8_t> encode_high_state(const HighState& state, StateLayout layout);
// Decodes a HighCmd (113 bytes, levelFlag checked, crc checked). Never throws.
CmdDecode decode_high_cmd(std::span<const std::uint8_t> datagram);

// "ok", "bad length", "bad levelFlag", "bad crc".
std::string to_string(DecodeStatus status);

}  // namespace ptnav::app::a1
