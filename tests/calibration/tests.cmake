forkbench_add_test_executable(calibration_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/test_definition_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/measured_dataset_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/damped_sine_fit_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/pitch_identification_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/free_fall_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/features_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/calibration_spec_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/parameter_map_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/evaluation_cache_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/optimizer_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/identifiability_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/synthetic_dataset_test.cpp
  LIBRARIES forkbench_calibration)
forkbench_add_test_executable(calibration_command_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibrate_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/determinism_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/obstacle_clearance_test.cpp
  LIBRARIES forkbench_calibration)
# Whole calibrations against data the model made itself (minutes): label "long".
forkbench_add_test_executable(calibration_long_tests
  LABEL long
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/calibration_recovery_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/calibrate_resume_test.cpp
  LIBRARIES forkbench_calibration)
add_dependencies(calibration_command_tests forkbench)
add_dependencies(calibration_long_tests forkbench)
# The diagnosis: data split and criterion (quick), the command's errors (quick),
# every hidden effect of the catalogue end to end (minutes each: "long").
forkbench_add_test_executable(diagnosis_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_data_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_candidate_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/run_alignment_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/band_split_residual_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/heldout_comparison_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_command_test.cpp
  LIBRARIES forkbench_calibration)
forkbench_add_test_executable(diagnosis_long_tests
  LABEL long
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_hidden_effect_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnose_resume_test.cpp
  LIBRARIES forkbench_calibration)
add_dependencies(diagnosis_tests forkbench)
add_dependencies(diagnosis_long_tests forkbench)
