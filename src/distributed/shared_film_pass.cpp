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
    SharedFilmPassOutcome out;
    static_cast<SharedPassOutcome&>(out) = run_shared_pass(ranks, work, cancel);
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

bool share_film(const Ranks& ranks, Film& film, const std::atomic<bool>* cancel) {
    if (!ranks.distributed()) return true;
    const size_t n = film.rgba.size(), w = size_t(film.pixel_words());
    std::vector<uint32_t> words(n * w);
    if (ranks.root())
        for (size_t i = 0; i < n; ++i) film.pack_pixel(i, words.data() + i * w);
    if (!ranks.broadcast(words.data(), words.size() * 4, cancel)) return false;
    if (!ranks.root())
        for (size_t i = 0; i < n; ++i) film.unpack_pixel(i, words.data() + i * w);
    return true;
}

}  // namespace voxray
