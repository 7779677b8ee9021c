// Progress on a terminal for long work: percentage, rate and ETA on one rewritten stderr line.
// Silent when stderr is not a terminal or when quiet is asked, so pipes and CI logs stay clean.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace voxray {

class Progress {
public:
    // total: units of work (e.g. tiles); unit: what a unit is called in the rate ("tiles/s").
    Progress(std::string label, uint64_t total, std::string unit, bool quiet);
    ~Progress();

    void advance(uint64_t n = 1);  // thread-safe; redraws at most ~10 times a second
    void finish();                 // final line with the total time

    bool enabled() const { return m_enabled; }

private:
    void draw(bool final);

    std::string m_label, m_unit;
    uint64_t m_total;
    std::atomic<uint64_t> m_done{0};
    bool m_enabled;
    bool m_finished = false;
    std::chrono::steady_clock::time_point m_start, m_last_draw;
    std::mutex m_mutex;
};

// Peak resident memory of this process so far, in MiB (VmHWM).
double peak_memory_mib();

}  // namespace voxray
