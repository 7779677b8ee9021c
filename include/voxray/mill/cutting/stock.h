// The voxel stock a toolpath cuts: a narrow-band signed distance grid, stored sparsely.
//
// phi(i,j,k) is the signed distance (mm) from the voxel centre to the stock surface, negative in
// material, clamped to [-band, +band] with band = band_voxels * voxel size. The grid is split
// into bricks of 8^3 voxels; a brick is either uniform (all material, phi = -band, or all air,
// phi = +band: no voxel memory) or allocated, holding its voxels as int16
//     q = round(phi / band * 32767),   phi = q * band / 32767,
// a step of band/32767 (1e-4 voxel for the default band of 3 voxels), far below the cut's own
// error. Voxels are cubes in an axis-aligned grid (GridGeometry with identity direction and
// equal spacing): the row scan in cut() relies on world x being index i.
//
// cut(tool, a, b): phi <- max(phi, -swept_sdf(tool, a, b, x)) for every voxel within band of the
// swept solid; voxels deep inside become air. Work grows with the swept volume: per row (j,k)
// only the x-interval where the swept bounding cylinder of the cutter, widened by band, can be
// is scanned; brick z-layers without material and uniform-air bricks are skipped whole, voxels
// already at +band are skipped; along a row the swept distance is 1-Lipschitz, so one
// evaluation s decides the next (|s| - band)/h voxels without evaluating them (s > band:
// unchanged; s < -band: air). Bricks that a cut leaves all air are freed.
//
// Sub-voxel occupancy, for removed volumes: occ(phi) = clamp(1/2 - phi/h, 0, 1) with h the voxel
// size (exact for a plane along a grid axis). Material volume = h^3 * sum of occ.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "voxray/mill/cutting/tool.h"
#include "voxray/volume/grid_geometry.h"
#include "voxray/volume/volume.h"

namespace voxray::mill {

struct StockOptions {
    double band_voxels = 3.0;                       // narrow band half-width, voxels (>= 1.5)
    uint64_t memory_cap_bytes = uint64_t(4) << 30;  // refuse grids (and cuts) needing more
    bool parallel = true;                           // TBB over brick z-layers in large moves
};

struct CutStats {
    double removed_mm3 = 0.0;        // occupancy removed x voxel volume
    uint64_t voxels_visited = 0;     // voxels of non-air bricks scanned (the work)
    uint64_t voxels_evaluated = 0;   // of those, swept distance evaluations
    uint64_t voxels_changed = 0;     // phi raised
    uint64_t bricks_allocated = 0;   // uniform material bricks the cut split
    uint64_t bricks_freed = 0;       // bricks the cut left all air
    void add(const CutStats& o);
};

struct CollisionStats {
    double volume_mm3 = 0.0;  // overlap of the swept shank/holder with material
    uint64_t voxels = 0;      // voxels where both overlap
    bool any() const { return voxels > 0; }
};

struct BrickCounts {
    uint64_t material = 0, air = 0, allocated = 0;
};

class Stock {
public:
    static constexpr int kBrick = 8;
    static constexpr int16_t kAirQ = 32767, kMaterialQ = -32767;
    // Material where sdf < 0. The callback must be 1-Lipschitz (a true distance or a lower bound
    // of it, like the exact box and cylinder distances): bricks whose centre is further than
    // band + half a brick diagonal from the surface are made uniform without sampling them.
    using Sdf = std::function<double(const Vec3d&)>;

    Stock(const GridGeometry& geometry, const Sdf& material_sdf, const StockOptions& options = {});

    // A grid of cubic voxels covering [lo, hi] plus margin_voxels on every side; voxel centres
    // sit at lo + (i - margin + 1/2) * voxel, so faces at lo and hi fall between voxel centres.
    static GridGeometry grid_around(const Vec3d& lo, const Vec3d& hi, double voxel_size, int margin_voxels);
    // Stock blocks in a grid_around them with band + 1 voxels of air margin.
    static Stock box(const Vec3d& lo, const Vec3d& hi, double voxel_size, const StockOptions& options = {});
    // A cylinder along z: base centre, radius, height.
    static Stock cylinder(const Vec3d& base_centre, double radius, double height, double voxel_size,
                          const StockOptions& options = {});

    // Removes the cutter swept from tip a to tip b. Deterministic for any thread count.
    CutStats cut(const Tool& tool, const Vec3d& a, const Vec3d& b);
    // Does the shank or holder swept a->b overlap material as it is now? Call it before cut().
    // Overlap volume ~ h^3 * sum occ(phi) * clamp(1/2 - s/h, 0, 1), s the swept body distance.
    CollisionStats collision(const Tool& tool, const Vec3d& a, const Vec3d& b) const;

    const GridGeometry& geometry() const { return m_geometry; }
    double voxel_size() const { return m_h; }
    double band() const { return m_band; }
    // phi at a voxel (mm); +band outside the grid.
    double sdf(int i, int j, int k) const;
    // Trilinear phi at a world point; +band beyond the voxel centres at the grid's edge.
    double sample(const Vec3d& world) const;
    // Material volume, mm^3 (sum of occupancies).
    double material_volume() const;
    // The dense signed distance as f32, same geometry; refused above the memory cap.
    Volume to_volume() const;

    size_t memory_bytes() const;
    BrickCounts brick_counts() const;
    Vec3i brick_dims() const { return m_bdims; }

private:
    using Brick = std::array<int16_t, kBrick * kBrick * kBrick>;
    enum class State : uint8_t { material, air, allocated };
    struct Range {  // an inclusive voxel-index box
        Vec3i lo, hi;
        bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    };

    size_t brick_id(int bi, int bj, int bk) const { return (size_t(bk) * m_bdims.y + bj) * m_bdims.x + bi; }
    static int voxel_in_brick(int i, int j, int k) { return ((k & 7) * kBrick + (j & 7)) * kBrick + (i & 7); }
    double phi_of(int16_t q) const { return double(q) * m_band / 32767.0; }
    int16_t q_of(double phi) const;
    int16_t q_at(int i, int j, int k) const;
    Brick& allocate(size_t id, int16_t fill);
    bool fits(uint64_t more_bricks) const;  // within the memory cap with that many more bricks?
    void check_allocation(uint64_t more_bricks) const;  // throws when it does not fit
    // Voxel indices whose centres may lie within `pad` of a part swept a->b.
    static void check_move(const Vec3d& a, const Vec3d& b);  // throws on non-finite end points
    Range sweep_range(const Profile& part, const Vec3d& a, const Vec3d& b, double pad) const;
    CutStats cut_layer(const Profile& cutter, const Vec3d& a, const Vec3d& b, const Range& range, int bk);

    GridGeometry m_geometry;
    StockOptions m_options;
    double m_h = 0.0, m_band = 0.0;
    Vec3i m_bdims{0};
    std::vector<State> m_state;
    std::vector<std::unique_ptr<Brick>> m_bricks;
    // Bricks not all air, per brick z-layer: a move skips the layers above the stock (most of a
    // long tool's height) without scanning their rows.
    std::vector<uint32_t> m_layer_live;
    uint64_t m_allocated = 0;  // bricks holding voxels
};

// Exact signed distances of the standard stock shapes, for Stock and for tests.
double box_sdf(const Vec3d& p, const Vec3d& lo, const Vec3d& hi);
double cylinder_z_sdf(const Vec3d& p, const Vec3d& base_centre, double radius, double height);

}  // namespace voxray::mill
