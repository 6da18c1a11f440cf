forkbench_add_test_executable(campaign_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/design_of_experiments_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sobol_indices_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/campaign_plan_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/campaign_command_test.cpp
  LIBRARIES forkbench_campaign)
add_dependencies(campaign_tests forkbench)
if(FORKBENCH_WITH_MPI)
  target_compile_definitions(campaign_tests PRIVATE FORKBENCH_WITH_MPI FORKBENCH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
