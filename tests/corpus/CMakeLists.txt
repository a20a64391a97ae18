# The corpus sweep (sweep.sh, docs/reliability.md): every file of assimp-testmodels and
# glmark2-data's models through `quatcam info` and a one-frame render, each under a time and
# memory cap, compared with what assimp alone loads (assimp_check). corpus.reliability_doc then
# requires docs/reliability.md's table to be this run's.
add_executable(assimp_check assimp_check.cpp)
target_include_directories(assimp_check PRIVATE "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(assimp_check PRIVATE assimp::assimp quatcam_warnings)

set(sweep_results "${CMAKE_CURRENT_BINARY_DIR}/sweep_results.tsv")
add_test(NAME corpus.sweep
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh" "$<TARGET_FILE:quatcam>"
                 "$<TARGET_FILE:assimp_check>" "${sweep_results}"
                 "${QUATCAM_ASSIMP_MODELS_DIR}" "${QUATCAM_GLMARK2_MODELS_DIR}")
add_test(NAME corpus.reliability_doc
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh" --check-doc
                 "${PROJECT_SOURCE_DIR}/docs/reliability.md" "${sweep_results}")
# The sweep runs its files in parallel on every CPU: ctest -j counts it as all of them.
set_tests_properties(corpus.sweep PROPERTIES LABELS cli FIXTURES_SETUP corpus_sweep
                     PROCESSORS 2)
set_tests_properties(corpus.reliability_doc PROPERTIES LABELS cli FIXTURES_REQUIRED corpus_sweep)
