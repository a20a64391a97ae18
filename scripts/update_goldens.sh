#!/usr/bin/env bash
# Rewrites the goldens of FAILED golden tests only, or of the tests named by a ctest regex,
# then lists the golden files that changed. A normal test run never writes a golden.
#
#   scripts/update_goldens.sh            run every golden test; update those that failed
#   scripts/update_goldens.sh REGEX      update every golden test matching REGEX (ctest -R),
#                                        passing or not
#
# Environment: QUATCAM_BUILD_DIR (default: build/ of this checkout; a relative path is taken
# from the current directory), QUATCAM_JOBS (default: nproc).
# Look at every changed golden (the render is beside it in <build>/golden/<name>/) before
# committing it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${QUATCAM_BUILD_DIR:-$root/build}
jobs=${QUATCAM_JOBS:-$(nproc)}
goldens="$root/golden_images"

if [[ $# -gt 1 || ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,13p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
regex=${1:-}
if [[ ! -f $build/CTestTestfile.cmake ]]; then
  echo "update_goldens: $build is not a configured build folder (set QUATCAM_BUILD_DIR)" >&2
  exit 2
fi

echo "== building quatcam in $build" >&2
cmake --build "$build" -j"$jobs" --target quatcam >/dev/null

checksums() { (cd "$goldens" && find . -type f -name '*.png' -print0 | sort -z | xargs -0 -r sha256sum); }
before=$(checksums)

if [[ -n $regex ]]; then
  # Named tests: every golden test matching the regex, whatever its result.
  mapfile -t names < <(ctest --test-dir "$build" -L golden -R "$regex" -N |
                       sed -n 's/^ *Test *#[0-9]*: \(.*\)$/\1/p')
  if [[ ${#names[@]} -eq 0 ]]; then
    echo "update_goldens: no golden test matches '$regex'" >&2
    exit 1
  fi
else
  echo "== running the golden tests" >&2
  failed_log="$build/Testing/Temporary/LastTestsFailed.log"
  rm -f "$failed_log"
  ctest --test-dir "$build" -L golden -j"$jobs" || true
  names=()
  if [[ -f $failed_log ]]; then
    mapfile -t names < <(sed -n 's/^[0-9]*:\(.*\)$/\1/p' "$failed_log")
  fi
  if [[ ${#names[@]} -eq 0 ]]; then
    echo "update_goldens: every golden test passes; nothing to update."
    exit 0
  fi
fi

# Re-run exactly those tests with QUATCAM_UPDATE_GOLDENS=1 (names escaped into one anchored regex).
escaped=()
for name in "${names[@]}"; do
  escaped+=("$(printf '%s' "$name" | sed 's/[][\.^$*+?(){}|]/\\&/g')")
done
only="^($(IFS='|'; echo "${escaped[*]}"))\$"
echo "== updating ${#names[@]} golden(s): ${names[*]}" >&2
status=0
output=$(QUATCAM_UPDATE_GOLDENS=1 ctest --test-dir "$build" -L golden -R "$only" -j"$jobs" -V) || status=$?
sed -n 's/^.*\(updated golden .*\): look at it before committing.*$/\1/p' <<<"$output"
if [[ $status -ne 0 ]]; then
  printf '%s\n' "$output" | grep -E 'FAILED|Error|failed' >&2 || true
  echo "update_goldens: some tests could not be updated (see above)" >&2
fi

after=$(checksums)
changed=$(diff <(printf '%s\n' "$before") <(printf '%s\n' "$after") |
          sed -n 's/^> [0-9a-f]*  \.\//golden_images\//p' | sort -u || true)
echo
if [[ -z $changed ]]; then
  echo "No golden file under golden_images/ changed."
else
  echo "Changed golden files:"
  printf '%s\n' "$changed" | sed 's/^/  /'
  echo
  echo "Look at each one before committing it: <build>/golden/<name>/side-by-side.png shows the"
  echo "new render beside the old golden, diff.png what moved."
fi
exit "$status"
