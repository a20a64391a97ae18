cmake_minimum_required(VERSION 3.25)
project(quatcam VERSION 0.1.0 DESCRIPTION "Headless quaternion-posed rendering" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUATCAM_WERROR "Treat warnings in quatcam's own code as errors" ON)
option(QUATCAM_SANITIZE "Build library, executable and tests with ASan + UBSan" OFF)
option(QUATCAM_BUILD_TESTS "Build the test suite" ON)
option(QUATCAM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(QUATCAM_FUZZ "Build only the libFuzzer targets of tests/fuzz (CXX=clang++-14, own build folder)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)

# ---- dependencies (all from Debian 12 packages; scripts/setup.sh installs them) ----------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
# The GL context's two backends (docs/backends.md), found independently; each is built where found
# unless switched off, and at least one is needed. Mesa >= 25.1 ships no OSMesa: EGL alone.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
option(QUATCAM_WITH_OSMESA "Build the OSMesa backend (libosmesa6-dev)" ${OSMESA_FOUND})
option(QUATCAM_WITH_EGL "Build the EGL backend (libegl-dev; Mesa's libegl1-mesa at run time)" ${EGL_FOUND})
if(QUATCAM_WITH_OSMESA AND NOT OSMESA_FOUND)
  message(FATAL_ERROR "QUATCAM_WITH_OSMESA is ON but pkg-config finds no osmesa: install libosmesa6-dev")
endif()
if(QUATCAM_WITH_EGL AND NOT EGL_FOUND)
  message(FATAL_ERROR "QUATCAM_WITH_EGL is ON but pkg-config finds no egl: install libegl-dev")
endif()
if(NOT QUATCAM_WITH_OSMESA AND NOT QUATCAM_WITH_EGL)
  message(FATAL_ERROR "quatcam needs a GL backend: install libosmesa6-dev or libegl-dev (or switch "
                      "QUATCAM_WITH_OSMESA / QUATCAM_WITH_EGL back on)")
endif()
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenEXR 3 REQUIRED)  # ground-truth .exr files (libopenexr-dev)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PNG image data (libdeflate-dev)
# The ground truth's OpenEXR ZIP chunks: Intel ISA-L's igzip (libisal-dev, Debian has it on
# amd64), about 3x faster than libdeflate; without it libdeflate deflates them.
pkg_check_modules(ISAL IMPORTED_TARGET libisal)
# Texture decoding: stb_image, header-only (Debian libstb-dev), compiled in src/image/texture_decode.cpp.
find_path(QUATCAM_STB_INCLUDE_DIR stb/stb_image.h REQUIRED)

# ---- warnings and sanitizers, scoped to our own targets ------------------------------------
add_library(quatcam_warnings INTERFACE)
target_compile_options(quatcam_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       $<$<BOOL:${QUATCAM_WERROR}>:-Werror>)

add_library(quatcam_sanitize INTERFACE)
if(QUATCAM_SANITIZE)
  target_compile_options(quatcam_sanitize INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(quatcam_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# ---- fuzzing: a build of its own (scripts/fuzz.sh), the parsers' modules and the targets only --
if(QUATCAM_FUZZ)
  include(QuatcamModules)
  add_subdirectory(tests/fuzz)
  return()
endif()

# ---- shaders: every file in shaders/ becomes a string in a generated source ----------------
file(GLOB QUATCAM_SHADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert"
     "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.geom" "${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag")
set(QUATCAM_EMBEDDED_SHADERS "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp")
add_custom_command(
  OUTPUT "${QUATCAM_EMBEDDED_SHADERS}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${QUATCAM_EMBEDDED_SHADERS}" "-DSHADERS=${QUATCAM_SHADERS}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake"
  DEPENDS ${QUATCAM_SHADERS} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake"
  COMMENT "Embedding shaders"
  VERBATIM)

# ---- GL functions: the table of every gl* call of the renderer (src/render/detail/gl.h) -------
file(GLOB QUATCAM_GL_CALLERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/render/*.cpp")
list(APPEND QUATCAM_GL_CALLERS "${CMAKE_CURRENT_SOURCE_DIR}/bench/render_floor.cpp")
set(QUATCAM_GL_FUNCTIONS "${CMAKE_CURRENT_BINARY_DIR}/generated/quatcam_gl_functions.h")
add_custom_command(
  OUTPUT "${QUATCAM_GL_FUNCTIONS}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${QUATCAM_GL_FUNCTIONS}" "-DSOURCES=${QUATCAM_GL_CALLERS}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/gl_functions.cmake"
  DEPENDS ${QUATCAM_GL_CALLERS} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/gl_functions.cmake"
  COMMENT "Listing the OpenGL functions quatcam calls"
  VERBATIM)

configure_file(cmake/version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/quatcam_version.h" @ONLY)

# ---- the library: every module but cli (cmake/QuatcamModules.cmake lists them) ---------------
include(QuatcamModules)
set(QUATCAM_LIB_SOURCES "")
foreach(module IN LISTS QUATCAM_LIBRARY_MODULES)
  file(GLOB module_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp")
  list(APPEND QUATCAM_LIB_SOURCES ${module_sources})
endforeach()
add_library(quatcam_lib STATIC ${QUATCAM_LIB_SOURCES} "${QUATCAM_EMBEDDED_SHADERS}" "${QUATCAM_GL_FUNCTIONS}")
target_include_directories(quatcam_lib PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>"
                           PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(quatcam_lib
  PUBLIC Eigen3::Eigen quatcam_sanitize
  PRIVATE quatcam_warnings assimp::assimp PNG::PNG Freetype::Freetype yaml-cpp fmt::fmt
          nlohmann_json::nlohmann_json OpenEXR::OpenEXRCore PkgConfig::LIBDEFLATE
          $<$<BOOL:${QUATCAM_WITH_EGL}>:PkgConfig::EGL> $<$<BOOL:${ISAL_FOUND}>:PkgConfig::ISAL> ${CMAKE_DL_LIBS})
set_source_files_properties(src/image/exr_encode.cpp PROPERTIES COMPILE_DEFINITIONS "QUATCAM_HAVE_ISAL=$<BOOL:${ISAL_FOUND}>")
# OSMesa's headers only: context_osmesa.cpp opens libOSMesa with dlopen when a context is made,
# so the processes that never render do not load LLVM (0.1-0.2 s of start-up each).
if(QUATCAM_WITH_OSMESA)
  target_include_directories(quatcam_lib SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
endif()
# Only the two backend files see the switches: the other objects are the same in every build.
set_source_files_properties(src/render/context_osmesa.cpp src/render/context_egl.cpp PROPERTIES
  COMPILE_DEFINITIONS "QUATCAM_WITH_OSMESA=$<BOOL:${QUATCAM_WITH_OSMESA}>;QUATCAM_WITH_EGL=$<BOOL:${QUATCAM_WITH_EGL}>")
# Third-party headers are SYSTEM includes: their warnings never fail our build.
set_target_properties(quatcam_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---- help topics: docs (or marked parts of them) become strings of the executable ----------
include(QuatcamHelpTopics)
set(QUATCAM_HELP_FILES "")
foreach(entry IN LISTS QUATCAM_HELP_TOPICS)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 1 file)
  list(APPEND QUATCAM_HELP_FILES "${CMAKE_CURRENT_SOURCE_DIR}/${file}")
endforeach()
list(REMOVE_DUPLICATES QUATCAM_HELP_FILES)
set(QUATCAM_EMBEDDED_HELP "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_help.cpp")
add_custom_command(
  OUTPUT "${QUATCAM_EMBEDDED_HELP}"
  COMMAND "${CMAKE_COMMAND}" "-DOUTPUT=${QUATCAM_EMBEDDED_HELP}"
          "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_help.cmake"
  DEPENDS ${QUATCAM_HELP_FILES} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_help.cmake"
          "${CMAKE_CURRENT_SOURCE_DIR}/cmake/QuatcamHelpTopics.cmake"
  COMMENT "Embedding help topics"
  VERBATIM)

# ---- the executable ------------------------------------------------------------------------
file(GLOB QUATCAM_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp")
add_executable(quatcam ${QUATCAM_CLI_SOURCES} "${QUATCAM_EMBEDDED_HELP}")
target_include_directories(quatcam PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(quatcam PRIVATE quatcam_lib quatcam_warnings CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)
install(TARGETS quatcam EXPORT quatcamTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- package config: find_package(quatcam) gives quatcam::quatcam and quatcam_add_golden_test --
include(CMakePackageConfigHelpers)
set(QUATCAM_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/quatcam")
install(EXPORT quatcamTargets NAMESPACE quatcam:: DESTINATION "${QUATCAM_CMAKE_INSTALL_DIR}")
configure_package_config_file(cmake/quatcamConfig.cmake.in
                              "${CMAKE_CURRENT_BINARY_DIR}/quatcamConfig.cmake"
                              INSTALL_DESTINATION "${QUATCAM_CMAKE_INSTALL_DIR}")
# 0.x: a new minor version may change the CLI, so only the same minor version is compatible.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/quatcamConfigVersion.cmake"
                                 COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/quatcamConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/quatcamConfigVersion.cmake"
              cmake/QuatcamGolden.cmake cmake/golden_check.cmake
        DESTINATION "${QUATCAM_CMAKE_INSTALL_DIR}")

# ---- tests and benchmarks --------------------------------------------------------------------
if(QUATCAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUATCAM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
