#pragma once
// What the encoder benchmarks (png_bench, exr_bench) measure of an encoding: the CPU time of the
// encoding thread per call (a loaded machine's wall clock says little) and the bytes it gives,
// kept by name for the table each prints at the end.

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <ctime>
#include <map>
#include <string>
#include <string_view>

namespace quatcam::bench {

inline double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

struct EncodeResult {
  double cpu_ms = 0.0;  ///< per call
  std::size_t bytes = 0;
};

/// The results so far, by the name measure() was given.
inline std::map<std::string, EncodeResult>& encode_results() {
  static std::map<std::string, EncodeResult> r;
  return r;
}

/// Runs `encode` (returning the file as a std::string) for the benchmark's iterations and keeps
/// its CPU ms per call and bytes under `name`; the bytes are also the benchmark's counter.
template <class Encode>
void measure_encode(benchmark::State& state, const std::string& name, Encode encode) {
  std::size_t bytes = 0;
  const double start = thread_cpu_s();
  for (auto _ : state) {
    const std::string file = encode();
    bytes = file.size();
    benchmark::DoNotOptimize(file.data());
  }
  encode_results()[name] = {(thread_cpu_s() - start) * 1e3 / static_cast<double>(state.iterations()), bytes};
  state.counters["bytes"] = static_cast<double>(bytes);
}

/// Google Benchmark's main (the benchmarks run), then the head of the table measured against
/// `baseline`. False when an argument is unknown.
inline bool run_benchmarks(int argc, char** argv, std::string_view baseline) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return false;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fmt::print("\n| frame | encoder | CPU ms per frame | × {0} | bytes | × {0} |\n|---|---|---:|---:|---:|---:|\n", baseline);
  return true;
}

/// One row of that table: the result named `name`, if it ran, beside `base`.
inline void print_row(std::string_view frame, std::string_view encoder, const std::string& name, const EncodeResult& base) {
  const auto it = encode_results().find(name);
  if (it == encode_results().end()) return;
  fmt::print("| {} | {} | {:.1f} | {:.2f} | {} | {:.3f} |\n", frame, encoder, it->second.cpu_ms,
             it->second.cpu_ms / base.cpu_ms, it->second.bytes,
             static_cast<double>(it->second.bytes) / static_cast<double>(base.bytes));
}

}  // namespace quatcam::bench
