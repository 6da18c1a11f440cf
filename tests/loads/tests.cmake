forkbench_add_test_executable(loads_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/time_history_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/fft_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/butterworth_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/fir_filter_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spectrum_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/reversals_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rainflow_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/fatigue_damage_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/range_mean_matrix_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/level_crossings_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/peak_table_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/durability_analysis_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rpc3_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/loads_command_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/loads_output_folder_test.cpp
  LIBRARIES forkbench_loads)
