// Trilinear reconstruction and central-difference gradients against closed-form fields.
#include <gtest/gtest.h>

#include "test_volumes.h"
#include "voxray/integrator/opacity_correction.h"
#include "voxray/volume/macrocell_grid.h"
#include "voxray/volume/sampler.h"

using namespace voxray;

TEST(Sampler, TrilinearIsExactOnATrilinearField) {
    // f = 3 + 2x - y + 0.5z + xy: every trilinear function is reproduced exactly.
    auto f = [](const Vec3d& p) { return 3.0 + 2.0 * p.x - p.y + 0.5 * p.z + 0.25 * p.x * p.y; };
    GridGeometry g;
    g.dims = {5, 6, 7};
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 7; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 5; ++i) v.set_value(i, j, k, f(Vec3d(i, j, k)));
    Sampler<float> s(v);
    for (Vec3f p : {Vec3f(0.5f, 0.5f, 0.5f), Vec3f(3.25f, 4.75f, 5.5f), Vec3f(4.f, 5.f, 6.f), Vec3f(0.f)})
        EXPECT_NEAR(s.value(p), f(Vec3d(p)), 1e-4) << p.x << "," << p.y << "," << p.z;
    // Outside the grid the sampler clamps to the faces.
    EXPECT_NEAR(s.value(Vec3f(-3.f, 0.f, 0.f)), f(Vec3d(0.0)), 1e-5);
}

TEST(Sampler, CentralDifferenceIsExactForLinearFieldsAndZeroForConstants) {
    auto f = [](const Vec3d& p) { return 10.0 + 4.0 * p.x - 2.0 * p.y + 1.0 * p.z; };
    GridGeometry g;
    g.dims = {6, 6, 6};
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) v.set_value(i, j, k, f(Vec3d(i, j, k)));
    Sampler<float> s(v);
    for (Vec3f p : {Vec3f(2.5f), Vec3f(0.f), Vec3f(5.f, 5.f, 0.2f)}) {
        Vec3f grad = s.gradient(p);  // one-sided at the faces is exact for linear data too
        EXPECT_NEAR(grad.x, 4.f, 1e-4);
        EXPECT_NEAR(grad.y, -2.f, 1e-4);
        EXPECT_NEAR(grad.z, 1.f, 1e-4);
    }
    Volume c(g, VoxelType::u8);
    for (auto& b : c.bytes()) b = std::byte{7};
    Sampler<uint8_t> sc(c);
    EXPECT_EQ(sc.gradient(Vec3f(2.3f, 1.1f, 4.9f)), Vec3f(0.f));
}

TEST(Sampler, SphereNormalsPointOutwardWithinAFewDegrees) {
    const double r = 20.0;
    Volume v = test_fields::sphere_volume(64, 1.0, r, 4.0);
    Sampler<float> s(v);
    double max_deg = 0;
    for (int n = 0; n < 200; ++n) {
        const double th = std::acos(1.0 - 2.0 * (n + 0.5) / 200.0), ph = n * 2.399963;
        const Vec3d dir(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        const Vec3d idx = v.geometry().index_from_world(dir * r);
        const Vec3f normal = -glm::normalize(s.gradient(Vec3f(idx)));  // outward = -grad f
        max_deg = std::max(max_deg, std::acos(std::min(1.0, glm::dot(Vec3d(normal), dir))) * 180.0 / kPi);
    }
    EXPECT_LT(max_deg, 3.0);
}

TEST(Sampler, OneVoxelVolumeIsConstant) {
    GridGeometry g;
    g.dims = {1, 1, 1};
    Volume v(g, VoxelType::i16);
    v.set_value(0, 0, 0, -5);
    Sampler<int16_t> s(v);
    EXPECT_EQ(s.value(Vec3f(0.f)), -5.f);
    EXPECT_EQ(s.gradient(Vec3f(0.f)), Vec3f(0.f));
}

TEST(OpacityCorrection, MatchesTheBeerLambertComposition) {
    // Two half steps must composite to one full step.
    const float a = 0.3f;
    const float h = correct_opacity(a, 0.5f);
    EXPECT_NEAR(1.f - (1.f - h) * (1.f - h), a, 1e-6);
    EXPECT_FLOAT_EQ(correct_opacity(a, 1.f), a);
    EXPECT_FLOAT_EQ(correct_opacity(1.f, 0.25f), 1.f);
    EXPECT_FLOAT_EQ(correct_opacity(0.f, 2.f), 0.f);
}

TEST(MacrocellGrid, CellsBoundEveryTrilinearSampleAndIgnoreNan) {
    GridGeometry g;
    g.dims = {20, 9, 3};
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 9; ++j)
            for (int i = 0; i < 20; ++i) v.set_value(i, j, k, std::sin(0.7 * i) * 10 + j - k);
    v.data<float>()[v.index(3, 3, 1)] = std::nanf("");
    MacrocellGrid mc(v);
    EXPECT_EQ(mc.cells(), Vec3i(3, 1, 1));
    Sampler<float> s(v);
    for (float x = 0.f; x <= 19.f; x += 0.37f)
        for (float y = 0.f; y <= 8.f; y += 0.53f) {
            const int cx = std::min(int(x / 8), 2);
            const size_t c = mc.cell_index(cx, 0, 0);
            const float f = s.value(Vec3f(x, y, 1.5f));
            if (std::isnan(f)) continue;
            ASSERT_GE(f, mc.min(c) - 1e-4f);
            ASSERT_LE(f, mc.max(c) + 1e-4f);
        }
    EXPECT_FALSE(std::isnan(mc.min(0)));
}

TEST(Sampler, GradientIsTheTrilinearBlendOfVoxelGradientsEverywhere) {
    // Interior points take a branch-free path, points near the faces the general one: both must
    // equal the blend of voxel_gradient computed here by hand.
    GridGeometry g;
    g.dims = {7, 6, 5};
    Volume v(g, VoxelType::i16);
    uint64_t h = 12345;
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 7; ++i) {
                h = h * 6364136223846793005ull + 1442695040888963407ull;
                v.set_value(i, j, k, double(int(h >> 52) - 2048));
            }
    Sampler<int16_t> s(v);
    for (int n = 0; n < 500; ++n) {
        h = h * 6364136223846793005ull + 1442695040888963407ull;
        const Vec3f p(float((h >> 20) % 6000) / 1000.f, float((h >> 34) % 5000) / 1000.f, float((h >> 48) % 4000) / 1000.f);
        const Vec3i c = glm::min(Vec3i(p), g.dims - 2);
        const Vec3f f = p - Vec3f(c);
        Vec3f expected(0.f);
        for (int dz = 0; dz < 2; ++dz)
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    const float w = (dx ? f.x : 1 - f.x) * (dy ? f.y : 1 - f.y) * (dz ? f.z : 1 - f.z);
                    expected += w * s.voxel_gradient(c.x + dx, c.y + dy, c.z + dz);
                }
        const Vec3f got = s.gradient(p);
        ASSERT_NEAR(got.x, expected.x, 1e-2) << p.x << "," << p.y << "," << p.z;
        ASSERT_NEAR(got.y, expected.y, 1e-2);
        ASSERT_NEAR(got.z, expected.z, 1e-2);
    }
}
