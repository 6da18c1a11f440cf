# Features of measured and simulated signals, model updating and diagnosis.
# Signal and data files are free of Simbody; simulation.cpp runs the bench.
# identifiability.cpp holds the Eigen code of the calibration (no SimTK namespace there).
set(FORKBENCH_DEFAULT_SPEC_FILE ${PROJECT_SOURCE_DIR}/data/calibration/published.json)
file(READ ${FORKBENCH_DEFAULT_SPEC_FILE} FORKBENCH_DEFAULT_SPEC_JSON)
configure_file(default_calibration_spec.h.in ${CMAKE_CURRENT_BINARY_DIR}/default_calibration_spec.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FORKBENCH_DEFAULT_SPEC_FILE})

add_library(forkbench_calibration
  measured_dataset.cpp
  damped_sine_fit.cpp
  pitch_identification.cpp
  free_fall.cpp
  features.cpp
  feature_spectra.cpp
  obstacle_clearance.cpp
  simulation.cpp
  synthetic_dataset.cpp
  calibration_spec.cpp
  parameter_map.cpp
  objective.cpp
  evaluation_cache.cpp
  calibration_evaluator.cpp
  optimizer.cpp
  optimizer_status.cpp
  nlopt_optimizers.cpp
  ipopt_optimizer.cpp
  isres_optimizer.cpp
  mlsl_optimizer.cpp
  identifiability.cpp
  calibration_run.cpp
  band_split_residual.cpp
  diagnosis_data.cpp
  run_alignment.cpp
  diagnosis_symptoms.cpp
  diagnosis_candidate.cpp
  heldout_comparison.cpp
  diagnosis_run.cpp
)
target_include_directories(forkbench_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(forkbench_calibration PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(forkbench_calibration PUBLIC forkbench_bench forkbench_loads forkbench_common Eigen3::Eigen
  PRIVATE NLopt::nlopt PkgConfig::IPOPT Threads::Threads Boost::headers)
