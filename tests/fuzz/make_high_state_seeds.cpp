// Writes (or checks) the seed corpus of high_state_fuzz with the codec's own encoder
// (encode_high_state / encode_high_cmd of app/backends/a1/a1_protocol.hpp):
//   make_high_state_seeds DIR           writes DIR/<name>.bin
//   make_high_state_seeds --check DIR   exits 1 unless every file in DIR is what it would write
// The ctest high_state_seeds_test runs the second form on tests/fuzz/corpus/high_state_fuzz.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "app/backends/a1/a1_protocol.hpp"

namespace {

using namespace ptnav::app::a1;

// A robot walking forward at 0.4 m/s while turning, as the fake A1 reports it.
HighState walking() {
  HighState s;
  s.comm_version = 3;
  s.robot_id = 1;
  s.sn = 0x12345678u;
  s.band_width = 0x3a;
  s.mode = static_cast<std::uint8_t>(Mode::kWalk);
  s.progress = 0.0f;
  s.imu.quaternion = {0.9950042f, 0.0f, 0.0f, 0.0998334f};  // yaw 0.2 rad
  s.imu.gyroscope = {0.01f, -0.02f, 0.3f};
  s.imu.accelerometer = {0.1f, 0.0f, 9.81f};
  s.imu.rpy = {0.0f, 0.0f, 0.2f};
  s.imu.temperature = 35;
  s.gait_type = 1;
  s.foot_raise_height = 0.08f;
  s.position = {1.5f, -0.25f, 0.3f};
  s.body_height = 0.3f;
  s.velocity = {0.4f, 0.0f, 0.0f};
  s.yaw_speed = 0.3f;
  for (std::size_t i = 0; i < 4; ++i) {
    const float fx = i < 2 ? 0.18f : -0.18f, fy = (i % 2 == 0) ? -0.13f : 0.13f;
    s.foot_position_body[i] = {fx, fy, -0.3f};
    s.foot_speed_body[i] = {0.4f * static_cast<float>(i % 2), 0.0f, 0.0f};
    s.foot_force[i] = s.foot_force_est[i] = static_cast<std::int16_t>(i % 2 == 0 ? 120 : 0);
  }
  for (std::size_t i = 0; i < 12; ++i) {
    MotorState& m = s.motor_state[i];
    m.mode = 0x0A;
    m.q = 0.1f * static_cast<float>(i % 3) - 0.8f;
    m.dq = 0.5f;
    m.tau_est = 2.0f;
    m.q_raw = m.q;
    m.temperature = 40;
  }
  return s;
}

std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seeds() {
  HighState standing;
  standing.mode = static_cast<std::uint8_t>(Mode::kForceStand);
  standing.body_height = 0.28f;
  HighState v331 = walking();
  v331.motor_state = {};  // not in the 265-byte layout
  HighCmd cmd;
  cmd.mode = static_cast<std::uint8_t>(Mode::kWalk);
  cmd.gait_type = 1;
  cmd.velocity = {0.4f, 0.0f};
  cmd.yaw_speed = 0.3f;
  const auto c = encode_high_cmd(cmd);
  return {
      {"v331_standing_265B.bin", encode_high_state(standing, StateLayout::kV331)},
      {"v331_walking_265B.bin", encode_high_state(v331, StateLayout::kV331)},
      {"v334_walking_1025B.bin", encode_high_state(walking(), StateLayout::kV334)},
      {"high_cmd_113B.bin", std::vector<std::uint8_t>(c.begin(), c.end())},  // a wrong length for a HighState
  };
}

}  // namespace

int main(int argc, char** argv) {
  const bool check = argc == 3 && std::string(argv[1]) == "--check";
  if (argc != 2 && !check) {
    std::fprintf(stderr, "usage: make_high_state_seeds [--check] DIR\n");
    return 2;
  }
  const std::filesystem::path dir(argv[argc - 1]);
  int bad = 0;
  for (const auto& [name, bytes] : seeds()) {
    const auto path = dir / name;
    if (check) {
      std::ifstream in(path, std::ios::binary);
      const std::vector<std::uint8_t> have((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (have != bytes) {
        std::fprintf(stderr, "%s: differs from what the encoder writes (regenerate: make_high_state_seeds %s)\n",
                     path.c_str(), dir.c_str());
        ++bad;
      }
    } else {
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      if (!out) {
        std::fprintf(stderr, "%s: cannot be written\n", path.c_str());
        ++bad;
      }
    }
  }
  return bad ? 1 : 0;
}
