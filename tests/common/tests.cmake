forkbench_add_test_executable(common_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/json_input_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/parallel_for_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/number_format_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bundled_data_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/message_text_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/record_memory_budget_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/output_folder_test.cpp
  LIBRARIES forkbench_common)
