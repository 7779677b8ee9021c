// `voxray thickness`: the local wall thickness of a solid, on a closed mesh or on the sub-voxel
// iso-surface of a CT (docs/thickness.md). The steps, each in its own file here:
//   points     area-uniform face points and the vertices, with outward normals; on a CT moved
//              onto the reconstructed field (thickness_points);
//   ray        along the inward normal to where the ray leaves the material (ray_thickness);
//   sphere     the largest inscribed ball touching the point, by shrinking the ray's ball
//              (sphere_thickness);
//   statistics area-weighted over the face points, the minimum over every point (thickness_stats);
//   regions    connected patches thinner than --min-wall (thickness_regions).
// The report (HTML, JSON, CSV, PLY, PNG) is written by thickness_report.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "voxray/analysis/isosurface.h"
#include "voxray/analysis/thickness/thickness_points.h"
#include "voxray/analysis/thickness/thickness_regions.h"
#include "voxray/mesh/triangle_mesh.h"
#include "voxray/volume/volume.h"

namespace voxray {

enum class ThicknessMethod { ray, sphere };
const char* thickness_method_name(ThicknessMethod m);
bool parse_thickness_method(const std::string& name, ThicknessMethod& out);

struct ThicknessOptions {
    // Both methods are always measured; this one drives the histogram, the colours, the regions
    // and the verdict. The sphere thickness never exceeds the ray thickness at a point; the ray
    // is the default because it never reads a convex edge as thin (the sphere method reads a
    // rounded edge's own radius of curvature, and a CT's edges are rounded at the voxel scale).
    ThicknessMethod method = ThicknessMethod::ray;
    // false: measure only `method` (the other's figures are NaN). The sphere method costs about
    // 20 to 50 times the ray (two or three Embree point queries per point against one ray).
    bool both_methods = true;
    std::optional<double> min_wall_mm;  // thinner is marked; gives a verdict
    // Face points per mm^2. 0: a mesh gets 200000 points over its area, a CT one per voxel face
    // (1 / h^2 for the smallest spacing h), the scan's own resolution.
    double samples_per_mm2 = 0.0;
    uint64_t seed = 1;
    double max_opening_deg = 60.0;      // sphere method: see wall_probe.h
    size_t max_regions = 20;
    bool quiet = true;
    // Volumes only.
    std::optional<double> iso;          // stored voxel units; nullopt: --iso auto
    bool material_above = true;         // material is value > iso (CT: bright); false: below
    SamplingDesc sampling{};
};

struct ThicknessStats {
    size_t points = 0, with_data = 0;   // face points
    double area_mm2 = 0;                // their area with data
    double no_data_area_mm2 = 0;
    double min = 0, max = 0, mean = 0, stddev = 0;
    double p1 = 0, p5 = 0, p50 = 0, p95 = 0, p99 = 0;
    double thin_fraction = 0;           // area fraction thinner than min wall (0 without one)
};

struct ThicknessResult {
    std::string source_kind;            // "mesh" or "volume"
    double iso = 0;                     // volumes: stored units
    std::string iso_how;
    double voxel_mm = 0;                // volumes: the smallest spacing
    TriangleMesh surface;               // the mesh, or the CT's iso-surface
    IsosurfaceStats iso_stats;
    double area_mm2 = 0;                // of the surface (the CT's: inside the grid, caps left out)
    double samples_per_mm2 = 0;
    std::vector<ThicknessPoint> points; // vertices, then face points
    std::vector<double> ray, sphere;    // per point, mm; NaN for no data
    std::vector<Vec3f> ray_exit;        // per point: where the ray left the material
    size_t edge_stops = 0;              // sphere balls stopped at an edge (opening angle)
    size_t own_side_stops = 0;          // and at a point on the point's own side (SphereThickness)
    double mean_shrinks = 0;            // sphere method: shrinking steps per point
    ThicknessStats ray_stats, sphere_stats;
    std::vector<float> vertex_ray, vertex_sphere;  // per surface vertex, NaN where not measured
    double min_mm = 0;                  // the chosen method's minimum over every point
    Vec3d min_at{0.0};
    std::vector<ThinRegion> regions;
    size_t total_regions = 0;
    std::optional<bool> pass;           // with min wall: no point thinner than it
    std::vector<std::string> notes;
    struct Seconds {
        double iso = 0, bvh = 0, points = 0, measure = 0, statistics = 0, regions = 0;
    } seconds;

    const std::vector<double>& chosen(ThicknessMethod m) const { return m == ThicknessMethod::ray ? ray : sphere; }
    const ThicknessStats& chosen_stats(ThicknessMethod m) const { return m == ThicknessMethod::ray ? ray_stats : sphere_stats; }
};

// A closed, outward-oriented mesh (mm). Throws voxray::Error, naming what is wrong, for a mesh
// that is not closed or whose edges are misoriented; a connected piece that faces into the
// material (a whole mesh inside out, a hollow part's inner wall wound like an outer one: told by
// ray parity) is turned and says so in notes.
ThicknessResult run_thickness(const TriangleMesh& mesh, const ThicknessOptions& options);

// The iso-surface of a volume at options.iso (or --iso auto).
ThicknessResult run_thickness(const Volume& volume, const ThicknessOptions& options);

// Area-weighted statistics of the face points' thickness (NaN: no data).
ThicknessStats thickness_stats(const std::vector<ThicknessPoint>& points, const std::vector<double>& thickness,
                               std::optional<double> min_wall_mm);

// The smallest finite thickness over every point (vertices too) and where it is; NaN if none.
std::pair<double, Vec3d> thickness_minimum(const ThicknessResult& result, const std::vector<double>& thickness);

}  // namespace voxray
