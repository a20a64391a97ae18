# Fuzz targets (docs/reliability.md "Fuzzing"): one LLVMFuzzerTestOneInput per parser, seed and
# finding corpora in corpus/<target>/.
#  - QUATCAM_FUZZ=ON (a build of its own with clang++-14, scripts/fuzz.sh): <target>_fuzz
#    programs with libFuzzer, ASan and UBSan, over a library of only the modules the parsers
#    need (no GL).
#  - The normal build: <target>_fuzz_replay programs (replay_main.cpp) that feed every corpus
#    file to the same function, registered as the tests fuzz.<target>, so every finding stays a
#    regression test without clang.
set(QUATCAM_FUZZ_TARGETS scene quaternion_text trajectory png gltf_fixups)
set(corpus_dir "${CMAKE_CURRENT_SOURCE_DIR}/corpus")

if(QUATCAM_FUZZ)
  # The modules scene parsing reaches (render only for render/draw_list.h, a header).
  set(fuzz_modules base math camera anim image text document diagram model poses sensor scene)
  set(fuzz_sources "")
  foreach(module IN LISTS fuzz_modules)
    file(GLOB module_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${module}/*.cpp")
    list(APPEND fuzz_sources ${module_sources})
  endforeach()
  set(fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                 -include "${CMAKE_CURRENT_SOURCE_DIR}/source_location_shim.h")
  add_library(quatcam_fuzz_lib STATIC ${fuzz_sources})
  target_include_directories(quatcam_fuzz_lib PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_compile_options(quatcam_fuzz_lib PRIVATE ${fuzz_flags} -fsanitize=fuzzer-no-link)
  target_link_libraries(quatcam_fuzz_lib
    PUBLIC Eigen3::Eigen assimp::assimp PNG::PNG Freetype::Freetype yaml-cpp fmt::fmt
           nlohmann_json::nlohmann_json OpenEXR::OpenEXR PkgConfig::LIBDEFLATE
           $<$<BOOL:${ISAL_FOUND}>:PkgConfig::ISAL>)
  # As the top-level build sets it on this one file (source properties are per directory).
  set_source_files_properties("${PROJECT_SOURCE_DIR}/src/image/exr_encode.cpp" PROPERTIES
    COMPILE_DEFINITIONS "QUATCAM_HAVE_ISAL=$<BOOL:${ISAL_FOUND}>")
  foreach(target IN LISTS QUATCAM_FUZZ_TARGETS)
    add_executable(${target}_fuzz ${target}_fuzz.cpp)
    target_compile_options(${target}_fuzz PRIVATE ${fuzz_flags} -fsanitize=fuzzer)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target}_fuzz PRIVATE quatcam_fuzz_lib)
  endforeach()
  return()
endif()

foreach(target IN LISTS QUATCAM_FUZZ_TARGETS)
  add_executable(${target}_fuzz_replay ${target}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${target}_fuzz_replay PRIVATE quatcam_lib quatcam_warnings)
  add_test(NAME fuzz.${target} COMMAND ${target}_fuzz_replay "${corpus_dir}/${target}")
  set_tests_properties(fuzz.${target} PROPERTIES LABELS unit)
  add_dependencies(unit_tests ${target}_fuzz_replay)  # replayed under ASan too (scripts/test.sh)
endforeach()
