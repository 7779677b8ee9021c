// Signed distances between a mesh and the sub-voxel iso-surface of the reconstructed field, in
// both directions (Metro, Cignoni et al. 1998):
//   mesh -> iso: every mesh sample to the iso-surface: the closest point of the extracted
//     iso-mesh (ClosestPointIndex), moved onto the field's true iso-surface by Newton steps,
//     then the crossing along the surface normal through the sample;
//   iso -> mesh: every sample of the iso-surface to the mesh (ClosestPointIndex).
// Sign: positive where the mesh lies outside the material (excess), negative inside (missing),
// taken from the field value (at the mesh sample, or at the mesh's closest point), so it does not
// depend on how the mesh is oriented. A sample outside the volume's grid or with no surface
// within the search range is "no data": its distance is NaN and the reason is counted.
#pragma once

#include <cstdint>
#include <vector>

#include "voxray/analysis/compare/surface_samples.h"
#include "voxray/analysis/iso_field.h"
#include "voxray/analysis/compare/closest_points.h"

namespace voxray {

enum class NoData : uint8_t { none, outside_volume, no_surface_in_range };
const char* no_data_name(NoData r);

struct SampleDeviation {
    float distance = 0;        // signed mm; NaN when no data
    NoData no_data = NoData::none;
    Vec3f closest{0.f};        // the point it was measured to
    uint32_t closest_triangle = 0;  // the other surface's triangle nearest to the sample
};

struct DeviationOptions {
    double search_mm = 5.0;    // farther than this from any surface is no data
    bool quiet = true;         // no progress line
};

// mesh -> iso-surface. `iso_mesh` is the extracted iso-surface of `field` (projected onto it).
std::vector<SampleDeviation> mesh_to_iso(const std::vector<SurfaceSample>& mesh_samples, const IsoField& field,
                                         const ClosestPointIndex& iso_mesh, const DeviationOptions& options);

// iso-surface -> mesh. `iso_samples` are samples of the extracted iso-surface.
std::vector<SampleDeviation> iso_to_mesh(const std::vector<SurfaceSample>& iso_samples, const IsoField& field,
                                         const ClosestPointIndex& mesh, const DeviationOptions& options);

}  // namespace voxray
