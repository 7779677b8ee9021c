// Sphere, torus and Marschner-Lobb fields with their exact gradients.
#include "voxray/volume/phantom/analytic_fields.h"

#include <cmath>

namespace voxray {

namespace {

constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

FieldSample edge_field(const FieldSample& distance, const EdgeParams& edge) {
    const double range = edge.material - edge.background;
    FieldSample out;
    out.value = edge.background + range * edge_profile(distance.value, edge.blur_mm);
    out.gradient = range * edge_profile_derivative(distance.value, edge.blur_mm) * distance.gradient;
    return out;
}

}  // namespace

double edge_profile(double d, double blur) {
    if (blur <= 0.0) return d < 0.0 ? 1.0 : (d > 0.0 ? 0.0 : 0.5);
    // Phi(-d/blur) = erfc(d / (blur sqrt 2)) / 2; erfc keeps full precision far outside.
    return 0.5 * std::erfc(d / blur * kInvSqrt2);
}

double edge_profile_derivative(double d, double blur) {
    if (blur <= 0.0) return 0.0;
    const double x = d / blur;
    return -kInvSqrt2Pi * std::exp(-0.5 * x * x) / blur;
}

FieldSample sphere_distance(const Vec3d& p, double radius) {
    const double r = glm::length(p);
    return {r - radius, r > 0.0 ? p / r : Vec3d(0.0)};
}

FieldSample torus_distance(const Vec3d& p, double major, double minor) {
    // Distance to the core circle (radius `major` in z = 0), minus the tube radius.
    const double q = std::sqrt(p.x * p.x + p.y * p.y);
    const double u = q - major;
    const double w = std::sqrt(u * u + p.z * p.z);
    FieldSample out;
    out.value = w - minor;
    if (w > 0.0 && q > 0.0) out.gradient = Vec3d(u / w * p.x / q, u / w * p.y / q, p.z / w);
    else if (w > 0.0) out.gradient = Vec3d(0.0, 0.0, p.z / w);  // on the axis: radial part is 0
    return out;
}

FieldSample sphere_field(const Vec3d& p, double radius, const EdgeParams& edge) {
    return edge_field(sphere_distance(p, radius), edge);
}

FieldSample torus_field(const Vec3d& p, double major, double minor, const EdgeParams& edge) {
    return edge_field(torus_distance(p, major, minor), edge);
}

FieldSample marschner_lobb_field(const Vec3d& p, const MarschnerLobbParams& ml) {
    const Vec3d u = p / ml.half_extent_mm;
    const double f = ml.frequency, alpha = ml.alpha;
    const double norm = 1.0 / (2.0 * (1.0 + alpha));
    const double r = std::sqrt(u.x * u.x + u.y * u.y);
    const double g = 2.0 * kPi * f * std::cos(0.5 * kPi * r);  // argument of rho_r
    const double rho_r = std::cos(g);
    const double rho = (1.0 - std::sin(0.5 * kPi * u.z) + alpha * (1.0 + rho_r)) * norm;

    // d rho_r / dr = pi^2 f sin(pi r / 2) sin(g); the radial direction is (u_x, u_y) / r, and
    // sin(pi r / 2) / r stays finite as r -> 0, so the gradient is 0 on the axis.
    Vec3d grad_u(0.0);
    if (r > 0.0) {
        const double drho_r = kPi * kPi * f * std::sin(0.5 * kPi * r) * std::sin(g);
        grad_u.x = alpha * norm * drho_r * u.x / r;
        grad_u.y = alpha * norm * drho_r * u.y / r;
    }
    grad_u.z = -0.5 * kPi * std::cos(0.5 * kPi * u.z) * norm;

    const double range = ml.material - ml.background;
    return {ml.background + range * rho, range * grad_u / ml.half_extent_mm};  // chain rule du/dp
}

}  // namespace voxray
