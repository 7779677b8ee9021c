// run_compare: the steps of docs/compare.md in order, timed.
#include "voxray/analysis/compare/compare.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "voxray/analysis/compare/icp.h"
#include "voxray/analysis/compare/iso_threshold.h"
#include "voxray/analysis/compare/space_hints.h"
#include "voxray/analysis/iso_field.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The field at the mesh's vertices that lie in the grid (for --iso auto's choice of peaks).
std::vector<float> values_at(const Volume& volume, const TriangleMesh& mesh) {
    const IsoField field(volume, SamplingDesc{}, 0.f);
    std::vector<float> out;
    const size_t step = std::max<size_t>(1, mesh.positions.size() / 20000);
    for (size_t i = 0; i < mesh.positions.size(); i += step)
        if (field.inside_grid(Vec3d(mesh.positions[i]))) out.push_back(field.value(Vec3d(mesh.positions[i])));
    return out;
}

// Area fraction within tolerance, counting no-data area as outside it.
double within_with_no_data(const DeviationStats& s) {
    const double total = s.area_mm2 + s.no_data_area_mm2;
    return total > 0 ? s.within_tolerance * s.area_mm2 / total : 0.0;
}

}  // namespace

CompareResult run_compare(const Volume& volume, const TriangleMesh& mesh_in, const CompareOptions& o) {
    if (mesh_in.triangles.empty()) throw Error("compare: the mesh has no triangles");
    CompareResult r;
    r.mesh = mesh_in;
    const double h = volume.geometry().min_spacing();  // "a voxel"
    // The BVHs below are local to this function and borrow r's meshes rather than copy them.
    const auto borrowed = [](const TriangleMesh& m) { return std::shared_ptr<const TriangleMesh>(std::shared_ptr<void>(), &m); };
    auto t0 = std::chrono::steady_clock::now();
    if (o.iso) {
        r.iso = *o.iso;
        r.iso_how = "given (--iso)";
    } else {
        const IsoThreshold t = auto_iso_threshold(volume, values_at(volume, r.mesh));
        r.iso = t.iso;
        r.iso_how = t.how;
    }
    const IsoField field(volume, o.sampling, float(r.iso));
    IsosurfaceOptions io;
    io.iso = float(r.iso);
    io.sampling = o.sampling;
    io.quiet = o.quiet;
    // Closed at the grid boundary so the overlap and signs are well defined; the caps are not
    // the scan's surface, so iso samples on them are left out below.
    r.iso_surface = extract_isosurface(volume, io, &r.iso_stats);
    r.seconds.iso = since(t0);
    if (r.iso_surface.triangles.empty())
        throw Error("compare: the volume has no iso-surface at " + std::to_string(r.iso) + " (value range " +
                    std::to_string(volume.min_value()) + " .. " + std::to_string(volume.max_value()) + ")");
    const Bounds3f ib = r.iso_surface.bounds();
    r.bbox_diagonal_mm = glm::length(Vec3d(ib.extent()));
    for (const SpaceHint& h : space_hints(r.mesh.bounds(), ib))
        r.notes.push_back(h.message);  // the message names the flag that fixes it

    t0 = std::chrono::steady_clock::now();
    const MeshBvh iso_bvh(borrowed(r.iso_surface), BvhQuality::medium);
    r.seconds.bvh = since(t0);
    if (o.align_icp) {
        // Rigid (optionally scaled) best fit of the mesh onto the iso-surface before measuring.
        t0 = std::chrono::steady_clock::now();
        const std::vector<SurfaceSample> pts = sample_surface(r.mesh, 0.5 / (h * h), 3);
        std::vector<Vec3d> source;
        std::vector<double> weights;
        // Only points over the scan: beyond the grid the iso-surface is its boundary cap, which
        // would pull the fit.
        for (const SurfaceSample& p : pts)
            if (field.inside_grid(p.point)) source.push_back(p.point), weights.push_back(p.weight_mm2);
        IcpOptions icp;
        icp.scale = o.icp_scale;
        icp.search_mm = std::max(20.0, 0.1 * r.bbox_diagonal_mm);
        const IcpResult fit = align_icp(source, weights, iso_bvh, icp);
        r.alignment = fit.transform;
        for (Vec3f& p : r.mesh.positions) p = Vec3f(Vec3d(fit.transform * glm::dvec4(Vec3d(p), 1.0)));
        std::ostringstream a;
        a << "point-to-plane ICP" << (o.icp_scale ? " with uniform scale" : "") << ": translation (" << fit.translation.x
          << ", " << fit.translation.y << ", " << fit.translation.z << ") mm, rotation (" << fit.rotation_deg.x << ", "
          << fit.rotation_deg.y << ", " << fit.rotation_deg.z << ") deg";
        if (o.icp_scale) a << ", scale " << fit.scale;
        a << "; residual RMS " << fit.rms_before_mm << " -> " << fit.rms_after_mm << " mm over " << fit.pairs
          << " pairs, " << fit.iterations << " iterations" << (fit.converged ? "" : " (not converged: " + fit.message + ")");
        r.alignment_text = a.str();
        r.seconds.align = since(t0);
    }

    t0 = std::chrono::steady_clock::now();
    r.samples_per_mm2 = o.samples_per_mm2 > 0 ? o.samples_per_mm2 : 1.0 / (h * h);
    r.mesh_samples = sample_surface(r.mesh, r.samples_per_mm2, 1);
    r.iso_samples = sample_surface(r.iso_surface, r.samples_per_mm2, 2);
    // Iso samples on the boundary caps stand for no surface of the scan.
    std::vector<SurfaceSample> on_scan;
    on_scan.reserve(r.iso_samples.size());
    for (const SurfaceSample& s : r.iso_samples)
        if (field.inside_grid(s.point)) on_scan.push_back(s);
    r.iso_samples.swap(on_scan);
    r.seconds.sampling = since(t0);

    DeviationOptions dopt;
    dopt.search_mm = o.search_mm > 0 ? o.search_mm : 10.0 * h;
    dopt.quiet = o.quiet;
    t0 = std::chrono::steady_clock::now();
    const MeshBvh mesh_bvh(borrowed(r.mesh), BvhQuality::medium);
    r.seconds.bvh += since(t0);

    t0 = std::chrono::steady_clock::now();
    r.mesh_to_iso = mesh_to_iso(r.mesh_samples, field, iso_bvh, dopt);
    r.seconds.mesh_to_iso = since(t0);
    t0 = std::chrono::steady_clock::now();
    r.iso_to_mesh = iso_to_mesh(r.iso_samples, field, mesh_bvh, dopt);
    r.seconds.iso_to_mesh = since(t0);

    t0 = std::chrono::steady_clock::now();
    r.mesh_stats = deviation_stats(r.mesh_samples, r.mesh_to_iso, o.tolerance_mm);
    r.iso_stats_dev = deviation_stats(r.iso_samples, r.iso_to_mesh, o.tolerance_mm);
    r.hausdorff_mm = std::max(r.mesh_stats.hausdorff, r.iso_stats_dev.hausdorff);
    r.vertex_deviation.assign(r.mesh.positions.size(), std::numeric_limits<float>::quiet_NaN());
    for (size_t i = 0; i < r.mesh_samples.size(); ++i)
        if (r.mesh_samples[i].vertex >= 0) r.vertex_deviation[size_t(r.mesh_samples[i].vertex)] = r.mesh_to_iso[i].distance;
    r.seconds.statistics = since(t0);

    t0 = std::chrono::steady_clock::now();
    r.regions = deviation_regions(r.mesh, r.vertex_deviation, o.tolerance_mm);
    r.seconds.regions = since(t0);
    if (o.overlap) {
        t0 = std::chrono::steady_clock::now();
        r.overlap = volume_overlap(volume, r.iso, mesh_bvh);
        r.seconds.overlap = since(t0);
    }

    const double w1 = within_with_no_data(r.mesh_stats), w2 = within_with_no_data(r.iso_stats_dev);
    r.pass = w1 >= o.pass_fraction && w2 >= o.pass_fraction;
    auto no_data_note = [&](const char* dir, const DeviationStats& s) {
        if (s.outside_volume + s.no_surface == 0) return;
        std::ostringstream n;
        n << dir << ": " << (s.outside_volume + s.no_surface) << " of " << s.samples << " samples have no data ("
          << s.outside_volume << " outside the volume, " << s.no_surface << " with no surface within " << dopt.search_mm
          << " mm), " << s.no_data_area_mm2 << " mm²; counted as out of tolerance in the verdict";
        r.notes.push_back(n.str());
    };
    no_data_note("mesh → iso-surface", r.mesh_stats);
    no_data_note("iso-surface → mesh", r.iso_stats_dev);
    return r;
}

}  // namespace voxray
