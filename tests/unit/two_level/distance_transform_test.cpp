// The exact Euclidean distance transform (Felzenszwalb & Huttenlocher) against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "voxray/volume/distance_transform.h"

using namespace voxray;

TEST(DistanceTransform, EqualsBruteForceOnAnAnisotropicGrid) {
    const Vec3i dims(7, 5, 6);
    const Vec3d spacing(1.0, 0.5, 2.0);
    std::mt19937 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        std::vector<uint8_t> feature(size_t(dims.x * dims.y * dims.z));
        for (uint8_t& f : feature) f = rng() % 17 == 0;
        feature[size_t(trial)] = 1;
        const std::vector<float> d = euclidean_distance_transform(feature, dims, spacing);
        double worst = 0.0;
        for (int k = 0; k < dims.z; ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    double best = std::numeric_limits<double>::infinity();
                    for (int c = 0; c < dims.z; ++c)
                        for (int b = 0; b < dims.y; ++b)
                            for (int a = 0; a < dims.x; ++a)
                                if (feature[size_t((c * dims.y + b) * dims.x + a)]) {
                                    const Vec3d r = Vec3d(a - i, b - j, c - k) * spacing;
                                    best = std::min(best, std::sqrt(glm::dot(r, r)));
                                }
                    worst = std::max(worst, std::abs(double(d[size_t((k * dims.y + j) * dims.x + i)]) - best));
                }
        std::printf("  trial %d: largest |EDT - brute force| = %.3g mm\n", trial, worst);
        EXPECT_LT(worst, 1e-5);
    }
}

TEST(DistanceTransform, NoFeatureIsInfinitelyFar) {
    const std::vector<float> d = euclidean_distance_transform(std::vector<uint8_t>(8, 0), Vec3i(2), Vec3d(1.0));
    for (float v : d) EXPECT_TRUE(std::isinf(v));
}

TEST(DistanceTransform, FeatureTransformFindsTheNearestFeature) {
    // Each voxel gets the payload of a nearest feature voxel: its distance to that feature
    // equals the brute-force minimum (ties may go to either).
    const Vec3i dims(9, 7, 8);
    const Vec3d spacing(1.0, 0.5, 2.0);
    std::mt19937 rng(11);
    for (int trial = 0; trial < 5; ++trial) {
        const size_t n = size_t(dims.x * dims.y * dims.z);
        std::vector<uint32_t> payload(n, kNoFeature);
        std::vector<Vec3i> where;  // payload -> its voxel
        for (size_t i = 0; i < n; ++i)
            if (rng() % 23 == 0 || i == size_t(trial)) {
                payload[i] = uint32_t(where.size());
                where.push_back(Vec3i(int(i % size_t(dims.x)), int(i / size_t(dims.x) % size_t(dims.y)), int(i / size_t(dims.x * dims.y))));
            }
        const std::vector<uint32_t> nearest = euclidean_feature_transform(payload, dims, spacing);
        double worst = 0.0;
        for (int k = 0; k < dims.z; ++k)
            for (int j = 0; j < dims.y; ++j)
                for (int i = 0; i < dims.x; ++i) {
                    double best = std::numeric_limits<double>::infinity();
                    for (const Vec3i& w : where) {
                        const Vec3d r = Vec3d(w - Vec3i(i, j, k)) * spacing;
                        best = std::min(best, std::sqrt(glm::dot(r, r)));
                    }
                    const uint32_t got = nearest[size_t((k * dims.y + j) * dims.x + i)];
                    ASSERT_LT(got, where.size());
                    const Vec3d r = Vec3d(where[got] - Vec3i(i, j, k)) * spacing;
                    worst = std::max(worst, std::sqrt(glm::dot(r, r)) - best);
                }
        std::printf("  trial %d: %zu features, largest distance to the chosen one over the nearest %.3g mm\n", trial, where.size(), worst);
        EXPECT_LT(worst, 1e-6);
    }
    // None: no payload anywhere.
    const std::vector<uint32_t> none = euclidean_feature_transform(std::vector<uint32_t>(size_t(dims.x * dims.y * dims.z), kNoFeature), dims, spacing);
    for (uint32_t v : none) ASSERT_EQ(v, kNoFeature);
}
