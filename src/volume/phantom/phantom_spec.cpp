// Phantom kinds by name, the automatic defaults, and which analytic field a spec means.
#include <algorithm>
#include <cctype>
#include <cmath>

#include "voxray/core/error.h"
#include "voxray/volume/phantom/analytic_fields.h"

namespace voxray {

namespace {

constexpr PhantomKind kKinds[] = {PhantomKind::sphere, PhantomKind::torus, PhantomKind::marschner_lobb,
                                  PhantomKind::shepp_logan};

Vec3d half_extent(const PhantomSpec& spec) { return (Vec3d(spec.dims) - 1.0) * spec.spacing * 0.5; }

double smallest_half_extent(const PhantomSpec& spec) {
    const Vec3d h = half_extent(spec);
    return std::min({h.x, h.y, h.z});
}

}  // namespace

const char* phantom_kind_name(PhantomKind kind) {
    switch (kind) {
        case PhantomKind::sphere: return "sphere";
        case PhantomKind::torus: return "torus";
        case PhantomKind::marschner_lobb: return "marschner-lobb";
        case PhantomKind::shepp_logan: return "shepp-logan";
    }
    return "?";
}

std::vector<std::string> phantom_kind_names() {
    std::vector<std::string> names;
    for (PhantomKind k : kKinds) names.emplace_back(phantom_kind_name(k));
    return names;
}

bool parse_phantom_kind(const std::string& name, PhantomKind& out) {
    std::string s = name;
    std::replace(s.begin(), s.end(), '_', '-');
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (PhantomKind k : kKinds)
        if (s == phantom_kind_name(k)) {
            out = k;
            return true;
        }
    return false;
}

GridGeometry phantom_geometry(const PhantomSpec& spec) {
    GridGeometry g;
    g.dims = spec.dims;
    g.spacing = spec.spacing;
    g.origin = -(Vec3d(spec.dims) - 1.0) * 0.5 * spec.spacing;  // centre of the grid at 0
    g.direction = Mat3d(1.0);
    return g;
}

PhantomSpec resolve_phantom_defaults(const PhantomSpec& spec) {
    PhantomSpec s = spec;
    const double h = smallest_half_extent(spec);
    if (s.radius_mm <= 0.0) s.radius_mm = (s.kind == PhantomKind::torus ? 0.55 : 0.7) * h;
    if (s.minor_radius_mm <= 0.0) s.minor_radius_mm = 0.2 * h;
    return s;
}

std::function<FieldSample(const Vec3d&)> phantom_field(const PhantomSpec& spec_in) {
    const PhantomSpec spec = resolve_phantom_defaults(spec_in);
    const EdgeParams edge{spec.blur_mm, spec.background, spec.material};
    switch (spec.kind) {
        case PhantomKind::sphere:
            return [r = spec.radius_mm, edge](const Vec3d& p) { return sphere_field(p, r, edge); };
        case PhantomKind::torus:
            return [R = spec.radius_mm, r = spec.minor_radius_mm, edge](const Vec3d& p) {
                return torus_field(p, R, r, edge);
            };
        case PhantomKind::marschner_lobb: {
            const MarschnerLobbParams ml{half_extent(spec), spec.ml_frequency, spec.ml_alpha, spec.background,
                                         spec.material};
            return [ml](const Vec3d& p) { return marschner_lobb_field(p, ml); };
        }
        case PhantomKind::shepp_logan: {
            const SheppLoganParams sl{half_extent(spec), spec.shepp_logan_original, spec.background, spec.material,
                                      spec.blur_mm};
            return [sl](const Vec3d& p) { return shepp_logan_field(p, sl); };
        }
    }
    throw Error("unknown phantom kind");
}

}  // namespace voxray
