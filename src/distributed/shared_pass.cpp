#include "voxray/distributed/shared_pass.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "voxray/core/error.h"

namespace voxray {

namespace {

// A worker's request carries the chunk it finished (an empty range first) and its words; rank
// 0's answer is the next chunk, or an empty range at `items` when the pass is handed out.
constexpr int kRequestTag = 7101, kAssignTag = 7102;
// Two uint64 (first, last), then the sender's tallies.
constexpr size_t kRangeWords = 4, kHeaderWords = kRangeWords + 2 * kPassTallies;

void put_range(uint32_t* w, uint64_t first, uint64_t last) {
    std::memcpy(w, &first, 8);
    std::memcpy(w + 2, &last, 8);
}
void get_range(const uint32_t* w, uint64_t& first, uint64_t& last) {
    std::memcpy(&first, w, 8);
    std::memcpy(&last, w + 2, 8);
}

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

SharedPassOutcome serve(const Ranks& ranks, const SharedPassWork& work, const std::atomic<bool>* cancel) {
    // Guided: chunks of work.chunk items while much is left, then a share of what is left
    // (half of it over the ranks), down to single items, so the pass's last chunks are short
    // and no rank waits long at its end for another.
    std::atomic<size_t> next{0};
    const size_t spread = 2 * size_t(ranks.size());
    auto take = [&](uint64_t& first, uint64_t& last) {
        size_t at = next.load();
        for (;;) {
            if (at >= work.items) {
                first = last = work.items;
                return false;
            }
            const size_t size = std::clamp<size_t>((work.items - at + spread - 1) / spread, 1, std::max<size_t>(1, work.chunk));
            if (next.compare_exchange_weak(at, at + size)) {
                first = at;
                last = at + size;
                return true;
            }
        }
    };
    // Rank 0 renders too, on a thread of its own: this one answers the others.
    std::exception_ptr local_error;
    std::thread local([&] {
        try {
            uint64_t first, last;
            while (!cancelled(cancel) && take(first, last)) work.render(first, last);
        } catch (...) {
            local_error = std::current_exception();
            next = work.items;
        }
    });
    SharedPassOutcome out;
    std::vector<uint8_t> busy(size_t(ranks.size()), 0);  // a chunk handed out, its pixels not back
    std::vector<uint64_t> tallies(size_t(ranks.size()) * kPassTallies, 0);  // each worker's latest
    int working = ranks.size() - 1;
    std::vector<uint32_t> message;
    try {
        while (working > 0) {
            if (cancelled(cancel)) break;
            int from = 0, tag = 0;
            size_t bytes = 0;
            if (!ranks.poll(from, tag, bytes)) {
                std::this_thread::sleep_for(std::chrono::microseconds(100));
                continue;
            }
            if (tag != kRequestTag || bytes < kHeaderWords * 4 || bytes % 4)
                throw Error("distributed render: rank " + std::to_string(from) + " sent an unexpected message (tag " +
                            std::to_string(tag) + ", " + std::to_string(bytes) + " bytes)");
            const auto handled = std::chrono::steady_clock::now();
            message.resize(bytes / 4);
            ranks.receive(from, tag, message.data(), bytes);
            uint64_t first, last;
            get_range(message.data(), first, last);
            std::memcpy(&tallies[size_t(from) * kPassTallies], message.data() + kRangeWords, 8 * kPassTallies);
            if (first < last) work.unpack(first, last, message.data() + kHeaderWords, message.size() - kHeaderWords, from);
            busy[size_t(from)] = 0;
            uint32_t assign[kRangeWords];
            if (take(first, last)) {
                busy[size_t(from)] = 1;
            } else {
                first = last = work.items;
                --working;
            }
            put_range(assign, first, last);
            ranks.send(from, kAssignTag, assign, sizeof assign);
            out.chunks_sent += first < last;
            out.serve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - handled).count();
        }
    } catch (const Error& e) {
        // An MPI error talking to a rank (Ranks' errors start "MPI: "): it is gone, and mpirun is
        // stopping the job or will. Rank 0 stops as for a cancel, so that it still saves what it
        // has. Any other error (a malformed chunk) is one.
        next = work.items;
        local.join();
        if (std::string(e.what()).rfind("MPI: ", 0) != 0) throw;
        if (local_error) std::rethrow_exception(local_error);
        out.complete = false;
        for (int r = 1; r < ranks.size(); ++r)
            if (busy[size_t(r)]) out.unfinished.push_back(r);
        return out;
    } catch (...) {
        next = work.items;
        local.join();
        throw;
    }
    local.join();
    if (local_error) std::rethrow_exception(local_error);
    if (work.tally) work.tally(out.totals);
    for (int r = 1; r < ranks.size(); ++r)
        for (int t = 0; t < kPassTallies; ++t) out.totals[t] += tallies[size_t(r) * kPassTallies + size_t(t)];
    if (working > 0 || cancelled(cancel)) {
        out.complete = false;
        for (int r = 1; r < ranks.size(); ++r)
            if (busy[size_t(r)]) out.unfinished.push_back(r);
    }
    return out;
}

void work_for_root(const Ranks& ranks, const SharedPassWork& work) {
    std::vector<uint32_t> message(kHeaderWords, 0);
    put_range(message.data(), 0, 0);
    for (;;) {
        uint64_t tallies[kPassTallies] = {};
        if (work.tally) work.tally(tallies);
        std::memcpy(message.data() + kRangeWords, tallies, sizeof tallies);
        ranks.send(0, kRequestTag, message.data(), message.size() * 4);
        uint32_t assign[kRangeWords];
        ranks.receive(0, kAssignTag, assign, sizeof assign);
        uint64_t first, last;
        get_range(assign, first, last);
        if (first >= last) return;
        work.render(first, last);
        message.resize(kHeaderWords);
        put_range(message.data(), first, last);
        work.pack(first, last, message);
    }
}

}  // namespace

SharedPassOutcome run_shared_pass(const Ranks& ranks, const SharedPassWork& work, const std::atomic<bool>* cancel) {
    if (!ranks.distributed()) {
        SharedPassOutcome out;
        if (work.items > 0) work.render(0, work.items);
        if (work.tally) work.tally(out.totals);
        return out;
    }
    if (ranks.root()) return serve(ranks, work, cancel);
    work_for_root(ranks, work);
    return {};
}

bool share_film(const Ranks& ranks, Film& film, uint64_t (&totals)[kPassTallies], const std::atomic<bool>* cancel) {
    if (!ranks.distributed()) return true;
    const size_t n = film.rgba.size(), w = size_t(film.pixel_words());
    std::vector<uint32_t> words(n * w + 2 * kPassTallies);
    if (ranks.root()) {
        for (size_t i = 0; i < n; ++i) film.pack_pixel(i, words.data() + i * w);
        std::memcpy(words.data() + n * w, totals, sizeof totals);
    }
    if (!ranks.broadcast(words.data(), words.size() * 4, cancel)) return false;
    if (!ranks.root()) {
        for (size_t i = 0; i < n; ++i) film.unpack_pixel(i, words.data() + i * w);
        std::memcpy(totals, words.data() + n * w, sizeof totals);
    }
    return true;
}

size_t shared_pass_chunk(size_t items, int ranks, size_t max_items) {
    const size_t even = (items + size_t(8 * std::max(1, ranks)) - 1) / size_t(8 * std::max(1, ranks));
    return std::clamp<size_t>(even, 1, std::max<size_t>(1, max_items));
}

}  // namespace voxray
