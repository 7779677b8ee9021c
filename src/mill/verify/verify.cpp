// Residue and gouges of a cut stock against the part: see voxray/mill/verify/verify.h.
#include "voxray/mill/verify/verify.h"

#include <algorithm>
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

namespace {

// The thickness at a point of the part's surface along its normal (the part's signed distance
// gradient): residue outwards, a gouge's depth inwards (negative); NaN outside the raw stock.
// A gouge's depth is the distance from the design surface to the nearest remaining material:
// phi itself inside the narrow band (sub-voxel), beyond it the distance transform of the
// material voxels (to half a voxel) -- or the depth along the inward normal (sub-voxel) when
// that agrees with it within a voxel, as for a plunge or an overcut face. Along the normal
// alone it would be ill-posed: a side face whose slab was cut away reads the part's width.
class SurfaceThickness {
public:
    SurfaceThickness(const Stock& stock, const Stock::Sdf& initial, const Volume& part)
        : m_stock(stock), m_initial(initial), m_g(stock.geometry()), m_h(stock.voxel_size()), m_sampler(part),
          m_max_mm(glm::length(Vec3d(m_g.dims - 1) * m_h)) {
        std::vector<uint8_t> material(m_g.voxel_count());
        for (int k = 0; k < m_g.dims.z; ++k)
            for (int j = 0; j < m_g.dims.y; ++j)
                for (int i = 0; i < m_g.dims.x; ++i)
                    material[(size_t(k) * m_g.dims.y + j) * m_g.dims.x + i] = stock.sdf(i, j, k) < 0;
        m_to_material = distance_to(material, m_g);
    }

    // The part's outward unit normal at p, or 0 outside the grid / where it is flat.
    Vec3d normal(const Vec3d& p) const {
        const Vec3d q = m_g.index_from_world(p);
        const bool in_grid = q.x >= 0 && q.y >= 0 && q.z >= 0 && q.x <= m_g.dims.x - 1 && q.y <= m_g.dims.y - 1 &&
                             q.z <= m_g.dims.z - 1;
        const Vec3d grad = in_grid ? Vec3d(m_sampler.gradient(Vec3f(q))) : Vec3d(0.0);
        const double len = glm::length(grad);
        return len > 0 ? grad / len : Vec3d(0.0);
    }

    // p moved onto the part's surface: Newton steps on its signed distance.
    Vec3d onto_surface(Vec3d p) const {
        for (int it = 0; it < 4; ++it) {
            const Vec3d n = normal(p);
            if (n == Vec3d(0.0)) break;
            p -= double(m_sampler.value(Vec3f(m_g.index_from_world(p)))) * n;
        }
        return p;
    }

    double at(const Vec3d& p) const {
        const Vec3d n = normal(p);
        // Outside the raw stock (beyond 0.05 voxel: the surface's own extraction error) there
        // is nothing to measure.
        if (n == Vec3d(0.0) || m_initial(p) > 0.05 * m_h) return std::numeric_limits<double>::quiet_NaN();
        const double phi = m_stock.sample(p);
        const double along = thickness_along_normal(m_stock, p, n, m_max_mm);
        if (phi <= 0) return along;
        const double nearest = gouge_depth(p, phi);
        return -(-along <= nearest + m_h ? -along : nearest);
    }

    double voxel() const { return m_h; }

private:
    double gouge_depth(const Vec3d& p, double phi) const {
        if (phi < m_stock.band() - m_h) return phi;
        const Vec3i v = glm::clamp(Vec3i(glm::round(m_g.index_from_world(p))), Vec3i(0), m_g.dims - 1);
        return std::max(phi, double(m_to_material[(size_t(v.z) * m_g.dims.y + v.y) * m_g.dims.x + v.x]));
    }

    const Stock& m_stock;
    const Stock::Sdf& m_initial;
    const GridGeometry& m_g;
    double m_h;
    Sampler<float> m_sampler;
    double m_max_mm;
    std::vector<float> m_to_material;
};

// The largest sign * thickness near the surface point p0. Two steps:
//  1. a compass search over the part's surface (steps in its tangent plane, each point moved
//     back onto the surface), from half a voxel down to 1e-3 voxel: the vertices sample the
//     surface about a voxel apart, and the best vertex can sit beside the extreme;
//  2. a ridge -- a scallop's cusp, where two cutter sweeps meet at an angle -- is a kink in the
//     stock's surface, which its voxel distance field rounds off: interpolated across the kink
//     it reads low by about (slope x half a voxel). Across the ridge (the tangent direction in
//     which the thickness falls fastest) each flank, sampled one to three voxels away where the
//     field is smooth, is fitted by a parabola; the two parabolas' upper crossing within a
//     voxel of the found point is the ridge's height (a smooth maximum has one parabola on both
//     sides, so the crossing is its top). Kept only if it lies between the measured value and
//     half a voxel above it.
double refine_extreme(const SurfaceThickness& t, const Vec3d& p0, double sign) {
    const double h = t.voxel();
    Vec3d p = t.onto_surface(p0);
    double best = sign * t.at(p);
    if (!std::isfinite(best)) return best;
    auto tangent_frame = [](const Vec3d& n, Vec3d& u, Vec3d& v) {
        u = glm::normalize(std::abs(n.x) < 0.9 ? glm::cross(n, Vec3d(1, 0, 0)) : glm::cross(n, Vec3d(0, 1, 0)));
        v = glm::cross(n, u);
    };
    Vec3d u, v;
    tangent_frame(t.normal(p), u, v);
    const Vec3d dirs[8] = {u, -u, v, -v, glm::normalize(u + v), glm::normalize(u - v), glm::normalize(-u + v), glm::normalize(-u - v)};
    int evaluations = 0;
    for (double step = 0.5 * h; step > 1e-3 * h && evaluations < 400;) {
        bool moved = false;
        for (const Vec3d& d : dirs) {
            const Vec3d q = t.onto_surface(p + step * d);
            // Stay near where it started: the search refines an extreme, it does not roam.
            if (glm::length(q - p0) > 2.0 * h) continue;
            const double value = sign * t.at(q);
            ++evaluations;
            if (value > best) {
                best = value, p = q, moved = true;
                break;
            }
        }
        if (!moved) step *= 0.5;
    }
    // 2. Across the ridge: of four tangent directions, the one whose +-2 voxel points fall most.
    tangent_frame(t.normal(p), u, v);
    const Vec3d axes[4] = {u, v, glm::normalize(u + v), glm::normalize(u - v)};
    Vec3d across(0.0);
    double steepest = -1.0;
    for (const Vec3d& a : axes) {
        const double drop = 2.0 * best - sign * (t.at(t.onto_surface(p + 2.0 * h * a)) + t.at(t.onto_surface(p - 2.0 * h * a)));
        if (std::isfinite(drop) && drop > steepest) steepest = drop, across = a;
    }
    if (!(steepest > 1e-3 * h)) return sign * best;
    // Each flank's parabola through its samples at 1 .. 3 voxels (least squares in s / h).
    struct Parabola { double a = 0, b = 0, c = 0; double operator()(double x) const { return a + x * (b + x * c); } };
    auto fit = [&](double side, Parabola& out) {
        double S[5] = {0, 0, 0, 0, 0}, T[3] = {0, 0, 0};
        for (int k = 0; k <= 8; ++k) {
            const double x = side * (1.0 + 0.25 * k);
            const double y = sign * t.at(t.onto_surface(p + x * h * across));
            if (!std::isfinite(y)) return false;
            double xp = 1.0;
            for (int e = 0; e < 5; ++e) S[e] += xp, xp *= x;
            T[0] += y, T[1] += y * x, T[2] += y * x * x;
        }
        const glm::dmat3 m(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
        if (std::abs(glm::determinant(m)) < 1e-12) return false;
        const Vec3d c = glm::inverse(m) * Vec3d(T[0], T[1], T[2]);
        out = Parabola{c.x, c.y, c.z};
        return true;
    };
    Parabola left, right;
    if (!fit(-1.0, left) || !fit(1.0, right)) return sign * best;
    double ridge = -std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 200; ++k) {
        const double x = -1.0 + 0.01 * k;
        ridge = std::max(ridge, std::min(left(x), right(x)));
    }
    if (ridge > best && ridge < best + 0.5 * h) best = ridge;
    return sign * best;
}

// The indices of up to `count` vertices with the largest sign * thickness, at least two voxels
// apart (so that one ridge does not take every candidate).
std::vector<size_t> extreme_vertices(const std::vector<float>& thickness, const TriangleMesh& mesh, double sign, double min_value,
                                     double spacing, size_t count) {
    std::vector<size_t> order;
    for (size_t i = 0; i < thickness.size(); ++i)
        if (std::isfinite(thickness[i]) && sign * thickness[i] > min_value) order.push_back(i);
    const size_t keep = std::min(order.size(), count * 64);
    std::partial_sort(order.begin(), order.begin() + ptrdiff_t(keep), order.end(),
                      [&](size_t a, size_t b) { return sign * thickness[a] > sign * thickness[b]; });
    std::vector<size_t> chosen;
    for (size_t k = 0; k < keep && chosen.size() < count; ++k) {
        bool apart = true;
        for (size_t c : chosen) apart = apart && glm::length(mesh.positions[order[k]] - mesh.positions[c]) > float(spacing);
        if (apart) chosen.push_back(order[k]);
    }
    return chosen;
}

std::vector<float> thickness_at_vertices(const SurfaceThickness& thickness, const TriangleMesh& mesh) {
    std::vector<float> out(mesh.positions.size());
    tbb::parallel_for(size_t(0), mesh.positions.size(), [&](size_t i) { out[i] = float(thickness.at(Vec3d(mesh.positions[i]))); });
    return out;
}

// The largest residue thickness and the deepest gouge over the part's surface, sub-voxel: the
// vertices' extremes, refined around the best few vertices (refine_extreme).
struct ExtremeThickness {
    double max_thickness = 0.0, max_gouge_depth = 0.0;  // mm; 0 when there is none
};
ExtremeThickness refine_extremes(const SurfaceThickness& thickness, double h, const TriangleMesh& mesh,
                                 const std::vector<float>& vertex_thickness) {
    ExtremeThickness e;
    for (size_t i = 0; i < vertex_thickness.size(); ++i) {
        if (!std::isfinite(vertex_thickness[i])) continue;
        e.max_thickness = std::max(e.max_thickness, double(vertex_thickness[i]));
        e.max_gouge_depth = std::max(e.max_gouge_depth, -double(vertex_thickness[i]));
    }
    for (double sign : {1.0, -1.0}) {
        const std::vector<size_t> start = extreme_vertices(vertex_thickness, mesh, sign, 0.0, 2.0 * h, 8);
        std::vector<double> found(start.size(), 0.0);
        tbb::parallel_for(size_t(0), start.size(), [&](size_t k) {
            found[k] = refine_extreme(thickness, Vec3d(mesh.positions[start[k]]), sign);
        });
        for (double f : found) {
            if (!std::isfinite(f)) continue;
            if (sign > 0) e.max_thickness = std::max(e.max_thickness, f);
            else e.max_gouge_depth = std::max(e.max_gouge_depth, -f);
        }
    }
    return e;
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
    // One thickness probe (its material distance transform) for the vertices and the extremes.
    const SurfaceThickness thickness(stock, initial, part);
    r.vertex_thickness = thickness_at_vertices(thickness, r.part_surface);
    std::vector<float> deviation(r.vertex_thickness.size());
    for (size_t i = 0; i < deviation.size(); ++i)
        deviation[i] = float(r.vertex_thickness[i] - options.allowance);  // NaN stays NaN: no data
    const ExtremeThickness extremes = refine_extremes(thickness, h, r.part_surface, r.vertex_thickness);
    r.max_thickness = extremes.max_thickness;
    r.max_gouge_depth = extremes.max_gouge_depth;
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
    return thickness_at_vertices(SurfaceThickness(stock, initial, part), mesh);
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
