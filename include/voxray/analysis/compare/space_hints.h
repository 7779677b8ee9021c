// Why a mesh may not sit on its volume before any deviation is measured: a unit mismatch (mesh in
// cm, inches or metres) or an axis-convention mismatch (RAS against DICOM's LPS, InVesalius's
// mirrored y), told from the two bounding boxes alone, so compare can say which flag fixes it
// instead of reporting centimetres of "deviation".
#pragma once

#include <string>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

struct SpaceHint {
    std::string message;  // a sentence with the figures it rests on
    std::string flag;     // the compare flag that fixes it, e.g. "--mesh-units in" or "--mesh-space ras"; empty if none does
};

// From the mesh's and the volume's world bounding boxes (best the iso-surface's: the volume's box
// also holds air around the object), in mm:
// - a size ratio (box diagonals) within 20% of 10, 25.4 or 1000 says a unit mismatch: a smaller
//   mesh is in cm/in/m (--mesh-units), a larger one says the volume's spacing is not in mm; not
//   for a mesh inside the volume's box that scaling would place no better (a part of the object);
// - boxes that overlap poorly (IoU < 0.5, after the unit fix if any) but well after mirroring x and
//   y through the world origin (--mesh-space ras) or y alone (as InVesalius writes its meshes) say
//   an axis-convention mismatch. A mirror about the volume's centre maps the volume's box onto
//   itself, so no box test can see one, nor a mirror through an origin the volume is centred on
//   (a scan centred on the scanner's axis): those show only in the deviations;
// - boxes that overlap poorly though their sizes agree, with no mirror that helps, say the mesh is
//   in some other frame, with the offset between the centres.
// No hint when the boxes already agree (IoU > 0.5 and size ratio within 20%), nor for an empty box.
std::vector<SpaceHint> space_hints(const Bounds3f& mesh_bounds, const Bounds3f& volume_bounds);

// From a mesh's bounding box alone (`voxray info`, no volume to compare with): a part under
// 2 mm across is probably in metres (x1000 makes it 0.1 .. 2000 mm); over 20 m across, probably
// in micrometres or the file's own units. Empty when the size is plausible in mm, or the box empty.
std::vector<SpaceHint> mesh_size_hints(const Bounds3f& mesh_bounds);

}  // namespace voxray
