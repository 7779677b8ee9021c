// The macrocell bounds hold for every reconstruction filter: a property test samples each filter
// at random points of every cell (faces and corners included) against the cell's [min, max];
// the old bound (the cell's own voxels, right for trilinear only) is shown to fail for the cubic
// filters; and the ray caster's skipping with a cubic filter changes no pixel against a render
// that skips nothing.
#include <gtest/gtest.h>

#include "../render_core/ray_mode_util.h"
#include "every_filter.h"
#include "voxray/core/rng.h"
#include "voxray/classify/linear_opacity.h"
#include "voxray/volume/macrocell_grid.h"
#include "voxray/volume/sampler.h"

using namespace voxray;
using test_filters::FilterCase;
using test_filters::every_reconstruction_filter;

namespace {

// Mostly empty with sparse bright voxels, so cell ranges are tight and a filter that reads a
// neighbour cell's spike shows it.
Volume sparse_spikes(Vec3i dims, uint64_t seed) {
    GridGeometry g;
    g.dims = dims;
    Volume v(g, VoxelType::u8);
    Rng rng(seed, 0, 0);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) v.set_value(i, j, k, rng.uniform() < 0.01f ? 200.0 + 55.0 * rng.uniform() : 0.0);
    v.update_range();
    return v;
}

// The largest excess of a sampled value over its cell's bounds (0 when every sample is inside),
// over `per_cell` random points per cell, a third of them snapped to a face of the cell.
double worst_excess(const Volume& v, const SamplingDesc& desc, const SamplingData* data, const MacrocellGrid& cells,
                    int per_cell) {
    const Sampler<uint8_t> sampler(v, desc, data);
    const Vec3i n = cells.cells();
    const float C = float(cells.cell_size());
    const Vec3f top = Vec3f(v.dims() - 1);
    Rng rng(7, 0, 0);
    double worst = 0.0;
    for (int cz = 0; cz < n.z; ++cz)
        for (int cy = 0; cy < n.y; ++cy)
            for (int cx = 0; cx < n.x; ++cx) {
                const size_t c = cells.cell_index(cx, cy, cz);
                const Vec3f lo = Vec3f(cx, cy, cz) * C, hi = glm::min(lo + C, top);
                for (int s = 0; s < per_cell; ++s) {
                    Vec3f p = lo + Vec3f(rng.uniform(), rng.uniform(), rng.uniform()) * (hi - lo);
                    if (s % 3 == 0) {
                        const int axis = int(rng.uniform() * 3.f) % 3;
                        p[axis] = rng.uniform() < 0.5f ? lo[axis] : hi[axis];
                    }
                    const float f = sampler.value(p);
                    worst = std::max({worst, double(cells.min(c)) - f, f - double(cells.max(c))});
                }
            }
    return worst;
}

}  // namespace

TEST(MacrocellBounds, HoldForEveryReconstructionFilter) {
    const Volume v = sparse_spikes(Vec3i(33, 27, 20), 3);
    for (const FilterCase& fc : every_reconstruction_filter())
        for (int size : {MacrocellGrid::kCellSize, 2}) {  // the macrocells and the DVR scan's cells
            const auto data = prepare_sampling(v, fc.desc);
            const MacrocellGrid cells(v, fc.desc, data.get(), size);
            // Float rounding of the filter sums only: far below a grey level.
            EXPECT_LE(worst_excess(v, fc.desc, data.get(), cells, size == 2 ? 40 : 300), 1e-3) << fc.name << ", cells of " << size;
        }
}

// The occupancy computed without keeping the bounds (the DVR scan's cells) is the grid's, flag
// for flag, for every filter and cell size (the odd dims leave partial cells at the far faces).
TEST(MacrocellBounds, OccupancyWithoutTheGridIsTheGrids) {
    const Volume v = sparse_spikes(Vec3i(33, 27, 20), 5);
    const LinearOpacity opacity({{0.f, 0.f, 0.f}, {120.f, 0.f, 0.f}, {255.f, 0.5f, 0.f}});
    auto max_alpha = [&](float lo, float hi) { return opacity.max_alpha(lo, hi); };
    for (const FilterCase& fc : every_reconstruction_filter())
        for (int size : {1, 2, 3, 4, 8}) {
            const auto data = prepare_sampling(v, fc.desc);
            const MacrocellGrid cells(v, fc.desc, data.get(), size);
            const std::vector<uint8_t> expected = cells.occupancy(max_alpha);
            EXPECT_EQ(MacrocellGrid::cells_for(v.dims(), size), cells.cells()) << fc.name << ", cells of " << size;
            const std::vector<uint8_t> occupied = MacrocellGrid::occupancy(v, fc.desc, data.get(), size, max_alpha);
            size_t set = 0;
            for (uint8_t o : expected) set += o;
            EXPECT_GT(set, 0u) << "the spikes make some cells visible";
            if (size <= 4) EXPECT_LT(set, expected.size()) << "and leave others empty";  // 8^3 cells all hold spikes
            EXPECT_EQ(occupied, expected) << fc.name << ", cells of " << size;
        }
}

// The bound of the cell's own voxels -- what the grid used for every filter before -- misses what
// a cubic filter reads across the cell's faces. (Were this to pass, the widening would be waste.)
TEST(MacrocellBounds, OwnVoxelsBoundFailsForCubicFilters) {
    const Volume v = sparse_spikes(Vec3i(33, 27, 20), 3);
    const MacrocellGrid own_voxels(v);  // the trilinear bound
    for (const FilterCase& fc : every_reconstruction_filter()) {
        const auto data = prepare_sampling(v, fc.desc);
        const double excess = worst_excess(v, fc.desc, data.get(), own_voxels, 300);
        if (fc.desc.reconstruction == Reconstruction::nearest || fc.desc.reconstruction == Reconstruction::trilinear)
            EXPECT_LE(excess, 1e-3) << fc.name;
        else
            EXPECT_GT(excess, 1.0) << fc.name << ": the own-voxel bound should be exceeded";
    }
}

// Rays along z through cell 0 (index x < 8) close to its face with cell 1, whose first voxel
// layer (index 9) differs from everything else. The B-spline reads that layer from x > 7: a bright
// layer in an empty volume puts a faint tail into cell 0, whose own voxels are all 0. Catmull-Rom's
// negative lobe makes a dark layer in a uniform volume overshoot above the uniform value there.
// With the widened bounds the skipping DVR equals the DVR that skips nothing, pixel for pixel.
TEST(MacrocellBounds, CubicSkippingChangesNoPixel) {
    using namespace test_modes;
    struct Case {
        Reconstruction filter;
        double background, layer;
        LinearOpacity opacity;  // visible only where the filter's spill takes the value
    };
    const Case cases[] = {
        {Reconstruction::tricubic_bspline, 0.0, 100.0, LinearOpacity({{0.f, 0.f, 0.f}, {1e-3f, 0.05f, 0.f}, {100.f, 0.05f, 0.f}})},
        {Reconstruction::catmull_rom, 100.0, 0.0,
         LinearOpacity({{0.f, 0.f, 0.f}, {100.5f, 0.f, 0.f}, {100.6f, 0.05f, 0.f}, {200.f, 0.05f, 0.f}})},
    };
    for (const Case& c : cases) {
        GridGeometry g;
        g.dims = Vec3i(24, 24, 24);
        g.spacing = Vec3d(1.0);
        g.origin = Vec3d(-11.5);
        Volume v(g, VoxelType::f32);
        for (int k = 0; k < 24; ++k)
            for (int j = 0; j < 24; ++j)
                for (int i = 0; i < 24; ++i) v.set_value(i, j, k, i == 9 ? c.layer : c.background);
        v.update_range();
        SceneDesc desc = mode_scene(RenderDesc{}, 0.25f);
        desc.volumes[0].sampling.reconstruction = c.filter;
        desc.volumes[0].shading = false;
        desc.volumes[0].opacity = c.opacity;
        ModeRig skipping(desc, v);
        ModeRig every_cell(desc, v);
        std::fill(every_cell.scene.volumes[0].occupied.begin(), every_cell.scene.volumes[0].occupied.end(), uint8_t(1));
        every_cell.integrator = make_integrator(every_cell.scene, *every_cell.camera);
        // Index x = world x + 11.5: 7.2, 7.5, 7.7.
        for (float x : {-4.3f, -4.0f, -3.8f}) {
            const PixelSample a = skipping.trace(Vec3f(x, 0.3f, 100.f), Vec3f(0, 0, -1));
            const PixelSample b = every_cell.trace(Vec3f(x, 0.3f, 100.f), Vec3f(0, 0, -1));
            EXPECT_GT(b.rgba.a, 0.f) << name_of(c.filter) << ": the spill should be visible at x = " << x;
            EXPECT_EQ(a.rgba.a, b.rgba.a) << name_of(c.filter) << " at x = " << x;
        }
    }
}
