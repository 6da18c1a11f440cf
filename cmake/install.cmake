# What `cmake --install` puts under the prefix (docs/interface.md, "Installation"):
#   bin/forkbench
#   share/forkbench/data/   the bundled data, in the repository's own layout, so a path such
#                           as data/vehicles/traigo80/vehicle.json means the same file from the
#                           repository root and, through the executable's location, from an
#                           install (common/bundled_data.h)
#   share/doc/forkbench/    README.md and docs/
# The forkbench libraries are static: nothing else of the build is installed.
# Installing and packaging never build: `make install` and cpack (whose preinstall step is
# `make install`) take the tree as built. Otherwise the package test would rebuild targets,
# the git revision stamp among them, while the other tests run those executables.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
install(TARGETS forkbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Everything a command reads by default or names as bundled: the vehicles, the measured
# datasets, the calibration specs and the diagnosis's base parameters (the last two are also
# compiled in; the files are there to read and to pass to --spec). data/tests/refbench-dev
# is left out: it is development data for the long tests (about 50 MB), not an input a
# command defaults to.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/vehicles ${PROJECT_SOURCE_DIR}/data/calibration
                  ${PROJECT_SOURCE_DIR}/data/diagnosis ${PROJECT_SOURCE_DIR}/data/campaigns
        DESTINATION ${FORKBENCH_INSTALL_DATADIR}/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/tests
        DESTINATION ${FORKBENCH_INSTALL_DATADIR}/data
        PATTERN refbench-dev EXCLUDE)

# README.md links to docs/<file>.md: keep that layout under the doc folder.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})
