#pragma once
/// The MPI job this process may be one rank of (`mpirun -np N forkbench ...`), on the
/// cluster's own MPI (OpenMPI from Debian): no home-made networking. remote_work.h spreads
/// the commands' independent simulations over the ranks.
///
/// Without MPI at run time (a plain `forkbench ...`) or in a build without it, nothing here
/// is used and every command runs on its --jobs threads.

namespace forkbench {

/// True when this process is one of several ranks of an MPI launch (OpenMPI's
/// OMPI_COMM_WORLD_SIZE, or PMI_SIZE of MPICH-style launchers, above 1) and the build has MPI.
bool launchedUnderMpi();

/// MPI_Init_thread on construction, MPI_Finalize on destruction (also on unwinding). One
/// thread of the rank at a time calls MPI (MPI_THREAD_SERIALIZED): remote_work.cpp gives
/// every MPI call of a rank to one thread.
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace forkbench
