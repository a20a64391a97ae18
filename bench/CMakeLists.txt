# Benchmarks are separate Google Benchmark programs, not tests: bench/<name>_bench.cpp -> <name>_bench.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE quatcam_lib quatcam_warnings benchmark::benchmark)
endforeach()
