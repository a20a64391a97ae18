#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz (clang++-14, -fsanitize=fuzzer,address,undefined)
# in build-fuzz/ and runs each for SECONDS (default 60) on its corpus, tests/fuzz/corpus/<target>/.
# New inputs the fuzzer finds go to build-fuzz/corpus/<target>/ (not into the source tree);
# a crash is written to build-fuzz/findings/<target>/ and ends the script with exit 1: fix the
# parser, then copy the input into tests/fuzz/corpus/<target>/, where the test fuzz.<target>
# replays it in every build. Prints each target's last status line (executions/s, cov:, ft:).
#   scripts/fuzz.sh [SECONDS] [TARGET...]      (targets: tests/fuzz/CMakeLists.txt)
# Environment: QUATCAM_JOBS (build jobs, and targets fuzzed at once; default: the number of
# CPUs), QUATCAM_FUZZ_RSS_MB
# (libFuzzer's -rss_limit_mb, default 2048), QUATCAM_ASSIMP_MODELS (assimp-testmodels' folder,
# whose small glTF 2 files seed gltf_fixups; default /usr/share/assimp/models).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
[ "$#" -gt 0 ] && shift
jobs=${QUATCAM_JOBS:-$(nproc)}
build=$root/build-fuzz
assimp_gltf2=${QUATCAM_ASSIMP_MODELS:-/usr/share/assimp/models}/glTF2
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  read -r -a targets < <(sed -n 's/^set(QUATCAM_FUZZ_TARGETS \(.*\))$/\1/p' "$root/tests/fuzz/CMakeLists.txt")
fi

command -v clang++-14 >/dev/null || { echo "quatcam fuzz: error: clang++-14 is missing (scripts/setup.sh installs it)" >&2; exit 2; }
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root" -B "$build" -DQUATCAM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]/%/_fuzz}"

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS=detect_leaks=1
# One target: its run's summary goes to $build/$target.report, its exit status is the verdict.
fuzz_one() {
  local target=$1 corpus=$build/corpus/$1 findings=$build/findings/$1 log=$build/$1.log report=$build/$1.report
  mkdir -p "$corpus" "$findings"
  # glTF seeds: the project's own files in the corpus, plus (read-only, never copied into the
  # source tree) the small glTF 2 files of Debian's assimp-testmodels where they are installed.
  local seeds=()
  if [ "$target" = gltf_fixups ] && [ -d "$assimp_gltf2" ]; then
    seeds=("$build/seeds/$target")
    mkdir -p "${seeds[0]}"
    find "$assimp_gltf2" -type f \( -name '*.gltf' -o -name '*.glb' \) -size -16k -exec cp -t "${seeds[0]}" {} + 2>/dev/null || true
  fi
  echo "== $target: $seconds s" >"$report"
  if "$build/tests/fuzz/${target}_fuzz" -max_total_time="$seconds" -rss_limit_mb="${QUATCAM_FUZZ_RSS_MB:-2048}" \
       -timeout=10 -print_final_stats=1 -artifact_prefix="$findings/" \
       "$corpus" "$root/tests/fuzz/corpus/$target" "${seeds[@]}" >"$log" 2>&1; then
    grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -n 1 >>"$report" || true
    grep -E '^stat::(number_of_executed_units|average_exec_per_sec)' "$log" >>"$report" || true
  else
    echo "FAIL: $target found a crash (log: $log, input: $findings/):" >>"$report"
    grep -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" | head -n 5 >>"$report" || true
    return 1
  fi
}

# Each libFuzzer run uses one core: as many targets at once as there are jobs, reported in order.
status=0
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  pids=()
  for target in "${targets[@]:i:jobs}"; do
    fuzz_one "$target" &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid" || status=1; done
  for target in "${targets[@]:i:jobs}"; do cat "$build/$target.report" >&2; done
done
exit $status
