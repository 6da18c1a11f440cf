#pragma once
/// The campaign's cases over the ranks of an MPI job (`mpirun -np N forkbench campaign ...`),
/// on the cluster's own MPI (OpenMPI from Debian), no home-made networking.
///
/// Rank 0 hands the cases out one at a time to whichever worker thread asks next (cases
/// differ in cost, so a static split would leave ranks idle) and collects their rows; the
/// other ranks simulate, each on --jobs threads, every thread asking for its own next case.
/// The protocol: a worker thread sends "ready" with the row of the case it just finished
/// (none at first) and gets back the next case's index, or a stop once none is left. Rank 0
/// ends when every worker thread has been told to stop, by which time it holds every row.
/// MPI calls within a rank are serialised by a mutex (MPI_THREAD_SERIALIZED).
///
/// Without MPI at run time (a plain `forkbench campaign`, or a build without MPI) nothing
/// here is used and the cases run on threads, with the same rows.
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace forkbench {

/// True when this process is one of several ranks of an MPI launch (OpenMPI's
/// OMPI_COMM_WORLD_SIZE, or PMI_SIZE of MPICH-style launchers, above 1) and the build has MPI.
bool launchedUnderMpi();

/// MPI_Init_thread on construction, MPI_Finalize on destruction (also on unwinding).
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }
    /// Ends the whole job at once (a failure on rank 0 while workers wait for it).
    [[noreturn]] void abort(int code) const;

private:
    int rank_ = 0, size_ = 1;
};

/// Rank 0: hands out `caseIndices`, calls `finished(index, rowText)` for each row as it
/// arrives; returns when every worker thread has stopped. `threadsPerWorker` is the --jobs
/// every rank was started with.
void scheduleCases(const MpiSession& session, const std::vector<std::size_t>& caseIndices, int threadsPerWorker,
                   const std::function<void(std::size_t, const std::string&)>& finished);

/// Ranks above 0: `threads` threads, each asking rank 0 for a case, running `run(index)`
/// (which returns the row's text) and sending the row back, until told to stop.
void workOnCases(const MpiSession& session, int threads, const std::function<std::string(std::size_t)>& run);

}  // namespace forkbench
