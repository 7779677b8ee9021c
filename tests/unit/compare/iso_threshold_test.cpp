// --iso auto on synthetic volumes with known materials: three materials (air 0, tissue 100,
// bone 1000, with noise), so the two rules can be told apart.
#include <gtest/gtest.h>

#include "voxray/analysis/compare/iso_threshold.h"
#include "voxray/core/error.h"
#include "voxray/core/rng.h"

namespace voxray {
namespace {

Volume three_materials() {
    GridGeometry g;
    g.dims = Vec3i(64, 64, 64);
    Volume v(g, VoxelType::i16);
    Rng rng(7, 0, 0);
    for (int k = 0; k < 64; ++k)
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                // Half air, 35% tissue, 15% bone, each with near-Gaussian noise (sigma 10).
                const double base = k < 32 ? 0.0 : (k < 54 ? 100.0 : 1000.0);
                double noise = 0;
                for (int n = 0; n < 4; ++n) noise += rng.uniform() - 0.5;
                v.set_value(i, j, k, base + 17.3 * noise);
            }
    v.update_range();
    return v;
}

TEST(IsoThreshold, MostProminentPeaksWithoutAMesh) {
    const IsoThreshold t = auto_iso_threshold(three_materials());
    std::printf("%s\n", t.how.c_str());
    ASSERT_EQ(t.peaks.size(), 3u);
    EXPECT_NEAR(t.background.value, 0.0, 2.0);
    EXPECT_NEAR(t.material.value, 100.0, 2.0);
    EXPECT_NEAR(t.iso, 50.0, 2.0);
}

TEST(IsoThreshold, PeaksAroundTheMeshValues) {
    // A bone surface: the mesh's vertices sit where the field crosses tissue|bone.
    const std::vector<float> at_mesh(100, 560.f);
    const IsoThreshold t = auto_iso_threshold(three_materials(), at_mesh);
    std::printf("%s\n", t.how.c_str());
    EXPECT_NEAR(t.background.value, 100.0, 2.0);
    EXPECT_NEAR(t.material.value, 1000.0, 2.0);
    EXPECT_NEAR(t.iso, 550.0, 2.0);
    EXPECT_NE(t.how.find("median value at the mesh"), std::string::npos);
}

TEST(IsoThreshold, OneMaterialIsAnError) {
    GridGeometry g;
    g.dims = Vec3i(64, 64, 64);
    Volume v(g, VoxelType::u8);
    v.set_value(3, 4, 5, 1);
    v.update_range();
    // One voxel of 1 in a volume of 0: a peak too small to count.
    EXPECT_THROW(auto_iso_threshold(v), Error);
}

}  // namespace
}  // namespace voxray
