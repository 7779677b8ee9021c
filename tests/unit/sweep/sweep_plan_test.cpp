// What a sweep renders: axes, combinations, the reference's settings, the Pareto front.
#include <gtest/gtest.h>

#include "voxray/analysis/sweep.h"
#include "voxray/core/error.h"

using namespace voxray;

TEST(SweepPlan, ParsesAxesKeepingArraysWhole) {
    const SweepAxis a = parse_sweep_axis("volume.step=0.25,0.5,1");
    EXPECT_EQ(a.key, "volume.step");
    EXPECT_EQ(a.values, (std::vector<std::string>{"0.25", "0.5", "1"}));
    EXPECT_EQ(parse_sweep_axis("render.window=[0, 1],[0,2]").values, (std::vector<std::string>{"[0, 1]", "[0,2]"}));
    EXPECT_THROW(parse_sweep_axis("volume.step"), Error);
    EXPECT_THROW(parse_sweep_axis("volume.step=0.5,,1"), Error);
}

TEST(SweepPlan, EnumeratesEveryCombinationFirstAxisSlowest) {
    const auto c = sweep_combinations({parse_sweep_axis("a=1,2"), parse_sweep_axis("b=x,y,z")});
    ASSERT_EQ(c.size(), 6u);
    EXPECT_EQ(c[0], (std::vector<std::string>{"a=1", "b=x"}));
    EXPECT_EQ(c[2], (std::vector<std::string>{"a=1", "b=z"}));
    EXPECT_EQ(c[5], (std::vector<std::string>{"a=2", "b=z"}));
    EXPECT_TRUE(sweep_combinations({}).empty());
}

TEST(SweepPlan, ReferenceTakesTheSmallestStepOverFour) {
    SweepOptions o;
    o.axes = {parse_sweep_axis("volume.step=0.5,0.25,2"), parse_sweep_axis("render.refinement=none,secant")};
    o.reference_spp = 9;
    EXPECT_EQ(sweep_reference_overrides(o),
              (std::vector<std::string>{"volume.step=0.062500", "film.spp=9", "film.seed=1000003"}));
}

TEST(SweepPlan, ParetoFrontOnHandMadePoints) {
    // (time, error): A(1,5) B(2,3) C(3,3.5) dominated by B, D(4,1), E(2,3) ties B, F(5,1) dominated by D.
    const std::vector<double> t{1, 2, 3, 4, 2, 5}, e{5, 3, 3.5, 1, 3, 1};
    EXPECT_EQ(pareto_front(t, e), (std::vector<bool>{true, true, false, true, true, false}));
}
