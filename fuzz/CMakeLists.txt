# libFuzzer targets, one per input parser (README.md here). Built only with FORKBENCH_FUZZ.
function(forkbench_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

forkbench_add_fuzz_target(vehicle_spec_fuzzer LIBRARIES forkbench_bench)
forkbench_add_fuzz_target(calibration_spec_fuzzer LIBRARIES forkbench_calibration)
forkbench_add_fuzz_target(test_definition_fuzzer LIBRARIES forkbench_common)
forkbench_add_fuzz_target(time_history_csv_fuzzer LIBRARIES forkbench_loads)
forkbench_add_fuzz_target(measured_csv_fuzzer LIBRARIES forkbench_measurement)
forkbench_add_fuzz_target(rpc3_fuzzer LIBRARIES forkbench_loads)

add_custom_target(fuzz_targets DEPENDS vehicle_spec_fuzzer calibration_spec_fuzzer test_definition_fuzzer
                                       time_history_csv_fuzzer measured_csv_fuzzer rpc3_fuzzer)
