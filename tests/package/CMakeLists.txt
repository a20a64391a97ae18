# The package config used as a downstream project uses it: install this build into a temporary
# prefix, then configure, build and test tests/package/downstream/ against it (package_test.cmake).
add_test(NAME cli.package_find_package_and_golden_test
         COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DCONFIG=$<CONFIG>"
                 "-DDOWNSTREAM=${CMAKE_CURRENT_SOURCE_DIR}/downstream"
                 "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_test" "-DGENERATOR=${CMAKE_GENERATOR}"
                 "-DCTEST=${CMAKE_CTEST_COMMAND}"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake")
# One run at a time: every run starts by deleting the work folder.
set_tests_properties(cli.package_find_package_and_golden_test PROPERTIES LABELS cli
                     RESOURCE_LOCK quatcam_package_test TIMEOUT 300)
