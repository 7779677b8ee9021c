// run_compare: the steps of docs/compare.md in order, timed.
#include "voxray/analysis/compare/compare.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>

#include <tbb/parallel_invoke.h>

#include "voxray/core/seconds_since.h"
#include "voxray/analysis/compare/global_alignment.h"
#include "voxray/analysis/compare/icp.h"
#include "voxray/analysis/compare/iso_threshold.h"
#include "voxray/analysis/compare/space_hints.h"
#include "voxray/analysis/iso_field.h"
#include "voxray/core/error.h"

namespace voxray {

namespace {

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

void transform_points(TriangleMesh& mesh, const Mat4d& m) {
    for (Vec3f& p : mesh.positions) p = Vec3f(Vec3d(m * glm::dvec4(Vec3d(p), 1.0)));
}

std::string vec_text(const Vec3d& v) {
    std::ostringstream s;
    s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
}

// The registration: pre-alignment (Alignment::global), then trimmed, optionally scaled ICP, and
// the check that the result is a fit at all. Moves r.mesh and composes r.alignment.
void align_mesh(CompareResult& r, const IsoField& field, const MeshBvh& iso_bvh, double h, const CompareOptions& o) {
    // Face points only (they stand for area), and only over the scan: beyond the grid the
    // iso-surface is its boundary cap, which would pull the fit.
    auto area_points = [&](const TriangleMesh& m, double per_mm2, uint64_t seed, std::vector<Vec3d>& pts, std::vector<double>& w) {
        for (const SurfaceSample& p : sample_surface(m, per_mm2, seed))
            if (p.weight_mm2 > 0 && field.inside_grid(p.point)) pts.push_back(p.point), w.push_back(p.weight_mm2);
    };
    CompareResult::Registration& reg = r.registration;
    reg.applied = true;
    reg.matched_mm = std::max(2.0 * h, 2.0 * o.tolerance_mm);
    std::ostringstream a;
    if (o.initial_transform) a << "initial transform given; ";
    if (o.align == Alignment::global) {
        // The whole mesh (not only the part over the grid: its pose is unknown), and the scan's
        // surface without the caps.
        std::vector<Vec3d> src, tgt;
        std::vector<double> sw, tw;
        // By count, not density: a mesh in other units (metres read as mm) is tiny or huge here.
        double mesh_area = 0;
        for (const Triangle& t : r.mesh.triangles)
            mesh_area += 0.5 * glm::length(glm::cross(Vec3d(r.mesh.positions[t.y]) - Vec3d(r.mesh.positions[t.x]),
                                                      Vec3d(r.mesh.positions[t.z]) - Vec3d(r.mesh.positions[t.x])));
        for (const SurfaceSample& p : sample_surface(r.mesh, mesh_area > 0 ? 20000.0 / mesh_area : 0.0, 5))
            if (p.weight_mm2 > 0) src.push_back(p.point), sw.push_back(p.weight_mm2);
        area_points(r.iso_surface, 0.25 / (h * h), 6, tgt, tw);
        GlobalAlignmentOptions go;
        go.scale = o.icp_scale;
        go.match_mm = reg.matched_mm;
        go.search_mm = std::max(20.0 * h, 0.25 * r.bbox_diagonal_mm);
        const GlobalAlignment g = align_global(src, sw, tgt, tw, iso_bvh, go);
        transform_points(r.mesh, g.transform);
        r.alignment = g.transform * r.alignment;
        reg.scale = std::cbrt(std::abs(glm::determinant(Mat3d(g.transform))));
        a << g.message << "; then ";
    }
    std::vector<Vec3d> source;
    std::vector<double> weights;
    area_points(r.mesh, 0.5 / (h * h), 3, source, weights);
    IcpOptions icp;
    icp.scale = o.icp_scale;
    icp.search_mm = std::max(20.0, 0.1 * r.bbox_diagonal_mm);
    icp.trim_fraction = o.icp_trim;
    icp.matched_mm = reg.matched_mm;
    // One independent residual per (3 voxels)^2 of surface: the spread of the fitted scale over
    // noisy scans (Registration.ScaleUncertaintyMatchesTheSpreadOverNoisyScans) is 1.7x what
    // (2 voxels)^2 gives.
    icp.correlation_weight = 9.0 * h * h;
    const IcpResult fit = align_icp(source, weights, iso_bvh, icp);
    transform_points(r.mesh, fit.transform);
    r.alignment = fit.transform * r.alignment;
    reg.scale *= fit.scale;
    reg.scale_sigma = reg.scale / fit.scale * fit.scale_sigma;
    reg.rms_mm = fit.rms_after_mm;
    reg.matched_fraction = fit.matched_fraction;  // of the mesh's part over the scan
    double over_grid = 0, total = 0;
    for (const SurfaceSample& p : sample_surface(r.mesh, 0.1 / (h * h), 7))
        total += p.weight_mm2, over_grid += field.inside_grid(p.point) ? p.weight_mm2 : 0.0;
    a << "point-to-plane ICP" << (o.icp_scale ? " with uniform scale" : "")
      << (o.icp_trim < 1.0 ? " trimmed to the closest " + std::to_string(int(std::lround(100 * o.icp_trim))) + "% of pairs" : "")
      << ": translation " << vec_text(fit.translation) << " mm, rotation " << vec_text(fit.rotation_deg) << " deg";
    if (o.icp_scale) a << ", scale " << reg.scale << " ± " << reg.scale_sigma;
    a << "; residual RMS " << fit.rms_before_mm << " -> " << fit.rms_after_mm << " mm over " << fit.pairs << " pairs, "
      << fit.iterations << " iterations" << (fit.converged ? "" : " (not converged: " + fit.message + ")") << "; "
      << std::lround(100 * reg.matched_fraction) << "% of the mesh within " << reg.matched_mm << " mm of the scan's surface";
    if (total > 0 && over_grid < 0.999 * total) a << " (of the " << std::lround(100 * over_grid / total) << "% of it over the scan)";
    r.alignment_text = a.str();
    // No fit: a collapsed or swollen scale, or too little of the mesh on the scan.
    // A true fit lays nearly all of the mesh near the scan's surface (its deviations are mostly
    // within tolerance, and matched_mm is twice that or two voxels); a wrong local minimum of
    // a box turned 90 degrees still matches ~55 %.
    const double need = 0.8 * o.icp_trim;
    if (fit.scale_at_bound) {
        reg.failure = fit.message;
    } else if (reg.matched_fraction < need) {
        std::ostringstream f;
        f << "only " << std::lround(100 * reg.matched_fraction) << "% of the mesh lies within " << reg.matched_mm
          << " mm of the scan's surface after the fit (at least " << std::lround(100 * need) << "% is needed)"
          << (o.align == Alignment::global ? ": the mesh is not of this object, or the scan holds more than it (give "
                                             "--initial-transform, or --icp-trim for a part)"
                                           : ": the start may lie beyond ICP's reach (try --align global)");
        reg.failure = f.str();
    }
    reg.ok = reg.failure.empty();
    if (!reg.ok) r.notes.push_back("registration failed: " + reg.failure + "; the verdict is FAIL");
}

}  // namespace

CompareResult run_compare(const Volume& volume, const TriangleMesh& mesh_in, const CompareOptions& o) {
    if (mesh_in.triangles.empty()) throw Error("compare: the mesh has no triangles");
    if (!(o.icp_trim > 0.0 && o.icp_trim <= 1.0)) throw Error("compare: the ICP trim fraction must be in (0, 1]");
    CompareResult r;
    r.mesh = mesh_in;
    if (o.initial_transform) {
        r.alignment = *o.initial_transform;
        transform_points(r.mesh, r.alignment);
        if (glm::determinant(Mat3d(r.alignment)) < 0)  // a mirror: keep the normals pointing out
            for (Triangle& t : r.mesh.triangles) std::swap(t.y, t.z);
    }
    const double h = volume.geometry().min_spacing();  // "a voxel"
    // The BVHs below are local to this function and borrow r's meshes rather than copy them.
    const auto borrowed = [](const TriangleMesh& m) { return std::shared_ptr<const TriangleMesh>(std::shared_ptr<void>(), &m); };
    // The mesh's side of the measurement (its samples and its closest-point index) needs nothing
    // from the scan while the mesh stays where it is: without alignment it is made alongside the
    // scan's side, whose polarity test, extraction and index have serial stretches. Phases that
    // run together are each timed on their own, so they add up to more than the wall time.
    r.samples_per_mm2 = o.samples_per_mm2 > 0 ? o.samples_per_mm2 : 1.0 / (h * h);
    std::optional<IsoField> field_holder;
    std::optional<ClosestPointIndex> iso_points, mesh_points;
    double iso_sampling_s = 0, iso_index_s = 0, mesh_sampling_s = 0, mesh_index_s = 0;
    auto mesh_side = [&] {
        auto t0 = std::chrono::steady_clock::now();
        r.mesh_samples = sample_surface(r.mesh, r.samples_per_mm2, 1);
        mesh_sampling_s = seconds_since(t0);
        t0 = std::chrono::steady_clock::now();
        mesh_points.emplace(borrowed(r.mesh));
        mesh_index_s = seconds_since(t0);
    };
    auto scan_side = [&] {
        auto t0 = std::chrono::steady_clock::now();
        // In an unknown pose the mesh's vertices say nothing about which peaks it lies between.
        const bool hint = !o.iso && o.align != Alignment::global;
        const IsoThreshold t = given_or_auto_iso(o.iso, volume, hint ? values_at(volume, r.mesh) : std::vector<float>{});
        r.iso = t.iso;
        r.iso_how = t.how;
        // The material's side; in an unknown pose the mesh cannot tell yet (the grid's border does),
        // so a detected side is checked again once the mesh is aligned.
        r.polarity = material_polarity(volume, r.mesh, r.iso, o.material);
        field_holder.emplace(volume, o.sampling, float(r.iso), r.polarity.material_below);
        IsosurfaceOptions io;
        io.iso = float(r.iso);
        io.sampling = o.sampling;
        io.material_below = r.polarity.material_below;
        io.quiet = o.quiet;
        // Closed at the grid boundary so the overlap and signs are well defined; the caps are not
        // the scan's surface, so iso samples on them are left out below.
        r.iso_surface = extract_isosurface(volume, io, &r.iso_stats);
        r.seconds.iso = seconds_since(t0);
        if (r.iso_surface.triangles.empty())
            throw Error("compare: the volume has no iso-surface at " + std::to_string(r.iso) + " (value range " +
                        std::to_string(volume.min_value()) + " .. " + std::to_string(volume.max_value()) + ")");
        const Bounds3f ib = r.iso_surface.bounds();
        r.bbox_diagonal_mm = glm::length(Vec3d(ib.extent()));
        if (o.align != Alignment::global)  // a pose that is unknown anyway needs no hint about it
            for (const SpaceHint& hint : space_hints(r.mesh.bounds(), ib))
                r.notes.push_back(hint.message);  // the message names the flag that fixes it

        if (o.align != Alignment::none) {
            t0 = std::chrono::steady_clock::now();
            const MeshBvh iso_bvh(borrowed(r.iso_surface), BvhQuality::medium);  // ICP reads its mesh too
            r.seconds.bvh = seconds_since(t0);
            t0 = std::chrono::steady_clock::now();
            align_mesh(r, *field_holder, iso_bvh, h, o);
            r.seconds.align = seconds_since(t0);
            if (r.polarity.detected) {
                const Polarity again = material_polarity(volume, r.mesh, r.iso, MaterialSide::detect);
                if (again.material_below != r.polarity.material_below) {
                    // The aligned mesh tells the other side: the iso-surface turns round, the field's sign too.
                    r.polarity = again;
                    field_holder.emplace(volume, o.sampling, float(r.iso), r.polarity.material_below);
                    for (Triangle& t : r.iso_surface.triangles) std::swap(t.y, t.z);
                } else if (again.votes_above + again.votes_below > r.polarity.votes_above + r.polarity.votes_below) {
                    r.polarity = again;  // the same side, on better evidence
                }
            }
        }
        if (r.polarity.material_below)
            r.notes.push_back(std::string("the material lies below the iso value (") + r.polarity.how +
                              "): the field is read negated, so excess and missing keep their meaning");
        else if (!r.polarity.detected && r.polarity.how.find("; but") != std::string::npos)
            r.notes.push_back("material " + r.polarity.how);
        t0 = std::chrono::steady_clock::now();
        r.iso_samples = sample_surface(r.iso_surface, r.samples_per_mm2, 2);
        // Iso samples on the boundary caps stand for no surface of the scan (removed in place: a
        // copy of a million samples cost more than the test).
        std::erase_if(r.iso_samples, [&](const SurfaceSample& s) { return !field_holder->inside_grid(s.point); });
        iso_sampling_s = seconds_since(t0);
        t0 = std::chrono::steady_clock::now();
        iso_points.emplace(borrowed(r.iso_surface));
        iso_index_s = seconds_since(t0);
    };
    if (o.align == Alignment::none) {
        // Each side's error is kept and rethrown once both are done: an exception leaving a
        // parallel_invoke cancels its task group, and the other side's own parallel loops with
        // it, which then return with their work half done (a crash, seen under load, when the
        // scan side refused an iso value while the mesh side was sampling).
        std::exception_ptr scan_error, mesh_error;
        tbb::parallel_invoke(
            [&] {
                try {
                    scan_side();
                } catch (...) {
                    scan_error = std::current_exception();
                }
            },
            [&] {
                try {
                    mesh_side();
                } catch (...) {
                    mesh_error = std::current_exception();
                }
            });
        if (scan_error) std::rethrow_exception(scan_error);
        if (mesh_error) std::rethrow_exception(mesh_error);
    } else {
        scan_side();  // moves the mesh
        mesh_side();
    }
    r.seconds.sampling = iso_sampling_s + mesh_sampling_s;
    r.seconds.bvh += iso_index_s + mesh_index_s;
    const IsoField& field = *field_holder;

    DeviationOptions dopt;
    dopt.search_mm = o.search_mm > 0 ? o.search_mm : 10.0 * h;
    dopt.quiet = o.quiet;
    auto t0 = std::chrono::steady_clock::now();
    r.mesh_to_iso = mesh_to_iso(r.mesh_samples, field, *iso_points, dopt);
    r.seconds.mesh_to_iso = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    r.iso_to_mesh = iso_to_mesh(r.iso_samples, field, *mesh_points, dopt);
    r.seconds.iso_to_mesh = seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    // The two directions at once: each is a serial pass over its samples and a sort.
    tbb::parallel_invoke(
        [&] {
            r.mesh_stats = deviation_stats(r.mesh_samples, r.mesh_to_iso, o.tolerance_mm);
            r.vertex_deviation.assign(r.mesh.positions.size(), std::numeric_limits<float>::quiet_NaN());
            for (size_t i = 0; i < r.mesh_samples.size(); ++i)
                if (r.mesh_samples[i].vertex >= 0) r.vertex_deviation[size_t(r.mesh_samples[i].vertex)] = r.mesh_to_iso[i].distance;
        },
        [&] { r.iso_stats_dev = deviation_stats(r.iso_samples, r.iso_to_mesh, o.tolerance_mm); });
    r.hausdorff_mm = std::max(r.mesh_stats.hausdorff, r.iso_stats_dev.hausdorff);
    r.seconds.statistics = seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    r.regions = deviation_regions(r.mesh, r.vertex_deviation, o.tolerance_mm);
    r.seconds.regions = seconds_since(t0);
    if (o.overlap) {
        t0 = std::chrono::steady_clock::now();
        const MeshBvh mesh_bvh(borrowed(r.mesh), BvhQuality::medium);  // ray parity: triangles, not clusters
        r.overlap = volume_overlap(volume, r.iso, mesh_bvh, r.polarity.material_below);
        r.seconds.overlap = seconds_since(t0);
    }

    const double w1 = within_with_no_data(r.mesh_stats), w2 = within_with_no_data(r.iso_stats_dev);
    r.pass = w1 >= o.pass_fraction && w2 >= o.pass_fraction && r.registration.ok;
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
