// run_porosity: the steps of docs/porosity.md in order, timed.
#include "voxray/analysis/porosity/porosity.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <tbb/parallel_for.h>

#include "voxray/core/seconds_since.h"
#include "voxray/analysis/compare/iso_threshold.h"
#include "voxray/analysis/porosity/phase_labels.h"
#include "voxray/analysis/porosity/phase_measures.h"
#include "voxray/analysis/porosity/pore_surface.h"
#include "voxray/core/error.h"
#include "voxray/core/progress.h"

namespace voxray {

namespace {

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

struct PhaseOutcome {
    std::vector<PoreMeasure> kept;
    size_t small = 0, open = 0;
    double small_volume_mm3 = 0, enclosed_volume_mm3 = 0, open_volume_mm3 = 0;
};

// Measures the enclosed components of one phase, keeps those of at least min_volume_mm3.
PhaseOutcome measure_phase(const Volume& volume, const PhaseLabels& labels, const PorosityOptions& o, double min_volume_mm3,
                           const OuterSurface* outer, double& measure_s, double& surface_s) {
    PhaseOutcome out;
    const GridGeometry& g = volume.geometry();
    const double voxel_mm3 = std::abs(glm::determinant(g.world_from_index_linear()));
    auto t0 = std::chrono::steady_clock::now();
    PhaseMeasureOptions mo;
    mo.reconstruction = o.reconstruction;
    mo.subsamples = o.subsamples;
    mo.quiet = o.quiet;
    const std::vector<ComponentMoments> moments = measure_components(volume, labels, mo);
    measure_s += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    std::vector<uint32_t> kept;
    for (uint32_t c = 0; c < labels.components(); ++c) {
        const double v = moments[c].volume * voxel_mm3;
        if (labels.touches_boundary[c]) {
            ++out.open;
            out.open_volume_mm3 += v;
            continue;
        }
        out.enclosed_volume_mm3 += v;
        if (v < min_volume_mm3 || v <= 0) {
            ++out.small;
            out.small_volume_mm3 += v;
        } else {
            kept.push_back(c);
        }
    }
    out.kept.resize(kept.size());
    SamplingDesc sampling;
    sampling.reconstruction = o.reconstruction;
    Progress progress(labels.phase == Phase::below ? "porosity: pores" : "porosity: inclusions", kept.size(), "regions", o.quiet);
    tbb::parallel_for(size_t(0), kept.size(), [&](size_t n) {
        const uint32_t c = kept[n];
        PoreMeasure& p = out.kept[n];
        p.volume_mm3 = moments[c].volume * voxel_mm3;
        p.voxels = labels.voxels[c];
        p.equivalent_diameter_mm = std::cbrt(6.0 * p.volume_mm3 / M_PI);
        p.surface_area_mm2 = component_surface_area(volume, labels, c, sampling);
        p.sphericity = p.surface_area_mm2 > 0 ? std::cbrt(M_PI) * std::pow(6.0 * p.volume_mm3, 2.0 / 3.0) / p.surface_area_mm2 : 0.0;
        p.centroid_index = moments[c].centroid();
        p.centroid = g.world_from_index(p.centroid_index);
        p.distance_to_surface_mm = outer ? outer->distance(p.centroid) : std::numeric_limits<double>::infinity();
        p.lo = labels.lo[c], p.hi = labels.hi[c];
        p.component = c;
        progress.advance();
    });
    progress.finish();
    // Largest first; ties (equal volumes) by position in scan order, so the order is stable.
    std::stable_sort(out.kept.begin(), out.kept.end(), [](const PoreMeasure& a, const PoreMeasure& b) { return a.volume_mm3 > b.volume_mm3; });
    for (size_t n = 0; n < out.kept.size(); ++n) out.kept[n].id = int(n + 1);
    surface_s += seconds_since(t0);
    return out;
}

}  // namespace

PorosityResult run_porosity(const Volume& volume, const PorosityOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    if (o.min_volume_mm3 && !(*o.min_volume_mm3 >= 0)) throw Error("porosity: the minimum volume must be >= 0 mm^3");
    if (!(o.min_voxels >= 0)) throw Error("porosity: the minimum size must be >= 0 voxels");
    if (o.max_porosity && !(*o.max_porosity >= 0 && *o.max_porosity <= 1)) throw Error("porosity: --max-porosity must be in [0, 1]");
    const Vec3i d = volume.dims();
    if (d.x < 3 || d.y < 3 || d.z < 3) throw Error("porosity: the volume must be at least 3 voxels along every axis");
    if (!(volume.max_value() > volume.min_value()))
        throw Error("porosity: the volume is constant (" + num(volume.min_value()) + "): no material to tell from voids");
    PorosityResult r;
    const GridGeometry& g = volume.geometry();
    r.voxel_volume_mm3 = std::abs(glm::determinant(g.world_from_index_linear()));
    r.min_volume_mm3 = o.min_volume_mm3 ? *o.min_volume_mm3 : o.min_voxels * r.voxel_volume_mm3;
    r.reconstruction = name_of(o.reconstruction);

    auto t0 = std::chrono::steady_clock::now();
    const IsoThreshold t = given_or_auto_iso(o.iso, volume);
    r.iso = t.iso;
    r.iso_how = t.how;
    if (!(r.iso >= volume.min_value() && r.iso < volume.max_value()))
        throw Error("porosity: the iso value " + num(r.iso) + " lies outside the volume's values (" + num(volume.min_value()) +
                    " .. " + num(volume.max_value()) + "): nothing is material or everything is");
    if (o.inclusion_threshold) {
        if (!(*o.inclusion_threshold > r.iso))
            throw Error("porosity: the inclusion threshold " + num(*o.inclusion_threshold) + " must lie above the iso value " + num(r.iso));
        r.inclusion_threshold = o.inclusion_threshold;
    }
    r.seconds.iso = seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    auto voids_ptr = std::make_shared<const PhaseLabels>(label_phase(volume, float(r.iso), Phase::below));
    const PhaseLabels& voids = *voids_ptr;
    r.void_labels = voids_ptr;
    r.seconds.labels = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const OuterSurface outer(volume, voids);
    r.seconds.surfaces += seconds_since(t0);
    r.outer_surface_points = double(outer.points());
    const PhaseOutcome pv = measure_phase(volume, voids, o, r.min_volume_mm3, &outer, r.seconds.measures, r.seconds.surfaces);
    r.pores = pv.kept;
    r.small_voids = pv.small;
    r.small_void_volume_mm3 = pv.small_volume_mm3;
    r.open_voids = pv.open;
    r.grid_volume_mm3 = double(d.x - 1) * double(d.y - 1) * double(d.z - 1) * r.voxel_volume_mm3;
    r.outside_volume_mm3 = pv.open_volume_mm3;
    r.part_volume_mm3 = r.grid_volume_mm3 - r.outside_volume_mm3;
    r.material_volume_mm3 = r.part_volume_mm3 - pv.enclosed_volume_mm3;
    if (!(r.part_volume_mm3 > 0.5 * r.voxel_volume_mm3))
        throw Error("porosity: no part at iso " + num(r.iso) + ": every void reaches the grid's faces");
    for (const PoreMeasure& p : r.pores) r.pore_volume_mm3 += p.volume_mm3;
    r.porosity = r.pore_volume_mm3 / r.part_volume_mm3;
    if (pv.open == 0)
        r.notes.push_back("no void touches the grid's faces: the part fills the grid, so there is no outside and no "
                          "outer surface (distances to the surface are not available)");

    if (r.inclusion_threshold) {
        t0 = std::chrono::steady_clock::now();
        auto dense_ptr = std::make_shared<const PhaseLabels>(label_phase(volume, float(*r.inclusion_threshold), Phase::above));
        const PhaseLabels& dense = *dense_ptr;
        r.inclusion_labels = dense_ptr;
        r.seconds.labels += seconds_since(t0);
        const PhaseOutcome pi = measure_phase(volume, dense, o, r.min_volume_mm3, &outer, r.seconds.measures, r.seconds.surfaces);
        r.inclusions = pi.kept;
        r.small_inclusions = pi.small;
        r.open_inclusions = pi.open;
        for (const PoreMeasure& p : r.inclusions) r.inclusion_volume_mm3 += p.volume_mm3;
        if (pi.open)
            r.notes.push_back(std::to_string(pi.open) + " region(s) above the inclusion threshold touch the grid's faces and are "
                              "not counted as inclusions");
    }
    if (o.max_porosity) r.pass = r.porosity <= *o.max_porosity;
    r.seconds.total = seconds_since(start);
    return r;
}

}  // namespace voxray
