// Fuzz target: the A1 HighState decoder (app/backends/a1/a1_protocol.hpp, decode_high_state), which
// reads every UDP datagram that reaches the A1 backend.
// Contract: never throws or reads out of bounds; kOk exactly for a 265- or 1025-byte datagram with
// levelFlag 0x00 and a right checksum; an accepted datagram re-encodes byte for byte (every byte
// is a field, so nothing is dropped or misplaced). Because random bytes almost never carry the right
// checksum, each input of a HighState length is also decoded with its checksum put right, so the
// fuzzer explores the field decoding too.
#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "app/backends/a1/a1_protocol.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace ptnav::app::a1;

void check(std::span<const std::uint8_t> d) {
  const StateDecode dec = decode_high_state(d);
  const bool right_length = d.size() == kHighStateSizeV331 || d.size() == kHighStateSizeV334;
  if (!right_length) {
    if (dec.status != DecodeStatus::kBadLength) ptnav::fuzz::contract_broken("a wrong length not rejected as one");
    return;
  }
  if ((dec.layout == StateLayout::kV331) != (d.size() == kHighStateSizeV331)) {
    ptnav::fuzz::contract_broken("the layout does not match the length");
  }
  if (dec.crc_computed != a1_crc(d)) ptnav::fuzz::contract_broken("crc_computed is not a1_crc of the datagram");
  const bool crc_right = dec.crc_received == dec.crc_computed;
  const DecodeStatus expected =
      !crc_right ? DecodeStatus::kBadCrc : (d[0] != kHighLevel ? DecodeStatus::kBadLevelFlag : DecodeStatus::kOk);
  if (dec.status != expected) {
    ptnav::fuzz::contract_broken("status '" + to_string(dec.status) + "', expected '" + to_string(expected) + "'");
  }
  if (dec.status != DecodeStatus::kOk) return;
  const std::vector<std::uint8_t> again = encode_high_state(dec.state, dec.layout);
  if (!std::equal(again.begin(), again.end(), d.begin(), d.end())) {
    ptnav::fuzz::contract_broken("an accepted HighState does not re-encode to the same bytes");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> d(data, size);
  check(d);
  if (size == kHighStateSizeV331 || size == kHighStateSizeV334) {
    // the same bytes with the checksum (the last 4 bytes, little-endian) put right
    std::vector<std::uint8_t> fixed(d.begin(), d.end());
    const std::uint32_t crc = a1_crc(fixed);
    for (std::size_t i = 0; i < 4; ++i) fixed[size - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    check(fixed);
  }
  return 0;
}
