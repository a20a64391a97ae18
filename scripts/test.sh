#!/usr/bin/env bash
# Sets everything up and runs the whole test suite:
#   1. the unit tests built with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/),
#   2. a short run of each libFuzzer target (build-fuzz/, clang++-14; scripts/fuzz.sh,
#      QUATCAM_FUZZ_SECONDS per target, default 10),
#   3. every other test (render, golden, cli, corpus, package) of the Release build (build/),
#      last, so the output ends with CTest's summary line. Each test runs once: the unit tests
#      ran in stage 1, and the Release build leaves them out (-DQUATCAM_UNIT_TESTS=OFF; a
#      build folder configured without it, as a fresh one is, has them all).
# Extra arguments go to the final ctest (e.g. -R golden).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${QUATCAM_JOBS:-$(nproc)}

"$root/scripts/setup.sh"

echo "== unit tests under ASan + UBSan (build-asan/)" >&2
# -O1 -g1 (line tables: enough for the sanitizers' stack traces) compiles about twice as fast as
# RelWithDebInfo's -O2 -g (scene.cpp: 21 s against 39 s of CPU) and is the optimisation level
# the sanitizer documentation recommends.
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DQUATCAM_SANITIZE=ON \
      -DQUATCAM_BUILD_BENCHMARKS=OFF -DQUATCAM_TEST_PCH=ON >/dev/null
cmake --build "$root/build-asan" -j"$jobs" --target unit_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0" \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" -L unit -j"$jobs" --output-on-failure

echo "== fuzz targets, ${QUATCAM_FUZZ_SECONDS:-10} s each (build-fuzz/)" >&2
"$root/scripts/fuzz.sh" "${QUATCAM_FUZZ_SECONDS:-10}"

echo "== whole suite, Release build (build/)" >&2
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DQUATCAM_UNIT_TESTS=OFF >/dev/null
cmake --build "$root/build" -j"$jobs"
ctest --test-dir "$root/build" -j"$jobs" --output-on-failure "$@"
