#include "voxray/distributed/shared_film_pass.h"

#include <algorithm>
#include <string>

#include "voxray/core/error.h"

namespace voxray {

SharedFilmPassOutcome run_shared_film_pass(const Ranks& ranks, Film& film, const std::vector<FilmRect>& items,
                                           const SharedFilmPass& pass, const std::atomic<bool>* cancel) {
    SharedPassWork work;
    work.items = items.size();
    // Chunks of at most about a million pixels, so that no message grows large.
    size_t item_pixels = 1;
    for (const FilmRect& r : items) item_pixels = std::max(item_pixels, r.pixels());
    work.chunk = shared_pass_chunk(items.size(), ranks.size(), std::max<size_t>(1, (size_t(1) << 20) / item_pixels));
    work.render = pass.render;
    work.tally = pass.tally;
    const size_t words = size_t(film.pixel_words());
    work.pack = [&](size_t first, size_t last, std::vector<uint32_t>& out) {
        for_each_pixel(film, items, first, last, [&](size_t i) {
            out.resize(out.size() + words);
            film.pack_pixel(i, out.data() + out.size() - words);
        });
    };
    work.unpack = [&](size_t first, size_t last, const uint32_t* in, size_t count, int from) {
        size_t expected = 0;
        for (size_t k = first; k < last; ++k) expected += items[k].pixels() * words;
        if (count != expected)
            throw Error("distributed render: rank " + std::to_string(from) + " sent a chunk of " + std::to_string(count) +
                        " words, " + std::to_string(expected) + " expected (do all ranks run the same scene and options?)");
        for_each_pixel(film, items, first, last, [&](size_t i) {
            film.unpack_pixel(i, in);
            in += words;
        });
    };
    work.finished = [&](size_t first, size_t last, int) {
        if (pass.received) pass.received(last - first);
    };
    SharedPassOutcome shared = run_shared_pass(ranks, work, cancel);
    SharedFilmPassOutcome out;
    out.chunks_sent = shared.chunks_sent;
    out.serve_seconds = shared.serve_seconds;
    out.unfinished = shared.unfinished;
    out.complete = shared.complete;
    std::copy(std::begin(shared.totals), std::end(shared.totals), out.totals);
    if (out.complete) {
        out.whole_items = items.size();
    } else {
        for (size_t k = 0; k < items.size(); ++k) {
            bool all = true;
            for_each_pixel(film, items, k, k + 1, [&](size_t i) { all = all && film.done[i] != 0; });
            out.whole_items += all;
        }
    }
    return out;
}

}  // namespace voxray
