// Stock construction, the memory cap, and read access.
#include "voxray/mill/cutting/stock.h"

#include <sstream>

namespace voxray::mill {

namespace {

std::string mib(double bytes) {
    std::ostringstream s;
    s.precision(4);
    s << bytes / double(1 << 20) << " MiB";
    return s.str();
}

}  // namespace

void CutStats::add(const CutStats& o) {
    removed_mm3 += o.removed_mm3;
    voxels_visited += o.voxels_visited;
    voxels_evaluated += o.voxels_evaluated;
    voxels_changed += o.voxels_changed;
    bricks_allocated += o.bricks_allocated;
    bricks_freed += o.bricks_freed;
}

double box_sdf(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
    const Vec3d c = 0.5 * (lo + hi), e = 0.5 * (hi - lo);
    const Vec3d q = glm::abs(p - c) - e;
    return glm::length(glm::max(q, 0.0)) + std::min(std::max({q.x, q.y, q.z}), 0.0);
}

double cylinder_z_sdf(const Vec3d& p, const Vec3d& base, double radius, double height) {
    const double dr = std::hypot(p.x - base.x, p.y - base.y) - radius;
    const double dz = std::abs(p.z - (base.z + 0.5 * height)) - 0.5 * height;
    return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
}

GridGeometry Stock::grid_around(const Vec3d& lo, const Vec3d& hi, double h, int margin) {
    if (!(h > 0.0) || !std::isfinite(h)) throw Error("stock: voxel size must be positive, got " + std::to_string(h));
    if (!(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z)) throw Error("stock: the box must have positive size on every axis");
    GridGeometry g;
    g.spacing = Vec3d(h);
    const Vec3d cells = glm::ceil((hi - lo) / h - 1e-9);
    for (int a = 0; a < 3; ++a) {
        const double n = cells[a] + 2.0 * margin;
        // Checked before converting: a huge box or a tiny voxel must not wrap to a small int.
        if (!(n <= double(1 << 30))) {
            std::ostringstream s;
            s << "stock: " << n << " voxels along axis " << a << " (box " << hi[a] - lo[a] << " mm at " << h
              << " mm voxels) is too many";
            throw Error(s.str());
        }
        g.dims[a] = int(n);
    }
    g.origin = lo + (0.5 - double(margin)) * h;
    return g;
}

Stock Stock::box(const Vec3d& lo, const Vec3d& hi, double h, const StockOptions& options) {
    return Stock(grid_around(lo, hi, h, int(std::ceil(options.band_voxels)) + 1),
                 [lo, hi](const Vec3d& p) { return box_sdf(p, lo, hi); }, options);
}

Stock Stock::cylinder(const Vec3d& base, double radius, double height, double h, const StockOptions& options) {
    if (!(radius > 0.0 && height > 0.0)) throw Error("stock: cylinder radius and height must be positive");
    const Vec3d lo(base.x - radius, base.y - radius, base.z), hi(base.x + radius, base.y + radius, base.z + height);
    return Stock(grid_around(lo, hi, h, int(std::ceil(options.band_voxels)) + 1),
                 [=](const Vec3d& p) { return cylinder_z_sdf(p, base, radius, height); }, options);
}

Stock::Stock(const GridGeometry& g, const Sdf& material_sdf, const StockOptions& options)
    : m_geometry(g), m_options(options) {
    if (g.dims.x <= 0 || g.dims.y <= 0 || g.dims.z <= 0) throw Error("stock: the grid needs at least one voxel on every axis");
    if (!(g.spacing.x > 0.0) || g.spacing.y != g.spacing.x || g.spacing.z != g.spacing.x)
        throw Error("stock: voxels must be cubes (equal positive spacing on x, y and z)");
    if (g.direction != Mat3d(1.0)) throw Error("stock: the grid must be axis-aligned (identity direction)");
    if (!(options.band_voxels >= 1.5 && options.band_voxels <= 16.0))
        throw Error("stock: band_voxels must be in [1.5, 16], got " + std::to_string(options.band_voxels));
    m_h = g.spacing.x;
    m_band = options.band_voxels * m_h;
    m_bdims = (g.dims + (kBrick - 1)) / kBrick;
    // The brick grid itself, computed in double so that no product can wrap.
    const double bricks = double(m_bdims.x) * double(m_bdims.y) * double(m_bdims.z);
    const double grid_bytes = bricks * double(sizeof(State) + sizeof(std::unique_ptr<Brick>));
    if (grid_bytes > double(options.memory_cap_bytes))
        throw Error("stock: " + std::to_string(g.dims.x) + " x " + std::to_string(g.dims.y) + " x " +
                    std::to_string(g.dims.z) + " voxels need a brick grid of " + mib(grid_bytes) +
                    ", more than the memory cap of " + mib(double(options.memory_cap_bytes)));
    m_state.assign(size_t(bricks), State::air);
    m_bricks.resize(size_t(bricks));
    m_layer_live.assign(size_t(m_bdims.z), 0);

    // sdf is 1-Lipschitz: a brick whose centre is further than band + half its diagonal from the
    // surface is uniform.
    const double half_diag = 0.5 * (kBrick - 1) * std::sqrt(3.0) * m_h;
    Brick scratch;
    for (int bk = 0; bk < m_bdims.z; ++bk)
        for (int bj = 0; bj < m_bdims.y; ++bj)
            for (int bi = 0; bi < m_bdims.x; ++bi) {
                const size_t id = brick_id(bi, bj, bk);
                const Vec3d centre = g.origin + m_h * (Vec3d(bi, bj, bk) * double(kBrick) + 0.5 * (kBrick - 1));
                const double s = material_sdf(centre);
                if (s - half_diag >= m_band) continue;  // air
                if (s + half_diag <= -m_band) {
                    m_state[id] = State::material;
                    ++m_layer_live[size_t(bk)];
                    continue;
                }
                bool all_air = true, all_material = true;
                for (int k = 0; k < kBrick; ++k)
                    for (int j = 0; j < kBrick; ++j)
                        for (int i = 0; i < kBrick; ++i) {
                            const Vec3i ijk(bi * kBrick + i, bj * kBrick + j, bk * kBrick + k);
                            int16_t q = kAirQ;  // voxels past the grid's end count as air
                            if (ijk.x < g.dims.x && ijk.y < g.dims.y && ijk.z < g.dims.z)
                                q = q_of(material_sdf(g.origin + m_h * Vec3d(ijk)));
                            scratch[voxel_in_brick(i, j, k)] = q;
                            all_air &= q == kAirQ;
                            all_material &= q == kMaterialQ;
                        }
                if (all_air) continue;
                ++m_layer_live[size_t(bk)];
                if (all_material) {
                    m_state[id] = State::material;
                    continue;
                }
                check_allocation(1);
                allocate(id, 0) = scratch;
                ++m_allocated;
            }
}

int16_t Stock::q_of(double phi) const {
    const double q = std::round(std::clamp(phi / m_band, -1.0, 1.0) * 32767.0);
    return int16_t(q);
}

bool Stock::fits(uint64_t more) const {
    return double(memory_bytes()) + double(more) * double(sizeof(Brick)) <= double(m_options.memory_cap_bytes);
}

void Stock::check_allocation(uint64_t more) const {
    const double bytes = double(memory_bytes()) + double(more) * double(sizeof(Brick));
    if (!fits(more))
        throw Error("stock: " + std::to_string(m_allocated + more) + " allocated bricks would need " + mib(bytes) +
                    ", more than the memory cap of " + mib(double(m_options.memory_cap_bytes)));
}

Stock::Brick& Stock::allocate(size_t id, int16_t fill) {
    auto brick = std::make_unique<Brick>();
    brick->fill(fill);
    m_bricks[id] = std::move(brick);
    m_state[id] = State::allocated;
    return *m_bricks[id];
}

int16_t Stock::q_at(int i, int j, int k) const {
    const size_t id = brick_id(i / kBrick, j / kBrick, k / kBrick);
    switch (m_state[id]) {
        case State::air: return kAirQ;
        case State::material: return kMaterialQ;
        case State::allocated: break;
    }
    return (*m_bricks[id])[voxel_in_brick(i, j, k)];
}

double Stock::sdf(int i, int j, int k) const {
    const Vec3i& d = m_geometry.dims;
    if (i < 0 || j < 0 || k < 0 || i >= d.x || j >= d.y || k >= d.z) return m_band;
    return phi_of(q_at(i, j, k));
}

double Stock::sample(const Vec3d& world) const {
    const Vec3d u = (world - m_geometry.origin) / m_h;
    const Vec3d f = glm::floor(u);
    if (!(std::abs(f.x) < 1e9 && std::abs(f.y) < 1e9 && std::abs(f.z) < 1e9)) return m_band;
    const Vec3d w = u - f;
    const int i = int(f.x), j = int(f.y), k = int(f.z);
    double v = 0.0;
    for (int c = 0; c < 8; ++c) {
        const int di = c & 1, dj = (c >> 1) & 1, dk = c >> 2;
        const double wt = (di ? w.x : 1 - w.x) * (dj ? w.y : 1 - w.y) * (dk ? w.z : 1 - w.z);
        if (wt != 0.0) v += wt * sdf(i + di, j + dj, k + dk);
    }
    return v;
}

double Stock::material_volume() const {
    double sum = 0.0;
    const Vec3i& d = m_geometry.dims;
    for (int bk = 0; bk < m_bdims.z; ++bk)
        for (int bj = 0; bj < m_bdims.y; ++bj)
            for (int bi = 0; bi < m_bdims.x; ++bi) {
                const size_t id = brick_id(bi, bj, bk);
                if (m_state[id] == State::air) continue;
                const int ni = std::min(kBrick, d.x - bi * kBrick), nj = std::min(kBrick, d.y - bj * kBrick),
                          nk = std::min(kBrick, d.z - bk * kBrick);
                if (m_state[id] == State::material) {
                    sum += double(ni * nj * nk);
                    continue;
                }
                const Brick& b = *m_bricks[id];
                for (int k = 0; k < nk; ++k)
                    for (int j = 0; j < nj; ++j)
                        for (int i = 0; i < ni; ++i)
                            sum += std::clamp(0.5 - phi_of(b[voxel_in_brick(i, j, k)]) / m_h, 0.0, 1.0);
            }
    return sum * m_h * m_h * m_h;
}

Volume Stock::to_volume() const {
    const double bytes = double(m_geometry.voxel_count()) * 4.0;
    if (bytes > double(m_options.memory_cap_bytes))
        throw Error("stock: a dense copy needs " + mib(bytes) + ", more than the memory cap of " +
                    mib(double(m_options.memory_cap_bytes)));
    Volume v(m_geometry, VoxelType::f32);
    float* out = v.data<float>();
    const Vec3i& d = m_geometry.dims;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) out[v.index(i, j, k)] = float(phi_of(q_at(i, j, k)));
    v.name = "stock";
    v.value_unit = "mm";
    v.update_range();
    return v;
}

size_t Stock::memory_bytes() const {
    return m_state.size() * (sizeof(State) + sizeof(std::unique_ptr<Brick>)) + size_t(m_allocated) * sizeof(Brick);
}

BrickCounts Stock::brick_counts() const {
    BrickCounts c;
    for (State s : m_state) {
        if (s == State::material) ++c.material;
        else if (s == State::air) ++c.air;
        else ++c.allocated;
    }
    return c;
}

}  // namespace voxray::mill
