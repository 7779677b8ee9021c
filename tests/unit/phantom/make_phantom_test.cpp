// Sampled phantoms: geometry, values against the analytic field, volume, determinism across
// thread counts, quantisation.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "voxray/core/error.h"
#include "voxray/volume/phantom/analytic_fields.h"
#include "voxray/volume/phantom/phantom.h"

using namespace voxray;

TEST(MakePhantom, CentredOnTheOrigin) {
    PhantomSpec spec;
    spec.dims = Vec3i(11, 21, 31);
    spec.spacing = Vec3d(0.5, 1.0, 2.0);
    const Volume v = make_phantom(spec);
    const GridGeometry& g = v.geometry();
    EXPECT_EQ(g.origin, Vec3d(-2.5, -10.0, -30.0));
    EXPECT_EQ(g.direction, Mat3d(1.0));
    EXPECT_EQ(g.world_from_index(Vec3d(5, 10, 15)), Vec3d(0.0));
    EXPECT_EQ(v.type(), VoxelType::u8);
}

TEST(MakePhantom, SphereVoxelsFollowThePhiProfile) {
    PhantomSpec spec;
    spec.dims = Vec3i(41);
    spec.type = VoxelType::f32;
    spec.radius_mm = 12.0;
    spec.blur_mm = 2.0;
    spec.background = -1000.0;
    spec.material = 1000.0;
    const Volume v = make_phantom(spec);
    // Voxel (20 + x, 20, 20) sits at world (x, 0, 0): signed distance x - 12.
    const double phi1 = 0.8413447460685429;  // Phi(1)
    EXPECT_NEAR(v.value(20, 20, 20), 1000.0, 1e-3);
    EXPECT_NEAR(v.value(32, 20, 20), 0.0, 1e-3);                        // d = 0
    EXPECT_NEAR(v.value(30, 20, 20), -1000.0 + 2000.0 * phi1, 1e-3);     // d = -2 = -1 sigma
    EXPECT_NEAR(v.value(20, 34, 20), -1000.0 + 2000.0 * (1 - phi1), 1e-3);  // d = +2 along y
    EXPECT_NEAR(v.value(0, 0, 0), -1000.0, 1e-3);
}

TEST(MakePhantom, ThresholdedSphereVolume) {
    // Voxels with value above the mid level are those with d < 0 (the profile is symmetric),
    // so their count times the voxel volume estimates 4/3 pi r^3; for r = 20 voxels the
    // lattice-count error is well under 1 %.
    PhantomSpec spec;
    spec.dims = Vec3i(64);
    spec.spacing = Vec3d(0.5);
    spec.radius_mm = 10.0;
    spec.blur_mm = 0.5;
    spec.type = VoxelType::u16;
    spec.material = 1000.0;
    const Volume v = make_phantom(spec);
    const uint16_t* p = v.data<uint16_t>();
    size_t inside = 0;
    for (size_t i = 0; i < v.voxel_count(); ++i) inside += p[i] > 500;
    const double measured = double(inside) * 0.125;
    const double truth = 4.0 / 3.0 * kPi * 1000.0;
    EXPECT_NEAR(measured / truth, 1.0, 0.01) << measured << " vs " << truth;
}

TEST(MakePhantom, VoxelsEqualTheAnalyticField) {
    for (PhantomKind kind : {PhantomKind::torus, PhantomKind::marschner_lobb, PhantomKind::shepp_logan}) {
        PhantomSpec spec;
        spec.kind = kind;
        spec.dims = Vec3i(17, 19, 21);
        spec.type = VoxelType::f32;
        const Volume v = make_phantom(spec);
        const auto field = phantom_field(spec);
        for (int k = 0; k < 21; k += 4)
            for (int j = 0; j < 19; j += 3)
                for (int i = 0; i < 17; i += 2)
                    EXPECT_FLOAT_EQ(float(v.value(i, j, k)),
                                    float(field(v.geometry().world_from_index(Vec3d(i, j, k))).value))
                        << phantom_kind_name(kind);
    }
}

TEST(MakePhantom, SheppLoganCentreVoxel) {
    PhantomSpec spec;
    spec.kind = PhantomKind::shepp_logan;
    spec.dims = Vec3i(33);
    spec.blur_mm = 0.0;  // the table itself; on this coarse grid a 1 mm blur reaches the centre
    const Volume v = make_phantom(spec);
    EXPECT_EQ(v.value(16, 16, 16), std::round(255.0 * (1 - 0.8)));
}

TEST(MakePhantom, BlurredSheppLoganKeepsTheTableAwayFromEdgesAndIsSmoothAcrossThem) {
    SheppLoganParams sharp{Vec3d(80.0), false, 0.0, 1000.0, 0.0};
    SheppLoganParams soft = sharp;
    soft.blur_mm = 0.8;
    // Inside the brain, millimetres from every edge: the same value.
    const Vec3d deep(0.0, -0.3 * 80.0, -0.35 * 80.0);
    EXPECT_NEAR(shepp_logan_field(deep, soft).value, shepp_logan_field(deep, sharp).value, 1e-6);
    // Across the skull's outer surface along x (a = 0.69): the blurred value passes 500 at the
    // surface and changes by less than 40% of the step per 0.5 mm.
    const double x_surface = 0.69 * 80.0;
    EXPECT_NEAR(shepp_logan_field(Vec3d(x_surface, 0, 0), soft).value, 500.0, 5.0);
    double prev = shepp_logan_field(Vec3d(x_surface - 3.0, 0, 0), soft).value;
    for (double x = x_surface - 2.5; x <= x_surface + 3.0; x += 0.5) {
        const double v = shepp_logan_field(Vec3d(x, 0, 0), soft).value;
        EXPECT_LT(std::abs(v - prev), 400.0) << x;
        prev = v;
    }
}

TEST(MakePhantom, DeterministicAcrossThreadCounts) {
    PhantomSpec spec;
    spec.kind = PhantomKind::marschner_lobb;
    spec.dims = Vec3i(24, 20, 40);
    spec.type = VoxelType::f32;
    spec.noise = 5.0;
    spec.seed = 42;
    Volume one, two;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = make_phantom(spec);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = make_phantom(spec);
    }
    ASSERT_EQ(one.size_bytes(), two.size_bytes());
    EXPECT_EQ(std::memcmp(one.bytes().data(), two.bytes().data(), one.size_bytes()), 0);

    spec.seed = 43;
    const Volume other = make_phantom(spec);
    EXPECT_NE(std::memcmp(one.bytes().data(), other.bytes().data(), one.size_bytes()), 0);
}

TEST(MakePhantom, NoiseHasTheRequestedSpread) {
    PhantomSpec spec;
    spec.dims = Vec3i(32);
    spec.type = VoxelType::f32;
    spec.radius_mm = 100.0;  // the whole grid is material: constant field
    spec.material = 100.0;
    spec.noise = 10.0;
    const Volume v = make_phantom(spec);
    double sum = 0, sum2 = 0;
    const float* p = v.data<float>();
    const size_t n = v.voxel_count();
    for (size_t i = 0; i < n; ++i) sum += p[i], sum2 += double(p[i]) * p[i];
    const double mean = sum / double(n), sd = std::sqrt(sum2 / double(n) - mean * mean);
    EXPECT_NEAR(mean, 100.0, 0.1);  // 3 sigma of the mean of 32768 samples is 0.17
    EXPECT_NEAR(sd, 10.0, 0.15);
}

TEST(MakePhantom, QuantisationRoundsAndClamps) {
    PhantomSpec spec;
    spec.dims = Vec3i(21);
    spec.blur_mm = 0.0;
    spec.background = -100.0;  // below u8
    spec.material = 400.0;     // above u8
    const Volume u8 = make_phantom(spec);
    EXPECT_EQ(u8.value(10, 10, 10), 255.0);
    EXPECT_EQ(u8.value(0, 0, 0), 0.0);

    spec.type = VoxelType::i16;
    spec.background = -1000.4;
    spec.material = 40000.6;  // above i16
    const Volume i16 = make_phantom(spec);
    EXPECT_EQ(i16.value(0, 0, 0), -1000.0);
    EXPECT_EQ(i16.value(10, 10, 10), 32767.0);
    spec.material = 1000.5;  // half rounds away from zero
    EXPECT_EQ(make_phantom(spec).value(10, 10, 10), 1001.0);
    EXPECT_EQ(i16.min_value(), -1000.0);
}

TEST(MakePhantom, KindNamesAndValidation) {
    EXPECT_EQ(phantom_kind_names(), (std::vector<std::string>{"sphere", "torus", "marschner-lobb", "shepp-logan"}));
    PhantomKind k;
    EXPECT_TRUE(parse_phantom_kind("Shepp_Logan", k));
    EXPECT_EQ(k, PhantomKind::shepp_logan);
    EXPECT_FALSE(parse_phantom_kind("cube", k));

    PhantomSpec spec;
    spec.dims = Vec3i(0, 4, 4);
    EXPECT_THROW(make_phantom(spec), Error);
    spec = PhantomSpec{};
    spec.kind = PhantomKind::torus;
    spec.radius_mm = 5;
    spec.minor_radius_mm = 6;
    EXPECT_THROW(make_phantom(spec), Error);
    spec = PhantomSpec{};
    spec.noise = -1;
    EXPECT_THROW(make_phantom(spec), Error);
}
