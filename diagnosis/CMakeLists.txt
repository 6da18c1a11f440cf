# The diagnosis: residual symptoms of the base model, every candidate extension fitted on the
# odd runs, judged on the even runs (band-split residual, paired per-run test, BIC), and
# the verdict with its result files.
add_library(forkbench_diagnosis
  band_split_residual.cpp
  diagnosis_data.cpp
  diagnosis_symptoms.cpp
  diagnosis_candidate.cpp
  heldout_comparison.cpp
  diagnosis_run.cpp
)
target_include_directories(forkbench_diagnosis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_diagnosis PUBLIC forkbench_calibration forkbench_measurement
  forkbench_bench forkbench_loads forkbench_common
  PRIVATE Threads::Threads Boost::headers)
