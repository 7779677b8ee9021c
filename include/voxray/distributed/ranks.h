// The process's place in a distributed run (docs/distributed.md). Started by `mpirun -np N`,
// voxray is one of N ranks that share a render or a sweep; started alone, or built without MPI
// (VOXRAY_MPI=OFF), it is rank 0 of 1 and every distributed step is the single-process one.
// Only this folder talks MPI: callers see ranks, broadcasts and sums.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>

namespace voxray {

class Ranks {
public:
    // The ranks of this process's job. start() must have run for MPI to be used; before it (and
    // in tests) this is rank 0 of 1.
    static const Ranks& world();

    // Joins the MPI job when the process was launched by mpirun (Open MPI, MPICH or PMIx
    // environment variables say so); otherwise does nothing, so a plain `voxray` never loads
    // MPI's runtime. Call once, at the start of main.
    static void start(int& argc, char**& argv);
    // Leaves the job normally (MPI_Finalize) -- every rank must call it.
    static void stop();
    // Ends the whole job at once (MPI_Abort): what rank 0 does after saving an interrupted render,
    // since the other ranks may be waiting for messages it will never send. Returns normally in
    // a single process, where there is nothing to end.
    static void abort_job(int exit_code);

    int rank() const { return m_rank; }
    int size() const { return m_size; }
    bool root() const { return m_rank == 0; }
    bool distributed() const { return m_size > 1; }
    // The ranks of this job on this rank's machine (they share its memory).
    int local_size() const { return m_local_size; }
    // "rank 2 of 3" (empty for a single process), for messages.
    std::string label() const;

    // Rank 0's bytes into every rank's buffer (any size: sent in pieces under 2 GiB). Rank 0
    // never blocks on the others: it sends without waiting and checks `cancel` while the sends
    // complete, and returns false if it was set first (a rank may have died: mpirun then stops
    // the job, and a collective call would hang until it is killed). The others wait.
    bool broadcast(void* data, size_t bytes, const std::atomic<bool>* cancel = nullptr) const;

    // Point to point, for the tile scheduler (distributed/pass_scheduler.cpp).
    void send(int to, int tag, const void* data, size_t bytes) const;
    // A message waiting from any rank with any tag: its sender, tag and size; false if none.
    bool poll(int& from, int& tag, size_t& bytes) const;
    void receive(int from, int tag, void* data, size_t bytes) const;

private:
    int m_rank = 0, m_size = 1, m_local_size = 1;
};

}  // namespace voxray
