# Command-line tests: every `case_NAME() {` function of every tests/cli/*_test.sh script is
# discovered here and registered as one test (cli_test.sh: cli.NAME; X_cli_test.sh: cli.X.NAME),
# so a new case cannot silently not run. A script without case functions runs as one test
# (quat_cli_test.sh: cli.quat). Every script gets the same arguments:
#   QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
# A case that exits 77 is reported as skipped (farm_cli_test.sh without Slurm or parallel), not
# as passed.
file(GLOB cli_scripts CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.sh")
foreach(script IN LISTS cli_scripts)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${script}")
  get_filename_component(stem "${script}" NAME_WE)
  if(stem STREQUAL "cli_test")
    set(prefix "cli.")
  else()
    string(REGEX REPLACE "_cli_test$" "" group "${stem}")
    set(prefix "cli.${group}.")
  endif()
  set(arguments "${PROJECT_SOURCE_DIR}/assets" "${QUATCAM_ASSIMP_MODELS_DIR}"
                "${QUATCAM_GLMARK2_MODELS_DIR}" "${PROJECT_SOURCE_DIR}/tests/data")
  file(STRINGS "${script}" case_lines REGEX "^case_[a-z0-9_]+\\(\\)")
  if(NOT case_lines)
    string(REGEX REPLACE "\\.$" "" name "${prefix}")
    add_test(NAME ${name} COMMAND bash "${script}" "$<TARGET_FILE:quatcam>" all ${arguments})
    set_tests_properties(${name} PROPERTIES LABELS cli)
    continue()
  endif()
  foreach(line IN LISTS case_lines)
    string(REGEX REPLACE "^case_([a-z0-9_]+)\\(\\).*" "\\1" case "${line}")
    add_test(NAME ${prefix}${case}
             COMMAND bash "${script}" "$<TARGET_FILE:quatcam>" ${case} ${arguments})
    set_tests_properties(${prefix}${case} PROPERTIES LABELS cli SKIP_RETURN_CODE 77)
  endforeach()
endforeach()
