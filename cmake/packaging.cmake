# The Debian package: `cpack -G DEB` (or `cpack`) in the build folder packs what
# cmake/install.cmake installs, under /usr. Its Depends field is what dpkg-shlibdeps finds the
# executable linked against (Simbody, Ipopt, NLopt, Ceres, assimp, FFTW, PLplot, OpenSSL, ...),
# plus the PLplot cairo driver: the report opens it by name at run time (plsdev "pdfcairo"),
# so no linked library reveals it. And the reference BLAS and LAPACK, which the executable
# loads from their own folders (cmake/reference_lapack.cmake) whatever the system's alternative.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME forkbench)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "forkbench developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "virtual test bench for the structural loads of counterbalance forklift trucks")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
    "Builds a Simbody multibody model of a forklift truck from its vehicle file, drives it over the obstacle "
    "of a measured bump test, and records the rig's channels, the interface loads and the modes; calibrates "
    "and diagnoses the model against the measured runs. With the bundled Traigo 80 data.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "plplot-driver-cairo, libblas3, liblapack3")
include(CPack)
