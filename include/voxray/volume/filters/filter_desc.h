// One manipulation-stage filter as the scene describes it (volume_filters.h applies it). Kept
// apart so that scene descriptions can hold filters without the filter code or TOML.
#pragma once

namespace voxray {

struct FilterDesc {
    enum class Kind { median, gaussian } kind = Kind::median;
    int radius = 1;      // median: 1 (3^3) or 2 (5^3)
    double sigma = 1.0;  // gaussian: voxels, in [0.1, 16]
};

}  // namespace voxray
