#include "voxray/analysis/compare/polarity.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "voxray/analysis/compare/surface_samples.h"
#include "voxray/analysis/iso_field.h"

namespace voxray {

namespace {

// Signed volume about `origin` (divergence theorem). A closed mesh gives the same figure about
// any origin; an open one does not.
double signed_volume_about(const TriangleMesh& m, const Vec3d& origin) {
    double v = 0;
    for (const Triangle& t : m.triangles) {
        const Vec3d a = Vec3d(m.positions[t.x]) - origin, b = Vec3d(m.positions[t.y]) - origin,
                    c = Vec3d(m.positions[t.z]) - origin;
        v += glm::dot(a, glm::cross(b, c));
    }
    return v / 6.0;
}

// +1 when the winding's normals point out, -1 for a closed inside-out mesh.
double orientation(const TriangleMesh& m) {
    const Bounds3f b = m.bounds();
    const double v1 = signed_volume_about(m, Vec3d(b.lo)), v2 = signed_volume_about(m, Vec3d(b.center()));
    const bool closed = std::abs(v1 - v2) <= 1e-3 * std::max(std::abs(v1), std::abs(v2));
    return closed && v1 < 0 ? -1.0 : 1.0;
}

}  // namespace

double grid_border_median(const Volume& volume) {
    const Vec3i d = volume.dims();
    std::vector<float> v;
    const int step = std::max(1, std::max({d.x, d.y, d.z}) / 128);
    auto at = [&](int i, int j, int k) { v.push_back(float(volume.value(i, j, k))); };
    for (int k = 0; k < d.z; k += step)
        for (int j = 0; j < d.y; j += step) at(0, j, k), at(d.x - 1, j, k);
    for (int k = 0; k < d.z; k += step)
        for (int i = 0; i < d.x; i += step) at(i, 0, k), at(i, d.y - 1, k);
    for (int j = 0; j < d.y; j += step)
        for (int i = 0; i < d.x; i += step) at(i, j, 0), at(i, j, d.z - 1);
    v.erase(std::remove_if(v.begin(), v.end(), [](float x) { return std::isnan(x); }), v.end());
    if (v.empty()) return std::nan("");
    std::nth_element(v.begin(), v.begin() + ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}


const char* material_side_name(bool material_below) { return material_below ? "below" : "above"; }

Polarity material_polarity(const Volume& volume, const TriangleMesh& mesh, double iso, MaterialSide side) {
    Polarity p;
    // About 5000 points uniform in area (a box has 8 vertices, a fine mesh a million), each with
    // its triangle's normal from the winding.
    double area = 0;
    for (const Triangle& t : mesh.triangles)
        area += 0.5 * glm::length(glm::cross(Vec3d(mesh.positions[t.y]) - Vec3d(mesh.positions[t.x]),
                                             Vec3d(mesh.positions[t.z]) - Vec3d(mesh.positions[t.x])));
    std::vector<SurfaceSample> points = sample_surface(mesh, area > 0 ? 5000.0 / area : 0.0, 17);
    const size_t step = std::max<size_t>(1, points.size() / 5000);
    const double out = orientation(mesh);
    const IsoField field(volume, SamplingDesc{}, float(iso));
    const double h = volume.geometry().min_spacing();
    for (size_t i = 0; i < points.size(); i += step) {
        const SurfaceSample& s = points[i];
        if (!(s.weight_mm2 > 0)) continue;  // a vertex
        const Triangle& t = mesh.triangles[s.triangle];
        const Vec3d normal = glm::cross(Vec3d(mesh.positions[t.y]) - Vec3d(mesh.positions[t.x]),
                                        Vec3d(mesh.positions[t.z]) - Vec3d(mesh.positions[t.x]));
        const double len = glm::length(normal);
        if (!(len > 0)) continue;
        const Vec3d p0 = s.point, n = out * normal / len;
        for (double delta : {h, 3.0 * h}) {
            const Vec3d pin = p0 - delta * n, pout = p0 + delta * n;
            if (!field.inside_grid(pin) || !field.inside_grid(pout)) break;
            const double fin = field.value(pin) - iso, fout = field.value(pout) - iso;
            if (fin > 0 && fout < 0) { ++p.votes_above; break; }
            if (fin < 0 && fout > 0) { ++p.votes_below; break; }
        }
    }
    p.border_median = grid_border_median(volume);
    const size_t votes = p.votes_above + p.votes_below;
    std::ostringstream s;
    const bool clear = votes >= 20 && double(std::max(p.votes_above, p.votes_below)) >= 0.8 * double(votes);
    const bool from_mesh_below = p.votes_below > p.votes_above;
    const bool border_ok = std::isfinite(p.border_median) && p.border_median != iso;
    const bool from_border_below = border_ok && p.border_median > iso;
    if (side != MaterialSide::detect) {
        p.material_below = side == MaterialSide::below;
        s << "given (--material " << material_side_name(p.material_below) << ")";
        if (clear && from_mesh_below != p.material_below)
            s << "; but at " << std::max(p.votes_above, p.votes_below) << " of " << votes
              << " points where the mesh crosses the iso value the field is " << (from_mesh_below ? "lower" : "higher")
              << " inside the mesh, which says material " << material_side_name(from_mesh_below);
    } else if (clear) {
        p.detected = true;
        p.material_below = from_mesh_below;
        s << "detected from the mesh: at " << std::max(p.votes_above, p.votes_below) << " of " << votes
          << " points where it crosses the iso value the field is " << (from_mesh_below ? "lower" : "higher")
          << " on its inside";
    } else if (border_ok) {
        p.detected = true;
        p.material_below = from_border_below;
        s << "detected from the grid's border, whose median value " << p.border_median << " lies "
          << (from_border_below ? "above" : "below") << " the iso value (the mesh gave no clear answer: " << p.votes_above
          << " points say above, " << p.votes_below << " below)";
    } else {
        p.detected = true;
        s << "assumed (neither the mesh nor the grid's border tells; give --material)";
    }
    p.how = s.str();
    return p;
}

}  // namespace voxray
