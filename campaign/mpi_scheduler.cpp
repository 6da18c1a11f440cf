#include "campaign/mpi_scheduler.h"

#include "common/errors.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

#ifdef FORKBENCH_WITH_MPI
// The C API only: OpenMPI's and MPICH's deprecated C++ bindings would need their own library.
// Every call goes to the PMPI_ entry points (the standard's profiling interface, which every
// MPI library exports): Debian's sequential MUMPS, which Ipopt brings into the executable,
// exports stubs named MPI_Init, MPI_Comm_rank and MPI_Finalize that answer "rank 0" and do
// nothing, and the dynamic linker can bind the MPI_ names to them.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace forkbench {

namespace {

/// "ready" (worker -> rank 0): an 8-byte case index (-1: no row yet) followed by the row's
/// text; "next" (rank 0 -> worker): an 8-byte case index, -1 to stop.
constexpr int kReadyTag = 1, kNextTag = 2;

[[maybe_unused]] long long environmentSize() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        if (const char* v = std::getenv(name)) return std::atoll(v);
    return 0;
}

}  // namespace

#ifdef FORKBENCH_WITH_MPI

bool launchedUnderMpi() { return environmentSize() > 1; }

MpiSession::MpiSession() {
    int provided = 0;
    PMPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
        PMPI_Finalize();
        throw ComputationError("MPI: the library offers no MPI_THREAD_SERIALIZED, which --jobs above 1 per rank needs");
    }
    PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    PMPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { PMPI_Finalize(); }

void MpiSession::abort(int code) const {
    PMPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
}

void scheduleCases(const MpiSession& session, const std::vector<std::size_t>& caseIndices, int threadsPerWorker,
                   const std::function<void(std::size_t, const std::string&)>& finished) {
    const long long workerThreads = static_cast<long long>(session.size() - 1) * threadsPerWorker;
    std::size_t next = 0;
    long long stopped = 0;
    while (stopped < workerThreads) {
        // Poll with a pause rather than block in MPI_Probe: OpenMPI's blocking calls spin,
        // and rank 0, which only schedules, would take a core from the simulating ranks
        // (measured on 2 cores with 2 workers: 1.44 times one worker's throughput instead
        // of about 1.9). A millisecond's delay is nothing against a case of about a second.
        MPI_Status status;
        for (int ready = 0;;) {
            PMPI_Iprobe(MPI_ANY_SOURCE, kReadyTag, MPI_COMM_WORLD, &ready, &status);
            if (ready) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        int bytes = 0;
        PMPI_Get_count(&status, MPI_CHAR, &bytes);
        std::string message(static_cast<std::size_t>(bytes), '\0');
        PMPI_Recv(message.data(), bytes, MPI_CHAR, status.MPI_SOURCE, kReadyTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        long long done = -1;
        if (message.size() < sizeof done) throw ComputationError("MPI: a worker's message is shorter than its header");
        std::memcpy(&done, message.data(), sizeof done);
        if (done >= 0) finished(static_cast<std::size_t>(done), message.substr(sizeof done));
        long long reply = -1;
        if (next < caseIndices.size()) reply = static_cast<long long>(caseIndices[next++]);
        else ++stopped;
        PMPI_Send(&reply, 1, MPI_LONG_LONG, status.MPI_SOURCE, kNextTag, MPI_COMM_WORLD);
    }
}

void workOnCases(const MpiSession&, int threads, const std::function<std::string(std::size_t)>& run) {
    std::mutex mpi;  // MPI_THREAD_SERIALIZED: one thread of the rank in MPI at a time
    auto exchange = [&](long long done, const std::string& row) {
        std::string message(sizeof done, '\0');
        std::memcpy(message.data(), &done, sizeof done);
        message += row;
        long long next = -1;
        std::lock_guard<std::mutex> guard(mpi);
        // Send and receive under one lock: the reply that arrives is this thread's.
        PMPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kReadyTag, MPI_COMM_WORLD);
        PMPI_Recv(&next, 1, MPI_LONG_LONG, 0, kNextTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return next;
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&] {
            for (long long index = exchange(-1, ""); index >= 0;) {
                const std::string row = run(static_cast<std::size_t>(index));
                index = exchange(index, row);
            }
        });
    for (std::thread& t : pool) t.join();
}

#else

bool launchedUnderMpi() { return false; }
MpiSession::MpiSession() { throw ComputationError("MPI: this forkbench was built without MPI"); }
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) const { std::_Exit(code); }
void scheduleCases(const MpiSession&, const std::vector<std::size_t>&, int,
                   const std::function<void(std::size_t, const std::string&)>&) {}
void workOnCases(const MpiSession&, int, const std::function<std::string(std::size_t)>&) {}

#endif

}  // namespace forkbench
