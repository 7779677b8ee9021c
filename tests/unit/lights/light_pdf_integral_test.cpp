// Each light's solid-angle density integrates to 1 over the sphere of directions. Quadrature,
// not sampling, so that a pdf() that disagrees with what sample() draws cannot pass with it:
// the midpoint rule on an equal-solid-angle grid over a cone around the light that holds its
// whole support (checked: pdf() is 0 just outside). The error is the cells the support's edge
// cuts, ~1 / (cells across the support); the tolerances are stated per case.
#include <gtest/gtest.h>

#include "lights_test_util.h"

using namespace voxray;
using namespace voxray::lights_test;

TEST(LightPdfIntegral, SphereFromOutsideAndInside) {
    const PathLight sphere = SphereLight(Vec3f(0, 0, 0), 10.f, Vec3f(1.f));
    for (float d : {11.f, 50.f, 1e4f}) {
        const Vec3f p(0, -d, 0);
        const double sin2 = 100.0 / (double(d) * d), omc = sin2 / (1 + std::sqrt(1 - sin2));
        // Cone of 1.25 x the support in 1 - cos; the edge falls inside one of 4000 rings.
        const double got = pdf_integral_over_cone(sphere, p, Vec3f(0, 1, 0), 1.25 * omc, 4000, 16);
        figure(("sphere pdf integral, d/r = " + std::to_string(d / 10.f)).c_str(), got, 1.0, 1e-3);
        EXPECT_NEAR(got, 1.0, 1e-3) << "d = " << d;
        EXPECT_EQ(sphere.pdf(p, Vec3f(0, 0, 1)), 0.f);
    }
    const double inside = pdf_integral_over_cone(sphere, Vec3f(3, 2, 1), Vec3f(0, 0, 1), 2.0, 200, 200);
    figure("sphere pdf integral, inside", inside, 1.0, 1e-6);
    EXPECT_NEAR(inside, 1.0, 1e-6);
}

TEST(LightPdfIntegral, Rect) {
    const Vec3f c(0, 0, 100), eu(40, 0, 0), ev(0, 20, 0);
    for (bool two_sided : {false, true}) {
        const PathLight rect = RectLight(c, eu, ev, Vec3f(1.f), two_sided);
        // From in front, off-axis, and from behind: the density is the sampler's either way.
        for (const Vec3f& p : {Vec3f(0, 0, 150), Vec3f(-60, 30, 130), Vec3f(5, 5, 0)}) {
            const Vec3f axis = glm::normalize(c - p);
            double max_omc = 0.0;  // the cone through the farthest corner, widened by 20 %
            for (float a : {-0.5f, 0.5f})
                for (float b : {-0.5f, 0.5f}) {
                    const Vec3f w = glm::normalize(c + a * eu + b * ev - p);
                    max_omc = std::max(max_omc, 1.0 - double(glm::dot(w, axis)));
                }
            // 1000 x 1000 cells: the rect's outline cuts ~4000 of the ~5e5 inside, each off by
            // at most half its value with signs mixed; 1e-3 bounds the sum.
            const double got = pdf_integral_over_cone(rect, p, axis, std::min(2.0, 1.2 * max_omc), 1000, 1000);
            figure(("rect pdf integral from (" + std::to_string(int(p.x)) + ", " + std::to_string(int(p.y)) + ", " +
                    std::to_string(int(p.z)) + ")" + (two_sided ? " two-sided" : ""))
                       .c_str(),
                   got, 1.0, 1e-3);
            EXPECT_NEAR(got, 1.0, 1e-3);
        }
    }
}

TEST(LightPdfIntegral, SunCone) {
    for (float deg : {0.27f, 5.f}) {
        const PathLight sun = DirectionalLight(Vec3f(1, -2, -1), Vec3f(1.f), deg * float(kPi) / 180.f);
        const double omc = one_minus_cos(deg * float(kPi) / 180.f);
        const double got = pdf_integral_over_cone(sun, Vec3f(0.f), glm::normalize(Vec3f(-1, 2, 1)), 1.25 * omc, 4000, 16);
        figure(("sun pdf integral, " + std::to_string(deg).substr(0, 4) + " deg").c_str(), got, 1.0, 1e-3);
        EXPECT_NEAR(got, 1.0, 1e-3);
    }
}

namespace {

// The integral of an environment light's pdf on a grid aligned with the map's texels (k x k
// cells each, in the map's frame, turned into the world by the light's rotation), each cell
// weighted by its exact solid angle: the density is constant over a texel in (u, v), so only
// its 1/sin(theta) variation inside a cell is left to the midpoint rule (second order).
double pdf_integral_texel_grid(const EnvironmentLight& light, int k) {
    const EnvironmentMap& map = *light.map();
    const int nu = map.width() * k, nt = map.height() * k;
    double sum = 0.0;
    for (int j = 0; j < nt; ++j) {
        const double t0 = kPi * j / nt, t1 = kPi * (j + 1) / nt;
        const double omega = 2 * kPi / nu * (std::cos(t0) - std::cos(t1));
        for (int i = 0; i < nu; ++i) {
            const Vec2f uv(float((i + 0.5) / nu), float(1.0 - (j + 0.5) / nt));
            sum += double(light.pdf(Vec3f(0.f), light.map_to_world(equirect_direction(uv)))) * omega;
        }
    }
    return sum;
}

}  // namespace

TEST(LightPdfIntegral, EnvironmentMaps) {
    const auto map = test_sky_map(64);
    for (float rot : {0.f, 90.f, 211.f}) {
        const EnvironmentLight sky(map, Vec3f(1.f), rot);
        const double got = pdf_integral_texel_grid(sky, 4);
        figure(("map pdf integral, texel grid, rotation " + std::to_string(int(rot))).c_str(), got, 1.0, 1e-4);
        EXPECT_NEAR(got, 1.0, 1e-4);
    }
    const EnvironmentLight mixed(map, Vec3f(1.f), 0.f, Vec3f(0.2f));
    const double mix = pdf_integral_texel_grid(mixed, 4);
    figure("map + uniform mixture pdf integral, texel grid", mix, 1.0, 1e-4);
    EXPECT_NEAR(mix, 1.0, 1e-4);
    // The same on the world's own grid (2000 x 2000 equal-solid-angle cells), which knows
    // nothing of texels: the sun blob (3/4 of the density on ~30 texels) has its edges cut by
    // cells 1/16 of a texel wide, up to ~8e-4 per cut edge and ~24 edges, signs mixed: 5e-3.
    const PathLight turned = EnvironmentLight(map, Vec3f(1.f), 211.f);
    const double world = pdf_integral_over_cone(turned, Vec3f(0.f), Vec3f(0, 0, 1), 2.0, 2000, 2000);
    figure("map pdf integral, world grid, rotation 211", world, 1.0, 5e-3);
    EXPECT_NEAR(world, 1.0, 5e-3);
    const PathLight uniform = EnvironmentLight(Vec3f(1.f));
    EXPECT_NEAR(pdf_integral_over_cone(uniform, Vec3f(0.f), Vec3f(1, 0, 0), 2.0, 100, 100), 1.0, 1e-6);
}
