# Installation and packaging (quick): CMake scripts, not GoogleTest, since they drive
# `cmake --install`, the installed executable and cpack from outside.
add_test(NAME InstalledForkbench.RelocatedPrefixSimulatesBundledData
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/install_test.cmake)
set_tests_properties(InstalledForkbench.RelocatedPrefixSimulatesBundledData PROPERTIES LABELS quick TIMEOUT 300)

