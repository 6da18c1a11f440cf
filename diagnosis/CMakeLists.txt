# The diagnosis: residual symptoms of the base model, every candidate extension fitted on the
# odd runs, judged on the even runs (band-split residual, paired per-run test, BIC), and
# the verdict with its result files. The base parameters it fits are data
# (data/diagnosis/base-parameters*.json), compiled in like the calibration's default spec.
set(FORKBENCH_DIAGNOSIS_BASE_FILE ${PROJECT_SOURCE_DIR}/data/diagnosis/base-parameters.json)
set(FORKBENCH_DIAGNOSIS_FULL_ONLY_FILE ${PROJECT_SOURCE_DIR}/data/diagnosis/base-parameters-full-only.json)
file(READ ${FORKBENCH_DIAGNOSIS_BASE_FILE} FORKBENCH_DIAGNOSIS_BASE_JSON)
file(READ ${FORKBENCH_DIAGNOSIS_FULL_ONLY_FILE} FORKBENCH_DIAGNOSIS_FULL_ONLY_JSON)
configure_file(default_base_parameters.h.in ${CMAKE_CURRENT_BINARY_DIR}/default_base_parameters.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${FORKBENCH_DIAGNOSIS_BASE_FILE} ${FORKBENCH_DIAGNOSIS_FULL_ONLY_FILE})

add_library(forkbench_diagnosis
  diagnosis_data.cpp
  diagnosis_symptoms.cpp
  diagnosis_candidate.cpp
  screening_refinement.cpp
  heldout_comparison.cpp
  diagnosis_base_parameters.cpp
  diagnosis_verdict.cpp
  diagnosis_signature.cpp
  diagnosis_physics_checks.cpp
  diagnosis_control.cpp
  diagnosis_assessment.cpp
  diagnosis_evidence.cpp
  diagnosis_result.cpp
  diagnosis_run.cpp
  diagnosis_inputs.cpp
  remote_candidate_evaluation.cpp
)
target_include_directories(forkbench_diagnosis PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(forkbench_diagnosis PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(forkbench_diagnosis PUBLIC forkbench_calibration forkbench_measurement
  forkbench_bench forkbench_loads forkbench_common
  PRIVATE Boost::headers)
