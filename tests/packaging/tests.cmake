# Installation and packaging (quick): CMake scripts, not GoogleTest, since they drive
# `cmake --install`, the installed executable and cpack from outside.
add_test(NAME InstalledForkbench.RelocatedPrefixSimulatesBundledData
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_LIST_DIR}/install_test.cmake)
set_tests_properties(InstalledForkbench.RelocatedPrefixSimulatesBundledData PROPERTIES LABELS quick TIMEOUT 300)

# The Debian package needs dpkg-deb (and dpkg-shlibdeps for its Depends): Debian only. cpack
# packs the tree as built (CMAKE_SKIP_INSTALL_ALL_DEPENDENCY, cmake/install.cmake): it never
# rebuilds an executable another test is running.
find_program(FORKBENCH_DPKG_DEB dpkg-deb)
find_program(FORKBENCH_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(FORKBENCH_DPKG_DEB AND FORKBENCH_DPKG_SHLIBDEPS)
  add_test(NAME DebianPackage.HoldsExecutableDataDocsAndDepends
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DCPACK=${CMAKE_CPACK_COMMAND}
                   -DDPKG_DEB=${FORKBENCH_DPKG_DEB} -P ${CMAKE_CURRENT_LIST_DIR}/package_test.cmake)
  set_tests_properties(DebianPackage.HoldsExecutableDataDocsAndDepends PROPERTIES LABELS quick TIMEOUT 300)
else()
  message(STATUS "dpkg-deb or dpkg-shlibdeps not found: the Debian package test is not registered")
endif()
