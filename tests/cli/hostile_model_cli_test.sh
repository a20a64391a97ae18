#!/usr/bin/env bash
# Command-line tests of hostile model files (issue 17): small files that declare more data than
# memory holds are refused with one clear line and exit 2, nothing written, under a memory
# ulimit as a machine with less memory would impose (never killed for memory).
# Usage: hostile_model_cli_test.sh QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2_MODELS TEST_DATA
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"  # begin_case, fail, run, expect_error
begin_case "$1" "$2"

# write_huge_ply FILE: an ASCII PLY whose header claims 10^10 vertices (120 GB of floats) and
# holds one triangle.
write_huge_ply() {
  printf 'ply\nformat ascii 1.0\nelement vertex 10000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$1"
}

# capped_run KB ARGS...: run under `ulimit -v KB`.
capped_run() {
  local kb=$1
  shift
  ( ulimit -v "$kb"; "$QUATCAM" "$@" >out.txt 2>err.txt )
  rc=$?
}

# Before: "assimp cannot load 'huge.ply': std::bad_alloc" (or, without a ulimit, whatever the
# machine's memory allows). Under 8 GiB the import's own 4 GiB cap is the one that binds.
case_declared_vertices_beyond_memory_are_refused() {
  write_huge_ply huge.ply
  capped_run 8388608 info huge.ply
  expect_error 2 "huge.ply: " "cannot import 'huge.ply': it needs more than the 4 GiB of memory a model import may use"
  capped_run 8388608 render huge.ply -o frames --resolution 32x24
  expect_error 2 "huge.ply: " "it needs more than the 4 GiB of memory" frames
  expect_absent frames/frame_0000.png
}

# Under a lower ulimit the message names what was left for the import, not the 4 GiB cap.
case_a_lower_ulimit_is_named_as_the_limit() {
  write_huge_ply huge.ply
  capped_run 1572864 info huge.ply
  expect_error 2 "huge.ply: " "MiB of memory a model import may use"
  ! grep -q "4 GiB" err.txt || fail "named the 4 GiB cap under a 1.5 GiB ulimit: $(cat err.txt)"
}

# A binary STL whose header claims 2^32 - 1 triangles in a file of one: refused by its size.
case_binary_stl_with_a_false_count_is_refused() {
  { head -c 80 /dev/zero; printf '\377\377\377\377'; head -c 50 /dev/zero; } >count.stl
  capped_run 8388608 info count.stl
  expect_error 2 "count.stl: " "assimp cannot load 'count.stl'"
}

run_case
