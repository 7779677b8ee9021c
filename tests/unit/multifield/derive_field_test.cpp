// Derived fields against closed forms: |grad f| of a linear field, the Laplacian of a quadratic,
// the distance to one voxel; Gaussian and median are the manipulation stage's filters on floats.
#include <gtest/gtest.h>

#include <cmath>

#include "voxray/core/error.h"
#include "voxray/volume/fields/derive_field.h"
#include "voxray/volume/filters/volume_filters.h"

using namespace voxray;

namespace {

// f(world) on a grid with anisotropic spacing and an offset origin.
template <class F>
Volume sampled(const Vec3i& dims, const Vec3d& spacing, F&& f, VoxelType type = VoxelType::f32) {
    GridGeometry g;
    g.dims = dims;
    g.spacing = spacing;
    g.origin = Vec3d(-3.0, 1.5, 2.0);
    Volume v(g, type);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v.set_value(i, j, k, f(g.world_from_index(Vec3d(i, j, k))));
    v.update_range();
    return v;
}

}  // namespace

TEST(DeriveField, GradientMagnitudeOfALinearFieldIsExactEverywhere) {
    // f = 3x - 2y + 0.5z: |grad f| = sqrt(9 + 4 + 0.25), at the faces (one-sided) too.
    const Volume v = sampled(Vec3i(9, 7, 5), Vec3d(0.5, 1.0, 2.0), [](Vec3d p) { return 3 * p.x - 2 * p.y + 0.5 * p.z; });
    const Volume g = derive_field(v, DeriveOp::gradient_magnitude, {});
    ASSERT_EQ(g.type(), VoxelType::f32);
    EXPECT_EQ(g.dims(), v.dims());
    EXPECT_EQ(g.geometry().origin, v.geometry().origin);
    const double want = std::sqrt(9.0 + 4.0 + 0.25);
    double worst = 0.0;
    for (int k = 0; k < 5; ++k)
        for (int j = 0; j < 7; ++j)
            for (int i = 0; i < 9; ++i) worst = std::max(worst, std::abs(g.value(i, j, k) - want));
    EXPECT_LT(worst, 1e-5) << "worst |grad f| error " << worst;
}

TEST(DeriveField, GradientMagnitudeFollowsARotatedGrid) {
    // The grid's axes rotated 90 degrees about z: index i runs along world y.
    GridGeometry g;
    g.dims = Vec3i(6, 6, 3);
    g.spacing = Vec3d(2.0, 1.0, 1.0);
    g.direction = Mat3d(Vec3d(0, 1, 0), Vec3d(-1, 0, 0), Vec3d(0, 0, 1));
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 6; ++j)
            for (int i = 0; i < 6; ++i) {
                const Vec3d p = g.world_from_index(Vec3d(i, j, k));
                v.set_value(i, j, k, 4.0 * p.y + 1.0 * p.x);  // |grad| = sqrt(17)
            }
    v.update_range();
    const Volume m = derive_field(v, DeriveOp::gradient_magnitude, {});
    EXPECT_NEAR(m.value(2, 3, 1), std::sqrt(17.0), 1e-5);
    EXPECT_NEAR(m.value(0, 0, 0), std::sqrt(17.0), 1e-5);
}

TEST(DeriveField, LaplacianOfAQuadraticIsExactInTheInterior) {
    // f = x^2 + 2y^2 - 3z^2 + xy: Laplacian 2 + 4 - 6 = 0; f = x^2 + y^2 + z^2: 6.
    const Vec3i d(8, 7, 6);
    const Vec3d h(0.5, 1.0, 1.5);
    const Volume a = sampled(d, h, [](Vec3d p) { return p.x * p.x + 2 * p.y * p.y - 3 * p.z * p.z + p.x * p.y; });
    const Volume b = sampled(d, h, [](Vec3d p) { return p.x * p.x + p.y * p.y + p.z * p.z; });
    const Volume la = derive_field(a, DeriveOp::laplacian, {}), lb = derive_field(b, DeriveOp::laplacian, {});
    double worst_a = 0.0, worst_b = 0.0;
    for (int k = 1; k < d.z - 1; ++k)
        for (int j = 1; j < d.y - 1; ++j)
            for (int i = 1; i < d.x - 1; ++i) {
                worst_a = std::max(worst_a, std::abs(la.value(i, j, k)));
                worst_b = std::max(worst_b, std::abs(lb.value(i, j, k) - 6.0));
            }
    EXPECT_LT(worst_a, 2e-4);
    EXPECT_LT(worst_b, 2e-4);
    // On a face the replicated edge voxel makes the outward difference zero: along x at i = 0,
    // (f(1) - f(0)) / h^2 instead of the second difference.
    const double x0 = -3.0, x1 = -2.5;  // the first two sample positions along x
    EXPECT_NEAR(lb.value(0, 3, 2), (x1 * x1 - x0 * x0) / 0.25 + 2.0 + 2.0, 1e-3);
}

TEST(DeriveField, DistanceToALabelIsEuclideanInMillimetres) {
    GridGeometry g;
    g.dims = Vec3i(10, 8, 6);
    g.spacing = Vec3d(0.5, 1.0, 2.0);
    Volume labels(g, VoxelType::u8);
    labels.set_value(2, 3, 1, 7);
    labels.set_value(8, 0, 5, 3);  // another label, not the feature
    labels.update_range();
    DeriveParams p;
    p.lo = p.hi = 7;
    const Volume d = derive_field(labels, DeriveOp::distance, p);
    for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 10; ++i) {
                const double want = std::sqrt(std::pow(0.5 * (i - 2), 2) + std::pow(1.0 * (j - 3), 2) + std::pow(2.0 * (k - 1), 2));
                ASSERT_NEAR(d.value(i, j, k), want, 1e-5) << i << " " << j << " " << k;
            }
    // A range as the feature: both labels.
    p.lo = 3;
    const Volume both = derive_field(labels, DeriveOp::distance, p);
    EXPECT_EQ(both.value(8, 0, 5), 0.0);
    EXPECT_EQ(both.value(2, 3, 1), 0.0);
    p.lo = 8;
    p.hi = 1;
    EXPECT_THROW(derive_field(labels, DeriveOp::distance, p), Error);
}

TEST(DeriveField, GaussianAndMedianAreTheFiltersOnFloats) {
    // u8 input: the derived Gaussian keeps fractions the u8 filter would round away.
    const Volume v = sampled(Vec3i(9, 9, 9), Vec3d(1.0), [](Vec3d p) { return (int(p.x + p.y + p.z) % 3) * 50.0; }, VoxelType::u8);
    DeriveParams p;
    p.sigma = 1.3;
    const Volume g = derive_field(v, DeriveOp::gaussian, p);
    const Volume want = gaussian_filter(to_float_volume(v), 1.3);
    ASSERT_EQ(g.type(), VoxelType::f32);
    for (size_t i = 0; i < g.voxel_count(); ++i) ASSERT_EQ(g.data<float>()[i], want.data<float>()[i]);
    bool fractional = false;
    for (size_t i = 0; i < g.voxel_count(); ++i) fractional = fractional || g.data<float>()[i] != std::round(g.data<float>()[i]);
    EXPECT_TRUE(fractional);
    p.radius = 2;
    const Volume m = derive_field(v, DeriveOp::median, p);
    const Volume want_m = median_filter(to_float_volume(v), 2);
    for (size_t i = 0; i < m.voxel_count(); ++i) ASSERT_EQ(m.data<float>()[i], want_m.data<float>()[i]);
    p.radius = 3;
    EXPECT_THROW(derive_field(v, DeriveOp::median, p), Error);
}

TEST(DeriveField, NamesRoundTrip) {
    for (const std::string& n : derive_op_names()) {
        DeriveOp op{};
        ASSERT_TRUE(parse_derive_op(n, op));
        EXPECT_EQ(n, derive_op_name(op));
    }
    DeriveOp op{};
    EXPECT_FALSE(parse_derive_op("gradient", op));
}
