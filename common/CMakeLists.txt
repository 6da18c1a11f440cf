add_library(forkbench_common
  json_input.cpp
  message_text.cpp
  file_output.cpp
  output_folder.cpp
  number_format.cpp
  parallel_for.cpp
  test_definition.cpp
)
target_include_directories(forkbench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forkbench_common PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
