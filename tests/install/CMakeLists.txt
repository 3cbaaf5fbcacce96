# install.FindPackageBuildsExamples: `cmake --install` into a temporary prefix, examples/ built
# against it with find_package(aimpc) and run with no AIMPC_* variable from outside the source
# tree, no source or build path anywhere in the install, a relocated install still runs.
add_test(NAME install.FindPackageBuildsExamples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} "$<CONFIG>" ${CMAKE_CXX_COMPILER})
# It builds (2 jobs): alone, so the other tests keep their timing.
set_tests_properties(install.FindPackageBuildsExamples PROPERTIES RUN_SERIAL TRUE TIMEOUT 300)
