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
# BACKENDS "osmesa,egl" (QuatcamGolden.cmake): render with both and require the same bytes, unless
# QUATCAM_BACKEND in the environment picks the one backend of this run.
set(backends "")
set(also_against_golden "")
if(BACKENDS MATCHES "," AND "$ENV{QUATCAM_BACKEND}" STREQUAL "")
  string(REPLACE "," ";" backends "${BACKENDS}")
endif()

# render_frame(OUT [BACKEND]): renders the frame into the file OUT, with --backend BACKEND when given.
# --verbose: the log names the backend and the renderer (GL_RENDERER), as a golden's
# reproducibility depends on them.
function(render_frame out)
  set(backend_args "")
  set(frames_dir "${WORK_DIR}/frames")
  if(ARGC GREATER 1)
    set(backend_args --backend "${ARGV1}")
    set(frames_dir "${WORK_DIR}/frames_${ARGV1}")
  endif()
  file(MAKE_DIRECTORY "${frames_dir}")
  if(MODE STREQUAL "figure")
    # A figure file: `quatcam figure` composes its views into one PNG.
    execute_process(COMMAND "${QUATCAM}" figure "${SCENE}" -o "${frames_dir}/frame_0000.png" --verbose ${backend_args} ${RENDER_ARGS}
                    RESULT_VARIABLE render_result OUTPUT_QUIET ERROR_VARIABLE render_error)
  else()
    execute_process(COMMAND "${QUATCAM}" render "${SCENE}" -o "${frames_dir}" --verbose ${frame_args} ${backend_args} ${RENDER_ARGS}
                    RESULT_VARIABLE render_result OUTPUT_QUIET ERROR_VARIABLE render_error)
  endif()
  if(NOT render_result EQUAL 0)
    message(FATAL_ERROR "quatcam render ${SCENE} ${backend_args} failed (${render_result}): ${render_error}")
  endif()
  string(REGEX MATCH "GL backend [^\n]*" gl_backend "${render_error}")
  string(REGEX MATCH "GL_RENDERER [^\n]*" gl_renderer "${render_error}")
  message(STATUS "${NAME}: rendered with ${gl_backend}, ${gl_renderer}")
  set(gl_renderer "${gl_renderer}" PARENT_SCOPE)
  file(GLOB frames "${frames_dir}/frame_*.png")
  list(LENGTH frames frame_count)
  if(NOT frame_count EQUAL 1)
    message(FATAL_ERROR "expected one frame from quatcam render, got ${frame_count}: ${frames}")
  endif()
  file(RENAME "${frames}" "${out}")
endfunction()

set(actual "${WORK_DIR}/actual.png")
if(backends)
  list(GET backends 0 first_backend)
  list(GET backends 1 second_backend)
  render_frame("${actual}" "${first_backend}")
  set(first_renderer "${gl_renderer}")
  set(second "${WORK_DIR}/actual_${second_backend}.png")
  render_frame("${second}" "${second_backend}")
  if(NOT gl_renderer STREQUAL first_renderer)
    # Another renderer behind the second backend (Mesa's surfaceless platform on a GPU): its
    # pixels may differ within the tolerance, so it meets the golden on its own.
    set(also_against_golden "${second}")
  else()
    execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${actual}" "${second}" RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      execute_process(COMMAND "${QUATCAM}" compare "${second}" "${actual}" --diff "${WORK_DIR}/diff_backends.png"
                      OUTPUT_VARIABLE figures ERROR_VARIABLE figures)
      string(STRIP "${figures}" figures)
      message(FATAL_ERROR "${NAME}: --backend ${second_backend} and --backend ${first_backend} give different "
                          "PNG files with the same ${gl_renderer}: ${figures}\n"
                          "  ${first_backend}: ${actual}\n  ${second_backend}: ${second}\n"
                          "  diff: ${WORK_DIR}/diff_backends.png")
    endif()
    message(STATUS "${NAME}: --backend ${first_backend} and --backend ${second_backend} give the same bytes")
  endif()
else()
  render_frame("${actual}")
endif()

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
# The render (and the second backend's, where another renderer made it) against the golden.
foreach(image IN ITEMS "${actual}" ${also_against_golden})
  get_filename_component(stem "${image}" NAME_WE)
  string(REPLACE "actual" "" suffix "${stem}")
  execute_process(COMMAND "${QUATCAM}" compare "${image}" "${GOLDEN}" --threshold "${THRESHOLD}"
                          --max-differing-fraction "${MAX_DIFFERING_FRACTION}"
                          --diff "${WORK_DIR}/diff${suffix}.png" --side-by-side "${WORK_DIR}/side-by-side${suffix}.png"
                  RESULT_VARIABLE compare_result OUTPUT_VARIABLE figures ERROR_VARIABLE compare_error)
  string(STRIP "${figures}" figures)
  message(STATUS "${NAME}: ${figures}")
  if(NOT compare_result EQUAL 0)
    file(COPY_FILE "${GOLDEN}" "${WORK_DIR}/expected.png")
    message(FATAL_ERROR "${NAME} differs from its golden beyond tolerance (threshold ${THRESHOLD}, "
                        "max differing fraction ${MAX_DIFFERING_FRACTION}): ${figures} ${compare_error}\n"
                        "  actual:   ${image}\n  expected: ${WORK_DIR}/expected.png\n"
                        "  diff:     ${WORK_DIR}/diff${suffix}.png\n"
                        "  side by side: ${WORK_DIR}/side-by-side${suffix}.png")
  endif()
endforeach()
