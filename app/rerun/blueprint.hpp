#pragma once
// ptnav's default viewer layout as a Rerun blueprint (app/rerun/README.md §9): the 3D
// world view (/world) on the left; on the right three time-series views (/plots/r,
// /plots/delta, /plots/cmd) above a text log (/log) / about (/about) tab pair.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "app/rerun/chunk.hpp"

namespace ptnav::app::rerun {

// Builds the chunks of the default blueprint. `seed` (e.g. the recording id) makes the
// container and view ids deterministic; `ids` issues the row ids.
std::vector<ChunkBuilder> default_blueprint_chunks(const std::string& seed, TuidGenerator* ids);

// A version-4 style UUID derived from `seed` and `name` (FNV-1a), as 16 bytes and as text.
std::array<std::uint8_t, 16> blueprint_uuid(const std::string& seed, const std::string& name);
std::string uuid_string(const std::array<std::uint8_t, 16>& uuid);

}  // namespace ptnav::app::rerun
