add_library(forkbench_common
  json_input.cpp
  message_text.cpp
  file_output.cpp
  output_folder.cpp
  number_format.cpp
  parallel_for.cpp
  test_definition.cpp
  bundled_data.cpp
)
target_include_directories(forkbench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_common PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
# An installed forkbench finds its data relative to its own executable: the install's data
# folder relative to its bindir ("../share/forkbench" with the GNU defaults) is all that is
# compiled in, so a moved prefix still works. Only bundled_data.cpp sees it.
file(RELATIVE_PATH forkbench_data_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/forkbench)
set_source_files_properties(bundled_data.cpp PROPERTIES
  COMPILE_DEFINITIONS FORKBENCH_DATA_FROM_BINDIR="${forkbench_data_from_bindir}")
