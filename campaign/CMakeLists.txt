# Campaigns: many bump runs from one plan (cases or a design of experiments), each into its
# own folder, and one table. Boost.Random's Sobol engine is header-only.
add_library(forkbench_campaign
  design_of_experiments.cpp
  sobol_indices.cpp
  sensitivity_output.cpp
  mpi_scheduler.cpp
  campaign_plan.cpp
  campaign_case.cpp
  case_results.cpp
  campaign_run.cpp
)
target_include_directories(forkbench_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_campaign
  PUBLIC forkbench_reports forkbench_calibration forkbench_measurement forkbench_bench forkbench_loads forkbench_common
  PRIVATE Boost::headers)
# Under mpirun the cases spread over the ranks (mpi_scheduler.h); without MPI at build time
# the campaign runs on threads only. FORKBENCH_MPI=OFF leaves MPI out (the sanitizer build:
# OpenMPI's own allocations are not ours to check).
option(FORKBENCH_MPI "spread campaign cases over MPI ranks under mpirun" ON)
if(FORKBENCH_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(FORKBENCH_MPI AND MPI_C_FOUND)
  target_link_libraries(forkbench_campaign PRIVATE MPI::MPI_C)
  target_compile_definitions(forkbench_campaign PRIVATE FORKBENCH_WITH_MPI)
  set(FORKBENCH_WITH_MPI ON CACHE INTERNAL "the campaign is built with MPI")
else()
  set(FORKBENCH_WITH_MPI OFF CACHE INTERNAL "the campaign is built with MPI")
endif()
