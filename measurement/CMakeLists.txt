# Measured datasets and the simulated test as the optimisers and the diagnosis see it:
# the dataset reader, run alignment, features (pk1, pk2, the body lines), their spectra,
# and the bump-test simulation with the obstacle-clearance check. Signal and data files are
# free of Simbody; simulation.cpp runs the bench. damped_sine_fit.cpp holds Eigen code
# (no SimTK namespace there).
add_library(forkbench_measurement
  measured_dataset.cpp
  measured_rpc3.cpp
  damped_sine_fit.cpp
  pitch_identification.cpp
  free_fall.cpp
  features.cpp
  feature_spectra.cpp
  run_alignment.cpp
  run_split.cpp
  band_split_residual.cpp
  obstacle_clearance.cpp
  simulation.cpp
  braking_simulation.cpp
  lift_cycle_simulation.cpp
)
target_include_directories(forkbench_measurement PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_measurement PUBLIC forkbench_bench forkbench_loads forkbench_common Eigen3::Eigen)
