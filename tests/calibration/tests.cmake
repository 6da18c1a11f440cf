forkbench_add_test_executable(calibration_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_spec_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/parameter_map_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/evaluation_cache_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/optimizer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/identifiability_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/least_squares_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_objective_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/evaluation_determinism_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/remote_evaluation_test.cpp
  LIBRARIES forkbench_calibration)
forkbench_add_test_executable(calibration_command_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibrate_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/determinism_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mpi_calibrate_test.cpp
  LIBRARIES forkbench_calibration)
if(FORKBENCH_WITH_MPI)
  target_compile_definitions(calibration_command_tests PRIVATE FORKBENCH_WITH_MPI FORKBENCH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# Whole calibrations against data the model made itself (minutes): label "long".
forkbench_add_test_executable(calibration_long_tests
  LABEL long
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_recovery_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/calibrate_resume_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_calibration_test.cpp
  LIBRARIES forkbench_calibration forkbench_test_support)
# The input files' JSON Schemas (docs/schema/) against the bundled data and the readers;
# valijson is header-only.
find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp REQUIRED)
forkbench_add_test_executable(input_schema_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/input_schema_test.cpp
  LIBRARIES forkbench_calibration)
target_include_directories(input_schema_tests SYSTEM PRIVATE ${VALIJSON_INCLUDE_DIR})
add_dependencies(calibration_command_tests forkbench)
add_dependencies(calibration_long_tests forkbench)
