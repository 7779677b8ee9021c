// A render pass shared by the ranks of an MPI job (shared_pass.h) whose work items are
// rectangles of the film (the ray caster's tiles, the path tracer's pixel blocks): a chunk's
// pixels travel back to rank 0's film as Film::pack_pixel words, bit for bit. Rank 0 ends the
// pass with the whole film and the tallies summed over the ranks; the others with their own
// chunks' pixels (share_film gives them rank 0's when they need it).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "voxray/distributed/ranks.h"
#include "voxray/distributed/shared_pass.h"
#include "voxray/film/film.h"

namespace voxray {

struct FilmRect {
    int x0, y0, x1, y1;  // pixels [x0, x1) x [y0, y1)
    size_t pixels() const { return size_t(x1 - x0) * size_t(y1 - y0); }
};

// f(pixel index) for every pixel of items [first, last), item by item, row by row.
template <class F>
void for_each_pixel(const Film& film, const std::vector<FilmRect>& items, size_t first, size_t last, F&& f) {
    for (size_t k = first; k < last; ++k)
        for (int y = items[k].y0; y < items[k].y1; ++y)
            for (int x = items[k].x0; x < items[k].x1; ++x) f(film.pixel_index(x, y));
}

struct SharedFilmPass {
    // Renders items [first, last) into this rank's film, with all of its threads.
    std::function<void(size_t first, size_t last)> render;
    // This rank's tallies so far in the pass.
    std::function<void(uint64_t* tallies)> tally;
    // Rank 0: another rank has rendered `count` items (progress; their pixels reach rank 0's film
    // when that rank is done with the pass).
    std::function<void(size_t count)> received;
};

// run_shared_pass's outcome (on rank 0: every item in its film and the totals summed over the
// ranks, or the ranks whose chunks never came back), and the items whose pixels are all in rank
// 0's film: every one unless `cancel` stopped the pass.
struct SharedFilmPassOutcome : SharedPassOutcome {
    size_t whole_items = 0;
};

// Rank 0's film into every rank's (every channel a pass writes), for the ranks that need the
// whole picture (a sweep's reference). False on rank 0 when `cancel` came first
// (Ranks::broadcast).
bool share_film(const Ranks& ranks, Film& film, const std::atomic<bool>* cancel);

// Runs on every rank at once, with the same items (run_shared_pass: a set `cancel` ends the
// pass on rank 0 without waiting for the others). Chunks hold at most about a million pixels.
SharedFilmPassOutcome run_shared_film_pass(const Ranks& ranks, Film& film, const std::vector<FilmRect>& items,
                                           const SharedFilmPass& pass, const std::atomic<bool>* cancel);

}  // namespace voxray
