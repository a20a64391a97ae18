# quatcam_add_golden_test(NAME SCENE|FIGURE GOLDEN [FRAME N] [THRESHOLD T] [MAX_DIFFERING_FRACTION F]
#                         [ARGS render-args...] [LABELS ...])
#
# Registers a CTest test that renders frame N (default 0) of SCENE with `quatcam render` and
# compares it with the golden PNG under a tolerance: THRESHOLD is the per-channel delta (0-255) still counted equal,
# MAX_DIFFERING_FRACTION the share of pixels allowed beyond it. Give both a reason where you
# call this: llvmpipe is deterministic on one machine but differs by a few levels between CPUs
# and Mesa versions.
#
# On failure the test leaves actual.png, expected.png, diff.png and side-by-side.png in
# <build>/golden/<NAME>/ and prints their paths and the figures.
# A normal run never writes a golden. To update goldens (after looking at the new image!):
#   scripts/update_goldens.sh [regex]    in quatcam itself: failed (or named) tests only
#   QUATCAM_UPDATE_GOLDENS=1 ctest --test-dir build -L golden -R <NAME>    anywhere
#
# Which quatcam runs: the imported quatcam::quatcam (after find_package(quatcam)), else the
# in-tree quatcam target, else the path in QUATCAM_EXECUTABLE.
#
# Backends (docs/backends.md): quatcam's own default (auto) unless QUATCAM_BACKEND is set in the
# test's environment (QUATCAM_BACKEND=egl ctest -L golden). With QUATCAM_GOLDEN_BACKENDS set to
# two backends ("osmesa,egl", as quatcam's own tests do where both are built), each test renders
# with both and fails unless the two PNGs are byte-identical (one rasteriser, llvmpipe, behind
# both), then compares the first with the golden; such tests carry the label golden-egl too, as
# do all golden tests of a build whose only backend is EGL (QUATCAM_GOLDEN_EGL).
function(quatcam_add_golden_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SCENE;FIGURE;GOLDEN;FRAME;THRESHOLD;MAX_DIFFERING_FRACTION"
                        "ARGS;LABELS")
  # FIGURE instead of SCENE: the image is `quatcam figure FIGURE -o actual.png` (a figure file).
  set(_quatcam_golden_mode render)
  if(arg_FIGURE)
    set(arg_SCENE "${arg_FIGURE}")
    set(_quatcam_golden_mode figure)
  endif()
  if(NOT arg_SCENE OR NOT arg_GOLDEN)
    message(FATAL_ERROR "quatcam_add_golden_test(${name}): SCENE and GOLDEN are required")
  endif()
  if(NOT DEFINED arg_THRESHOLD)
    set(arg_THRESHOLD 0)
  endif()
  if(NOT DEFINED arg_MAX_DIFFERING_FRACTION)
    set(arg_MAX_DIFFERING_FRACTION 0)
  endif()
  if(TARGET quatcam::quatcam)
    set(exe "$<TARGET_FILE:quatcam::quatcam>")
  elseif(TARGET quatcam)
    set(exe "$<TARGET_FILE:quatcam>")
  elseif(QUATCAM_EXECUTABLE)
    set(exe "${QUATCAM_EXECUTABLE}")
  else()
    message(FATAL_ERROR "quatcam_add_golden_test(${name}): no quatcam executable; call "
                        "find_package(quatcam) or set QUATCAM_EXECUTABLE")
  endif()
  # golden_check.cmake lies beside this file, in the source tree and once installed alike.
  set(_quatcam_golden_check_script "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/golden_check.cmake")
  string(REPLACE ";" "\\;" render_args "${arg_ARGS}")
  set(_quatcam_golden_labels golden ${arg_LABELS})
  if(QUATCAM_GOLDEN_BACKENDS MATCHES "egl" OR QUATCAM_GOLDEN_EGL)
    list(APPEND _quatcam_golden_labels golden-egl)
  endif()
  add_test(NAME golden.${name}
           COMMAND "${CMAKE_COMMAND}" "-DQUATCAM=${exe}" "-DNAME=${name}" "-DSCENE=${arg_SCENE}"
                   "-DGOLDEN=${arg_GOLDEN}" "-DFRAME=${arg_FRAME}" "-DTHRESHOLD=${arg_THRESHOLD}"
                   "-DMAX_DIFFERING_FRACTION=${arg_MAX_DIFFERING_FRACTION}"
                   "-DRENDER_ARGS=${render_args}" "-DMODE=${_quatcam_golden_mode}" "-DBACKENDS=${QUATCAM_GOLDEN_BACKENDS}" "-DWORK_DIR=${CMAKE_BINARY_DIR}/golden/${name}"
                   -P "${_quatcam_golden_check_script}")
  set_tests_properties(golden.${name} PROPERTIES LABELS "${_quatcam_golden_labels}")
endfunction()
