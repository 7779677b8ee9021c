// OccupiedSamples against a brute force that looks at every point of the ray one by one: the
// scan (with its leaps over empty cells) must hand out exactly the points whose reconstruction
// cell lies in an occupied cell, in ray order, and its chessboard distances must be the
// definition's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "../simd_targets_test_util.h"
#include "voxray/volume/occupied_samples.h"

namespace voxray {
namespace {

struct Grid {
    Vec3i dims, cells;
    int cell_size;
    std::vector<uint8_t> occupied;
    size_t index(int x, int y, int z) const { return (size_t(z) * size_t(cells.y) + size_t(y)) * size_t(cells.x) + size_t(x); }
};

// Blobs of occupied cells in an otherwise empty grid: long empty runs (where the scan leaps) next
// to occupied cells (where a leap one cell too long would skip points).
Grid blob_grid(std::mt19937& rng, const Vec3i& dims, int cell_size, int blobs) {
    Grid g{dims, Vec3i(0), cell_size, {}};
    for (int a = 0; a < 3; ++a) g.cells[a] = std::max(1, (dims[a] - 1 + cell_size - 1) / cell_size);
    g.occupied.assign(size_t(g.cells.x) * g.cells.y * g.cells.z, 0);
    std::uniform_int_distribution<int> cx(0, g.cells.x - 1), cy(0, g.cells.y - 1), cz(0, g.cells.z - 1);
    for (int b = 0; b < blobs; ++b) {
        const int x = cx(rng), y = cy(rng), z = cz(rng);
        g.occupied[g.index(x, y, z)] = 1;
        if (b % 3 == 0 && x + 1 < g.cells.x) g.occupied[g.index(x + 1, y, z)] = 1;
    }
    return g;
}

// The reconstruction cell's occupancy cell, as the scan's contract states it.
int cell_of(float x, int n, int cells, int cell_size) {
    x = std::min(std::max(x, 0.f), float(n - 1));
    return std::min(std::min(int(x), n - 2) / cell_size, cells - 1);
}

struct Point {
    float t, x, y, z;
};

// o + t d as the scan's target computes it: one fused operation, or a product rounded and then a
// sum (volatile: the compiler must not fuse them itself).
float position(float t, float d, float o, bool fused) {
    if (fused) return std::fma(t, d, o);
    volatile float product = t * d;
    return product + o;
}

std::vector<Point> brute_force(const Grid& g, const OccupiedSamples::Ray& r, long long k, uint64_t& looked_at, bool fused) {
    std::vector<Point> out;
    for (;; ++k) {
        const float t = (float(k) + r.jitter) * r.dt;
        if (!(t <= r.t1)) break;
        ++looked_at;
        const float x = position(t, r.d.x, r.o.x, fused), y = position(t, r.d.y, r.o.y, fused), z = position(t, r.d.z, r.o.z, fused);
        const size_t c = g.index(cell_of(x, g.dims.x, g.cells.x, g.cell_size), cell_of(y, g.dims.y, g.cells.y, g.cell_size),
                                 cell_of(z, g.dims.z, g.cells.z, g.cell_size));
        if (g.occupied[c]) out.push_back({t, x, y, z});
    }
    return out;
}

std::vector<Point> scanned(const OccupiedSamples& scan, const OccupiedSamples::Ray& r, long long k, uint64_t& skipped) {
    std::vector<Point> out;
    OccupiedSamples::Points b;
    const long long first = k;
    for (bool more = true; more;) {
        more = scan(r, k, b);
        for (int i = 0; i < b.n; ++i) out.push_back({b.t[i], b.x[i], b.y[i], b.z[i]});
        b.n = 0;
    }
    skipped = uint64_t(std::min(k, OccupiedSamples::last_index(r) + 1) - first) - out.size();
    return out;
}

// From a point of the grid in a random direction, with anisotropic index steps (a direction per
// millimetre in index space need not be unit length); every seventh along an axis.
OccupiedSamples::Ray random_ray(std::mt19937& rng, const Vec3i& dims, int ray) {
    std::uniform_real_distribution<float> u(0.f, 1.f);
    OccupiedSamples::Ray r;
    r.o = Vec3f(u(rng) * float(dims.x - 1), u(rng) * float(dims.y - 1), u(rng) * float(dims.z - 1));
    Vec3f d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
    if (ray % 7 == 0) d = Vec3f(ray % 2 ? 1.f : -1.f, 0.f, 0.f);
    r.d = glm::normalize(d) * Vec3f(1.f, 1.25f, 0.6f);
    r.dt = 0.2f + 0.6f * u(rng);
    r.jitter = u(rng);
    r.t1 = 80.f * u(rng);
    return r;
}

TEST(OccupiedSamples, HandsOutExactlyTheOccupiedPointsInRayOrder) {
    test::for_each_simd_target([&](int64_t target) {
        std::mt19937 rng(20261225);
        std::uniform_real_distribution<float> u(0.f, 1.f);
        size_t points = 0, rays_with_points = 0;
        for (int cell_size : {4, 8}) {
            for (int trial = 0; trial < 6; ++trial) {
                const Vec3i dims(40 + trial * 9, 33 + trial * 5, 21 + trial * 7);
                const Grid g = blob_grid(rng, dims, cell_size, 12 + 4 * trial);
                const OccupiedSamples scan(g.occupied, g.cells, cell_size, dims);
                ASSERT_FALSE(scan.empty());
                for (int ray = 0; ray < 400; ++ray) {
                    const OccupiedSamples::Ray r = random_ray(rng, dims, ray);
                    const long long k = (long long)std::ceil(-2.f / r.dt - r.jitter);
                    uint64_t looked_at = 0, skipped = 0;
                    const std::vector<Point> want = brute_force(g, r, k, looked_at, test::fuses_multiply_add(target)), got = scanned(scan, r, k, skipped);
                    ASSERT_EQ(got.size(), want.size()) << "cell size " << cell_size << " trial " << trial << " ray " << ray;
                    // Every point is either handed out or passed over, once (the count the marcher
                    // reports as skipped).
                    ASSERT_EQ(skipped + got.size(), looked_at) << "ray " << ray;
                    if (looked_at > 0) {
                        ASSERT_EQ(OccupiedSamples::last_index(r), k + (long long)looked_at - 1) << "ray " << ray;
                    }
                    for (size_t i = 0; i < want.size(); ++i) {
                        ASSERT_EQ(got[i].t, want[i].t) << "point " << i << " of ray " << ray;
                        ASSERT_EQ(got[i].x, want[i].x);
                        ASSERT_EQ(got[i].y, want[i].y);
                        ASSERT_EQ(got[i].z, want[i].z);
                    }
                    points += want.size();
                    rays_with_points += want.empty() ? 0 : 1;
                }
            }
        }
        // The rays met the blobs often enough for the comparison to mean something.
        EXPECT_GT(rays_with_points, 600u);
        EXPECT_GT(points, 20000u);
    });
}

TEST(OccupiedSamples, StopsWithAFullBatchAndGoesOnWhereItStopped) {
    test::for_each_simd_target([&] {
        // Every cell occupied: each call hands out at least kBatch points, and the calls together
        // every point once.
        const Vec3i dims(64, 8, 8), cells(16, 2, 2);
        const OccupiedSamples scan(std::vector<uint8_t>(64, 1), cells, 4, dims);
        OccupiedSamples::Ray r{Vec3f(0.f, 3.f, 3.f), Vec3f(1.f, 0.f, 0.f), 0.5f, 0.f, 63.f};
        long long k = 0;
        OccupiedSamples::Points b;
        int total = 0;
        EXPECT_TRUE(scan(r, k, b));
        EXPECT_GE(b.n, OccupiedSamples::kBatch);
        EXPECT_EQ(b.t[0], 0.f);
        while (true) {
            total += std::min(b.n, OccupiedSamples::kBatch);
            const bool full = b.n >= OccupiedSamples::kBatch;
            b.drop_front(std::min(b.n, OccupiedSamples::kBatch));
            if (!full) break;
            if (!scan(r, k, b) && b.n < OccupiedSamples::kBatch) {
                total += b.n;
                break;
            }
        }
        EXPECT_EQ(total, 127);  // t = 0, 0.5, ..., 63
    });
}

TEST(OccupiedSamples, DistancesAreTheChessboardDistancesToTheNearestOccupiedCell) {
    std::mt19937 rng(7);
    const Vec3i dims(61, 45, 37);
    const Grid g = blob_grid(rng, dims, 4, 4);
    const OccupiedSamples scan(g.occupied, g.cells, 4, dims);
    const auto d = scan.distances();
    ASSERT_EQ(d.size(), g.occupied.size());
    for (int z = 0; z < g.cells.z; ++z)
        for (int y = 0; y < g.cells.y; ++y)
            for (int x = 0; x < g.cells.x; ++x) {
                int best = 255;
                for (int c = 0; c < int(g.occupied.size()); ++c)
                    if (g.occupied[size_t(c)]) {
                        const int cx = c % g.cells.x, cy = c / g.cells.x % g.cells.y, cz = c / (g.cells.x * g.cells.y);
                        best = std::min(best, std::max({std::abs(cx - x), std::abs(cy - y), std::abs(cz - z)}));
                    }
                ASSERT_EQ(int(d[g.index(x, y, z)]), best) << x << " " << y << " " << z;
            }
    // With nothing occupied, every cell is as far as a byte says.
    const OccupiedSamples none(std::vector<uint8_t>(g.occupied.size(), 0), g.cells, 4, dims);
    EXPECT_EQ(*std::min_element(none.distances().begin(), none.distances().end()), 255);
}

// first_near_occupied against the definition, point by point: the first point whose cell is
// within `margin` cells (chessboard) of an occupied cell, or last_index + 1. Its leaps over far
// cells must never pass such a point, for any margin, cell size and ray. And
// first_far_from_occupied from there: the first point beyond the margin again.
TEST(OccupiedSamples, FirstNearAndFirstFarAreThePointsTheDefinitionGives) {
    test::for_each_simd_target([&] {
        std::mt19937 rng(1225);
        std::uniform_real_distribution<float> u(0.f, 1.f);
        int found = 0, none = 0, leapt = 0;
        for (int cell_size : {2, 4}) {
            for (int trial = 0; trial < 4; ++trial) {
                const Vec3i dims(50 + trial * 11, 41 + trial * 3, 29 + trial * 9);
                const Grid g = blob_grid(rng, dims, cell_size, 6 + 3 * trial);
                const OccupiedSamples scan(g.occupied, g.cells, cell_size, dims);
                const auto distance = scan.distances();
                for (int ray = 0; ray < 300; ++ray) {
                    OccupiedSamples::Ray r;
                    r.o = Vec3f(u(rng) * float(dims.x - 1), u(rng) * float(dims.y - 1), u(rng) * float(dims.z - 1));
                    Vec3f d(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f);
                    if (ray % 5 == 0) d = Vec3f(0.f, ray % 2 ? 1.f : -1.f, 0.f);
                    r.d = glm::normalize(d) * Vec3f(0.8f, 1.f, 1.3f);
                    r.dt = 0.25f + 0.5f * u(rng);
                    r.jitter = 0.f;
                    r.t1 = 90.f * u(rng);
                    const int margin = ray % 4;
                    const long long k0 = (long long)std::floor(-1.f / r.dt);
                    // The first point from k on whose cell's distance is near (<= margin) or not.
                    auto first_point = [&](long long k, bool near) {
                        for (const long long end = OccupiedSamples::last_index(r) + 1; k < end; ++k) {
                            const float t = float(k) * r.dt;
                            const float x = std::fma(t, r.d.x, r.o.x), y = std::fma(t, r.d.y, r.o.y), z = std::fma(t, r.d.z, r.o.z);
                            const size_t c = g.index(cell_of(x, dims.x, g.cells.x, cell_size), cell_of(y, dims.y, g.cells.y, cell_size),
                                                     cell_of(z, dims.z, g.cells.z, cell_size));
                            if ((distance[c] <= margin) == near) return k;
                        }
                        return OccupiedSamples::last_index(r) + 1;
                    };
                    const long long want = first_point(k0, true);
                    const long long got = scan.first_near_occupied(r, k0, margin);
                    ASSERT_EQ(got, want) << "cell size " << cell_size << " trial " << trial << " ray " << ray << " margin " << margin;
                    // And from there the first point that is not near (first_far_from_occupied).
                    const long long want_far = first_point(want, false);
                    ASSERT_EQ(scan.first_far_from_occupied(r, want, margin), want_far) << "ray " << ray << " margin " << margin;
                    if (want > OccupiedSamples::last_index(r)) ++none;
                    else ++found;
                    leapt += want - k0 > 40 ? 1 : 0;
                }
            }
        }
        EXPECT_GT(found, 300);
        EXPECT_GT(none, 100);
        EXPECT_GT(leapt, 200) << "long empty stretches before the first near point, where the leaps count";
    });
}

// Distances bounded from a coarse grid's (what the scene builds for its 2-voxel scan cells, from
// the 4-voxel fine cells): 0 exactly on the occupied cells, never above the exact chessboard
// distance elsewhere, and a scan with them hands out exactly the brute force's points.
TEST(OccupiedSamples, DistancesFromACoarseGridAreLowerBoundsAndScanTheSame) {
    test::for_each_simd_target([&](int64_t target) {
        std::mt19937 rng(2412);
        std::uniform_real_distribution<float> u(0.f, 1.f);
        for (int trial = 0; trial < 4; ++trial) {
            const Vec3i dims(45 + trial * 7, 38 + trial * 5, 27 + trial * 3);
            const Grid fine = blob_grid(rng, dims, 2, 8 + 4 * trial);
            // The coarse grid: 4-voxel cells occupied wherever one of their 2-voxel cells is.
            Grid coarse{dims, Vec3i(0), 4, {}};
            for (int a = 0; a < 3; ++a) coarse.cells[a] = std::max(1, (dims[a] - 1 + 3) / 4);
            coarse.occupied.assign(size_t(coarse.cells.x) * coarse.cells.y * coarse.cells.z, 0);
            for (int z = 0; z < fine.cells.z; ++z)
                for (int y = 0; y < fine.cells.y; ++y)
                    for (int x = 0; x < fine.cells.x; ++x)
                        if (fine.occupied[fine.index(x, y, z)]) coarse.occupied[coarse.index(x / 2, y / 2, z / 2)] = 1;
            const OccupiedSamples coarse_scan(coarse.occupied, coarse.cells, 4, dims);
            const OccupiedSamples exact(fine.occupied, fine.cells, 2, dims), bounded(fine.occupied, fine.cells, 2, dims, coarse_scan);
            ASSERT_FALSE(bounded.empty());
            int below = 0;
            for (size_t c = 0; c < fine.occupied.size(); ++c) {
                ASSERT_EQ(bounded.distances()[c] == 0, fine.occupied[c] != 0) << "cell " << c;
                ASSERT_LE(bounded.distances()[c], exact.distances()[c]) << "cell " << c;
                below += bounded.distances()[c] < exact.distances()[c] ? 1 : 0;
            }
            EXPECT_GT(below, 0) << "the bound is not the exact distance everywhere (else the test shows nothing)";
            for (int ray = 0; ray < 300; ++ray) {
                const OccupiedSamples::Ray r = random_ray(rng, dims, ray);
                const long long k = (long long)std::ceil(-1.f / r.dt - r.jitter);
                uint64_t looked_at = 0, skipped = 0;
                const std::vector<Point> want = brute_force(fine, r, k, looked_at, test::fuses_multiply_add(target)), got = scanned(bounded, r, k, skipped);
                ASSERT_EQ(got.size(), want.size()) << "trial " << trial << " ray " << ray;
                for (size_t i = 0; i < want.size(); ++i) ASSERT_EQ(got[i].t, want[i].t) << "point " << i << " of ray " << ray;
            }
        }
        // A coarse grid that is not one refuses: its cells must be a multiple of these.
        const Vec3i dims(9, 9, 9);
        const OccupiedSamples same(std::vector<uint8_t>(64, 1), Vec3i(4, 4, 4), 2, dims);
        EXPECT_TRUE(OccupiedSamples(std::vector<uint8_t>(64, 1), Vec3i(4, 4, 4), 2, dims, same).empty());
    });
}

TEST(OccupiedSamples, RefusesGridsThatDoNotFit) {
    EXPECT_TRUE(OccupiedSamples(std::vector<uint8_t>(7), Vec3i(2, 2, 2), 4, Vec3i(9, 9, 9)).empty());  // too few flags
    EXPECT_TRUE(OccupiedSamples(std::vector<uint8_t>(8), Vec3i(2, 2, 2), 3, Vec3i(9, 9, 9)).empty());  // not a power of two
    EXPECT_TRUE(OccupiedSamples(std::vector<uint8_t>(8), Vec3i(2, 2, 2), 4, Vec3i(1, 9, 9)).empty());  // one voxel thick
    EXPECT_FALSE(OccupiedSamples(std::vector<uint8_t>(8), Vec3i(2, 2, 2), 4, Vec3i(9, 9, 9)).empty());
}

}  // namespace
}  // namespace voxray
