add_library(forkbench_common
  json_input.cpp
  message_text.cpp
  file_output.cpp
  output_folder.cpp
  number_format.cpp
  parallel_for.cpp
  mpi_session.cpp
  remote_work.cpp
  test_definition.cpp
  test_definition_sections.cpp
  bundled_data.cpp
)
target_include_directories(forkbench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_common PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
# An installed forkbench finds its data relative to its own executable: the install's data
# folder relative to its bindir ("../share/forkbench" with the GNU defaults) is all that is
# compiled in, so a moved prefix still works. Only bundled_data.cpp sees it.
file(RELATIVE_PATH forkbench_data_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/forkbench)
set_source_files_properties(bundled_data.cpp PROPERTIES
  COMPILE_DEFINITIONS FORKBENCH_DATA_FROM_BINDIR="${forkbench_data_from_bindir}")
# Under mpirun the commands' simulations spread over the ranks (remote_work.h); without MPI
# at build time everything runs on threads only. FORKBENCH_MPI=OFF leaves MPI out (the
# sanitizer build: OpenMPI's own allocations are not ours to check).
option(FORKBENCH_MPI "spread simulations over MPI ranks under mpirun" ON)
if(FORKBENCH_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(FORKBENCH_MPI AND MPI_C_FOUND)
  target_link_libraries(forkbench_common PRIVATE MPI::MPI_C)
  set_source_files_properties(mpi_session.cpp remote_work.cpp PROPERTIES COMPILE_DEFINITIONS FORKBENCH_WITH_MPI)
  set(FORKBENCH_WITH_MPI ON CACHE INTERNAL "forkbench is built with MPI")
else()
  set(FORKBENCH_WITH_MPI OFF CACHE INTERNAL "forkbench is built with MPI")
endif()
