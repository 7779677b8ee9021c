// Wall-clock seconds since a steady_clock time point: the phase timings reports and --stats print.
#pragma once

#include <chrono>

namespace voxray {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace voxray
