# Helpers shared by the command-line test scripts (tests/cli/*_cli_test.sh, cli_test.sh).
# Source it, do not run it:  . "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
# A script that runs one case of many calls begin_case; one that runs alone sets QUATCAM (the
# executable, an absolute path) and calls enter_temp_dir.

# enter_temp_dir: creates a fresh temporary folder, $TMP, removed when the script exits, and
# makes it the working folder; every file a case writes lands there.
enter_temp_dir() {
  TMP=$(mktemp -d) || { echo "FAIL: cannot create a temporary folder" >&2; exit 1; }
  trap 'rm -rf "$TMP"' EXIT
  cd "$TMP" || exit 1
}

# begin_case QUATCAM CASE: sets $QUATCAM and $CASE (the arguments every case script gets
# first from tests/cli/CMakeLists.txt), then enter_temp_dir. The script must end with run_case:
# a script that returns without having run its case fails (a case that never runs must not
# pass).
begin_case() {
  QUATCAM=$1
  CASE=$2
  CASE_RAN=
  enter_temp_dir
  trap 'status=$?; rm -rf "$TMP"; if [ "$status" -eq 0 ] && [ -z "$CASE_RAN" ]; then echo "FAIL [$CASE]: case_$CASE never ran (end the script with run_case)" >&2; exit 1; fi' EXIT
}

# run_case: runs the function case_$CASE of the script, the last line of every case script.
run_case() {
  declare -F "case_$CASE" >/dev/null || fail "no function case_$CASE in $0"
  "case_$CASE"
  CASE_RAN=1
}

# fail MESSAGE...: prints "FAIL [CASE]: MESSAGE" (without " [CASE]" when CASE is unset) on
# stderr and ends the script with exit 1.
fail() {
  echo "FAIL${CASE:+ [$CASE]}: $*" >&2
  exit 1
}

# run ARGS...: runs "$QUATCAM" ARGS..., capturing stdout in out.txt, stderr in err.txt and the
# exit code in $rc. Never fails itself: the case checks $rc.
run() {
  "$QUATCAM" "$@" >out.txt 2>err.txt
  rc=$?
}

# expect_error CODE LOCATION_PREFIX MESSAGE_PART [OUTPUT]: the last `run` failed the way
# CONVENTIONS.md requires: exit code CODE, nothing on stdout, exactly one line on stderr that
# starts with "quatcam: error: LOCATION_PREFIX" (a grep regex; "" accepts any location) and
# contains MESSAGE_PART (a fixed string). With OUTPUT (where the command was told to write), no
# partial output was left there: an existing folder OUTPUT holds no *.png and no *.tmp* file,
# any other OUTPUT does not exist. Prints "ok: <the error line>".
expect_error() {
  local code=$1 where=$2 part=$3 output=${4:-}
  [ "$rc" -eq "$code" ] || fail "exit code $rc, expected $code; stderr: $(cat err.txt)"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "expected one line on stderr, got: $(cat err.txt)"
  grep -q "^quatcam: error: $where" err.txt || fail "stderr does not start with 'quatcam: error: $where': $(cat err.txt)"
  grep -qF -- "$part" err.txt || fail "stderr lacks '$part': $(cat err.txt)"
  [ ! -s out.txt ] || fail "stdout should be empty on error, got: $(cat out.txt)"
  if [ -n "$output" ]; then
    if [ -d "$output" ]; then
      [ -z "$(find "$output" -name '*.png' -o -name '*.tmp*' | head -n 1)" ] || fail "partial output left in $output: $(ls -A "$output")"
    else
      [ ! -e "$output" ] || fail "$output was written"
    fi
  fi
  echo "ok: $(cat err.txt)"
}

# expect_absent PATH...: none of the PATHs exists (e.g. an output folder that a command which
# failed must not have created at all).
expect_absent() {
  local path
  for path in "$@"; do
    [ ! -e "$path" ] || fail "$path was created: $(ls -A "$path")"
  done
}

# png_size FILE: prints "WIDTH HEIGHT" of a PNG, read from its IHDR chunk (two big-endian 32-bit
# numbers at byte 16; the PNG signature is 8 bytes, the chunk length and type 8 more).
png_size() {
  od -An -tu1 -j16 -N8 "$1" | awk '{printf "%d %d\n", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'
}

# write_moving_scene [FILE]: a small animated scene in FILE (scene.yaml): 1 s at 4 fps, four
# frames of 64 x 48, the camera moving along x from (0, 0, 3) to (1, 0, 3) past a cube.
write_moving_scene() {
  cat >"${1:-scene.yaml}" <<YAML
render: {width: 64, height: 48, samples: 1, fps: 4}
camera:
  fov_y_deg: 45
  keyframes:
    - {t: 0, position: [0, 0, 3]}
    - {t: 1, position: [1, 0, 3]}
objects:
  - {name: box, primitive: cube}
YAML
}
