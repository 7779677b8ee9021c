// run_thickness: the steps of docs/thickness.md in order, timed -- on a mesh, or on the sub-voxel
// iso-surface of a volume.
#include "voxray/analysis/thickness/thickness.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "voxray/core/seconds_since.h"
#include "voxray/analysis/compare/iso_threshold.h"
#include "voxray/analysis/iso_field.h"
#include "voxray/analysis/thickness/wall_probe.h"
#include "voxray/core/error.h"
#include "voxray/core/progress.h"
#include "voxray/core/union_find.h"
#include "voxray/mesh/mesh_diagnostics.h"
#include "voxray/surface/mesh_bvh.h"

namespace voxray {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Thickness is only defined for a solid: a closed, consistently wound surface.
void require_solid(TriangleMesh& mesh, std::vector<std::string>& notes) {
    if (mesh.triangles.empty()) throw Error("thickness: the mesh has no triangles");
    const MeshDiagnostics d = diagnose_mesh(mesh);
    const std::string name = mesh.name.empty() ? "the mesh" : mesh.name;
    if (!d.closed) {
        std::ostringstream m;
        m << "thickness: " << name << " is not a closed surface (" << d.boundary_edges << " boundary edges in " << d.holes
          << " holes, " << d.non_manifold_edges << " non-manifold edges): wall thickness needs a closed, outward-oriented "
          << "solid (close the holes first, e.g. MeshLab's 'Close Holes'; `voxray info` lists what is wrong)";
        throw Error(m.str());
    }
    if (d.misoriented_edges > 0)
        throw Error("thickness: " + name + " has " + std::to_string(d.misoriented_edges) +
                    " misoriented edges: its triangles are not wound consistently, so inside and outside are not "
                    "defined (re-orient the faces coherently, e.g. MeshLab's 'Re-Orient all faces coherently')");
}

// Every connected piece of a solid must face out of the material; a hollow part's inner wall
// wound like an outer one (or a whole mesh inside out) faces in. Told by ray parity: a point a
// hair in front of a piece's largest triangle lies outside the solid exactly when a ray from it
// crosses the surface an even number of times. Winding does not enter the BVH (normals come
// from the triangles at each hit), so the pieces are turned in place under the built BVH.
void turn_inward_pieces(TriangleMesh& mesh, const MeshBvh& bvh, std::vector<std::string>& notes) {
    const size_t nt = mesh.triangles.size();
    UnionFind uf(mesh.positions.size());
    for (const Triangle& t : mesh.triangles) uf.unite(t.x, t.y), uf.unite(t.x, t.z);
    std::vector<int64_t> largest(mesh.positions.size(), -1);
    std::vector<double> largest_area(mesh.positions.size(), -1.0);
    for (size_t t = 0; t < nt; ++t) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        const uint32_t root = uf.find(tri.x);
        if (area > largest_area[root]) largest_area[root] = area, largest[root] = int64_t(t);
    }
    std::vector<uint8_t> inward(mesh.positions.size(), 0);
    size_t pieces = 0, turned = 0, turned_triangles = 0;
    std::vector<MeshHit> hits;
    for (size_t root = 0; root < largest.size(); ++root) {
        if (largest[root] < 0 || !(largest_area[root] > 0)) continue;
        ++pieces;
        const Triangle& tri = mesh.triangles[size_t(largest[root])];
        const Vec3d a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
        const Vec3d n = glm::normalize(glm::cross(b - a, c - a));
        const Vec3d x = (a + b + c) / 3.0 + 1e-3 * std::sqrt(largest_area[root]) * n;
        Ray ray;
        ray.origin = Vec3f(x);
        ray.dir = Vec3f(n);
        bvh.all_hits(ray, 0.f, kInfinity, hits);
        if (hits.size() % 2 == 1) inward[root] = 1, ++turned;
    }
    if (turned == 0) return;
    for (Triangle& t : mesh.triangles)
        if (inward[uf.find(t.x)]) std::swap(t.y, t.z), ++turned_triangles;
    const std::string name = mesh.name.empty() ? "the mesh" : mesh.name;
    notes.push_back(name + ": " + std::to_string(turned) + " of " + std::to_string(pieces) + " connected piece" +
                    (pieces == 1 ? "" : "s") + " (" + std::to_string(turned_triangles) +
                    " triangles) faced into the material, inside out (e.g. a hollow part's inner wall wound like an outer "
                    "one); measured with their triangles turned outward");
}

std::shared_ptr<const TriangleMesh> borrowed(const TriangleMesh& m) {
    return std::shared_ptr<const TriangleMesh>(std::shared_ptr<void>(), &m);
}

// Both methods at every point, in parallel.
void measure(ThicknessResult& r, const WallProbe& probe, const ThicknessOptions& o) {
    const bool ray_wanted = o.both_methods || o.method == ThicknessMethod::ray;
    const bool sphere_wanted = o.both_methods || o.method == ThicknessMethod::sphere;
    const size_t n = r.points.size();
    r.ray.assign(n, kNaN);
    r.sphere.assign(n, kNaN);
    r.ray_exit.assign(n, Vec3f(0.f));
    std::vector<uint8_t> edge(n, 0), own_side(n, 0);
    std::vector<uint16_t> shrinks(n, 0);
    Progress progress("thickness", n, "points", o.quiet);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 256), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
            const ThicknessPoint& p = r.points[i];
            const RayThickness ray = ray_thickness(probe, p.point, p.normal);
            if (!std::isfinite(ray.thickness)) continue;
            if (ray_wanted) r.ray[i] = ray.thickness;
            r.ray_exit[i] = Vec3f(ray.exit);
            if (!sphere_wanted) continue;
            const SphereThickness s = sphere_thickness(probe, p.point, p.normal, 0.5 * ray.thickness, ray.exit);
            r.sphere[i] = s.thickness;
            edge[i] = s.edge_stop;
            own_side[i] = s.own_side_stop;
            shrinks[i] = uint16_t(s.shrinks);
        }
        progress.advance(range.size());
    });
    progress.finish();
    r.edge_stops = size_t(std::count(edge.begin(), edge.end(), uint8_t(1)));
    r.own_side_stops = size_t(std::count(own_side.begin(), own_side.end(), uint8_t(1)));
    double total = 0;
    for (uint16_t s : shrinks) total += s;
    r.mean_shrinks = n ? total / double(n) : 0.0;
}

// Statistics, per-vertex values, the minimum, the regions and the verdict.
void summarise(ThicknessResult& r, const ThicknessOptions& o) {
    auto t0 = std::chrono::steady_clock::now();
    r.ray_stats = thickness_stats(r.points, r.ray, o.min_wall_mm);
    r.sphere_stats = thickness_stats(r.points, r.sphere, o.min_wall_mm);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    r.vertex_ray.assign(r.surface.positions.size(), nan);
    r.vertex_sphere.assign(r.surface.positions.size(), nan);
    // A sharp vertex has a point per group of its triangles: its value is the smallest.
    auto keep_min = [](float& slot, double v) {
        if (std::isfinite(v) && !(slot <= float(v))) slot = float(v);
    };
    for (size_t i = 0; i < r.points.size(); ++i)
        if (r.points[i].vertex >= 0) {
            keep_min(r.vertex_ray[size_t(r.points[i].vertex)], r.ray[i]);
            keep_min(r.vertex_sphere[size_t(r.points[i].vertex)], r.sphere[i]);
        }
    const std::vector<double>& v = r.chosen(o.method);
    std::tie(r.min_mm, r.min_at) = thickness_minimum(r, v);
    r.seconds.statistics = seconds_since(t0);
    const ThicknessStats& s = r.chosen_stats(o.method);
    if (s.points > s.with_data) {
        std::ostringstream m;
        m << (s.points - s.with_data) << " of " << s.points << " face points (" << s.no_data_area_mm2
          << " mm²) have no far side"
          << (r.source_kind == "volume" ? " inside the grid (the ray left it, or no crossing of the field)"
                                        : " (within rounding of an edge)")
          << "; left out of the statistics";
        r.notes.push_back(m.str());
    }
    if (r.edge_stops > 0) {
        std::ostringstream m;
        m << "sphere method: " << r.edge_stops << " of " << r.points.size() << " balls stopped shrinking at a wall meeting "
          << "the point's at more than " << o.max_opening_deg << "° (an edge of the part, not the far side of a wall): "
          << "there the thickness is the last ball's (--max-opening sets the angle)";
        r.notes.push_back(m.str());
    }
    if (o.min_wall_mm) {
        t0 = std::chrono::steady_clock::now();
        r.regions = thin_regions(r.surface, r.points, v, *o.min_wall_mm, o.max_regions, &r.total_regions);
        r.seconds.regions = seconds_since(t0);
        if (s.with_data == 0) throw Error("thickness: no point of the surface could be measured");
        r.pass = !(r.min_mm < *o.min_wall_mm);
    }
}

}  // namespace

const char* thickness_method_name(ThicknessMethod m) { return m == ThicknessMethod::ray ? "ray" : "sphere"; }

bool parse_thickness_method(const std::string& name, ThicknessMethod& out) {
    if (name == "ray") out = ThicknessMethod::ray;
    else if (name == "sphere") out = ThicknessMethod::sphere;
    else return false;
    return true;
}

ThicknessResult run_thickness(const TriangleMesh& mesh, const ThicknessOptions& o) {
    ThicknessResult r;
    r.source_kind = "mesh";
    r.surface = mesh;
    require_solid(r.surface, r.notes);
    r.area_mm2 = surface_area(r.surface);
    if (!(r.area_mm2 > 0)) throw Error("thickness: the mesh has no area");
    auto t0 = std::chrono::steady_clock::now();
    const MeshBvh bvh(borrowed(r.surface), BvhQuality::medium);
    turn_inward_pieces(r.surface, bvh, r.notes);
    r.seconds.bvh = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    r.samples_per_mm2 = o.samples_per_mm2 > 0 ? o.samples_per_mm2 : 200000.0 / r.area_mm2;
    r.points = thickness_points(r.surface, r.samples_per_mm2, o.seed);
    r.seconds.points = seconds_since(t0);
    const double diagonal = glm::length(Vec3d(r.surface.bounds().extent()));
    WallProbe probe;
    probe.surface = &bvh;
    probe.search_mm = 2.0 * diagonal;
    probe.epsilon_mm = 1e-9 * diagonal;  // self hits are told apart by facing, not by distance
    probe.max_opening_deg = o.max_opening_deg;
    t0 = std::chrono::steady_clock::now();
    measure(r, probe, o);
    r.seconds.measure = seconds_since(t0);
    summarise(r, o);
    return r;
}

ThicknessResult run_thickness(const Volume& volume_in, const ThicknessOptions& o) {
    if (volume_in.voxel_count() == 0) throw Error("thickness: the volume is empty (no voxels)");
    const Vec3i dims = volume_in.dims();
    if (dims.x < 2 || dims.y < 2 || dims.z < 2)
        throw Error("thickness: the volume must have at least 2 samples on every axis, got " + std::to_string(dims.x) +
                    "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z));
    ThicknessResult r;
    r.source_kind = "volume";
    r.voxel_mm = volume_in.geometry().min_spacing();
    auto t0 = std::chrono::steady_clock::now();
    const IsoThreshold t = given_or_auto_iso(o.iso, volume_in);
    r.iso = t.iso;
    r.iso_how = t.how;
    // Material below the iso value (a cavity, a dark material): the field read negated
    // (IsoField and the extraction's material_below), so the normals and the ray's inside keep
    // one convention without a negated copy of the volume.
    const bool below = !o.material_above;
    const IsoField field(volume_in, o.sampling, float(r.iso), below);
    IsosurfaceOptions io;
    io.iso = float(r.iso);
    io.sampling = o.sampling;
    io.material_below = below;
    io.quiet = o.quiet;
    r.surface = extract_isosurface(volume_in, io, &r.iso_stats);
    r.seconds.iso = seconds_since(t0);
    if (r.surface.triangles.empty() || r.iso_stats.cap_vertices >= r.iso_stats.vertices)
        throw Error("thickness: the volume has no iso-surface at " + std::to_string(r.iso) + " (value range " +
                    std::to_string(volume_in.min_value()) + " .. " + std::to_string(volume_in.max_value()) + ")");
    t0 = std::chrono::steady_clock::now();
    const MeshBvh bvh(borrowed(r.surface), BvhQuality::medium);
    r.seconds.bvh = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    r.samples_per_mm2 = o.samples_per_mm2 > 0 ? o.samples_per_mm2 : 1.0 / (r.voxel_mm * r.voxel_mm);
    r.points = thickness_points(r.surface, r.samples_per_mm2, o.seed, &field);
    // The area measured: the triangles inside the grid (the caps closing the surface at the
    // grid's boundary are not the scan's surface).
    for (const Triangle& t : r.surface.triangles) {
        const Vec3d a(r.surface.positions[t.x]), b(r.surface.positions[t.y]), c(r.surface.positions[t.z]);
        if (field.inside_grid((a + b + c) / 3.0)) r.area_mm2 += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    r.seconds.points = seconds_since(t0);
    if (r.iso_stats.cap_vertices > 0)
        r.notes.push_back("the iso-surface leaves the grid; it is closed there by caps half a voxel beyond the outermost "
                          "samples, which are not measured, and walls cut by the grid's boundary have no far side there");
    WallProbe probe;
    probe.surface = &bvh;
    probe.field = &field;
    probe.search_mm = 2.0 * glm::length(Vec3d(r.surface.bounds().extent()));
    probe.epsilon_mm = 1e-3 * r.voxel_mm;
    probe.max_opening_deg = o.max_opening_deg;
    t0 = std::chrono::steady_clock::now();
    measure(r, probe, o);
    r.seconds.measure = seconds_since(t0);
    summarise(r, o);
    return r;
}

}  // namespace voxray
