forkbench_add_test_executable(bench_tests
  SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/mass_properties_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mass_balance_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mesh_mass_properties_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tmeasy_vertical_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/mevea_2t_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/contact_law_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/lugre_friction_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tmeasy_longitudinal_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/wheel_drop_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/spring_mass_modes_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/traigo80_static_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/traigo80_hand_check_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/drive_linearisation_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/traigo80_drive_spring_hand_check_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bump_run_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/rolling_start_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/obstacle_section_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/tyre_law_bump_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/vehicle_file_errors_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/vehicle_file_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/interface_loads_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/bushing_laws_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/extensions_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/extension_runs_test.cpp
  LIBRARIES forkbench_measurement forkbench_bench)
add_dependencies(bench_tests forkbench)
