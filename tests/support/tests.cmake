# Test-only helpers: child processes of the forkbench executable, result-file comparison,
# model-made datasets (header-only), and the hidden-effect dataset generator (a library, as
# it runs the bench).
add_library(forkbench_test_support STATIC ${CMAKE_CURRENT_LIST_DIR}/synthetic_dataset.cpp)
target_include_directories(forkbench_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_test_support PUBLIC forkbench_measurement forkbench_bench forkbench_loads forkbench_common)
