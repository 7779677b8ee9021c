// The seed's precision experiment as a render (scenes/voxelized-sphere.toml): a geometric CSG
// sphere and its own voxel model, side by side. Both halves of the depth and normal images are
// compared with the closed-form sphere, so the figures are the error of each representation as
// the renderer shows it: the CSG sphere to float precision, the voxel model to a fraction of a
// voxel in position (iso-surface of the trilinear interpolant, marched at 0.1 mm steps) and to a
// few degrees in normal (the terraces of a central-difference gradient on a 1 mm grid).
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/camera/camera.h"
#include "voxray/integrator/render.h"
#include "voxray/scene/render_scene.h"

using namespace voxray;

namespace {

struct HalfError {
    int judged = 0, coverage_mismatch = 0;
    double sum_d2 = 0, max_d = 0, sum_angle = 0, max_angle = 0;
    double rms() const { return judged ? std::sqrt(sum_d2 / judged) : 0; }
    double mean_angle() const { return judged ? sum_angle / judged : 0; }
};

TEST(VoxelizedSphere, VoxelModelAgainstTheGeometricSphere) {
    const SceneDesc desc = load_scene_file(std::string(VOXRAY_SOURCE_DIR) + "/scenes/voxelized-sphere.toml",
                                           {"film.width=320", "film.height=160"});
    RenderScene scene = build_scene(desc);
    AovSet aovs;
    aovs.depth = aovs.normal = true;
    Film film(desc.film.width, desc.film.height, aovs);
    RenderOptions options;
    options.quiet = true;
    render(scene, film, options);

    const Camera camera(desc.camera, film.width(), film.height());
    const double r = 10.0;
    HalfError half[2];  // 0: the CSG sphere at x = -13, 1: its voxel model moved to x = +13
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const Ray ray = camera.generate(float(x) + 0.5f, float(y) + 0.5f);
            const glm::dvec3 o(ray.origin), d(ray.dir);
            const int h = o.x + 30 * d.x > 0 ? 1 : 0;
            const glm::dvec3 c(h ? 13.0 : -13.0, 0, 0);
            const double b = glm::dot(o - c, d), q = glm::dot(o - c, o - c) - r * r, disc = b * b - q;
            // Leave out the rim (within 0.5 mm of the silhouette), where a voxel's difference in
            // radius is a difference of hit or miss.
            const double miss_distance = std::sqrt(std::max(0.0, q - b * b + r * r));  // ray to centre
            if (std::abs(miss_distance - r) < 0.5) continue;
            const size_t i = film.pixel_index(x, y);
            const bool hit = std::isfinite(film.depth[i]);
            HalfError& e = half[h];
            ++e.judged;
            if (hit != (disc > 0)) {
                ++e.coverage_mismatch;
                continue;
            }
            if (!hit) continue;
            const double t = -b - std::sqrt(disc);
            // Position error as distance of the rendered hit from the sphere (along the normal),
            // not along the ray, which grows as 1/cos towards the rim.
            const double dd = std::abs(glm::length(o + double(film.depth[i]) * d - c) - r);
            const glm::dvec3 n_true = glm::normalize(o + t * d - c);
            const double cosang = std::clamp(glm::dot(glm::dvec3(film.normal[i]), n_true), -1.0, 1.0);
            const double angle = std::acos(cosang) * 180.0 / kPi;
            e.sum_d2 += dd * dd, e.max_d = std::max(e.max_d, dd);
            e.sum_angle += angle, e.max_angle = std::max(e.max_angle, angle);
        }
    // The image difference: at this size the view is 26 mm high over 160 pixels, so the voxel
    // model (26 mm to the right) is exactly 160 pixels from the sphere: compare the halves.
    ASSERT_EQ(film.width(), 2 * film.height());
    double sum2 = 0;
    int over = 0, n = 0;
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width() / 2; ++x) {
            const Vec4f a = film.rgba[film.pixel_index(x, y)], b = film.rgba[film.pixel_index(x + film.width() / 2, y)];
            const Vec4f diff = glm::abs(a - b);
            sum2 += double(glm::dot(diff, diff)) / 4.0;
            over += std::max({diff.r, diff.g, diff.b, diff.a}) > 0.05f;
            ++n;
        }
    std::printf("image difference, sphere vs its voxel model: RMSE %.4f, %.2f%% of pixels differ by more than 0.05\n",
                std::sqrt(sum2 / n), 100.0 * over / n);
    EXPECT_LT(std::sqrt(sum2 / n), 0.05);
    for (int h = 0; h < 2; ++h)
        std::printf("%s: %d pixels, %d coverage mismatches; hit-to-sphere distance RMS %.4f mm, max %.4f mm; normal mean %.3f deg, "
                    "max %.3f deg\n",
                    h ? "voxel model (1 mm, antialiased, trilinear, iso 0.5)" : "CSG sphere", half[h].judged,
                    half[h].coverage_mismatch, half[h].rms(), half[h].max_d, half[h].mean_angle(), half[h].max_angle);
    EXPECT_GT(half[0].judged, 3000);
    EXPECT_EQ(half[0].coverage_mismatch, 0);
    EXPECT_LT(half[0].max_d, 1e-3);
    EXPECT_LT(half[0].max_angle, 0.05);
    EXPECT_EQ(half[1].coverage_mismatch, 0);
    EXPECT_LT(half[1].rms(), 0.08);  // the iso-surface's own error (~0.04 voxel) plus the 0.1 mm step
    EXPECT_LT(half[1].max_d, 0.25);  // iso-surface max 0.11 voxel (VoxelizeCsg tests) + one 0.1 mm step
    EXPECT_LT(half[1].mean_angle(), 5.0);
}

}  // namespace
