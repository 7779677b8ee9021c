#include <gtest/gtest.h>

#include "voxray/core/error.h"
#include "voxray/core/math.h"

using namespace voxray;

TEST(SourceLoc, FormatsLineAndColumn) {
    EXPECT_EQ((SourceLoc{"a.toml", 3, 7}.str()), "a.toml:3:7");
    EXPECT_EQ((SourceLoc{"a.toml", 3, 0}.str()), "a.toml:3");
    EXPECT_EQ((SourceLoc{"v.nii", 0, 0, 40}.str()), "v.nii (byte 40)");
    Error e(SourceLoc{"s.toml", 2, 5}, "bad");
    EXPECT_STREQ(e.what(), "s.toml:2:5: bad");
}

TEST(DidYouMean, SuggestsTheClosestKnownName) {
    std::vector<std::string> keys{"width", "height", "spp", "seed"};
    EXPECT_EQ(did_you_mean("widht", keys), "did you mean 'width'?");
    EXPECT_EQ(did_you_mean("hieght", keys), "did you mean 'height'?");
    EXPECT_EQ(did_you_mean("colour_space_of_the_film", keys), "");
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

TEST(RayBox, SlabTestMatchesHandComputedInterval) {
    Bounds3f b{Vec3f(-1), Vec3f(1)};
    Interval i = intersect(b, Ray{Vec3f(0, 0, -5), Vec3f(0, 0, 1)});
    EXPECT_FLOAT_EQ(i.t0, 4.f);
    EXPECT_FLOAT_EQ(i.t1, 6.f);
    // Axis-parallel ray outside the slab misses; one on the slab plane is not widened by NaN.
    EXPECT_TRUE(intersect(b, Ray{Vec3f(2, 0, -5), Vec3f(0, 0, 1)}).empty());
    Interval edge = intersect(b, Ray{Vec3f(1, 0, -5), Vec3f(0, 0, 1)});
    EXPECT_FALSE(edge.empty());
    EXPECT_FLOAT_EQ(edge.t0, 4.f);
}
