// The active OpenColorIO config and display processors, private to src/film. OCIO types stay
// out of the public headers so that only the film module compiles against OCIO.
#pragma once

#include <string>

#include <OpenColorIO/OpenColorIO.h>

#include "voxray/colour/colour_spaces.h"

namespace voxray::film_detail {

namespace OCIO = OCIO_NAMESPACE;

// $OCIO when it is set and non-empty (as DCC tools do), else the embedded config. Loaded once
// per distinct $OCIO value; throws voxray::Error naming the file when it does not load.
OCIO::ConstConfigRcPtr active_ocio_config();

// The name of `space` in voxray's built-in config (ocio/voxray-config.ocio): the one place that
// maps a ColourSpace to an OCIO colour space. Also what an EXR's oiio:ColorSpace says.
const char* ocio_colourspace_name(ColourSpace space);

// The colour space of the active config that holds film values in `space`: the one named
// ocio_colourspace_name(space) (or aliased so); failing that, for linear Rec.709 only, the
// scene_linear role (what a studio config's renders are in). Otherwise throws voxray::Error
// naming the colour space looked for and the config ($OCIO) it was looked for in.
std::string input_colourspace(ColourSpace space);

// Film values in `input` -> display/view, as a CPU processor for packed float RGBA. Throws
// voxray::Error for an unknown display or view, listing the known ones, or an input colour
// space the config lacks (input_colourspace).
OCIO::ConstCPUProcessorRcPtr display_processor(ColourSpace input, const std::string& display,
                                               const std::string& view);

// True when the view shows data (a colour space with isdata, like "Raw"): OCIO passes the film's
// values through unconverted, so the result is in the film's space, not a display encoding.
bool view_is_data(const std::string& display, const std::string& view);

}  // namespace voxray::film_detail
