// Residue and gouges of a cut stock against the part: see voxray/mill/verify/verify.h.
#include "voxray/mill/verify/verify.h"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "voxray/analysis/isosurface.h"
#include "voxray/core/error.h"
#include "voxray/mill/cutting/swept_volume.h"
#include "voxray/volume/distance_transform.h"
#include "voxray/volume/sampler.h"

namespace voxray::mill {

int zone_of(double d, double t) {
    const double a = std::abs(d);
    const int z = a <= t ? 0 : a <= 2 * t ? 1 : a <= 5 * t ? 2 : 3;
    return d < 0 ? -z : z;
}

std::string zone_name(int zone) {
    if (zone == 0) return "on size";
    return std::string(zone > 0 ? "excess " : "gouge ") + std::to_string(std::abs(zone));
}

double thickness_along_normal(const Stock& stock, const Vec3d& p, const Vec3d& n, double max_mm) {
    const double h = stock.voxel_size();
    const double phi0 = stock.sample(p);
    if (phi0 == 0.0) return 0.0;
    // Outwards through material for residue, inwards through air for a gouge: march until phi
    // changes sign. |phi| is a lower bound of the distance to the surface (clamped at the band),
    // so steps of |phi| never jump over it; the bracket is then bisected.
    const double dir = phi0 < 0 ? 1.0 : -1.0;
    double t0 = 0.0, t = 0.0;
    double phi = phi0;
    while ((phi < 0) == (phi0 < 0)) {
        t0 = t;
        t += std::max(std::abs(phi), 0.05 * h);
        if (t > max_mm) return dir * max_mm;
        phi = stock.sample(p + dir * t * n);
    }
    double a = t0, b = t;
    while (b - a > 1e-3 * h) {
        const double m = 0.5 * (a + b);
        if ((stock.sample(p + dir * m * n) < 0) == (phi0 < 0)) a = m;
        else b = m;
    }
    return dir * 0.5 * (a + b);
}

namespace {

// Distance (mm) from each voxel to the nearest voxel with `feature`, corrected by half a voxel
// (the surface lies between the centres), never below 0.
std::vector<float> distance_to(const std::vector<uint8_t>& feature, const GridGeometry& g) {
    std::vector<float> d = euclidean_distance_transform(feature, g.dims, g.spacing);
    const float half = float(0.5 * g.spacing.x);
    for (float& v : d) v = std::max(0.f, v - half);
    return d;
}

}  // namespace

VerifyResult verify_part(const Stock& stock, const Stock::Sdf& initial, const Volume& part, const VerifyOptions& options) {
    const GridGeometry& g = stock.geometry();
    if (part.dims() != g.dims || part.type() != VoxelType::f32)
        throw Error("mill: the part's signed distance must be f32 on the stock's grid");
    const double h = stock.voxel_size(), voxel_mm3 = h * h * h;
    const Vec3i d = g.dims;
    const size_t n = g.voxel_count();
    VerifyResult r;
    r.labels = Volume(g, VoxelType::u8);
    r.residue = Volume(g, VoxelType::f32);
    r.thickness = Volume(g, VoxelType::f32);
    uint8_t* label = r.labels.data<uint8_t>();
    float* residue = r.residue.data<float>();
    const float* ps = part.data<float>();
    std::vector<float> phi(n);
    tbb::parallel_for(0, d.z, [&](int k) {
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const size_t v = (size_t(k) * d.y + j) * d.x + i;
                const double s = stock.sdf(i, j, k);
                phi[v] = float(s);
                const bool material = s < 0, in_part = ps[v] < 0;
                uint8_t l = material ? (in_part ? kPart : kResidue) : (in_part ? kGouge : kAir);
                // Part material the raw stock never held is not a gouge.
                if (l == kGouge && initial(g.world_from_index(Vec3d(i, j, k))) >= 0.0) l = kNoStock;
                // Never cut: phi still the stock's original distance (to int16 quantisation).
                if (l == kResidue && std::abs(s) < stock.band() &&
                    std::abs(s - std::clamp(initial(g.world_from_index(Vec3d(i, j, k))), -stock.band(), stock.band())) < 1e-3 * h)
                    l = kUncutStock;
                label[v] = l;
                residue[v] = std::max(float(s), -ps[v]);
            }
    });
    // Residue thickness through each residue voxel: distance to the part plus distance to air,
    // both sub-voxel where the signed distances reach, by distance transforms beyond.
    {
        std::vector<uint8_t> part_voxels(n), air_voxels(n);
        for (size_t v = 0; v < n; ++v) {
            part_voxels[v] = ps[v] < 0;
            air_voxels[v] = phi[v] >= 0;
        }
        const std::vector<float> to_part = distance_to(part_voxels, g), to_air = distance_to(air_voxels, g);
        float* th = r.thickness.data<float>();
        const float band = float(stock.band());
        // Volumes by sub-voxel occupancy (thin residue such as scallops lies mostly between voxel
        // centres). Along the surface normal through a voxel centre, residue is the interval
        // from the part's surface (part below it) to the stock's (phi below it), gouge the
        // interval from the stock's surface up to the part's; the voxel's share of it is exact
        // for parallel faces and zero where the two faces coincide (a cut exactly to size),
        // which max(phi, -part) as a signed distance would count as half a voxel.
        auto share = [h](double from, double to) { return std::max(0.0, std::min(0.5 * h, to) - std::max(-0.5 * h, from)) / h; };
        for (size_t v = 0; v < n; ++v) {
            const bool res = label[v] == kResidue || label[v] == kUncutStock;
            if (res) {
                const float dp = ps[v] < band ? std::max(ps[v], 0.f) : to_part[v];
                const float da = phi[v] > -band ? std::max(-phi[v], 0.f) : to_air[v];
                th[v] = dp + da;
            } else {
                th[v] = 0.f;
            }
            r.residue_volume_mm3 += voxel_mm3 * share(-ps[v], -phi[v]);
            if (label[v] == kNoStock) r.no_stock_volume_mm3 += voxel_mm3;
            else r.gouge_volume_mm3 += voxel_mm3 * share(-phi[v], -ps[v]);
            r.part_volume_mm3 += voxel_mm3 * std::clamp(0.5 - std::max(phi[v], ps[v]) / h, 0.0, 1.0);
        }
    }
    // The part's surface (material = -part > 0) and the thickness at its vertices.
    Volume inside = part;
    for (size_t v = 0; v < n; ++v) inside.data<float>()[v] = -ps[v];
    IsosurfaceOptions iso;
    iso.iso = 0.f;
    r.part_surface = extract_isosurface(inside, iso);
    const Sampler<float> sampler(part);
    r.vertex_thickness = thickness_at_vertices(stock, initial, part, r.part_surface);
    std::vector<float> deviation(r.vertex_thickness.size());
    for (size_t i = 0; i < deviation.size(); ++i) {
        deviation[i] = float(r.vertex_thickness[i] - options.allowance);  // NaN stays NaN: no data
        if (!std::isfinite(r.vertex_thickness[i])) continue;
        r.max_thickness = std::max(r.max_thickness, double(r.vertex_thickness[i]));
        r.max_gouge_depth = std::max(r.max_gouge_depth, -double(r.vertex_thickness[i]));
    }
    // Zone areas by the triangles' mean deviation.
    const auto& P = r.part_surface.positions;
    for (const Triangle& t : r.part_surface.triangles) {
        const double area = 0.5 * glm::length(glm::cross(Vec3d(P[t[1]] - P[t[0]]), Vec3d(P[t[2]] - P[t[0]])));
        const double mean = (deviation[t[0]] + deviation[t[1]] + deviation[t[2]]) / 3.0;
        r.surface_area_mm2 += area;
        if (!std::isfinite(mean)) r.no_stock_area_mm2 += area;
        else r.zone_area_mm2[zone_of(mean, options.tolerance) + 3] += area;
    }
    for (const DeviationRegion& patch : deviation_regions(r.part_surface, deviation, options.tolerance, options.max_regions)) {
        MillRegion m;
        m.patch = patch;
        m.zone = zone_of(patch.extreme_mm, options.tolerance);
        if (!patch.excess) {
            const Vec3d grad = Vec3d(sampler.gradient(Vec3f(g.index_from_world(patch.extreme_at))));
            const double len = glm::length(grad);
            // extreme_mm = -depth (allowance aside): half of the air below the surface.
            const double depth = std::max(0.0, -(patch.extreme_mm + options.allowance));
            m.inside = len > 0 ? patch.extreme_at - (0.5 * depth / len) * grad : patch.extreme_at;
        }
        (patch.excess ? r.excess_regions : r.gouge_regions)++;
        r.regions.push_back(std::move(m));
    }
    return r;
}

std::vector<float> thickness_at_vertices(const Stock& stock, const Stock::Sdf& initial, const Volume& part,
                                         const TriangleMesh& mesh) {
    const GridGeometry& g = stock.geometry();
    const double h = stock.voxel_size();
    const Sampler<float> sampler(part);
    const double max_mm = glm::length(Vec3d(g.dims - 1) * h);
    // A gouge's depth is the distance from the design surface to the nearest remaining material:
    // phi itself inside the narrow band (sub-voxel), beyond it the distance transform of the
    // material voxels (to half a voxel) -- or the depth along the inward normal (sub-voxel) when
    // that agrees with it within a voxel, as for a plunge or an overcut face. Along the normal
    // alone it would be ill-posed: a side face whose slab was cut away reads the part's width.
    std::vector<uint8_t> material(g.voxel_count());
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) material[(size_t(k) * g.dims.y + j) * g.dims.x + i] = stock.sdf(i, j, k) < 0;
    const std::vector<float> to_material = distance_to(material, g);
    auto gouge_depth = [&](const Vec3d& p, double phi) {
        if (phi < stock.band() - h) return phi;
        const Vec3i v = glm::clamp(Vec3i(glm::round(g.index_from_world(p))), Vec3i(0), g.dims - 1);
        return std::max(phi, double(to_material[(size_t(v.z) * g.dims.y + v.y) * g.dims.x + v.x]));
    };
    std::vector<float> out(mesh.positions.size());
    tbb::parallel_for(size_t(0), mesh.positions.size(), [&](size_t i) {
        const Vec3d p(mesh.positions[i]);
        const Vec3d q = g.index_from_world(p);
        const bool in_grid = q.x >= 0 && q.y >= 0 && q.z >= 0 && q.x <= g.dims.x - 1 && q.y <= g.dims.y - 1 && q.z <= g.dims.z - 1;
        const Vec3d grad = in_grid ? Vec3d(sampler.gradient(Vec3f(q))) : Vec3d(0.0);
        const double len = glm::length(grad);
        // Outside the raw stock (beyond 0.05 voxel: the surface's own extraction error) there is
        // nothing to measure.
        if (!(len > 0) || initial(p) > 0.05 * h) {
            out[i] = std::numeric_limits<float>::quiet_NaN();
            return;
        }
        const double phi = stock.sample(p);
        const double along = thickness_along_normal(stock, p, grad / len, max_mm);
        if (phi <= 0) {
            out[i] = float(along);
            return;
        }
        const double nearest = gouge_depth(p, phi);
        out[i] = float(-(-along <= nearest + h ? -along : nearest));
    });
    return out;
}

void attribute_gouges(std::vector<MillRegion>& regions, const GcodeProgram& program, const ToolTable& tools,
                      double chord_tolerance) {
    for (MillRegion& region : regions) {
        if (region.patch.excess) continue;
        const Vec3d at = region.inside;
        for (const Move& m : program.moves) {
            const Tool* tool = m.tool == 0 && tools.tools.size() == 1 ? &tools.tools.front() : tools.find(m.tool);
            if (!tool) continue;
            std::vector<Vec3d> pts;
            if (m.kind == MoveKind::arc_cw || m.kind == MoveKind::arc_ccw) pts = arc_points(m, chord_tolerance);
            else pts.push_back(m.to);
            Vec3d a = m.from;
            for (const Vec3d& b : pts) {
                if (swept_sdf(*tool, a, b, at) < 0.0) {
                    if (region.lines.empty() || region.lines.back() != m.line) region.lines.push_back(m.line);
                    break;
                }
                a = b;
            }
        }
    }
}

}  // namespace voxray::mill
