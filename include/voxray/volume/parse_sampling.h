// Scene keys of the reconstruction and gradient stages, read from a [[volume]] table.
#pragma once

#include <string>
#include <vector>

#include "voxray/scene/toml_reader.h"
#include "voxray/volume/sampling.h"

namespace voxray {

// The [[volume]] keys parse_sampling_desc reads, so the volume table accepts them.
const std::vector<std::string>& sampling_keys();
SamplingDesc parse_sampling_desc(scene::TableReader& volume_table);

}  // namespace voxray
