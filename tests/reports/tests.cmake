forkbench_add_test_executable(reports_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/cli_options_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/sha256_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/test_report_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/load_case_report_test.cpp
  LIBRARIES forkbench_reports)
