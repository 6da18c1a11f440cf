# Model updating: the calibration spec, parameters mapped onto a vehicle spec, objective and
# constraints, the evaluator and its cache, the optimisers (NLopt, Ipopt) behind one interface,
# identifiability and the calibration run (calibration_run: the steps; chosen_point_check: the
# re-check and finite differences after the optimiser; calibration_result: the result files).
# identifiability.cpp holds the Eigen code of the calibration (no SimTK namespace there).
set(FORKBENCH_DEFAULT_SPEC_FILE ${PROJECT_SOURCE_DIR}/data/calibration/published.json)
file(READ ${FORKBENCH_DEFAULT_SPEC_FILE} FORKBENCH_DEFAULT_SPEC_JSON)
set(FORKBENCH_RECORD_SPEC_FILE ${PROJECT_SOURCE_DIR}/data/calibration/record.json)
file(READ ${FORKBENCH_RECORD_SPEC_FILE} FORKBENCH_RECORD_SPEC_JSON)
configure_file(default_calibration_spec.h.in ${CMAKE_CURRENT_BINARY_DIR}/default_calibration_spec.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FORKBENCH_DEFAULT_SPEC_FILE} ${FORKBENCH_RECORD_SPEC_FILE})

add_library(forkbench_calibration
  calibration_spec.cpp
  parameter_coordinate.cpp
  parameter_map.cpp
  objective.cpp
  evaluation_cache.cpp
  calibration_evaluator.cpp
  calibration_setup.cpp
  remote_evaluation.cpp
  optimizer.cpp
  optimizer_status.cpp
  nlopt_optimizers.cpp
  ipopt_optimizer.cpp
  isres_optimizer.cpp
  mlsl_optimizer.cpp
  identifiability.cpp
  chosen_point_check.cpp
  calibration_result.cpp
  calibration_run.cpp
  calibration_output.cpp
  record_high_band.cpp
  record_objective.cpp
  heldout_record.cpp
  record_calibration.cpp
  least_squares.cpp
  confidence_intervals.cpp
)
target_include_directories(forkbench_calibration PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(forkbench_calibration PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(forkbench_calibration PUBLIC forkbench_measurement forkbench_bench forkbench_loads forkbench_common Eigen3::Eigen
  PRIVATE NLopt::nlopt PkgConfig::IPOPT Ceres::ceres Threads::Threads)
