find_package(GTest REQUIRED)
include(GoogleTest)
include(QuatcamGolden)

# Tests find assets/ and golden_images/ through this generated header, never the working directory.
set(QUATCAM_ASSIMP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH "assimp-testmodels")
set(QUATCAM_GLMARK2_MODELS_DIR "/usr/share/glmark2/models" CACHE PATH "glmark2-data models")
configure_file(support/test_paths.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.h" @ONLY)

# One GoogleTest program per module: tests/<module>/*_test.cpp -> <module>_tests, label LABEL.
function(quatcam_add_module_tests module label)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_include_directories(${module}_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                             "${CMAKE_CURRENT_BINARY_DIR}/generated")
  target_link_libraries(${module}_tests PRIVATE quatcam_lib quatcam_warnings GTest::gtest_main
                        GTest::gmock fmt::fmt nlohmann_json::nlohmann_json)
  gtest_discover_tests(${module}_tests TEST_PREFIX "${module}." PROPERTIES LABELS "${label}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

quatcam_add_module_tests(math unit)
quatcam_add_module_tests(anim unit)
quatcam_add_module_tests(image unit)
quatcam_add_module_tests(scene unit)
quatcam_add_module_tests(render render)
quatcam_add_module_tests(pipeline unit)

# Architecture: no module includes a module above it in ../shared/STYLE.md's table.
add_test(NAME architecture.module_includes
         COMMAND "${CMAKE_COMMAND}" "-DSRC=${PROJECT_SOURCE_DIR}/src"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.cmake")
set_tests_properties(architecture.module_includes PROPERTIES LABELS unit)

add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(package)
