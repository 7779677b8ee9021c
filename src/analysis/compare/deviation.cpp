#include "voxray/analysis/compare/deviation.h"

#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "voxray/core/progress.h"

namespace voxray {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Material is value > iso: a point there lies inside.
bool inside_material(const IsoField& field, const Vec3d& p) { return field.value(p) > field.iso(); }

SampleDeviation no_data(NoData why) {
    SampleDeviation d;
    d.distance = kNaN;
    d.no_data = why;
    return d;
}

template <class F>
std::vector<SampleDeviation> for_each_sample(const std::vector<SurfaceSample>& samples, const char* label, bool quiet,
                                             F&& measure) {
    std::vector<SampleDeviation> out(samples.size());
    Progress progress(label, samples.size(), "samples", quiet);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, samples.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) out[i] = measure(samples[i]);
        progress.advance(r.size());
    });
    progress.finish();
    return out;
}

}  // namespace

const char* no_data_name(NoData r) {
    switch (r) {
        case NoData::outside_volume: return "outside the volume";
        case NoData::no_surface_in_range: return "no iso-surface within the search range";
        case NoData::none: break;
    }
    return "data";
}

std::vector<SampleDeviation> mesh_to_iso(const std::vector<SurfaceSample>& mesh_samples, const IsoField& field,
                                         const ClosestPointIndex& iso_mesh, const DeviationOptions& options) {
    const double h = field.geometry().min_spacing();  // "a voxel", for the Newton step limit
    return for_each_sample(mesh_samples, "mesh -> iso-surface", options.quiet, [&](const SurfaceSample& s) {
        const Vec3d p = s.point;
        if (!field.inside_grid(p)) return no_data(NoData::outside_volume);
        ClosestPoint c;
        if (!iso_mesh.closest_point(Vec3f(p), float(options.search_mm), c)) return no_data(NoData::no_surface_in_range);
        // The iso-mesh is piecewise flat between vertices on the true surface: move its closest
        // point onto the field's surface, then take the distance to the tangent plane there (the
        // normal distance for a locally flat surface, to second order in the lateral offset).
        Vec3d q(c.point);
        double distance = glm::length(p - q);
        if (auto on = field.project(q, h)) {
            q = *on;
            const Vec3d g = field.gradient(q);
            const double gl = glm::length(g);
            distance = gl > 0.0 ? std::abs(glm::dot(p - q, g / gl)) : glm::length(p - q);
        }
        SampleDeviation d;
        d.distance = float(inside_material(field, p) ? -distance : distance);
        d.closest = Vec3f(q);
        d.closest_triangle = c.triangle;
        return d;
    });
}

std::vector<SampleDeviation> iso_to_mesh(const std::vector<SurfaceSample>& iso_samples, const IsoField& field,
                                         const ClosestPointIndex& mesh, const DeviationOptions& options) {
    return for_each_sample(iso_samples, "iso-surface -> mesh", options.quiet, [&](const SurfaceSample& s) {
        ClosestPoint c;
        if (!mesh.closest_point(Vec3f(s.point), float(options.search_mm), c)) return no_data(NoData::no_surface_in_range);
        const Vec3d q(c.point);
        // The mesh's deviation at q: excess when the mesh there lies outside the material.
        // Outside the grid the field is clamped; that side is air for a closed iso-surface.
        const bool inside = field.inside_grid(q) && inside_material(field, q);
        SampleDeviation d;
        d.distance = float(inside ? -double(c.distance) : double(c.distance));
        d.closest = c.point;
        d.closest_triangle = c.triangle;
        return d;
    });
}

}  // namespace voxray
