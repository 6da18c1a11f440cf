# The diagnosis: data split, residual, symptoms, which extensions apply, candidates, held-out
# comparison, the verdict rule and the command's errors (quick); every hidden effect of the
# catalogue end to end and a diagnosis killed and resumed (minutes each: "long").
forkbench_add_test_executable(diagnosis_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_data_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_candidate_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/screening_refinement_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/heldout_comparison_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_base_parameters_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_verdict_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_physics_checks_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_signature_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_calibration_record_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_symptoms_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/extension_applicability_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/synthetic_dataset_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_output_folder_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_rpc3_roundtrip_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/remote_candidate_evaluation_test.cpp
  LIBRARIES forkbench_diagnosis forkbench_test_support)
forkbench_add_test_executable(diagnosis_long_tests
  LABEL long
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/diagnosis_hidden_effect_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnose_resume_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/refbench_dev_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/diagnose_rpc3_roundtrip_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mpi_diagnose_test.cpp
  LIBRARIES forkbench_diagnosis forkbench_test_support)
if(FORKBENCH_WITH_MPI)
  target_compile_definitions(diagnosis_long_tests PRIVATE FORKBENCH_WITH_MPI FORKBENCH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(diagnosis_tests forkbench)
add_dependencies(diagnosis_long_tests forkbench)
