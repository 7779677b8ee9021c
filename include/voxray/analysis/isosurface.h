// The iso-surface value == iso of a volume as a triangle mesh in world coordinates (mm):
// marching cubes with consistent topology (src/analysis/isosurface/cube_polygons.cpp), then each
// vertex moved by Newton steps onto the reconstructed field (IsoField::project), so the mesh
// lies on the same sub-voxel surface that rendering and `voxray compare` see.
//
// Orientation: triangles are counter-clockwise seen from outside, outside being value < iso
// (material is value > iso), so a closed result has positive signed volume.
// Topology: watertight and edge-manifold wherever the surface stays inside the grid; with
// close_at_grid_boundary the grid's outside counts as below iso and the surface is capped half a
// voxel beyond the outermost samples, so the result is always closed.
#pragma once

#include <cstddef>

#include "voxray/mesh/triangle_mesh.h"
#include "voxray/volume/sampling.h"

namespace voxray {

class Volume;

struct IsosurfaceOptions {
    float iso = 0;
    SamplingDesc sampling{};              // the reconstruction the vertices are projected onto
    bool material_below = false;          // material is value < iso (IsoField): outside is then value > iso
    bool project = true;                  // Newton onto the reconstructed field (off: edge interpolation only)
    int newton_steps = 6;
    bool close_at_grid_boundary = true;   // cap the surface where it leaves the grid
    bool quiet = true;                    // no progress line
};

struct IsosurfaceStats {
    size_t triangles = 0, vertices = 0;
    // Vertices Newton put onto the field / left at their edge crossing: projection off, or it
    // failed (moved more than a voxel, left the grid, did not converge), or the crossing lies
    // within 1 % of a voxel corner (kept off the corner so that the vertices of the edges there
    // stay apart; such a vertex is within 0.01 voxel of the surface).
    size_t projected = 0, unprojected = 0;
    size_t cap_vertices = 0;                // on the grid-boundary caps: not on the iso-surface, not projected
    double max_residual = 0;                // max |value - iso| over the projected vertices
    double seconds_extract = 0, seconds_project = 0;
};

TriangleMesh extract_isosurface(const Volume& volume, const IsosurfaceOptions& options, IsosurfaceStats* stats = nullptr);

}  // namespace voxray
