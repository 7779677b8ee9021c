// The active OpenColorIO config and display processors, private to src/film. OCIO types stay
// out of the public headers so that only the film module compiles against OCIO.
#pragma once

#include <string>

#include <OpenColorIO/OpenColorIO.h>

namespace voxray::film_detail {

namespace OCIO = OCIO_NAMESPACE;

// $OCIO when it is set and non-empty (as DCC tools do), else the embedded config. Loaded once
// per distinct $OCIO value; throws voxray::Error naming the file when it does not load.
OCIO::ConstConfigRcPtr active_ocio_config();

// scene_linear -> display/view, as a CPU processor for packed float RGBA. Throws voxray::Error
// for an unknown display or view, listing the known ones.
OCIO::ConstCPUProcessorRcPtr display_processor(const std::string& display, const std::string& view);

}  // namespace voxray::film_detail
