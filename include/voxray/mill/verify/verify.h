// What the program left on the part (issue 8 "Results"), from the cut stock's signed distance
// phi (negative in material) and the part's signed distance on the same grid (negative inside):
//
//   residue  stock material outside the part: phi < 0 and part > 0
//   gouge    part material the tool removed:   phi > 0 and part < 0
//
// Residue thickness is measured along the part's surface normal: from each vertex of the part's
// surface (extracted from its signed distance, sub-voxel) the stock's surface is found by sphere
// tracing phi outwards, refined by bisection on trilinear phi to 1e-3 voxel. Where the vertex
// lies in air (a gouge) its depth -- reported as a negative thickness -- is the distance to the
// nearest remaining material: phi within the narrow band, a distance transform beyond (to half
// a voxel), or the inward depth along the normal when that agrees with it within a voxel.
//
// Tolerance zones, as CAM verifiers show them, on the deviation d = thickness - allowance with
// the tolerance t:
//     on size   |d| <= t
//     excess 1  t < d <= 2t      gouge 1  -2t <= d < -t
//     excess 2  2t < d <= 5t     gouge 2  -5t <= d < -2t
//     excess 3  d > 5t           gouge 3  d < -5t
// A region is a connected patch of the part's surface beyond the tolerance on one side
// (analysis/compare/regions.h); its zone is the zone of its extreme deviation.
#pragma once

#include <string>
#include <vector>

#include "voxray/analysis/compare/regions.h"
#include "voxray/mesh/triangle_mesh.h"
#include "voxray/mill/cutting/stock.h"
#include "voxray/mill/cutting/tool_table.h"
#include "voxray/mill/gcode/gcode.h"
#include "voxray/volume/volume.h"

namespace voxray::mill {

// Label volume values (labels.nrrd), ready for two-level rendering.
enum Label : uint8_t {
    kAir = 0,
    kPart = 1,         // part material, not cut
    kResidue = 2,      // stock left outside the part
    kGouge = 3,        // part material the tool removed
    kUncutStock = 4,   // residue at the stock's original faces (never touched by a tool)
    kNoStock = 5,      // part outside the raw stock: no tool could have left material there
};

// -3..3: gouge 3 .. gouge 1, 0 on size, excess 1 .. excess 3.
int zone_of(double deviation, double tolerance);
std::string zone_name(int zone);  // "on size", "excess 2", "gouge 1", ...

struct VerifyOptions {
    double allowance = 0.0;
    double tolerance = 0.1;
    size_t max_regions = 20;
};

struct MillRegion {
    DeviationRegion patch;  // excess = residue, !excess = gouge; extreme_mm = the deviation
    int zone = 0;
    // Gouges: the middle of the deepest gouge, half its depth below the part's surface along the
    // inward normal (a point the guilty tool was at), and the G-code lines whose sweep holds it.
    Vec3d inside{0.0};
    std::vector<int> lines;
};

struct VerifyResult {
    Volume labels;     // u8, Label per voxel
    Volume residue;    // f32: the residue solid's signed distance max(phi, -part) (negative inside residue)
    Volume thickness;  // f32: the residue layer's thickness through each residue voxel, mm (0 elsewhere)
    TriangleMesh part_surface;
    // Per part_surface vertex, mm: residue > 0, gouge < 0; NaN where the part lies outside the
    // raw stock by more than 0.05 voxel (the part surface's own extraction error): nothing to
    // measure there, the stock does not hold it.
    std::vector<float> vertex_thickness;
    std::vector<MillRegion> regions;      // largest first
    // By sub-voxel occupancy: each voxel's share of the residue (gouge) interval between the
    // part's and the stock's surfaces along the normal, [-part, -phi] ([-phi, -part]) in the
    // voxel's [-h/2, h/2]: exact for parallel faces, zero where they coincide; the part as cut
    // by clamp(1/2 - max(phi, part)/h, 0, 1).
    double residue_volume_mm3 = 0.0, gouge_volume_mm3 = 0.0, part_volume_mm3 = 0.0;
    double max_thickness = 0.0;    // mm, over the part's surface
    double max_gouge_depth = 0.0;  // mm, >= 0
    size_t gouge_regions = 0, excess_regions = 0;
    double zone_area_mm2[7] = {0, 0, 0, 0, 0, 0, 0};  // by zone + 3
    double surface_area_mm2 = 0.0;
    double no_stock_area_mm2 = 0.0;  // part surface outside the raw stock
    double no_stock_volume_mm3 = 0.0;
};

// `initial` is the stock's signed distance before any cut (to tell uncut faces); `part` the
// part's signed distance on stock.geometry() (voxelize sdf onto that grid).
VerifyResult verify_part(const Stock& stock, const Stock::Sdf& initial, const Volume& part, const VerifyOptions& options);

// Thickness along the normal n (unit, pointing out of the part) from the part surface point p:
// > 0 the distance to the stock surface outwards through residue, < 0 minus the depth of air
// inwards (a gouge), 0 when p lies on the stock surface. Searches at most max_mm.
double thickness_along_normal(const Stock& stock, const Vec3d& p, const Vec3d& n, double max_mm);

// The thickness (gouges: minus the depth) at the vertices of a mesh of the part (a [[mesh]] part's own triangles:
// per-vertex residue on the part mesh), normals from the part's signed distance; NaN where the
// vertex lies outside the raw stock. The regions and statistics stay on VerifyResult's dense
// extracted surface: a CAD mesh's large triangles would miss what happens inside them.
std::vector<float> thickness_at_vertices(const Stock& stock, const Stock::Sdf& initial, const Volume& part,
                                         const TriangleMesh& mesh);

// For each gouge region: the G-code lines whose cutter, swept along the move (arcs as chords),
// contains the region's `inside` point.
void attribute_gouges(std::vector<MillRegion>& regions, const GcodeProgram& program, const ToolTable& tools,
                      double chord_tolerance);

}  // namespace voxray::mill
