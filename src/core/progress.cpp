#include "voxray/core/progress.h"

#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace voxray {

Progress::Progress(std::string label, uint64_t total, std::string unit, bool quiet)
    : m_label(std::move(label)), m_unit(std::move(unit)), m_total(total ? total : 1),
      m_enabled(!quiet && isatty(STDERR_FILENO)), m_start(std::chrono::steady_clock::now()),
      m_last_draw(m_start) {}

Progress::~Progress() {
    if (!m_finished && m_enabled && m_done.load() > 0) std::fputs("\n", stderr);
}

void Progress::advance(uint64_t n) {
    m_done.fetch_add(n, std::memory_order_relaxed);
    if (!m_enabled) return;
    auto now = std::chrono::steady_clock::now();
    std::unique_lock lock(m_mutex, std::try_to_lock);
    if (!lock.owns_lock() || now - m_last_draw < std::chrono::milliseconds(100)) return;
    m_last_draw = now;
    draw(false);
}

void Progress::finish() {
    if (m_finished) return;
    m_finished = true;
    if (!m_enabled) return;
    std::lock_guard lock(m_mutex);
    draw(true);
    std::fputs("\n", stderr);
}

void Progress::draw(bool final) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const uint64_t done = std::min(m_done.load(), m_total);
    const double frac = double(done) / double(m_total);
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    char eta[32] = "--";
    if (final) std::snprintf(eta, sizeof eta, "done in %.1fs", elapsed);
    else if (rate > 0) std::snprintf(eta, sizeof eta, "ETA %.1fs", (m_total - done) / rate);
    std::fprintf(stderr, "\r%s %5.1f%%  %.1f %s/s  %s   ", m_label.c_str(), 100.0 * frac, rate,
                 m_unit.c_str(), eta);
    std::fflush(stderr);
}

double peak_memory_mib() {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmHWM:") {
            double kib = 0;
            status >> kib;
            return kib / 1024.0;
        }
        status.ignore(1 << 12, '\n');
    }
    return 0.0;
}

}  // namespace voxray
