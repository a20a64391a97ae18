# Benchmarks are separate Google Benchmark programs, not tests: bench/<name>_bench.cpp -> <name>_bench.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE quatcam_lib quatcam_warnings benchmark::benchmark fmt::fmt)
endforeach()

# The floor of `quatcam render` (a plain GL loop, no Google Benchmark): bench/run.sh runs it
# beside quatcam. It draws with the renderer's GL context and shaders, so it reaches into
# render's detail header; a benchmark is not a module and the include check covers src/ only.
find_package(PNG REQUIRED)
target_link_libraries(png_bench PRIVATE PNG::PNG)  # its baseline: plain libpng (libpng_plain.h)
add_executable(render_floor render_floor.cpp)
target_link_libraries(render_floor PRIVATE quatcam_lib quatcam_warnings PNG::PNG fmt::fmt)
target_include_directories(render_floor PRIVATE "${PROJECT_SOURCE_DIR}/src" "${PROJECT_BINARY_DIR}/generated")
target_link_libraries(exr_bench PRIVATE OpenEXR::OpenEXR)  # its baseline: libopenexr's C++ writer (Imf), and the frames read back
