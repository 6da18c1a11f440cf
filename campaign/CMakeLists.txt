# Campaigns: many bump runs from one plan (cases or a design of experiments), each into its
# own folder, and one table. Boost.Random's Sobol engine is header-only.
add_library(forkbench_campaign
  design_of_experiments.cpp
  sobol_indices.cpp
  sensitivity_output.cpp
  campaign_plan.cpp
  campaign_case.cpp
  case_results.cpp
  campaign_run.cpp
)
target_include_directories(forkbench_campaign PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_campaign
  PUBLIC forkbench_reports forkbench_calibration forkbench_measurement forkbench_bench forkbench_loads forkbench_common
  PRIVATE Boost::headers)
