// label_phase on hand-made grids: 6-connectivity, scan-order numbering, the outside.
#include <gtest/gtest.h>

#include "voxray/analysis/porosity/phase_labels.h"
#include "voxray/volume/volume.h"

namespace voxray {
namespace {

Volume solid(int n, float value) {
    GridGeometry g;
    g.dims = Vec3i(n);
    Volume v(g, VoxelType::f32);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) v.set_value(i, j, k, value);
    v.update_range();
    return v;
}

TEST(PorosityLabels, FaceNeighboursJoinEdgeNeighboursDoNot) {
    Volume v = solid(8, 1.f);
    v.set_value(2, 2, 2, 0), v.set_value(3, 2, 2, 0);  // one pair sharing a face
    v.set_value(4, 3, 2, 0);                          // touches (3,2,2) along an edge only
    v.set_value(5, 5, 5, 0), v.set_value(5, 5, 6, 0), v.set_value(5, 6, 6, 0);  // an L through z and y
    const PhaseLabels l = label_phase(v, 0.5f, Phase::below);
    ASSERT_EQ(l.components(), 3u);
    EXPECT_EQ(l.voxels[0], 2u);  // scan order: z slowest, then y, then x
    EXPECT_EQ(l.voxels[1], 1u);
    EXPECT_EQ(l.voxels[2], 3u);
    EXPECT_EQ(l.lo[2], Vec3i(5, 5, 5));
    EXPECT_EQ(l.hi[2], Vec3i(5, 6, 6));
    for (uint32_t c = 0; c < 3; ++c) EXPECT_FALSE(l.touches_boundary[c]);
    std::vector<uint32_t> row(8);
    l.fill_row(2, 2, row.data());
    EXPECT_EQ(row[2], 0u);
    EXPECT_EQ(row[3], 0u);
    EXPECT_EQ(row[4], kNoComponent);
}

TEST(PorosityLabels, ATunnelToAFaceIsOutside) {
    Volume v = solid(10, 1.f);
    for (int i = 0; i <= 5; ++i) v.set_value(i, 5, 5, 0);  // from the x = 0 face into the middle
    v.set_value(7, 7, 7, 0);
    const PhaseLabels l = label_phase(v, 0.5f, Phase::below);
    ASSERT_EQ(l.components(), 2u);
    EXPECT_TRUE(l.touches_boundary[0]);
    EXPECT_FALSE(l.touches_boundary[1]);
}

TEST(PorosityLabels, NanVoxelsAreVoidAndTheAbovePhaseIsStrict) {
    Volume v = solid(6, 1.f);
    v.set_value(2, 2, 2, std::nan(""));
    v.set_value(3, 3, 3, 2.0);
    EXPECT_EQ(label_phase(v, 0.5f, Phase::below).components(), 1u);
    const PhaseLabels above = label_phase(v, 1.0f, Phase::above);  // 1.0 itself is not above
    ASSERT_EQ(above.components(), 1u);
    EXPECT_EQ(above.voxels[0], 1u);
}

}  // namespace
}  // namespace voxray
