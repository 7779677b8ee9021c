#include "voxray/distributed/ranks.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>
#include <cstdio>
#include <cstdlib>

#include "voxray/core/error.h"

#ifdef VOXRAY_HAVE_MPI
// The C API only: Open MPI's and MPICH's headers otherwise pull in their deprecated C++ bindings.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace voxray {

namespace {

Ranks g_world;
constexpr int kBroadcastTag = 7001;
bool g_started = false;

// Whether mpirun (or another MPI launcher) started this process: Open MPI, PMIx and MPICH's
// Hydra set these. A process started alone never initialises MPI (a singleton MPI_Init would
// start Open MPI's runtime daemon for nothing).
bool launched_by_mpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

#ifdef VOXRAY_HAVE_MPI
void check(int rc, const char* what) {
    if (rc == MPI_SUCCESS) return;
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(rc, text, &length);
    throw Error(std::string("MPI: ") + what + ": " + std::string(text, size_t(length)));
}
#endif

}  // namespace

const Ranks& Ranks::world() { return g_world; }

std::string Ranks::label() const {
    return distributed() ? "rank " + std::to_string(m_rank) + " of " + std::to_string(m_size) : "";
}

#ifdef VOXRAY_HAVE_MPI

// Rank 0 and the workers call MPI from their main thread only (the renders' own threads never
// do), so MPI_THREAD_FUNNELED is all voxray needs.
void Ranks::start(int& argc, char**& argv) {
    if (g_started || !launched_by_mpi()) return;
    // Open MPI's shared-memory transport reads large messages straight from the sender's memory
    // (CMA); a sender that dies mid-message then makes Open MPI abort the receiver too, and rank
    // 0 could not save the render. Copying through the shared segment fails softly instead.
    // (setenv's 0: a value the user gave stays.)
    setenv("OMPI_MCA_btl_vader_single_copy_mechanism", "none", 0);
    // A rank waiting for a message (a worker for its next chunk, every rank for rank 0's word
    // after a pass) spins in Open MPI's progress loop; yielding there lets rank 0's threads, and
    // a worker's own, have the core (Open MPI yields by itself only when it counts more ranks
    // than cores, not more threads).
    setenv("OMPI_MCA_mpi_yield_when_idle", "1", 0);
    int provided = 0;
    check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    g_started = true;
    // Errors come back as codes (check() turns them into voxray::Error), not as an abort.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_world.m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_world.m_size);
    MPI_Comm node;
    check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node), "MPI_Comm_split_type");
    MPI_Comm_size(node, &g_world.m_local_size);
    MPI_Comm_free(&node);
}

void Ranks::stop() {
    if (!g_started) return;
    g_started = false;
    MPI_Finalize();
}

void Ranks::abort_job(int exit_code) {
    if (g_started && g_world.distributed()) MPI_Abort(MPI_COMM_WORLD, exit_code);
}

bool Ranks::broadcast(void* data, size_t bytes, const std::atomic<bool>* cancel) const {
    if (!distributed() || bytes == 0) return true;
    constexpr size_t kPiece = size_t(1) << 30;
    auto* p = static_cast<char*>(data);
    if (!root()) {
        for (size_t at = 0; at < bytes; at += kPiece)
            check(MPI_Recv(p + at, int(std::min(kPiece, bytes - at)), MPI_BYTE, 0, kBroadcastTag, MPI_COMM_WORLD,
                           MPI_STATUS_IGNORE),
                  "MPI_Recv");
        return true;
    }
    std::vector<MPI_Request> sends;
    for (int r = 1; r < m_size; ++r)
        for (size_t at = 0; at < bytes; at += kPiece) {
            sends.emplace_back();
            check(MPI_Isend(p + at, int(std::min(kPiece, bytes - at)), MPI_BYTE, r, kBroadcastTag, MPI_COMM_WORLD,
                            &sends.back()),
                  "MPI_Isend");
        }
    for (;;) {
        int done = 0;
        // An error here is a rank gone: rank 0 stops as for a cancel and saves what it has.
        if (MPI_Testall(int(sends.size()), sends.data(), &done, MPI_STATUSES_IGNORE) != MPI_SUCCESS) return false;
        if (done) return true;
        if (cancel && cancel->load(std::memory_order_relaxed)) return false;  // the requests are left: the job ends
        std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
}

void Ranks::send(int to, int tag, const void* data, size_t bytes) const {
    if (bytes > size_t(1) << 31) throw Error("MPI: a message of " + std::to_string(bytes) + " bytes (at most 2 GiB)");
    check(MPI_Send(data, int(bytes), MPI_BYTE, to, tag, MPI_COMM_WORLD), "MPI_Send");
}

bool Ranks::poll(int& from, int& tag, size_t& bytes) const {
    int flag = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
    if (!flag) return false;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    from = status.MPI_SOURCE;
    tag = status.MPI_TAG;
    bytes = size_t(count);
    return true;
}

void Ranks::receive(int from, int tag, void* data, size_t bytes) const {
    check(MPI_Recv(data, int(bytes), MPI_BYTE, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
}

#else  // a build without MPI: one rank, and mpirun starts independent copies

void Ranks::start(int&, char**&) {
    if (launched_by_mpi() && !g_started) {
        g_started = true;
        // Each copy would render the whole image and write the same file: say so once per copy.
        const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
        if (!rank || std::string(rank) == "0")
            std::fprintf(stderr, "voxray: this build has no MPI (VOXRAY_MPI=OFF or no MPI library found): every rank "
                                 "renders alone\n");
    }
}
void Ranks::stop() {}
void Ranks::abort_job(int) {}
bool Ranks::broadcast(void*, size_t, const std::atomic<bool>*) const { return true; }
void Ranks::send(int, int, const void*, size_t) const { throw Error("MPI: this build has no MPI"); }
bool Ranks::poll(int&, int&, size_t&) const { return false; }
void Ranks::receive(int, int, void*, size_t) const { throw Error("MPI: this build has no MPI"); }

#endif

}  // namespace voxray
