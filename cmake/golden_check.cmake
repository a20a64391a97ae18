# Renders one frame of a scene (FRAME, default 0) and compares it with a golden image. Run by the tests that
# quatcam_add_golden_test registers; see QuatcamGolden.cmake.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# ARGS arrive with their separators escaped ("--width\;320", so that add_test kept them in one
# -D argument): unescape them into a list, one render argument each.
string(REPLACE "\\;" ";" RENDER_ARGS "${RENDER_ARGS}")
set(frame_args "")
if(DEFINED FRAME AND NOT FRAME STREQUAL "")
  set(frame_args --frames "${FRAME}")
endif()
# --verbose: the log names the renderer (GL_RENDERER), as a golden's reproducibility depends on it.
if(MODE STREQUAL "figure")
  # A figure file: `quatcam figure` composes its views into one PNG.
  file(MAKE_DIRECTORY "${WORK_DIR}/frames")
  execute_process(COMMAND "${QUATCAM}" figure "${SCENE}" -o "${WORK_DIR}/frames/frame_0000.png" --verbose ${RENDER_ARGS}
                  RESULT_VARIABLE render_result OUTPUT_QUIET ERROR_VARIABLE render_error)
else()
execute_process(COMMAND "${QUATCAM}" render "${SCENE}" -o "${WORK_DIR}/frames" --verbose ${frame_args} ${RENDER_ARGS}
                RESULT_VARIABLE render_result OUTPUT_QUIET ERROR_VARIABLE render_error)
endif()
if(NOT render_result EQUAL 0)
  message(FATAL_ERROR "quatcam render ${SCENE} failed (${render_result}): ${render_error}")
endif()
string(REGEX MATCH "GL_RENDERER [^\n]*" gl_renderer "${render_error}")
message(STATUS "${NAME}: rendered with ${gl_renderer}")
set(actual "${WORK_DIR}/actual.png")
file(GLOB frames "${WORK_DIR}/frames/frame_*.png")
list(LENGTH frames frame_count)
if(NOT frame_count EQUAL 1)
  message(FATAL_ERROR "expected one frame from quatcam render, got ${frame_count}: ${frames}")
endif()
file(RENAME "${frames}" "${actual}")

# Only with QUATCAM_UPDATE_GOLDENS set (scripts/update_goldens.sh sets it for the tests it
# names): a normal run never writes a golden.
if(DEFINED ENV{QUATCAM_UPDATE_GOLDENS} AND NOT "$ENV{QUATCAM_UPDATE_GOLDENS}" STREQUAL "0")
  if(EXISTS "${GOLDEN}")
    # The figures of the old golden against the new render, so the log says how much moved, and
    # the old golden, diff and side-by-side kept in WORK_DIR for the review.
    file(COPY_FILE "${GOLDEN}" "${WORK_DIR}/expected.png")
    execute_process(COMMAND "${QUATCAM}" compare "${actual}" "${GOLDEN}" --threshold "${THRESHOLD}"
                            --max-differing-fraction "${MAX_DIFFERING_FRACTION}"
                            --diff "${WORK_DIR}/diff.png" --side-by-side "${WORK_DIR}/side-by-side.png"
                    OUTPUT_VARIABLE was ERROR_VARIABLE was_error)
    string(STRIP "${was}${was_error}" was)
    string(REPLACE "\n" "; " was "${was}")
  else()
    set(was "no golden yet")
  endif()
  get_filename_component(golden_dir "${GOLDEN}" DIRECTORY)
  file(MAKE_DIRECTORY "${golden_dir}")
  file(COPY_FILE "${actual}" "${GOLDEN}")
  message(STATUS "updated golden ${GOLDEN} (was: ${was}): look at it before committing; old "
                 "golden, diff and side-by-side are in ${WORK_DIR}")
  return()
endif()

if(NOT EXISTS "${GOLDEN}")
  message(FATAL_ERROR "golden image ${GOLDEN} does not exist; the render is at ${actual}. Create it "
                      "with QUATCAM_UPDATE_GOLDENS=1 ctest -L golden -R ${NAME}")
endif()
execute_process(COMMAND "${QUATCAM}" compare "${actual}" "${GOLDEN}" --threshold "${THRESHOLD}"
                        --max-differing-fraction "${MAX_DIFFERING_FRACTION}"
                        --diff "${WORK_DIR}/diff.png" --side-by-side "${WORK_DIR}/side-by-side.png"
                RESULT_VARIABLE compare_result OUTPUT_VARIABLE figures ERROR_VARIABLE compare_error)
string(STRIP "${figures}" figures)
message(STATUS "${NAME}: ${figures}")
if(NOT compare_result EQUAL 0)
  file(COPY_FILE "${GOLDEN}" "${WORK_DIR}/expected.png")
  message(FATAL_ERROR "${NAME} differs from its golden beyond tolerance (threshold ${THRESHOLD}, "
                      "max differing fraction ${MAX_DIFFERING_FRACTION}): ${figures} ${compare_error}\n"
                      "  actual:   ${actual}\n  expected: ${WORK_DIR}/expected.png\n"
                      "  diff:     ${WORK_DIR}/diff.png\n"
                      "  side by side: ${WORK_DIR}/side-by-side.png")
endif()
