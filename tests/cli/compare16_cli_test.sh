#!/usr/bin/env bash
# `quatcam compare` on real 16-bit PNG files: deltas exact on the 0..255 scale (one 16-bit level
# is 1/257, 257 levels are 1), fractional thresholds, in the line, in --json, in the PNG text of
# --diff, in the HTML report and for folders; 8-bit figures stay integers (docs/cli.md, compare).
# Arguments, as for every script of tests/cli: QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2 DATA.
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
begin_case "$1" "$2"

# grey16_png FILE LAST: a 4x2 16-bit grey PNG, every sample 30000 but the last, which is LAST.
# Written by ffmpeg (a test dependency already, for --video) from raw big-endian samples, and
# checked to be what it should: bit depth 16 (byte 24 of the file), colour type grey (byte 25).
grey16_png() {
  local file=$1 last=$2 i
  : >"$file.raw"
  for i in 1 2 3 4 5 6 7; do printf '\x75\x30' >>"$file.raw"; done  # 30000 = 0x7530
  printf "\\x$(printf %02x $((last >> 8)))\\x$(printf %02x $((last & 255)))" >>"$file.raw"
  ffmpeg -v error -y -f rawvideo -pix_fmt gray16be -s 4x2 -i "$file.raw" -frames:v 1 "$file" ||
    fail "ffmpeg could not write $file"
  rm -f "$file.raw"
  [ "$(od -An -tu1 -j24 -N2 "$file" | tr -s ' ')" = " 16 0" ] || fail "$file is not 16-bit grey"
}

# ref.png; one.png one 16-bit level above it in one sample; full.png 257 levels (one 8-bit level).
write_pairs() {
  grey16_png ref.png 30000
  grey16_png one.png 30001
  grey16_png full.png 30257
}

# json_field NAME: the raw value of "NAME" in out.txt's one JSON object (numbers, true/false).
json_field() {
  sed 's/.*"'"$1"'":\([^,}]*\).*/\1/' out.txt
}

case_one_level_and_257_levels_report_different_deltas() {
  write_pairs
  run compare one.png ref.png
  [ "$rc" -eq 1 ] || fail "one level: exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -qF 'beyond threshold 0, max delta 0.003891051, mean delta 0.0004864,' out.txt ||
    fail "one level: $(cat out.txt)"
  run compare full.png ref.png
  [ "$rc" -eq 1 ] || fail "257 levels: exit $rc: $(cat out.txt)"
  grep -qF 'beyond threshold 0, max delta 1, mean delta 0.125,' out.txt || fail "257 levels: $(cat out.txt)"
  # --json: the exact double, 1/257 to the last digit; an integral delta as a JSON integer.
  run compare one.png ref.png --json
  [ "$(json_field max_delta)" = "0.0038910505836575876" ] || fail "json one level: $(cat out.txt)"
  [ "$(json_field threshold)" = "0" ] || fail "json threshold: $(cat out.txt)"
  run compare full.png ref.png --json
  [ "$(json_field max_delta)" = "1" ] || fail "json 257 levels: $(cat out.txt)"
  echo "ok: 1/257 and 1"
}

case_fractional_threshold_passes_one_level_and_fails_257() {
  write_pairs
  run compare one.png ref.png --threshold 0.5
  [ "$rc" -eq 0 ] || fail "one level within 0.5: exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q '^4x2: 0 of 8 pixels differ (0%) beyond threshold 0.5, max delta 0.003891051, .*: passed$' out.txt ||
    fail "line: $(cat out.txt)"
  run compare full.png ref.png --threshold 0.5 --json
  [ "$rc" -eq 1 ] || fail "257 levels beyond 0.5: exit $rc: $(cat out.txt)"
  [ "$(json_field threshold)" = "0.5" ] && [ "$(json_field differing_pixels)" = "1" ] &&
    [ "$(json_field passed)" = "false" ] || fail "json: $(cat out.txt)"
  # The max delta printed, given back as the threshold, passes the same pair.
  run compare one.png ref.png --threshold 0.003891051
  [ "$rc" -eq 0 ] || fail "threshold = printed max delta: exit $rc: $(cat out.txt)"
  run compare one.png ref.png --threshold 0.00389
  [ "$rc" -eq 1 ] || fail "threshold below one level: exit $rc: $(cat out.txt)"
  echo "ok: --threshold 0.5"
}

case_folders_diff_and_report_carry_the_exact_figures() {
  write_pairs
  mkdir -p a b
  cp one.png a/one.png; cp ref.png b/one.png
  cp full.png a/full.png; cp ref.png b/full.png
  run compare a b --threshold 0.5 --diff diffs --report rep
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat out.txt) $(cat err.txt)"
  grep -q '^PASS one.png: .*beyond threshold 0.5, max delta 0.003891051,' out.txt || fail "one: $(cat out.txt)"
  grep -q '^FAIL full.png: .*beyond threshold 0.5, max delta 1,' out.txt || fail "full: $(cat out.txt)"
  [ "$(tail -n 2 out.txt)" = "diffs/full.png
rep/index.html" ] || fail "written: $(cat out.txt)"
  # The difference image's text chunk states the threshold as given.
  grep -qaF "threshold 0.5" diffs/full.png || fail "diff text chunk lacks the threshold"
  grep -qF '<li>max delta: 0.003891051</li>' rep/index.html || fail "report one: $(cat rep/index.html)"
  grep -qF '<li>max delta: 1</li>' rep/index.html || fail "report full: $(cat rep/index.html)"
  grep -qF 'beyond threshold 0.5</li>' rep/index.html || fail "report threshold: $(cat rep/index.html)"
  run compare a b --threshold 0.5 --json
  grep -qF '"max_delta":0.0038910505836575876' out.txt && grep -qF '"threshold":0.5' out.txt ||
    fail "folder json: $(cat out.txt)"
  echo "ok: folders, diff, report"
}

case_eight_bit_figures_stay_integers() {
  cp "$REPO/golden_images/demo/frame_48.png" a.png
  cp "$REPO/golden_images/demo/frame_0.png" b.png
  run compare a.png b.png --threshold 8 --json
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat err.txt)"
  grep -qF '"max_delta":229,' out.txt && grep -qF '"threshold":8,' out.txt || fail "json: $(cat out.txt)"
  run compare a.png b.png --threshold 8.0
  grep -qF 'beyond threshold 8, max delta 229, ' out.txt || fail "line: $(cat out.txt)"
  echo "ok: 8-bit integers"
}

case_bad_thresholds_are_refused() {
  write_pairs
  run compare one.png ref.png --threshold 255.5 --diff d.png
  expect_error 2 "" "threshold 255.5 must be 0..255" d.png
  run compare one.png ref.png --threshold nan
  expect_error 2 "" "threshold nan must be 0..255"
  run compare one.png ref.png --threshold -0.25
  expect_error 2 "" "threshold -0.25 must be 0..255"
  run compare one.png ref.png --threshold half
  expect_error 2 "" "--threshold"
}

run_case
