# cpack -G DEB on the built tree, then the package inspected as apt would see it: the
# executable, the bundled data and the documents under /usr (dpkg-deb -c), and a Depends
# field naming the runtime libraries and the PLplot cairo driver (dpkg-deb -I).
# Arguments: -DBUILD_DIR=<build folder> -DCPACK=<cpack> -DDPKG_DEB=<dpkg-deb>.
include(${CMAKE_CURRENT_LIST_DIR}/scratch.cmake)
forkbench_make_scratch(package)

execute_process(COMMAND ${CPACK} -G DEB --config ${BUILD_DIR}/CPackConfig.cmake -B ${SCRATCH}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  forkbench_fail("cpack failed (${rc})" "${out}" "${err}")
endif()
file(GLOB debs ${SCRATCH}/*.deb)
list(LENGTH debs count)
if(NOT count EQUAL 1)
  forkbench_fail("expected one .deb in ${SCRATCH}, found ${count}: ${debs}" "${out}" "${err}")
endif()

execute_process(COMMAND ${DPKG_DEB} -c ${debs} RESULT_VARIABLE rc OUTPUT_VARIABLE contents ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  forkbench_fail("dpkg-deb -c failed (${rc})" "${contents}" "${err}")
endif()
foreach(file usr/bin/forkbench
             usr/share/forkbench/data/vehicles/traigo80/vehicle.json
             usr/share/forkbench/data/tests/traigo80-bump-11kmh/test.json
             usr/share/forkbench/data/tests/traigo80-bump-11kmh/average.csv
             usr/share/forkbench/data/calibration/record.json
             usr/share/doc/forkbench/docs/interface.md)
  string(FIND "${contents}" " ./${file}\n" at)
  if(at EQUAL -1)
    forkbench_fail("the package holds no /${file}" "${contents}" "")
  endif()
endforeach()

execute_process(COMMAND ${DPKG_DEB} -I ${debs} RESULT_VARIABLE rc OUTPUT_VARIABLE info ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  forkbench_fail("dpkg-deb -I failed (${rc})" "${info}" "${err}")
endif()
foreach(pattern "\n Package: forkbench\n" "\n Depends: [^\n]*libsimbody" "\n Depends: [^\n]*plplot-driver-cairo"
        # the reference BLAS / LAPACK the executable loads from their own folders
        "\n Depends: [^\n]*libblas3" "\n Depends: [^\n]*liblapack3")
  if(NOT info MATCHES "${pattern}")
    forkbench_fail("dpkg-deb -I: no match for \"${pattern}\"" "${info}" "")
  endif()
endforeach()

file(REMOVE_RECURSE ${SCRATCH})
