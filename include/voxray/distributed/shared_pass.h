// One pass of a render shared by the ranks of an MPI job (docs/distributed.md). Every rank
// builds the same scene and enters the pass together; rank 0 hands the pass's work items (the
// ray caster's tiles, the path tracer's pixel blocks) out on demand, a chunk at a time, to the
// ranks that ask, and renders chunks itself meanwhile; a worker's next request says which chunk
// it finished, and when the pass is handed out it sends the results of all its chunks at once.
// A pixel's value depends only on the pixel and its sample indices, so
// whichever rank renders it the film is the one a single process makes, bit for bit.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "voxray/distributed/ranks.h"
#include "voxray/film/film.h"

namespace voxray {

// Counts a pass keeps per rank (rays, samples, ...), summed over the ranks for rank 0's report.
inline constexpr int kPassTallies = 8;

struct SharedPassWork {
    size_t items = 0;
    size_t chunk = 1;  // the most items in one hand-out (fewer towards the pass's end)
    // The requests a worker keeps unanswered, i.e. the chunks it may hold: with 2 the next one is
    // there when it finishes one (rank 0 answers late when its threads share busy cores); 1 for
    // items long enough that holding one back would unbalance the end (a sweep's combinations).
    int requests_ahead = 2;
    // Renders items [first, last) into this rank's film, with all of its threads.
    std::function<void(size_t first, size_t last)> render;
    // The results of items [first, last) (a render's film words, Film::pack_pixel), appended to
    // `out`; and back, on rank 0, from rank `from`, once that rank is done with the pass.
    std::function<void(size_t first, size_t last, std::vector<uint32_t>& out)> pack;
    std::function<void(size_t first, size_t last, const uint32_t* words, size_t count, int from)> unpack;
    // Rank 0, optional: rank `from` has rendered items [first, last) (their results come later).
    std::function<void(size_t first, size_t last, int from)> finished;
    // This rank's tallies so far in the pass.
    std::function<void(uint64_t* tallies)> tally;
};

struct SharedPassOutcome {
    // Every item rendered and in rank 0's film. False on rank 0 when `cancel` stopped the pass
    // (then `unfinished` lists the ranks whose results never came back: their chunks of the
    // pass are missing from rank 0's film).
    bool complete = true;
    std::vector<int> unfinished;
    uint64_t totals[kPassTallies] = {};  // rank 0: the tallies summed over the ranks
    // Rank 0: the chunks it handed to other ranks, and the time its main thread spent answering
    // them and unpacking their results (the scheduler's cost; its own chunks render meanwhile).
    uint64_t chunks_sent = 0;
    double serve_seconds = 0.0;
};

// Runs on every rank at once. On rank 0 a set `cancel` ends the pass without waiting for the
// others (a signal usually means mpirun is stopping the job, a rank may be gone): rank 0 then
// must make no further collective call (Ranks::abort_job ends the job).
SharedPassOutcome run_shared_pass(const Ranks& ranks, const SharedPassWork& work, const std::atomic<bool>* cancel);

// Chunks for `items` work items over `ranks`: about 8 hand-outs per rank, so the last chunk to
// finish is a small share of the pass, and at most `max_items` (messages stay small).
size_t shared_pass_chunk(size_t items, int ranks, size_t max_items);

}  // namespace voxray
