// The distributed pass in one process (the MPI protocol itself runs under mpirun in
// tests/cli/mpi_cli_test.sh): a single rank renders every item itself, once, and shares nothing;
// chunks spread a pass over about 8 hand-outs per rank within the message cap.
#include <gtest/gtest.h>

#include <vector>

#include "voxray/distributed/shared_film_pass.h"
#include "voxray/distributed/shared_pass.h"

namespace voxray {
namespace {

TEST(SharedPass, OneRankRendersEveryItemOnce) {
    const Ranks& ranks = Ranks::world();
    ASSERT_FALSE(ranks.distributed()) << "the unit tests run as one process";
    EXPECT_EQ(ranks.rank(), 0);
    EXPECT_EQ(ranks.size(), 1);
    EXPECT_EQ(ranks.label(), "");
    std::vector<int> rendered(37, 0);
    SharedPassWork work;
    work.items = rendered.size();
    work.chunk = 5;
    work.render = [&](size_t first, size_t last) {
        for (size_t k = first; k < last; ++k) ++rendered[k];
    };
    work.pack = [](size_t, size_t, std::vector<uint32_t>&) { FAIL() << "one rank sends nothing"; };
    work.unpack = [](size_t, size_t, const uint32_t*, size_t, int) { FAIL() << "one rank receives nothing"; };
    work.tally = [&](uint64_t* t) { t[0] = 37, t[kPassTallies - 1] = 5; };
    SharedPassOutcome out = run_shared_pass(ranks, work, nullptr);
    EXPECT_TRUE(out.complete);
    EXPECT_TRUE(out.unfinished.empty());
    for (size_t k = 0; k < rendered.size(); ++k) EXPECT_EQ(rendered[k], 1) << "item " << k;
    EXPECT_EQ(out.totals[0], 37u) << "the one rank's tallies are the totals";
    EXPECT_EQ(out.totals[kPassTallies - 1], 5u);
    // Sharing the film and a broadcast leave one rank's values as they are.
    Film film(3, 2, AovSet{});
    film.rgba[4] = Vec4f(0.5f);
    EXPECT_TRUE(share_film(ranks, film, nullptr));
    EXPECT_EQ(film.rgba[4], Vec4f(0.5f));
    int value = 7;
    EXPECT_TRUE(ranks.broadcast(&value, sizeof value));
    EXPECT_EQ(value, 7);
}

TEST(SharedPass, ChunksGiveEachRankAboutEightWithinTheCap) {
    EXPECT_EQ(shared_pass_chunk(2400, 3, 1000), 100u);  // 24 hand-outs
    EXPECT_EQ(shared_pass_chunk(2401, 3, 1000), 101u);  // rounded up: never a 25th sliver
    EXPECT_EQ(shared_pass_chunk(10, 4, 1000), 1u);      // fewer items than hand-outs
    EXPECT_EQ(shared_pass_chunk(0, 2, 1000), 1u);
    EXPECT_EQ(shared_pass_chunk(1000000, 2, 4096), 4096u);  // the cap on a message
}

}  // namespace
}  // namespace voxray
