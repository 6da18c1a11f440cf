#pragma once
/// The MPI C API, for the two files that talk to MPI (mpi_session.cpp, remote_work.cpp).
/// The C API only: OpenMPI's and MPICH's deprecated C++ bindings would need their own
/// library. Every call goes to the PMPI_ entry points (the standard's profiling interface,
/// which every MPI library exports): Debian's sequential MUMPS, which Ipopt brings into the
/// executable, exports stubs named MPI_Init, MPI_Comm_rank and MPI_Finalize that answer
/// "rank 0" and do nothing, and the dynamic linker can bind the MPI_ names to them.
#ifdef FORKBENCH_WITH_MPI
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif
