// The majorant grid bounds sigma_t everywhere, for every reconstruction filter and every form of
// the medium: a property test samples sigma_t at random points of every cell (faces included)
// against the cell's sigma_bar. A bound that fails here would bias delta and ratio tracking.
#include <gtest/gtest.h>

#include "../volume/every_filter.h"
#include "medium_test_util.h"
#include "voxray/core/rng.h"

using namespace voxray;
using namespace voxray::test_media;

namespace {

// CT-like: a noisy shell of dense material with sharp edges, mostly empty inside and out.
Volume ct_like(int n) {
    Rng rng(9, 0, 0);
    return field_volume(n, 0.8, [&](const Vec3d& p) {
        const double r = glm::length(p);
        const double shell = r > 6.0 && r < 9.0 ? 1400.0 : (r < 6.0 ? 40.0 : -900.0);
        return shell + 60.0 * (rng.uniform() - 0.5);
    });
}

// The largest sigma_t / sigma_bar - 1 over random points of every cell (<= 0 when the bound holds).
double worst_excess(const VolumeMedium<float>& m, const Vec3i& dims, int per_cell) {
    const MajorantGrid& g = m.majorants();
    const float C = float(g.cell_size());
    const Vec3f top = Vec3f(dims - 1);
    Rng rng(17, 0, 0);
    double worst = -1.0;
    for (int z = 0; z < g.cells().z; ++z)
        for (int y = 0; y < g.cells().y; ++y)
            for (int x = 0; x < g.cells().x; ++x) {
                const float bound = g[g.cell_index(x, y, z)];
                const Vec3f lo = Vec3f(x, y, z) * C, hi = glm::min(lo + C, top);
                for (int s = 0; s < per_cell; ++s) {
                    Vec3f p = lo + Vec3f(rng.uniform(), rng.uniform(), rng.uniform()) * (hi - lo);
                    if (s % 3 == 0) p[s % 9 / 3] = rng.uniform() < 0.5f ? lo[s % 9 / 3] : hi[s % 9 / 3];
                    const float sigma = m.sigma_t(p);
                    if (sigma <= 0.f) continue;
                    worst = std::max(worst, bound > 0.f ? double(sigma) / bound - 1.0 : 1e9);
                }
            }
    return worst;
}

}  // namespace

TEST(Majorant, BoundsSigmaForEveryFilterAndMediumForm) {
    const Volume v = ct_like(40);
    struct Form {
        const char* name;
        VolumeDesc desc;
    };
    std::vector<Form> forms;
    {   // physical sigma_t curve, post-classified
        VolumeDesc d;
        d.medium.sigma_t = PiecewiseLinear<float>({{150.f, 0.f}, {1500.f, 2.f}});
        forms.push_back({"physical post", d});
        d.medium.classification = MediumClassification::pre;
        forms.push_back({"physical pre", d});
    }
    {   // from the ray caster's opacity classifier, with the opacity unit distance
        VolumeDesc d;
        d.opacity = LinearOpacity({{0.f, 0.f, 0.f}, {300.f, 0.1f, 0.f}, {1200.f, 0.9f, 0.3f}, {1500.f, 1.f, 0.f}});
        d.opacity_unit_distance = 0.5f;
        d.medium.density_scale = 3.f;
        forms.push_back({"opacity classifier", d});
    }
    {   // a gradient-dependent classifier: the bound must hold for any gradient
        VolumeDesc d;
        d.opacity = LevoyBoundaryClassifier({{-900.f, 0.f}, {40.f, 0.4f}, {1400.f, 1.f}}, 1.f);
        forms.push_back({"levoy boundary (gradient)", d});
    }
    for (Form& f : forms)
        for (const auto& [name, sampling] : test_filters::every_reconstruction_filter()) {
            f.desc.name = "ct";
            f.desc.sampling = sampling;
            MediumRig rig(v, f.desc);
            EXPECT_LE(worst_excess(*rig.medium, v.dims(), 200), 1e-5) << f.name << ", " << name;
        }
}

TEST(Majorant, TightInUniformCellsZeroInEmptyOnes) {
    // Empty below z = 0, sigma_t = 0.3 above: the majorant is 0.3 in cells that hold material
    // and 0 in cells that hold none (nothing to walk there).
    MediumDesc medium = MediumRig::identity_medium();
    medium.majorant_cell = 8;
    MediumRig rig(field_volume(33, 1.0, [](const Vec3d& p) { return p.z > 0.0 ? 0.3 : 0.0; }), medium);
    const MajorantGrid& g = rig.medium->majorants();
    ASSERT_EQ(g.cells(), Vec3i(4));
    // Index z = world z + 16; voxels with z > 0 are index >= 17. Cell 0: 0..8, cell 1: 8..16 (all
    // empty), cell 2: 16..24 (holds 17..24), cell 3: 24..32.
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            EXPECT_EQ(g[g.cell_index(x, y, 0)], 0.f);
            EXPECT_EQ(g[g.cell_index(x, y, 1)], 0.f);
            EXPECT_FLOAT_EQ(g[g.cell_index(x, y, 2)], 0.3f);
            EXPECT_FLOAT_EQ(g[g.cell_index(x, y, 3)], 0.3f);
        }
    EXPECT_FLOAT_EQ(g.max(), 0.3f);
}

TEST(Majorant, FinerCellsBoundMoreTightly) {
    // A thin dense shell: with 2-voxel cells the bound's integral along rays through it is well
    // below that of 8-voxel cells, and both stay bounds (BoundsSigma... above checks all sizes'
    // validity on one volume; here only the default and the coarse one).
    const Volume v = ct_like(40);
    double integral[2] = {0.0, 0.0};
    int i = 0;
    for (int cell : {2, 8}) {
        VolumeDesc d;
        d.name = "ct";
        d.medium.sigma_t = PiecewiseLinear<float>({{150.f, 0.f}, {1500.f, 2.f}});
        d.medium.majorant_cell = cell;
        MediumRig rig(v, d);
        EXPECT_LE(worst_excess(*rig.medium, v.dims(), 50), 1e-5) << cell;
        const MajorantGrid& g = rig.medium->majorants();
        for (size_t c = 0; c < size_t(g.cells().x) * g.cells().y * g.cells().z; ++c) integral[i] += g[c] * std::pow(cell, 3);
        ++i;
    }
    EXPECT_LT(integral[0], 0.7 * integral[1]) << "2-voxel cells " << integral[0] << ", 8-voxel cells " << integral[1];
}
