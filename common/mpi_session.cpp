#include "common/mpi_session.h"

#include "common/errors.h"
#include "common/mpi_api.h"

#include <cstdlib>

namespace forkbench {

namespace {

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
        throw ComputationError("MPI: the library offers no MPI_THREAD_SERIALIZED, which a rank's threads need");
    }
    PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    PMPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { PMPI_Finalize(); }

#else

bool launchedUnderMpi() { return false; }
MpiSession::MpiSession() { throw ComputationError("MPI: this forkbench was built without MPI"); }
MpiSession::~MpiSession() = default;

#endif

}  // namespace forkbench
