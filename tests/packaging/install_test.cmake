# cmake --install into a temp prefix, move the prefix (an install must not depend on where
# it was made), then simulate the bundled Traigo 80 over the bundled bump test, named by
# the same relative paths as in the repository, from a working directory outside the source
# tree: the data must come from the install's share/forkbench (common/bundled_data.h).
# Arguments: -DBUILD_DIR=<build folder>.
include(${CMAKE_CURRENT_LIST_DIR}/scratch.cmake)
forkbench_make_scratch(install)

execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${SCRATCH}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  forkbench_fail("cmake --install failed (${rc})" "${out}" "${err}")
endif()

foreach(file bin/forkbench
             share/forkbench/data/vehicles/traigo80/vehicle.json
             share/forkbench/data/vehicles/traigo80/meshes/battery.obj
             share/forkbench/data/tests/traigo80-bump-11kmh/test.json
             share/forkbench/data/tests/traigo80-bump-11kmh/runs/run_15.csv
             share/forkbench/data/tests/mevea-2t-bump/test.json
             share/forkbench/data/calibration/record.json
             share/forkbench/data/diagnosis/base-parameters.json
             share/doc/forkbench/README.md
             share/doc/forkbench/docs/interface.md
             share/doc/forkbench/docs/data-format.md)
  if(NOT EXISTS ${SCRATCH}/prefix/${file})
    forkbench_fail("not installed: ${file}" "${out}" "")
  endif()
endforeach()
if(EXISTS ${SCRATCH}/prefix/share/forkbench/data/tests/refbench-dev)
  forkbench_fail("the development datasets are installed" "${out}" "")
endif()

file(RENAME ${SCRATCH}/prefix ${SCRATCH}/moved)
file(MAKE_DIRECTORY ${SCRATCH}/work)
set(forkbench ${SCRATCH}/moved/bin/forkbench)

execute_process(COMMAND ${forkbench} simulate --vehicle data/vehicles/traigo80/vehicle.json
                        --test data/tests/traigo80-bump-11kmh
                WORKING_DIRECTORY ${SCRATCH}/work
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  forkbench_fail("installed simulate failed (${rc})" "${out}" "${err}")
endif()
if(NOT out MATCHES "^simulate: traigo80 on traigo80-bump-11kmh: pk1 ")
  forkbench_fail("unexpected simulate summary line" "${out}" "${err}")
endif()
foreach(file channels.csv loads.csv summary.json timing.json)
  if(NOT EXISTS ${SCRATCH}/work/forkbench-out/simulate/${file})
    forkbench_fail("simulate wrote no ${file} under the working directory" "${out}" "${err}")
  endif()
endforeach()

# A path found neither in the working directory nor in the install is reported as typed.
execute_process(COMMAND ${forkbench} modes --vehicle data/vehicles/no-such-truck/vehicle.json
                WORKING_DIRECTORY ${SCRATCH}/work
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  forkbench_fail("a missing vehicle file did not exit 2 (${rc})" "${out}" "${err}")
endif()
if(NOT err MATCHES "data/vehicles/no-such-truck/vehicle.json")
  forkbench_fail("the error does not name the path as given" "${out}" "${err}")
endif()

file(REMOVE_RECURSE ${SCRATCH})
