cmake_minimum_required(VERSION 3.20)
project(forkbench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Debian's Simbody 3.7 was built without -DNDEBUG and SimTKcommon/internal/StateImpl.h
# changes a class layout under NDEBUG: every translation unit that sees Simbody headers
# must be compiled with NDEBUG undefined, or realizeTopology crashes. CMake's release
# flags add -DNDEBUG, so strip it from every configuration; bench/simbody.h refuses to
# compile if it comes back.
foreach(flags_var CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO CMAKE_CXX_FLAGS_MINSIZEREL
                  CMAKE_C_FLAGS_RELEASE CMAKE_C_FLAGS_RELWITHDEBINFO CMAKE_C_FLAGS_MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" ${flags_var} "${${flags_var}}")
endforeach()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1")
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

option(FORKBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The libFuzzer targets of the input parsers (fuzz/). Needs clang; everything is built with
# libFuzzer's coverage instrumentation and the sanitizers, so one build folder serves both
# the fuzz targets and a sanitized test pass.
option(FORKBENCH_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies FORKBENCH_SANITIZE)" OFF)
if(FORKBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FORKBENCH_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FORKBENCH_SANITIZE OR FORKBENCH_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Simbody REQUIRED CONFIG)
find_package(Eigen3 REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(Ceres REQUIRED CONFIG)
include(cmake/reference_lapack.cmake)
find_package(assimp REQUIRED CONFIG)
find_package(nlohmann_json REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
# Boost.Math (header-only): Student t quantiles of the diagnosis's significance test.
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
# FFTW, Ipopt, PLplot and cairo ship no usable CMake config on Debian 12.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# The git revision is read at every build (cmake/git_revision.cmake), not only at configure.
add_custom_target(forkbench_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/forkbench_revision.h
          -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/forkbench_revision.h
  COMMENT "Reading the git revision")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# The installed layout (cmake/install.cmake): the executable in bindir, the bundled data in
# <datadir>/forkbench/data, the documents in <docdir> (share/doc/forkbench).
include(GNUInstallDirs)
set(FORKBENCH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/forkbench)

add_subdirectory(common)
add_subdirectory(loads)
add_subdirectory(bench)
add_subdirectory(measurement)
add_subdirectory(calibration)
add_subdirectory(diagnosis)
add_subdirectory(reports)
add_subdirectory(campaign)
add_subdirectory(app)
add_subdirectory(benchmarks)
if(FORKBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/install.cmake)
include(cmake/packaging.cmake)

enable_testing()
add_subdirectory(tests)
