add_executable(forkbench
  main.cpp
  cli_options.cpp
  cmd_simulate.cpp
  cmd_modes.cpp
  cmd_extensions.cpp
  cmd_loads.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_calibrate.cpp
  cmd_diagnose.cpp
  cmd_massprops.cpp
  cmd_campaign.cpp
  remote_tasks.cpp
)
target_include_directories(forkbench PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(forkbench PRIVATE FORKBENCH_VERSION="${PROJECT_VERSION}")
add_dependencies(forkbench forkbench_git_revision)
target_link_libraries(forkbench PRIVATE forkbench_campaign forkbench_reports forkbench_diagnosis forkbench_calibration forkbench_measurement forkbench_bench forkbench_loads forkbench_common CLI11::CLI11)
