// Meshes and CSG solids to volumes (seed 003 §3.1): binary occupancy, anti-aliased coverage and
// signed distance, on an axis-aligned grid that covers the solid's bounds.
//
// Inside/outside comes from rays along voxel rows: each row's line gives exact inside intervals
// (mesh: all Embree hits of the line paired by winding/parity, surface/mesh_span_tracer.h; CSG:
// CsgSolid::spans). Rows are cast along several lattice directions and every voxel centre takes
// the majority vote, so a few flipped or missing triangles (which spoil the rows through them)
// do not leak into the volume.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "voxray/volume/volume.h"

namespace voxray {

class MeshBvh;
class CsgSolid;

enum class VoxelizeMode {
    binary,       // u8: 1 where the voxel centre is inside (majority vote), else 0
    antialiased,  // f32 (or u8 0..255): the fraction of the voxel's cube inside the solid
    sdf,          // f32: signed distance in mm, negative inside, clamped to +-sdf_band (the NRRD
                  // "content" field says so)
};
const char* voxelize_mode_name(VoxelizeMode m);
bool parse_voxelize_mode(const std::string& name, VoxelizeMode& out);

struct VoxelizeOptions {
    double spacing = 1.0;  // mm between voxel centres, all axes (> 0)
    VoxelizeMode mode = VoxelizeMode::binary;
    // Ray directions voted over, odd, 1..7: x, y, z, then the lattice diagonals (1,1,0), (0,1,1),
    // (1,0,1), (1,1,1). Anti-aliased coverage uses the axis directions among them (see below).
    int directions = 3;
    // Anti-aliased: sub-rows per voxel per axis across the row (k x k, at the centres of a
    // regular k x k subdivision of the voxel's cross-section). Along the row the coverage is
    // exact (span lengths clipped to the voxel), so k = 4 gives 16 rays per voxel row, not 64.
    int supersample = 4;
    bool coverage_u8 = false;  // anti-aliased: store round(255 * coverage) as u8 instead of f32
    // SDF: distances beyond this are clamped to +-sdf_band (and not searched); 0 means 4 voxels.
    float sdf_band = 0.f;
    int padding = 2;  // voxels added around the solid's bounds on every side (>= 0)
    uint64_t max_memory_bytes = uint64_t(4) << 30;  // refuse grids whose buffers exceed this
    bool quiet = true;  // no Progress line (the CLI sets it from -q / a non-terminal stderr)
    // Voxelize onto this grid instead of a grid made from the solid's bounds (spacing and
    // padding are then unused): binary mode on any grid (any spacing, direction and extent --
    // e.g. a CT's own grid, to compare the mesh's inside with the scan voxel for voxel); sdf mode
    // on an axis-aligned grid with one spacing (e.g. a mill stock's grid, to compare the part
    // with what the tool left).
    std::optional<GridGeometry> grid;
};

struct VoxelizeStats {
    Vec3i dims{0};
    uint64_t voxels = 0;
    uint64_t inside_voxels = 0;       // voxel centres inside (majority vote)
    double inside_volume_mm3 = 0.0;   // binary/sdf: inside_voxels x h^3; antialiased: sum coverage x h^3
    uint64_t rays = 0;                // row rays cast (all directions, all sub-rows)
    uint64_t disputed_voxels = 0;     // voxels where the directions did not all agree
    double seconds = 0.0;
};

// The grid for a solid with these bounds: padded by options.padding voxels, dims =
// ceil(extent / spacing) + 1 + 2 * padding per axis, centred on the bounds, identity direction,
// origin = the first voxel's centre (DESIGN "Coordinates and units"). Throws if the bounds are
// empty or not finite, or the mode's buffers would exceed max_memory_bytes (checked before
// anything is allocated).
GridGeometry voxelize_grid(const Bounds3f& bounds, const VoxelizeOptions& options);
// Bytes voxelize_* allocates for this grid and options (output plus scratch).
uint64_t voxelize_memory_bytes(const GridGeometry& grid, const VoxelizeOptions& options);

// Voxelizes a triangle mesh (closed; robust to a few bad triangles by the majority vote). The
// volume's metadata "content" states the mode and, for sdf, "negative inside".
Volume voxelize_mesh(const MeshBvh& mesh, const VoxelizeOptions& options, VoxelizeStats* stats = nullptr);

// Voxelizes a CSG solid. CSG has no closest-point query, so its sdf is the distance to the
// tangent planes at the nearest boundary crossings of the x, y and z rows (near-exact within a
// voxel of the surface, exact for planes; see sample_distances in src/voxelize/voxelize.cpp); the
// sign is the majority vote as for meshes.
Volume voxelize_csg(const CsgSolid& solid, const VoxelizeOptions& options, VoxelizeStats* stats = nullptr);

}  // namespace voxray
