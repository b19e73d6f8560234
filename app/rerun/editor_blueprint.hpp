#pragma once
// The scenario editor's viewer layout (defined in blueprint.cpp beside the default layout).
#include <string>
#include <vector>

#include "app/rerun/chunk.hpp"

namespace ptnav::app::rerun {

// One 3D view of /world filling the viewport (the editor page carries the controls).
std::vector<ChunkBuilder> editor_blueprint_chunks(const std::string& seed, TuidGenerator* ids);

}  // namespace ptnav::app::rerun
