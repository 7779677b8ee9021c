// The field cache: made once per key, kept entries survive a build, unkept ones are freed.
#include <gtest/gtest.h>

#include "voxray/volume/fields/field_cache.h"

using namespace voxray;

namespace {
Volume small(float value) {
    GridGeometry g;
    g.dims = Vec3i(4, 4, 4);
    Volume v(g, VoxelType::f32);
    for (size_t i = 0; i < v.voxel_count(); ++i) v.data<float>()[i] = value;
    v.update_range();
    return v;
}
}  // namespace

TEST(FieldCache, MakesOnceKeepsWhatTheBuildUsesFreesTheRest) {
    FieldCache cache;
    int made = 0;
    auto make = [&] { ++made; return small(1.f); };
    cache.begin_build();
    const auto a = cache.get("a", true, make);
    const auto b = cache.get("b", false, make);  // an intermediate
    EXPECT_FALSE(a.cached);
    EXPECT_EQ(made, 2);
    EXPECT_EQ(cache.size_bytes(), 2 * 64 * sizeof(float));
    EXPECT_EQ(cache.end_build(), 64 * sizeof(float));  // b freed
    EXPECT_EQ(cache.entry_count(), 1u);
    // The next build finds a without making it.
    cache.begin_build();
    const auto again = cache.get("a", true, make);
    EXPECT_TRUE(again.cached);
    EXPECT_EQ(again.seconds, 0.0);
    EXPECT_EQ(again.volume.get(), a.volume.get());
    EXPECT_EQ(made, 2);
    EXPECT_EQ(cache.end_build(), 0u);
    // A build that does not use it frees it; the holder of the pointer keeps its data.
    cache.begin_build();
    EXPECT_EQ(cache.end_build(), 64 * sizeof(float));
    EXPECT_EQ(cache.entry_count(), 0u);
    EXPECT_EQ(a.volume->data<float>()[0], 1.f);
}

TEST(FieldCache, AnEmptyKeyIsNeverCached) {
    FieldCache cache;
    int made = 0;
    cache.begin_build();
    cache.get("", true, [&] { ++made; return small(2.f); });
    cache.get("", true, [&] { ++made; return small(2.f); });
    EXPECT_EQ(made, 2);
    EXPECT_EQ(cache.entry_count(), 0u);
}

TEST(FieldCache, AnIntermediateLaterKeptStays) {
    FieldCache cache;
    cache.begin_build();
    cache.get("x", false, [] { return small(3.f); });
    EXPECT_TRUE(cache.get("x", true, [] { return small(4.f); }).cached);
    cache.end_build();
    EXPECT_EQ(cache.entry_count(), 1u);
}
