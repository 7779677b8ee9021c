// The analytic fields against hand-computed values and their gradients against finite
// differences of the values.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "voxray/volume/phantom/analytic_fields.h"

using namespace voxray;

namespace {

// Central differences of the value, h small enough for the smooth fields' curvature.
Vec3d numeric_gradient(const std::function<FieldSample(const Vec3d&)>& f, const Vec3d& p, double h) {
    Vec3d g;
    for (int a = 0; a < 3; ++a) {
        Vec3d d(0.0);
        d[a] = h;
        g[a] = (f(p + d).value - f(p - d).value) / (2.0 * h);
    }
    return g;
}

void expect_gradient_matches(const std::function<FieldSample(const Vec3d&)>& f, double extent, double h,
                             double tol, const char* what) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-extent, extent);  // sample points, not data: portability is moot
    for (int n = 0; n < 200; ++n) {
        const Vec3d p(u(rng), u(rng), u(rng));
        const Vec3d want = numeric_gradient(f, p, h);
        const Vec3d got = f(p).gradient;
        const double scale = std::max(1.0, glm::length(want));
        EXPECT_NEAR(glm::length(got - want) / scale, 0.0, tol)
            << what << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
    }
}

}  // namespace

TEST(AnalyticFields, EdgeProfileIsTheNormalCdf) {
    EXPECT_DOUBLE_EQ(edge_profile(0.0, 1.0), 0.5);
    EXPECT_NEAR(edge_profile(-1.0, 1.0), 0.8413447460685429, 1e-15);  // Phi(1)
    EXPECT_NEAR(edge_profile(2.0, 1.0), 0.0227501319481792, 1e-15);   // Phi(-2)
    EXPECT_NEAR(edge_profile(-1.0, 0.5), 0.9772498680518208, 1e-15);  // Phi(2)
    EXPECT_EQ(edge_profile(-0.1, 0.0), 1.0);
    EXPECT_EQ(edge_profile(0.1, 0.0), 0.0);
    EXPECT_EQ(edge_profile(0.0, 0.0), 0.5);
}

TEST(AnalyticFields, SphereProfileAtKnownPoints) {
    const EdgeParams edge{2.0, -1000.0, 1000.0};
    // At the surface the value is the mean; one sigma inside it is Phi(1) of the way.
    EXPECT_NEAR(sphere_field(Vec3d(10, 0, 0), 10.0, edge).value, 0.0, 1e-12);
    EXPECT_NEAR(sphere_field(Vec3d(0, 8, 0), 10.0, edge).value, -1000.0 + 2000.0 * 0.8413447460685429, 1e-9);
    EXPECT_NEAR(sphere_field(Vec3d(0, 0, -14), 10.0, edge).value, -1000.0 + 2000.0 * 0.0227501319481792, 1e-9);
}

TEST(AnalyticFields, TorusDistanceAtKnownPoints) {
    EXPECT_NEAR(torus_distance(Vec3d(10, 0, 0), 10, 3).value, -3.0, 1e-12);  // on the core circle
    EXPECT_NEAR(torus_distance(Vec3d(0, 13, 0), 10, 3).value, 0.0, 1e-12);   // outer equator
    EXPECT_NEAR(torus_distance(Vec3d(0, 0, 0), 10, 3).value, 7.0, 1e-12);    // the hole's centre
    EXPECT_NEAR(torus_distance(Vec3d(6, 8, 4), 10, 3).value, 1.0, 1e-12);    // above the core
    const Vec3d n = torus_distance(Vec3d(6, 8, 4), 10, 3).gradient;
    EXPECT_NEAR(glm::length(n - Vec3d(0, 0, 1)), 0.0, 1e-12);
}

TEST(AnalyticFields, MarschnerLobbHandComputedValues) {
    const MarschnerLobbParams ml{Vec3d(20.0), 6.0, 0.25, 0.0, 1.0};
    auto at = [&](double x, double y, double z) { return marschner_lobb_field(Vec3d(x, y, z) * 20.0, ml).value; };
    // u = 0: sin 0 = 0, rho_r(0) = cos(12 pi) = 1  ->  (1 + 0.25 * 2) / 2.5 = 0.6
    EXPECT_NEAR(at(0, 0, 0), 0.6, 1e-14);
    // u_z = 1: 1 - sin(pi/2) = 0  ->  0.5 / 2.5 = 0.2;  u_z = -1: 2.5 / 2.5 = 1
    EXPECT_NEAR(at(0, 0, 1), 0.2, 1e-14);
    EXPECT_NEAR(at(0, 0, -1), 1.0, 1e-14);
    // r = 1: cos(pi/2) = 0, rho_r = 1  ->  0.6
    EXPECT_NEAR(at(1, 0, 0), 0.6, 1e-14);
    // r = 0.5: 12 pi cos(pi/4) = 6 sqrt(2) pi = 26.6573 rad = 1.52459 mod 2 pi, cos = 0.046169
    //   ->  (1 + 0.25 * 1.046169) / 2.5 = 0.504622
    EXPECT_NEAR(at(0.5, 0, 0), 0.504622, 1e-6);
    // (0.3, 0.4, 0.5): r = 0.5 as above, sin(pi/4) = 0.707107  ->  (0.292893 + 0.261542) / 2.5
    EXPECT_NEAR(at(0.3, 0.4, 0.5), 0.221780, 1e-6);
}

TEST(AnalyticFields, SheppLoganAtEllipsoidCentres) {
    const SheppLoganParams sl{Vec3d(1.0), false, 0.0, 1.0};
    auto at = [&](double x, double y, double z, bool original = false) {
        SheppLoganParams s = sl;
        s.original_contrast = original;
        return shepp_logan_field(Vec3d(x, y, z), s).value;
    };
    // Sums of the table densities of the ellipsoids that contain each point (checked by hand
    // against the table: e.g. (0, .1, .25) lies in 1, 2 and 6, not in 5 or 7).
    EXPECT_NEAR(at(0, 0, 0), 1 - 0.8, 1e-12);                  // brain: 1, 2
    EXPECT_NEAR(at(0.22, 0, 0), 1 - 0.8 - 0.2, 1e-12);         // right ventricle: 1, 2, 3
    EXPECT_NEAR(at(-0.22, 0, 0), 1 - 0.8 - 0.2, 1e-12);        // left ventricle: 1, 2, 4
    EXPECT_NEAR(at(0, 0.35, -0.15), 1 - 0.8 + 0.1, 1e-12);     // 1, 2, 5
    EXPECT_NEAR(at(0, 0.1, 0.25), 1 - 0.8 + 0.1, 1e-12);       // 1, 2, 6
    EXPECT_NEAR(at(-0.08, -0.605, 0), 1 - 0.8 + 0.1, 1e-12);   // 1, 2, 8
    EXPECT_NEAR(at(0, 0, 0.8), 1.0, 1e-12);                    // skull only
    EXPECT_NEAR(at(0, 0, 0.9), 0.0, 1e-12);                    // outside
    EXPECT_NEAR(at(0, 0, 0, true), 1 - 0.98, 1e-12);
    EXPECT_NEAR(at(0, 0.1, 0.25, true), 1 - 0.98 + 0.01, 1e-12);
    EXPECT_EQ(shepp_logan_ellipsoids().size(), 10u);
}

TEST(AnalyticFields, GradientsMatchFiniteDifferences) {
    const EdgeParams edge{1.5, -1000.0, 1000.0};
    expect_gradient_matches([&](const Vec3d& p) { return sphere_field(p, 12.0, edge); }, 20.0, 1e-4, 1e-5, "sphere");
    expect_gradient_matches([&](const Vec3d& p) { return torus_field(p, 10.0, 4.0, edge); }, 20.0, 1e-4, 1e-5, "torus");
    expect_gradient_matches([](const Vec3d& p) { return sphere_distance(p, 5.0); }, 10.0, 1e-5, 1e-6, "sphere sdf");
    expect_gradient_matches([](const Vec3d& p) { return torus_distance(p, 6.0, 2.0); }, 10.0, 1e-5, 1e-6, "torus sdf");
    const MarschnerLobbParams ml{Vec3d(20.0, 15.0, 10.0), 6.0, 0.25, 0.0, 255.0};
    expect_gradient_matches([&](const Vec3d& p) { return marschner_lobb_field(p, ml); }, 10.0, 1e-5, 1e-5, "marschner-lobb");
}

TEST(AnalyticFields, GradientsAtSingularPointsAreZero) {
    EXPECT_EQ(sphere_distance(Vec3d(0.0), 3.0).gradient, Vec3d(0.0));
    EXPECT_EQ(torus_distance(Vec3d(5, 0, 0), 5.0, 1.0).gradient, Vec3d(0.0));
    const MarschnerLobbParams ml{Vec3d(1.0), 6.0, 0.25, 0.0, 1.0};
    const Vec3d g = marschner_lobb_field(Vec3d(0, 0, 0.3), ml).gradient;
    EXPECT_EQ(g.x, 0.0);
    EXPECT_EQ(g.y, 0.0);
}
