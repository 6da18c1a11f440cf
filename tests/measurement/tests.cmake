# Measured datasets, features and the simulated test (quick).
forkbench_add_test_executable(measurement_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/test_definition_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/measured_dataset_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/measured_rpc3_runs_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spreadsheet_export_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/damped_sine_fit_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pitch_identification_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/free_fall_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/features_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/run_alignment_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/band_split_residual_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/simulation_determinism_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sensor_roles_simulation_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/braking_simulation_test.cpp
  LIBRARIES forkbench_measurement)
forkbench_add_test_executable(measurement_command_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/obstacle_clearance_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/braking_command_test.cpp
  LIBRARIES forkbench_measurement)
add_dependencies(measurement_command_tests forkbench)
