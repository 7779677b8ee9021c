// The 3-D Shepp-Logan head phantom: ten ellipsoids whose densities add up.
#include <array>
#include <cmath>

#include "voxray/volume/phantom/analytic_fields.h"

namespace voxray {

namespace {

// Schabel's phantom3d table (modified contrasts). Columns: A, a, b, c, x0, y0, z0, phi, theta,
// psi. Only ellipsoids 3 and 4 are rotated (phi = -18 / 18, psi = 10, theta = 0: a rotation
// about z by phi + psi).
constexpr std::array<SheppLoganEllipsoid, 10> kModified = {{
    {1.0, .6900, .920, .810, 0, 0, 0, 0, 0, 0},
    {-.8, .6624, .874, .780, 0, -.0184, 0, 0, 0, 0},
    {-.2, .1100, .310, .220, .22, 0, 0, -18, 0, 10},
    {-.2, .1600, .410, .280, -.22, 0, 0, 18, 0, 10},
    {.1, .2100, .250, .410, 0, .35, -.15, 0, 0, 0},
    {.1, .0460, .046, .050, 0, .1, .25, 0, 0, 0},
    {.1, .0460, .046, .050, 0, -.1, .25, 0, 0, 0},
    {.1, .0460, .023, .050, -.08, -.605, 0, 0, 0, 0},
    {.1, .0230, .023, .020, 0, -.606, 0, 0, 0, 0},
    {.1, .0230, .046, .020, .06, -.605, 0, 0, 0, 0},
}};

constexpr std::array<SheppLoganEllipsoid, 10> original_table() {
    std::array<SheppLoganEllipsoid, 10> t = kModified;
    constexpr double a[10] = {1, -.98, -.02, -.02, .01, .01, .01, .01, .01, .01};
    for (int i = 0; i < 10; ++i) t[i].density = a[i];
    return t;
}
constexpr std::array<SheppLoganEllipsoid, 10> kOriginal = original_table();

// The Euler rotation of phantom3d (rows of its "alpha" matrix).
Mat3d euler_rotation(double phi_deg, double theta_deg, double psi_deg) {
    const double d = kPi / 180.0;
    const double cphi = std::cos(phi_deg * d), sphi = std::sin(phi_deg * d);
    const double cth = std::cos(theta_deg * d), sth = std::sin(theta_deg * d);
    const double cpsi = std::cos(psi_deg * d), spsi = std::sin(psi_deg * d);
    const double m[3][3] = {{cpsi * cphi - cth * sphi * spsi, cpsi * sphi + cth * cphi * spsi, spsi * sth},
                            {-spsi * cphi - cth * sphi * cpsi, -spsi * sphi + cth * cphi * cpsi, cpsi * sth},
                            {sth * sphi, -sth * cphi, cth}};
    Mat3d r;  // GLM is column-major: r[col][row]
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r[col][row] = m[row][col];
    return r;
}

}  // namespace

std::span<const SheppLoganEllipsoid> shepp_logan_ellipsoids(bool original_contrast) {
    return original_contrast ? std::span<const SheppLoganEllipsoid>(kOriginal) : std::span<const SheppLoganEllipsoid>(kModified);
}

FieldSample shepp_logan_field(const Vec3d& p, const SheppLoganParams& params) {
    const Vec3d u = p / params.half_extent_mm;
    double density = 0.0;
    Vec3d gradient(0.0);
    for (const SheppLoganEllipsoid& e : shepp_logan_ellipsoids(params.original_contrast)) {
        // Rotation about the ellipsoid's own centre (as Kak & Slaney do in 2-D). phantom3d
        // rotates before subtracting the centre, which moves ellipsoids 3 and 4 by about 0.07;
        // the others are unrotated and agree exactly.
        Vec3d q = u - Vec3d(e.x0, e.y0, e.z0);
        const bool rotated = e.phi != 0.0 || e.theta != 0.0 || e.psi != 0.0;
        const Mat3d rot = rotated ? euler_rotation(e.phi, e.theta, e.psi) : Mat3d(1.0);
        q = rot * q;
        const Vec3d axes(e.a, e.b, e.c);
        const Vec3d s = q / axes;
        if (params.blur_mm <= 0.0) {
            if (glm::dot(s, s) <= 1.0) density += e.density;
            continue;
        }
        const double rho = glm::length(s);
        if (rho < 1e-12) {  // the centre: deep inside every ellipsoid large enough to matter
            density += e.density;
            continue;
        }
        // grad_p rho = (R^T (s / (rho axes))) / half_extent, componentwise.
        const Vec3d grad_rho = (glm::transpose(rot) * (s / (rho * axes))) / params.half_extent_mm;
        const double g = glm::length(grad_rho);
        const double d = (rho - 1.0) / g;
        density += e.density * edge_profile(d, params.blur_mm);
        gradient += e.density * edge_profile_derivative(d, params.blur_mm) * grad_rho / g;
    }
    const double range = params.material - params.background;
    return {params.background + range * density, range * gradient};
}

}  // namespace voxray
