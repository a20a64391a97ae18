#!/usr/bin/env bash
# Command-line tests of a job split across processes: --shard K/N (contiguous blocks, each with
# its own poses.shard-K-of-N.json), `quatcam poses --merge` joining them into the whole run's
# poses.json, and --skip-existing redoing missing and partial frames (where --no-overwrite keeps
# any file).
# Usage: scale_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error, write_moving_scene
begin_case "$1" "$2"

# same_frames A B: the frames and poses.json of folder A are those of B, byte for byte.
same_frames() {
  local f
  for f in "$2"/frame_*.png "$2"/poses.json; do
    cmp -s "$f" "$1/$(basename "$f")" || fail "$1/$(basename "$f") differs from $f"
  done
  [ "$(ls "$1" | grep -c '^frame_')" -eq "$(ls "$2" | grep -c '^frame_')" ] || fail "$1 holds other frames than $2: $(ls "$1")"
}

case_shards_merged_give_the_bytes_of_the_whole_run() {
  write_moving_scene
  run render scene.yaml -o whole --quiet
  [ "$rc" -eq 0 ] || fail "whole: exit $rc: $(cat err.txt)"
  for n in 2 3; do
    for k in $(seq 0 $((n - 1))); do
      run render scene.yaml -o "n$n" --quiet --shard "$k/$n"
      [ "$rc" -eq 0 ] || fail "--shard $k/$n: exit $rc: $(cat err.txt)"
      [ -f "n$n/poses.shard-$k-of-$n.json" ] || fail "--shard $k/$n wrote no poses.shard-$k-of-$n.json: $(ls n$n)"
    done
    [ ! -e "n$n/poses.json" ] || fail "a shard wrote poses.json"
    run poses --merge "n$n"/poses.shard-*-of-$n.json -o "n$n/poses.json"
    [ "$rc" -eq 0 ] || fail "merge of $n: exit $rc: $(cat err.txt)"
    [ "$(cat out.txt)" = "n$n/poses.json" ] || fail "merge printed: $(cat out.txt)"
    same_frames "n$n" whole
  done
  # Contiguous blocks: 4 frames in 3 shards are 0, 1 and 2:4.
  [ "$(ls n3 | grep -c '^frame_')" -eq 4 ] || fail "n3: $(ls n3)"
  grep -q '"frame": 0' n3/poses.shard-0-of-3.json && grep -q '"frame": 3' n3/poses.shard-2-of-3.json &&
    grep -q '"frame": 2' n3/poses.shard-2-of-3.json || fail "shards are not contiguous blocks"
  # Shards of a --frames range; merged into a folder elsewhere, the scene path is rebased.
  run render scene.yaml -o part --quiet --frames 1:4
  run render scene.yaml -o ranged --quiet --frames 1:4 --shard 0/2
  run render scene.yaml -o ranged --quiet --frames 1:4 --shard 1/2
  mkdir -p elsewhere/deeper
  run poses --merge ranged/poses.shard-0-of-2.json ranged/poses.shard-1-of-2.json -o elsewhere/deeper/poses.json
  [ "$rc" -eq 0 ] || fail "merge elsewhere: exit $rc: $(cat err.txt)"
  grep -q '"scene": "../../scene.yaml"' elsewhere/deeper/poses.json || fail "scene not rebased: $(grep scene elsewhere/deeper/poses.json)"
  run poses --merge ranged/poses.shard-1-of-2.json ranged/poses.shard-0-of-2.json -o ranged/poses.json
  cmp -s ranged/poses.json part/poses.json || fail "shards of 1:4 merged (in any order) differ from one 1:4 run"
  # `poses` takes --shard too: the poses of that shard's frames.
  run poses scene.yaml --shard 1/2
  [ "$(grep -c '"frame":' out.txt)" -eq 2 ] && grep -q '"frame": 3' out.txt || fail "poses --shard 1/2: $(grep '"frame":' out.txt)"
}

case_shard_and_merge_errors() {
  write_moving_scene
  run render scene.yaml -o out --shard 3/3
  expect_error 2 "" "--shard '3/3' is not K/N; expected whole numbers with 0 <= K < N" out
  run render scene.yaml -o out --shard 1/x
  expect_error 2 "" "--shard '1/x' is not K/N" out
  run render scene.yaml -o out --shard 5/8
  expect_error 2 "" "--shard 5/8: the 4 frames 0:4 make at most 4 shards" out
  run render scene.yaml -o out --frames 1:3 --shard 0/3
  expect_error 2 "" "--shard 0/3: the 2 frames 1:3 make at most 2 shards" out
  run render scene.yaml -o a --quiet --shard 0/2
  run render scene.yaml -o b --quiet --shard 1/2 --width 40
  run poses --merge a/poses.shard-0-of-2.json b/poses.shard-1-of-2.json -o m/poses.json
  expect_error 2 "b/poses.shard-1-of-2.json: " "holds the poses of another render than a/poses.shard-0-of-2.json (image size 64x48 there, 40x48 now)" m
  run poses --merge a/poses.shard-0-of-2.json
  expect_error 2 "" "--merge writes a poses file: give it with -o FILE"
  run poses --merge a/poses.shard-0-of-2.json missing.json -o m.json
  expect_error 2 "missing.json" "" m.json
  echo '{}' >bad.json
  run poses --merge bad.json -o m.json
  expect_error 2 "bad.json:1:1: " "" m.json
}

case_skip_existing_redoes_missing_and_partial_frames() {
  write_moving_scene
  run render scene.yaml -o whole --quiet
  run render scene.yaml -o out --quiet
  head -c 200 out/frame_0001.png >cut && mv cut out/frame_0001.png  # a copy cut short
  rm out/frame_0003.png
  : >out/frame_0002.png                                                # an empty file
  touch -d '2001-01-01' out/frame_0000.png
  run render scene.yaml -o out --skip-existing
  [ "$rc" -eq 0 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(tr '\n' ' ' <out.txt)" = "out/frame_0001.png out/frame_0002.png out/frame_0003.png out/poses.json " ] ||
    fail "expected frames 1 to 3 rendered again: $(cat out.txt)"
  [ "$(date -r out/frame_0000.png +%Y)" = 2001 ] || fail "the whole frame 0 was written again"
  same_frames out whole
  # --no-overwrite keeps any file, whole or not.
  head -c 100 whole/frame_0002.png >out/frame_0002.png
  run render scene.yaml -o out --no-overwrite
  [ "$(tr '\n' ' ' <out.txt)" = "out/poses.json " ] || fail "--no-overwrite: $(cat out.txt)"
  [ "$(wc -c <out/frame_0002.png)" -eq 100 ] || fail "--no-overwrite replaced a partial frame"
  run render scene.yaml -o out --skip-existing --no-overwrite
  expect_error 2 "" "--skip-existing"
}

run_case
