#include "voxray/distributed/shared_pass.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>
#include <thread>

#include "voxray/core/error.h"

namespace voxray {

namespace {

// During a pass a worker's requests are a few words: the chunk it finished (an empty range at
// first) and its tallies; rank 0's answer is the next chunk, or an empty range at `items` when
// the pass is handed out. Small messages go out at once, whoever is busy. The results of all the
// worker's chunks follow in one message when it is done with the pass: a large message needs both
// ends inside MPI to move, and during the pass neither is (one renders, the other's main thread
// shares the cores with renderers), so each chunk's pixels sent alone kept a worker waiting
// milliseconds for rank 0 (bench/mpi.sh: 0.83-0.88 of one process; docs/distributed.md).
constexpr int kRequestTag = 7101, kAssignTag = 7102, kResultsTag = 7103;
// Two uint64 (first, last), then the sender's tallies.
constexpr size_t kRangeWords = 4, kRequestWords = kRangeWords + 2 * kPassTallies;

void put_range(uint32_t* w, uint64_t first, uint64_t last) {
    std::memcpy(w, &first, 8);
    std::memcpy(w + 2, &last, 8);
}
void get_range(const uint32_t* w, uint64_t& first, uint64_t& last) {
    std::memcpy(&first, w, 8);
    std::memcpy(&last, w + 2, 8);
}

bool cancelled(const std::atomic<bool>* cancel) { return cancel && cancel->load(std::memory_order_relaxed); }

struct Range {
    uint64_t first, last;
};

// What rank 0 knows of a worker during a pass.
struct WorkerState {
    int requests = 0;           // requests still to come: each gets one answer
    bool results_due = false;   // handed out to the end: its results message comes next
    bool done = false;          // its results are in
    std::vector<Range> chunks;  // handed to it, in order
    size_t finished = 0;        // of those, reported rendered
    uint64_t tallies[kPassTallies] = {};
};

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
    std::vector<WorkerState> workers(size_t(ranks.size()));
    for (WorkerState& w : workers) w.requests = std::max(1, work.requests_ahead);
    int working = ranks.size() - 1;
    // Kept from pass to pass: a fresh buffer of a film's words each pass costs its page faults
    // (bench/mpi.sh: 10 % of a 2-rank render on this VM).
    static thread_local std::vector<uint32_t> message;
    auto unexpected = [](int from, int tag, size_t bytes) {
        return Error("distributed render: rank " + std::to_string(from) + " sent an unexpected message (tag " +
                     std::to_string(tag) + ", " + std::to_string(bytes) + " bytes)");
    };
    auto unfinished = [&] {
        for (int r = 1; r < ranks.size(); ++r)
            if (!workers[size_t(r)].chunks.empty() && !workers[size_t(r)].done) out.unfinished.push_back(r);
    };
    try {
        while (working > 0) {
            if (cancelled(cancel)) break;
            int from = 0, tag = 0;
            size_t bytes = 0;
            if (!ranks.poll(from, tag, bytes)) {
                std::this_thread::sleep_for(std::chrono::microseconds(100));
                continue;
            }
            if (from <= 0 || from >= ranks.size() || bytes % 4) throw unexpected(from, tag, bytes);
            WorkerState& w = workers[size_t(from)];
            const auto handled = std::chrono::steady_clock::now();
            message.resize(bytes / 4);
            if (tag == kRequestTag && bytes == kRequestWords * 4 && w.requests > 0) {
                ranks.receive(from, tag, message.data(), bytes);
                uint64_t first, last;
                get_range(message.data(), first, last);
                std::memcpy(w.tallies, message.data() + kRangeWords, sizeof w.tallies);
                if (first < last) {
                    if (w.finished >= w.chunks.size() || w.chunks[w.finished].first != first || w.chunks[w.finished].last != last)
                        throw unexpected(from, tag, bytes);
                    if (work.finished) work.finished(first, last, from);
                    ++w.finished;
                }
                uint32_t assign[kRangeWords];
                const bool more = take(first, last);
                if (!more) first = last = work.items;
                put_range(assign, first, last);
                ranks.send(from, kAssignTag, assign, sizeof assign);
                if (more) {
                    w.chunks.push_back({first, last});
                    ++out.chunks_sent;
                } else if (--w.requests == 0) {
                    w.results_due = true;
                }
            } else if (tag == kResultsTag && w.results_due && !w.done) {
                ranks.receive(from, tag, message.data(), bytes);
                // The chunks' words one after another, as handed out (unpack checks each count).
                const uint32_t* at = message.data();
                const uint32_t* const end = message.data() + message.size();
                for (const Range& c : w.chunks) {
                    if (at + 2 > end) throw unexpected(from, tag, bytes);
                    uint64_t count;
                    std::memcpy(&count, at, 8);
                    at += 2;
                    if (count > size_t(end - at)) throw unexpected(from, tag, bytes);
                    work.unpack(c.first, c.last, at, count, from);
                    at += count;
                }
                if (at != end) throw unexpected(from, tag, bytes);
                w.done = true;
                --working;
            } else {
                throw unexpected(from, tag, bytes);
            }
            out.serve_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - handled).count();
        }
    } catch (const Error& e) {
        // An MPI error talking to a rank (Ranks' errors start "MPI: "): it is gone, and mpirun is
        // stopping the job or will. Rank 0 stops as for a cancel, so that it still saves what it
        // has. Any other error (a malformed message) is one.
        next = work.items;
        local.join();
        if (std::string(e.what()).rfind("MPI: ", 0) != 0) throw;
        if (local_error) std::rethrow_exception(local_error);
        out.complete = false;
        unfinished();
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
        for (int t = 0; t < kPassTallies; ++t) out.totals[t] += workers[size_t(r)].tallies[t];
    if (working > 0 || cancelled(cancel)) {
        out.complete = false;
        unfinished();
    }
    return out;
}

void work_for_root(const Ranks& ranks, const SharedPassWork& work) {
    uint32_t request[kRequestWords];
    auto ask = [&](uint64_t first, uint64_t last) {
        uint64_t tallies[kPassTallies] = {};
        if (work.tally) work.tally(tallies);
        put_range(request, first, last);
        std::memcpy(request + kRangeWords, tallies, sizeof tallies);
        ranks.send(0, kRequestTag, request, sizeof request);
    };
    // Each chunk's results, counted, in the order they were handed out; packed as each chunk is
    // done, while its pixels are in the cache. Kept from pass to pass, as serve's buffer.
    static thread_local std::vector<uint32_t> results;
    results.clear();
    // Requests ahead, so that the next chunk is here when this one is done.
    const int ahead = std::max(1, work.requests_ahead);
    for (int i = 0; i < ahead; ++i) ask(0, 0);
    for (int pending = ahead; pending > 0;) {
        uint32_t assign[kRangeWords];
        ranks.receive(0, kAssignTag, assign, sizeof assign);
        --pending;
        uint64_t first, last;
        get_range(assign, first, last);
        if (first >= last) continue;  // handed out: the answers still to come say so too
        work.render(first, last);
        ask(first, last);
        ++pending;
        const size_t at = results.size();
        results.resize(at + 2);
        work.pack(first, last, results);
        const uint64_t count = results.size() - at - 2;
        std::memcpy(results.data() + at, &count, 8);
    }
    ranks.send(0, kResultsTag, results.data(), results.size() * 4);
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

size_t shared_pass_chunk(size_t items, int ranks, size_t max_items) {
    const size_t even = (items + size_t(8 * std::max(1, ranks)) - 1) / size_t(8 * std::max(1, ranks));
    return std::clamp<size_t>(even, 1, std::max<size_t>(1, max_items));
}

}  // namespace voxray
