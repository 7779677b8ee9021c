// IsoField: Sampler<T> behind a two-function virtual interface, chosen once per volume; the
// world <-> index mapping and the root finding (Newton, bracketing) on top of it.
#include "voxray/analysis/iso_field.h"

#include <algorithm>
#include <cmath>

#include "voxray/volume/sampler.h"
#include "voxray/volume/volume.h"

namespace voxray {

struct IsoField::Reconstructor {
    virtual ~Reconstructor() = default;
    virtual float value(const Vec3f& ijk) const = 0;
    virtual Vec3f gradient(const Vec3f& ijk) const = 0;  // value per voxel
};

namespace {

template <class T>
class TypedReconstructor final : public IsoField::Reconstructor {
public:
    TypedReconstructor(const Volume& v, const SamplingDesc& desc, std::shared_ptr<const SamplingData> data)
        : m_data(std::move(data)), m_sampler(v, desc, m_data.get()) {}
    float value(const Vec3f& ijk) const override { return m_sampler.value(ijk); }
    Vec3f gradient(const Vec3f& ijk) const override { return m_sampler.filter_gradient(ijk); }

private:
    std::shared_ptr<const SamplingData> m_data;  // declared first: the sampler points into it
    Sampler<T> m_sampler;
};

// The value range that scales the convergence tolerance; readers and make_phantom have called
// update_range, but a volume filled by hand may not have.
double value_range(const Volume& v) {
    if (v.max_value() > v.min_value()) return v.max_value() - v.min_value();
    double lo = 0, hi = 0;
    visit_voxel_type(v.type(), [&](auto tag) {
        using T = decltype(tag);
        const T* d = v.data<T>();
        const size_t n = size_t(v.voxel_count());
        if (n == 0) return;
        auto [a, b] = std::minmax_element(d, d + n);
        lo = double(*a);
        hi = double(*b);
    });
    return std::isfinite(hi - lo) ? hi - lo : 0.0;
}

}  // namespace

IsoField::IsoField(const Volume& volume, const SamplingDesc& sampling, float iso, bool material_below)
    : m_geometry(volume.geometry()), m_iso(material_below ? -iso : iso), m_sign(material_below ? -1.f : 1.f) {
    SamplingDesc desc = sampling;
    desc.gradient = GradientEstimator::filter_derivative;
    desc.gradient_cache = false;
    std::shared_ptr<const SamplingData> data = prepare_sampling(volume, desc);
    m_reconstructor = visit_voxel_type(volume.type(), [&](auto tag) -> std::unique_ptr<const Reconstructor> {
        return std::make_unique<TypedReconstructor<decltype(tag)>>(volume, desc, data);
    });
    m_index_from_world = glm::inverse(m_geometry.world_from_index_linear());
    const double range = value_range(volume);
    // A constant volume has no range; the iso value itself (or 1) sets the scale then.
    m_tolerance = 1e-5 * (range > 0 ? range : std::max(1.0, std::fabs(double(iso))));
}

IsoField::~IsoField() = default;
IsoField::IsoField(IsoField&&) noexcept = default;
IsoField& IsoField::operator=(IsoField&&) noexcept = default;

bool IsoField::inside_grid(const Vec3d& world) const {
    const Vec3d ijk = m_index_from_world * (world - m_geometry.origin);
    // A little slack, so a point on a face computed through the inverse matrix still counts.
    const double slack = 1e-9 * double(std::max({m_geometry.dims.x, m_geometry.dims.y, m_geometry.dims.z}));
    for (int a = 0; a < 3; ++a)
        if (!(ijk[a] >= -slack && ijk[a] <= double(m_geometry.dims[a] - 1) + slack)) return false;
    return true;
}

float IsoField::value(const Vec3d& world) const {
    return m_sign * m_reconstructor->value(Vec3f(m_index_from_world * (world - m_geometry.origin)));
}

Vec3d IsoField::gradient(const Vec3d& world) const {
    const Vec3d g_index(m_reconstructor->gradient(Vec3f(m_index_from_world * (world - m_geometry.origin))));
    // value(world) = f(A^-1 (world - origin)), so d value / d world = A^-T grad_index f.
    return double(m_sign) * (glm::transpose(m_index_from_world) * g_index);
}

std::optional<Vec3d> IsoField::project(const Vec3d& world, double max_move_mm, int max_steps) const {
    if (!inside_grid(world)) return std::nullopt;  // the clamped value there is not the field's
    Vec3d p = world;
    double g = double(value(p)) - m_iso;
    for (int step = 0; step < max_steps && std::fabs(g) > m_tolerance; ++step) {
        const Vec3d grad = gradient(p);
        const double gg = glm::dot(grad, grad);
        if (!(gg > 0)) return std::nullopt;
        Vec3d delta = -g * grad / gg;
        // Backtracking: a full Newton step can overshoot where the field bends (cubic filters,
        // cell borders of the trilinear one); halve it until |value - iso| does not grow.
        Vec3d next = p + delta;
        double g_next = double(value(next)) - m_iso;
        for (int halving = 0; halving < 4 && std::fabs(g_next) > std::fabs(g); ++halving) {
            delta *= 0.5;
            next = p + delta;
            g_next = double(value(next)) - m_iso;
        }
        if (!inside_grid(next) || glm::length(next - world) > max_move_mm) return std::nullopt;
        p = next;
        g = g_next;
    }
    if (std::fabs(g) > m_tolerance) return std::nullopt;
    return p;
}

std::optional<double> IsoField::crossing_along(const Vec3d& p, const Vec3d& dir, double max_s) const {
    const double dir_len = glm::length(dir);
    if (!(dir_len > 0) || !(max_s >= 0)) return std::nullopt;
    // The part of the line inside the sample box, in s: a slab test in index space.
    const Vec3d p_index = m_index_from_world * (p - m_geometry.origin);
    const Vec3d d_index = m_index_from_world * dir;
    double lo = -max_s, hi = max_s;
    for (int a = 0; a < 3; ++a) {
        const double box_hi = double(m_geometry.dims[a] - 1);
        if (d_index[a] == 0.0) {
            if (p_index[a] < 0.0 || p_index[a] > box_hi) return std::nullopt;
            continue;
        }
        double t0 = (0.0 - p_index[a]) / d_index[a], t1 = (box_hi - p_index[a]) / d_index[a];
        if (t0 > t1) std::swap(t0, t1);
        lo = std::max(lo, t0);
        hi = std::min(hi, t1);
    }
    if (lo > hi) return std::nullopt;

    auto g_at = [&](double s) { return double(m_sign * m_reconstructor->value(Vec3f(p_index + s * d_index)) - m_iso); };
    // Refines a bracket [a, b] with g(a), g(b) of opposite signs (Illinois false position, which
    // keeps the bracket, so it cannot wander off like plain secant steps).
    auto refine = [&](double a, double ga, double b, double gb) {
        int side = 0;
        for (int it = 0; it < 60; ++it) {
            const double s = (std::fabs(gb - ga) > 0) ? b - gb * (b - a) / (gb - ga) : 0.5 * (a + b);
            const double gs = g_at(s);
            if (std::fabs(gs) <= m_tolerance || std::fabs(b - a) < 1e-12 * (1.0 + std::fabs(s))) return s;
            if ((gs > 0) == (gb > 0)) {
                b = s;
                gb = gs;
                if (side == -1) ga *= 0.5;
                side = -1;
            } else {
                a = s;
                ga = gs;
                if (side == +1) gb *= 0.5;
                side = +1;
            }
        }
        return std::fabs(ga) < std::fabs(gb) ? a : b;
    };

    const double s0 = std::clamp(0.0, lo, hi);
    const double g0 = g_at(s0);
    if (std::fabs(g0) <= m_tolerance) return s0;
    // Half a voxel per step along the line: the trilinear interpolant is at most cubic along a
    // line within a cell, so this misses only surface pieces thinner than about half a voxel.
    const double h = 0.5 * m_geometry.min_spacing() / dir_len;
    double s_fwd = s0, g_fwd = g0, s_bwd = s0, g_bwd = g0;
    while (s_fwd < hi || s_bwd > lo) {
        std::optional<double> best;
        auto step = [&](double& s, double& g, double limit, double sign) {
            if (sign > 0 ? s >= limit : s <= limit) return;
            const double next = sign > 0 ? std::min(s + h, limit) : std::max(s - h, limit);
            const double g_next = g_at(next);
            if ((g_next > 0) != (g > 0) || std::fabs(g_next) <= m_tolerance) {
                const double root = std::fabs(g_next) <= m_tolerance ? next : refine(s, g, next, g_next);
                if (!best || std::fabs(root) < std::fabs(*best)) best = root;
            }
            s = next;
            g = g_next;
        };
        step(s_fwd, g_fwd, hi, +1.0);
        step(s_bwd, g_bwd, lo, -1.0);
        if (best) return best;
    }
    return std::nullopt;
}

}  // namespace voxray
