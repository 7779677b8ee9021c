// The ray caster's empty-space skipping as a scan of sample points: a ray's points
// t_k = (k + jitter) dt (the global grid of integrator/ray_march.h) are placed a vector at a time,
// each looks up the occupancy of the cell it falls in, and the occupied ones are packed in ray
// order for the value batches (integrator/dvr_marcher.h). It replaces the two-level DDA walk
// for the batched paths: that walk did scalar work per macrocell, per fine cell and per sample
// (38 % of a shaded CT frame), where the scan does a few vector operations per 16 points.
//
// Empty stretches are leapt over rather than scanned: the grid keeps, per cell, its chessboard
// distance L (in cells) to the nearest occupied cell, so every cell within L - 1 of it is empty
// too; after a vector whose last point lies in such a cell, the scan jumps over the points that
// stay within (L - 1) C - 1 voxels of it along every axis (Cohen & Sheffer's proximity clouds,
// "Proximity clouds: an acceleration technique for 3D grid traversal", 1994). A leap is a few
// scalar operations on a vector already gathered, where the walk's leaps had to restart its DDA.
//
// The same samples as the walk's, up to zero-opacity ones at cell faces: a cell of the occupancy
// grid covers index range [c C, (c + 1) C] (volume/macrocell_grid.h), and a point is looked up in
// the cell holding its reconstruction cell (Sampler's min(int(x), n - 2) per axis), so every voxel
// its filter reads is one the cell's bounds include, and a point in an unoccupied cell is
// transparent. Where the walk's crossing times and the scan's cells round differently at a face,
// the sample one takes and the other skips has opacity 0 in both.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "voxray/core/math.h"

namespace voxray {

class OccupiedSamples {
public:
    // The points one call may hold: a full batch of kBatch and what one vector adds beyond it.
    static constexpr int kBatch = 16;
    static constexpr int kCapacity = 2 * kBatch;

    // Points in ray order, waiting for the value batches.
    struct Points {
        alignas(64) float t[kCapacity];
        alignas(64) float x[kCapacity];
        alignas(64) float y[kCapacity];
        alignas(64) float z[kCapacity];
        int n = 0;
        // Drops the first `count` points (a batch taken), keeping the rest in order.
        void drop_front(int count);
    };

    // A ray in index space and its samples' grid.
    struct Ray {
        Vec3f o, d;
        float dt = 0.f, jitter = 0.f;
        float t1 = 0.f;  // the last sample's t is at most this (finite: a ray clipped to the grid)
    };

    OccupiedSamples() = default;
    // `occupied`: one byte per cell of `cells` cells of `cell_size` (a power of two) voxels each,
    // non-zero where the classification can be visible, on a grid of `dims` voxels. Empty (and
    // unusable) when the sizes disagree or the cells overflow 32-bit indices.
    OccupiedSamples(const std::vector<uint8_t>& occupied, const Vec3i& cells, int cell_size, const Vec3i& dims);
    // The same occupancy with distances bounded from below by `coarse`'s (a grid of the same
    // voxels whose cells are a multiple of these and hold every occupied one of them): no
    // chamfer pass over the small cells (at 512^3 and 2-voxel cells it took 1.5 s of scene
    // build), leaps and tile margins a little shorter near the data. Empty when they disagree.
    OccupiedSamples(const std::vector<uint8_t>& occupied, const Vec3i& cells, int cell_size, const Vec3i& dims,
                    const OccupiedSamples& coarse);

    bool empty() const { return m_count == 0; }
    size_t size_bytes() const { return m_distance.size(); }
    // Per cell, x fastest: min(255, chessboard distance in cells to the nearest occupied cell),
    // 0 on occupied cells, 255 everywhere when none is (cells outside the grid count as empty);
    // with a coarse grid, a lower bound of it.
    std::span<const uint8_t> distances() const { return {m_distance.data(), m_count}; }

    // The index of the ray's last point: the largest k with (k + jitter) dt <= t1, as the scan
    // computes t. The points from k on that the scan passed over without handing them out
    // number min(k_after, last_index + 1) - k - handed.
    static long long last_index(const Ray& ray);

    // Appends the occupied points from index k on to `out`, advancing k, until `out` holds at
    // least kBatch points or the ray's points end. Returns false once they have ended (every point
    // with t <= ray.t1 was looked at).
    bool operator()(const Ray& ray, long long& k, Points& out) const;

    // The index of the first point from k on whose cell lies within `margin` cells (chessboard)
    // of an occupied one, or last_index(ray) + 1 when none does. The points before it are
    // certified empty with room to spare: every point within margin C - 1 voxels of one of them
    // (along each axis) lies in an empty cell, so rays that stay that close to this one (a camera
    // tile around one of its rays) can skip them (integrator/tile_spans.h). Leaps like the scan.
    long long first_near_occupied(const Ray& ray, long long k, int margin) const;
    // The index of the first point from k on whose cell is more than `margin` cells from every
    // occupied one (where such a bundle's rays see nothing again), or last_index(ray) + 1.
    long long first_far_from_occupied(const Ray& ray, long long k, int margin) const;
    int cell_size() const { return 1 << m_shift; }

private:
    // Whether the sizes agree and the cells fit 32-bit indices (else the grid stays empty).
    static bool fits(const std::vector<uint8_t>& occupied, const Vec3i& cells, int cell_size, const Vec3i& dims);
    long long seek(const Ray& ray, long long k, int margin, bool near) const;

    std::vector<uint8_t> m_distance;  // distances(), padded: the kernel reads a 32-bit word at each cell
    Vec3i m_cells{0}, m_dims{0};
    int m_shift = 0;
    size_t m_count = 0;  // cells
};

}  // namespace voxray
