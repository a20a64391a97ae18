# cmake -DBUILD_DIR=... -DCONFIG=... -DDOWNSTREAM=... -DWORK=... -DGENERATOR=... -DCTEST=...
#       -P package_test.cmake
#
# (a) installs BUILD_DIR into WORK/prefix; (b) copies the downstream project to WORK/src and
# renders its golden there with the installed quatcam (a fixture, not one of quatcam's goldens);
# (c) configures, builds and tests it against the prefix: must pass; (d) moves the cube: its
# test must fail and leave actual/expected/diff in its build tree; (e) QUATCAM_UPDATE_GOLDENS=1
# rewrites the golden and says so, after which the test passes again.
foreach(var BUILD_DIR DOWNSTREAM WORK GENERATOR CTEST)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "package_test.cmake: -D${var}=... is required")
  endif()
endforeach()
set(prefix "${WORK}/prefix")
set(src "${WORK}/src")
set(build "${WORK}/build")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# Runs a command with QUATCAM_UPDATE_GOLDENS unset (unless ENV_ARGS says otherwise); out: result,
# output.
function(run step)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "ENV_ARGS;COMMAND")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env --unset=QUATCAM_UPDATE_GOLDENS ${arg_ENV_ARGS}
                          ${arg_COMMAND}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  message(STATUS "[${step}] exit ${result}")
  set(result "${result}" PARENT_SCOPE)
  set(output "${output}" PARENT_SCOPE)
endfunction()
function(expect_success step)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "[${step}] failed (${result}):\n${output}")
  endif()
endfunction()

# (a) install
set(config_args "")
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
run(install COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" ${config_args})
expect_success(install)
foreach(f quatcamConfig.cmake quatcamConfigVersion.cmake quatcamTargets.cmake
          QuatcamGolden.cmake golden_check.cmake)
  file(GLOB_RECURSE found "${prefix}/*/cmake/quatcam/${f}")
  if(NOT found)
    message(FATAL_ERROR "[install] ${f} is not installed under ${prefix}/<libdir>/cmake/quatcam")
  endif()
endforeach()
set(quatcam "${prefix}/bin/quatcam")
if(NOT EXISTS "${quatcam}")
  message(FATAL_ERROR "[install] ${quatcam} is not installed")
endif()

# (b) the downstream project and its golden, rendered by the installed quatcam
file(COPY "${DOWNSTREAM}/" DESTINATION "${src}")
run(render-golden COMMAND "${quatcam}" render "${src}/cube.yaml" -o "${WORK}/golden_frames" --quiet)
expect_success(render-golden)
file(GLOB frames "${WORK}/golden_frames/frame_*.png")
list(LENGTH frames frame_count)
if(NOT frame_count EQUAL 1)
  message(FATAL_ERROR "[render-golden] expected one frame, got ${frame_count}: ${frames}")
endif()
file(MAKE_DIRECTORY "${src}/golden")
file(COPY_FILE "${frames}" "${src}/golden/cube.png")

# (c) configure, build, test: passes, and runs the installed executable
run(configure COMMAND "${CMAKE_COMMAND}" -S "${src}" -B "${build}" -G "${GENERATOR}"
                      "-DCMAKE_PREFIX_PATH=${prefix}")
expect_success(configure)
run(build COMMAND "${CMAKE_COMMAND}" --build "${build}" ${config_args})
expect_success(build)
run(ctest-pass COMMAND "${CTEST}" --test-dir "${build}" --output-on-failure -V ${config_args})
expect_success(ctest-pass)
string(FIND "${output}" "${prefix}/bin/quatcam" exe_at)
if(NOT output MATCHES "golden\\.cube" OR exe_at EQUAL -1)
  message(FATAL_ERROR "[ctest-pass] golden.cube did not run the installed ${quatcam}:\n${output}")
endif()

# (d) move the cube: the test fails and leaves its images in the downstream build tree
file(READ "${src}/cube.yaml" scene)
string(REPLACE "position: [0, 0, 0]" "position: [0.5, 0, 0]" moved "${scene}")
if(moved STREQUAL scene)
  message(FATAL_ERROR "[edit] cube.yaml has no 'position: [0, 0, 0]' to move")
endif()
file(WRITE "${src}/cube.yaml" "${moved}")
file(SHA256 "${src}/golden/cube.png" golden_before)
run(ctest-fail COMMAND "${CTEST}" --test-dir "${build}" --output-on-failure ${config_args})
if(result EQUAL 0)
  message(FATAL_ERROR "[ctest-fail] the moved cube still passed:\n${output}")
endif()
foreach(image actual expected diff side-by-side)
  if(NOT EXISTS "${build}/golden/cube/${image}.png")
    message(FATAL_ERROR "[ctest-fail] no ${build}/golden/cube/${image}.png:\n${output}")
  endif()
endforeach()
file(SHA256 "${src}/golden/cube.png" golden_after)
if(NOT golden_after STREQUAL golden_before)
  message(FATAL_ERROR "[ctest-fail] a failing test without QUATCAM_UPDATE_GOLDENS rewrote the golden")
endif()

# (e) the explicit update rewrites the golden and says what it was; then the test passes
run(ctest-update ENV_ARGS QUATCAM_UPDATE_GOLDENS=1
    COMMAND "${CTEST}" --test-dir "${build}" -V ${config_args})
expect_success(ctest-update)
if(NOT output MATCHES "updated golden [^\n]*cube\\.png \\(was: ")
  message(FATAL_ERROR "[ctest-update] no 'updated golden ... (was: ...)' line:\n${output}")
endif()
run(ctest-pass-again COMMAND "${CTEST}" --test-dir "${build}" --output-on-failure ${config_args})
expect_success(ctest-pass-again)
message(STATUS "package test passed")
