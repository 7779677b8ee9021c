// The one Embree device of the process (Embree's own advice: devices are expensive, scenes are
// cheap). Created on first use, so a mesh-free render never starts Embree.
#pragma once

#include <embree3/rtcore.h>

namespace voxray {

// Thread-safe; Embree errors become voxray::Error with Embree's message.
RTCDevice embree_device();

// Throws voxray::Error naming `what` if the device has a pending error.
void check_embree(const char* what);

}  // namespace voxray
