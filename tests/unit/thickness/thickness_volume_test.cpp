// voxray thickness on the sub-voxel iso-surface of sampled fields, against closed forms (0.1
// voxel): a plate, a spherical shell, a wedge; material below the iso value; bad volumes.
// Each volume is a signed field (positive inside) sampled on a grid of h = 0.5 mm, f32, so its
// trilinear iso-surface at 0 is the solid to within the interpolation error.
#include <gtest/gtest.h>

#include <cmath>

#include "thickness_shapes.h"
#include "voxray/analysis/thickness/thickness.h"
#include "voxray/core/error.h"

namespace voxray {
namespace {

constexpr double kH = 0.5;            // voxel, mm
constexpr double kTol = 0.1 * kH;     // the CT side's tolerance

ThicknessOptions options() {
    ThicknessOptions o;
    o.iso = 0.0;
    o.samples_per_mm2 = 2.0 / (kH * kH);
    return o;
}

// A 3.3 mm plate (6.6 voxels), 14 x 12 mm, off the lattice: ray and sphere thickness 3.3 on its
// big faces (points at least a wall's thickness from the rims).
TEST(ThicknessVolume, PlateMatchesClosedForm) {
    const double T = 3.3, z0 = 0.37;
    const Volume v = test::field_volume(Vec3i(40, 36, 20), kH, Vec3d(-9.8, -8.9, -4.6), [&](const Vec3d& p) {
        return std::min({0.5 * T - std::abs(p.z - z0), 7.0 - std::abs(p.x - 0.11), 6.0 - std::abs(p.y + 0.07)});
    });
    const ThicknessResult r = run_thickness(v, options());
    double worst_ray = 0, worst_sphere = 0;
    size_t n = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
        const ThicknessPoint& p = r.points[i];
        if (std::abs(p.normal.z) < 0.999 || std::abs(p.point.x - 0.11) > 7.0 - T || std::abs(p.point.y + 0.07) > 6.0 - T) continue;
        ++n;
        ASSERT_TRUE(std::isfinite(r.ray[i]) && std::isfinite(r.sphere[i]));
        worst_ray = std::max(worst_ray, std::abs(r.ray[i] - T));
        worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - T));
    }
    std::printf("CT plate %.1f mm, h %.1f: %zu points; ray max error %.5f mm (%.4f voxel), sphere %.5f mm (%.4f voxel)\n", T, kH,
                n, worst_ray, worst_ray / kH, worst_sphere, worst_sphere / kH);
    EXPECT_GT(n, 500u);
    EXPECT_LT(worst_ray, kTol);
    EXPECT_LT(worst_sphere, kTol);
}

// Shell between radii 6 and 9 mm (6 voxels thick), off the lattice: 3 mm at every point.
TEST(ThicknessVolume, SphericalShellMatchesClosedForm) {
    const Vec3d c(0.13, -0.21, 0.07);
    const double R1 = 6.0, R2 = 9.0;
    const Volume v = test::field_volume(Vec3i(44), kH, Vec3d(-10.75), [&](const Vec3d& p) {
        const double d = glm::length(p - c);
        return std::min(d - R1, R2 - d);
    });
    const ThicknessResult r = run_thickness(v, options());
    double worst_ray = 0, worst_sphere = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
        ASSERT_TRUE(std::isfinite(r.ray[i]) && std::isfinite(r.sphere[i])) << i;
        worst_ray = std::max(worst_ray, std::abs(r.ray[i] - (R2 - R1)));
        worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - (R2 - R1)));
    }
    std::printf("CT shell %.0f..%.0f mm, h %.1f: %zu points; ray max error %.5f mm (%.4f voxel), sphere %.5f mm (%.4f voxel); "
                "mean %.5f / %.5f\n",
                R1, R2, kH, r.points.size(), worst_ray, worst_ray / kH, worst_sphere, worst_sphere / kH, r.ray_stats.mean,
                r.sphere_stats.mean);
    EXPECT_LT(worst_ray, kTol);
    EXPECT_LT(worst_sphere, kTol);
    EXPECT_NEAR(r.area_mm2, 4 * M_PI * (R1 * R1 + R2 * R2), 0.01 * 4 * M_PI * (R1 * R1 + R2 * R2));
}

// Wedge of 20 deg opening, apex edge along y at (x, z) = (xa, za): bottom face points at x - xa
// = s from the apex read s tan(alpha) (ray) and 2 s tan(alpha / 2) (sphere); points where the
// wall is under two voxels (the two faces share cells), or the ball reaches the back or the side
// faces, are left out.
TEST(ThicknessVolume, WedgeThicknessIsLinearInPosition) {
    const double alpha = 20.0 * M_PI / 180.0, xa = -7.13, za = -2.31, L = 14.0, y0 = -6.0, y1 = 6.0;
    const double sa = std::sin(alpha), ca = std::cos(alpha);
    const Volume v = test::field_volume(Vec3i(36, 32, 24), kH, Vec3d(-8.6, -7.7, -3.9), [&](const Vec3d& p) {
        const double bottom = p.z - za, top = (p.x - xa) * sa - (p.z - za) * ca, back = xa + L - p.x;
        return std::min({bottom, top, back, p.y - y0, y1 - p.y});
    });
    const ThicknessResult r = run_thickness(v, options());
    double worst_ray = 0, worst_sphere = 0, worst_top = 0;
    size_t bottom = 0, top = 0;
    for (size_t i = 0; i < r.points.size(); ++i) {
        const ThicknessPoint& p = r.points[i];
        const double s_bottom = p.point.x - xa;
        if (p.point.y < y0 + 3.0 || p.point.y > y1 - 3.0) continue;
        if (p.normal.z < -0.999 && s_bottom * std::tan(alpha) > 2 * kH && s_bottom < L - 3.0) {
            ++bottom;
            worst_ray = std::max(worst_ray, std::abs(r.ray[i] - s_bottom * std::tan(alpha)));
            worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - 2.0 * s_bottom * std::tan(0.5 * alpha)));
        }
        // Top face: its normal is (-sin, 0, cos); s along the face from the apex.
        const double s_top = glm::length(Vec3d(p.point.x - xa, 0, p.point.z - za));
        if (glm::dot(p.normal, Vec3d(-sa, 0, ca)) > 0.999 && s_top * std::tan(alpha) > 2 * kH && s_top / ca < L - 3.0) {
            ++top;
            worst_top = std::max(worst_top, std::abs(r.ray[i] - s_top * std::tan(alpha)));
            worst_sphere = std::max(worst_sphere, std::abs(r.sphere[i] - 2.0 * s_top * std::tan(0.5 * alpha)));
        }
    }
    std::printf("CT wedge 20 deg, h %.1f: %zu bottom + %zu top points; ray max error %.5f / %.5f mm (%.4f voxel), sphere "
                "%.5f mm (%.4f voxel)\n",
                kH, bottom, top, worst_ray, worst_top, std::max(worst_ray, worst_top) / kH, worst_sphere, worst_sphere / kH);
    EXPECT_GT(bottom, 200u);
    EXPECT_GT(top, 200u);
    EXPECT_LT(worst_ray, kTol);
    EXPECT_LT(worst_top, kTol);
    EXPECT_LT(worst_sphere, kTol);
}

// Material below the iso value: the shell as a dark wall in bright surroundings.
TEST(ThicknessVolume, MaterialBelowTheIsoValue) {
    const double R1 = 6.0, R2 = 9.0;
    const Volume v = test::field_volume(Vec3i(44), kH, Vec3d(-10.75), [&](const Vec3d& p) {
        const double d = glm::length(p);
        return 100.0 - std::min(d - R1, R2 - d);  // 100 on the wall's surface, less inside it
    });
    ThicknessOptions o = options();
    o.iso = 100.0;
    o.material_above = false;
    o.min_wall_mm = 2.9;
    const ThicknessResult r = run_thickness(v, o);
    EXPECT_NEAR(r.sphere_stats.p1, R2 - R1, kTol);
    EXPECT_NEAR(r.sphere_stats.p99, R2 - R1, kTol);
    EXPECT_TRUE(r.pass && *r.pass);
}

TEST(ThicknessVolume, BadVolumesSayWhy) {
    EXPECT_THROW(run_thickness(Volume{}, options()), Error);
    const Volume flat = test::field_volume(Vec3i(8), kH, Vec3d(0.0), [](const Vec3d&) { return 1.0; });
    try {
        run_thickness(flat, options());
        FAIL() << "a volume without a surface was measured";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no iso-surface"), std::string::npos) << e.what();
    }
    ThicknessOptions automatic = options();
    automatic.iso.reset();
    EXPECT_THROW(run_thickness(flat, automatic), Error);  // one value: no two peaks for --iso auto
}

}  // namespace
}  // namespace voxray
