// Under mpirun every rank reads the volumes itself (docs/distributed.md): the k ranks on one
// machine get a k-th of its memory each as their cap, so that a scene too large for them is
// refused before anything is allocated, and the refusal says the cap was the rank's share.
#pragma once

#include <cstdint>
#include <string>
#include <unistd.h>

#include "voxray/core/error.h"
#include "voxray/distributed/ranks.h"

namespace voxray::app {

class RankMemoryShare {
public:
    // Lowers `cap_bytes` to this rank's share of the machine's memory when that is less.
    RankMemoryShare(const Ranks& ranks, uint64_t& cap_bytes) {
        if (!ranks.distributed() || ranks.local_size() <= 1) return;
        const uint64_t machine = uint64_t(sysconf(_SC_PHYS_PAGES)) * uint64_t(sysconf(_SC_PAGE_SIZE));
        const uint64_t share = machine / uint64_t(ranks.local_size());
        if (share >= cap_bytes) return;
        cap_bytes = share;
        m_note = " (the cap of each of the " + std::to_string(ranks.local_size()) +
                 " ranks on this machine: its memory shared between them; start fewer ranks per machine)";
    }
    // make(), with a refusal by the memory cap saying when the cap is the rank's share.
    template <class Make>
    auto operator()(Make&& make) const {
        try {
            return make();
        } catch (const Error& e) {
            if (m_note.empty() || std::string(e.what()).find("memory cap") == std::string::npos) throw;
            throw Error(e.what() + m_note);
        }
    }

private:
    std::string m_note;
};

}  // namespace voxray::app
