forkbench_add_test_executable(calibration_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_spec_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/parameter_map_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/evaluation_cache_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/optimizer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/identifiability_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/least_squares_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_objective_test.cpp
  LIBRARIES forkbench_calibration)
forkbench_add_test_executable(calibration_command_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibrate_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/determinism_test.cpp
  LIBRARIES forkbench_calibration)
# Whole calibrations against data the model made itself (minutes): label "long".
forkbench_add_test_executable(calibration_long_tests
  LABEL long
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_recovery_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/calibrate_resume_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_calibration_test.cpp
  LIBRARIES forkbench_calibration forkbench_test_support)
add_dependencies(calibration_command_tests forkbench)
add_dependencies(calibration_long_tests forkbench)
