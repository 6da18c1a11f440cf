# Deterministic linear algebra: the executables load the reference BLAS and LAPACK.
#
# Why: Debian's Ceres depends on ATLAS, and installing it makes ATLAS the system's
# libblas.so.3 / liblapack.so.3 alternative. ATLAS's kernels sum in an order that depends on
# where their arrays lie in memory, so the same bump run, repeated in one process with only the
# heap's layout changed, came out with 2839 or 2841 integrator steps (Simbody's CPodes solves
# its Newton systems and the modes with LAPACK; contact makes the run sensitive to the last
# bit), and a calibration took a different path from one run to the next. The reference
# libraries (libblas3, liblapack3) sum in a fixed order; they are small-matrix fast enough for
# a 30-coordinate model.
#
# How: the reference libraries' own folders go first in the executables' search path, as
# DT_RPATH (--disable-new-dtags), which, unlike DT_RUNPATH, also serves the libraries'
# dependencies (libSimTKmath.so needs liblapack.so.3 and libblas.so.3 itself). The direct
# links of Ceres and SuiteSparse to ATLAS's libf77blas / libatlas are dropped, so no ATLAS
# symbol comes first in the global scope. tests/bench/deterministic_run_test.cpp guards it.
set(FORKBENCH_REFERENCE_LAPACK_DIRS "")
foreach(lib blas lapack)
  set(dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/${lib}")
  if(EXISTS "${dir}/lib${lib}.so.3")
    list(APPEND FORKBENCH_REFERENCE_LAPACK_DIRS "${dir}")
  endif()
endforeach()
list(LENGTH FORKBENCH_REFERENCE_LAPACK_DIRS found_dirs)
if(found_dirs EQUAL 2)
  # The same search path in the build tree and installed (no build-tree libraries are shared),
  # so CMake pads nothing and rewrites nothing at install.
  set(CMAKE_INSTALL_RPATH ${FORKBENCH_REFERENCE_LAPACK_DIRS})
  set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)
  add_link_options("LINKER:--disable-new-dtags")
  message(STATUS "forkbench: reference BLAS/LAPACK from ${FORKBENCH_REFERENCE_LAPACK_DIRS}")
else()
  message(WARNING "forkbench: the reference BLAS/LAPACK (Debian: libblas3, liblapack3) were not found under "
                  "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/{blas,lapack}; results may then depend on the "
                  "system's BLAS and on memory layout")
endif()

# Ceres and SuiteSparse's imported targets name ATLAS's libraries next to libblas / liblapack.
get_directory_property(imported_targets IMPORTED_TARGETS)
foreach(target IN LISTS imported_targets)
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  if(links)
    set(kept ${links})
    list(FILTER kept EXCLUDE REGEX "lib(f77blas|atlas)\\.so$")
    if(NOT kept STREQUAL links)
      set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${kept}")
    endif()
  endif()
endforeach()
