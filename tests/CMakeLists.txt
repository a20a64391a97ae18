find_package(GTest REQUIRED)
include(GoogleTest)
include(QuatcamGolden)

# Tests find assets/ and golden_images/ through this generated header, never the working directory.
set(QUATCAM_ASSIMP_MODELS_DIR "/usr/share/assimp/models" CACHE PATH "assimp-testmodels")
set(QUATCAM_GLMARK2_MODELS_DIR "/usr/share/glmark2/models" CACHE PATH "glmark2-data models")
configure_file(support/test_paths.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.h" @ONLY)

# One GoogleTest program per module of cmake/QuatcamModules.cmake that has tests:
# tests/<module>/*_test.cpp -> <module>_tests. The render module's tests make GL contexts and
# carry the label `render`; every other module's are `unit`, and the target `unit_tests` builds
# all of those (the sanitizer run of scripts/test.sh).
#
# QUATCAM_UNIT_TESTS=OFF leaves the `unit` tests out of this build (scripts/test.sh's Release
# stage: they have just run under the sanitizers, and building them twice is CI time).
# QUATCAM_TEST_PCH=ON compiles GoogleTest, Eigen and fmt once, as a precompiled header that every
# test program reuses (scripts/test.sh's sanitizer build: a third of a test file's compile time is
# parsing those headers). Off by default: a precompiled header hides a missing #include, and
# ccache does not cache its users.
option(QUATCAM_UNIT_TESTS "Build the unit tests (label unit)" ON)
option(QUATCAM_TEST_PCH "Compile the test programs with one shared precompiled header" OFF)
add_custom_target(unit_tests)
set(pch_owner "")
foreach(module IN LISTS QUATCAM_MODULES)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp")
  if(NOT sources)
    continue()
  endif()
  set(label unit)
  if(module STREQUAL "render")
    set(label render)
  endif()
  if(label STREQUAL "unit" AND NOT QUATCAM_UNIT_TESTS)
    continue()
  endif()
  add_executable(${module}_tests ${sources})
  target_include_directories(${module}_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}"
                             "${CMAKE_CURRENT_BINARY_DIR}/generated")
  target_link_libraries(${module}_tests PRIVATE quatcam_lib quatcam_warnings GTest::gtest_main
                        GTest::gmock fmt::fmt nlohmann_json::nlohmann_json)
  if(module STREQUAL "image")
    target_link_libraries(image_tests PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore  # read the .exr files back
                          PkgConfig::LIBDEFLATE)  # inflates the PNG writer's image data
  endif()
  if(QUATCAM_TEST_PCH)
    if(pch_owner)
      target_precompile_headers(${module}_tests REUSE_FROM ${pch_owner})
    else()
      set(pch_owner ${module}_tests)
      target_precompile_headers(${module}_tests PRIVATE <gtest/gtest.h> <gmock/gmock.h>
                                <Eigen/Core> <Eigen/Geometry> <fmt/format.h> <string> <vector>)
    endif()
  endif()
  gtest_discover_tests(${module}_tests TEST_PREFIX "${module}." PROPERTIES LABELS "${label}"
                       DISCOVERY_TIMEOUT 60)
  if(label STREQUAL "unit")
    add_dependencies(unit_tests ${module}_tests)
  endif()
endforeach()

add_subdirectory(cli)
add_subdirectory(corpus)
add_subdirectory(golden)
add_subdirectory(package)
if(NOT QUATCAM_UNIT_TESTS)
  return()
endif()
add_subdirectory(fuzz)

# Architecture: no file includes outside its module's row of cmake/QuatcamModules.cmake.
set(check_includes "${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes.cmake")
set(module_table "${PROJECT_SOURCE_DIR}/cmake/QuatcamModules.cmake")
add_test(NAME architecture.module_includes
         COMMAND "${CMAKE_COMMAND}" "-DSRC=${PROJECT_SOURCE_DIR}/src" "-DMODULES=${module_table}"
                 -P "${check_includes}")
# The checker catches what it must: an include upwards (math reaching into scene), another
# module's detail/ header, and a third-party header outside its owner (yaml-cpp in math).
foreach(plant IN ITEMS "math/quaternion.cpp=scene/scene.h"
                       "scene/scene.cpp=diagram/detail/mesh_builder.h"
                       "math/quaternion.cpp=yaml-cpp/yaml.h")
  string(MAKE_C_IDENTIFIER "${plant}" plant_name)
  add_test(NAME architecture.catches_${plant_name}
           COMMAND "${CMAKE_COMMAND}" "-DSRC=${PROJECT_SOURCE_DIR}/src" "-DMODULES=${module_table}"
                   "-DPLANT=${plant}" -P "${check_includes}")
  string(REGEX REPLACE "^.*=" "" planted "${plant}")
  set_tests_properties(architecture.catches_${plant_name} PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "module boundaries broken:.*includes[^\n]*'${planted}'")
endforeach()
set_tests_properties(architecture.module_includes PROPERTIES LABELS unit)

