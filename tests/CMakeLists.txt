# One test executable per area; each test file pins one unit of behaviour. The lists are
# explicit (no globbing). Labels: "quick" runs in every CI pass (also under sanitizers),
# "long" holds the hidden-effect diagnosis runs.
find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

set(FORKBENCH_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)

function(forkbench_add_test_executable name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FORKBENCH_DATA_DIR="${FORKBENCH_TEST_DATA_DIR}"
    FORKBENCH_EXECUTABLE="$<TARGET_FILE:forkbench>")
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest_main)
  if(NOT ARG_LABEL)
    set(ARG_LABEL quick)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${ARG_LABEL} DISCOVERY_TIMEOUT 60)
endfunction()

include(common/tests.cmake)
include(loads/tests.cmake)
include(support/tests.cmake)
include(bench/tests.cmake)
include(measurement/tests.cmake)
include(calibration/tests.cmake)
include(diagnosis/tests.cmake)
include(reports/tests.cmake)
include(campaign/tests.cmake)
include(packaging/tests.cmake)
