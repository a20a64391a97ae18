#!/usr/bin/env bash
# What `quatcam compare` prints and writes: the figures, then every file written on stdout (as
# the other subcommands print theirs), the same paths in --json's "written", and a report folder
# whose thumbnails link to full-size images beside index.html (docs/cli.md, compare).
# Arguments, as for every script of tests/cli: QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2 DATA.
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
begin_case "$1" "$2"

# Two frames of the demo's golden images: a.png differs from b.png, same.png equals b.png.
cp "$REPO/golden_images/demo/frame_48.png" a.png
cp "$REPO/golden_images/demo/frame_0.png" b.png
cp b.png same.png

case_files_written_follow_the_figures_on_stdout() {
  run compare a.png b.png --threshold 8 --diff d.png --side-by-side s.png --report rep
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat err.txt)"
  [ ! -s err.txt ] || fail "stderr should be empty: $(cat err.txt)"
  [ "$(wc -l <out.txt)" -eq 4 ] || fail "4 lines expected: $(cat out.txt)"
  grep -q '^640x480: .*: failed$' <(head -n 1 out.txt) || fail "figures first: $(cat out.txt)"
  [ "$(tail -n 3 out.txt)" = "d.png
s.png
rep/index.html" ] || fail "paths: $(cat out.txt)"
  # Nothing written: the figures alone; --quiet does not silence results.
  run compare same.png b.png --quiet
  [ "$rc" -eq 0 ] && [ "$(wc -l <out.txt)" -eq 1 ] || fail "no files: $(cat out.txt)"
  run compare same.png b.png --quiet --diff d2.png
  [ "$(sed -n 2p out.txt)" = "d2.png" ] || fail "--quiet: $(cat out.txt)"
  echo "ok: figures, then paths"
}

case_json_lists_the_files_written() {
  run compare a.png b.png --threshold 8 --diff d.png --report rep --json
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(wc -l <out.txt)" -eq 1 ] || fail "one JSON object expected: $(cat out.txt)"
  grep -qF '"written":["d.png","rep/index.html"]' out.txt || fail "written: $(cat out.txt)"
  run compare same.png b.png --json
  grep -qF '"written":[]' out.txt || fail "written empty: $(cat out.txt)"
  echo "ok: json"
}

case_folders_print_one_image_per_failing_file() {
  mkdir -p x/sub y/sub
  cp a.png x/sub/changed.png; cp b.png y/sub/changed.png
  cp same.png x/ok.png; cp b.png y/ok.png
  run compare x y --diff diffs --side-by-side sbs
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat err.txt)"
  [ "$(tail -n 2 out.txt)" = "diffs/sub/changed.png
sbs/sub/changed.png" ] || fail "paths: $(cat out.txt)"
  [ -f diffs/sub/changed.png ] && [ -f sbs/sub/changed.png ] && [ ! -e diffs/ok.png ] || fail "files: $(find diffs sbs)"
  echo "ok: folders"
}

case_report_links_thumbnails_to_full_size_images() {
  run compare a.png b.png --report rep
  [ "$rc" -eq 1 ] || fail "exit $rc: $(cat err.txt)"
  local kind
  for kind in expected actual diff; do
    grep -qF "<a href=\"0001-$kind-full.png\"><img src=\"0001-$kind.png\"" rep/index.html ||
      fail "no link from the $kind thumbnail: $(cat rep/index.html)"
    [ -f "rep/0001-$kind-full.png" ] || fail "no full-size $kind image: $(ls rep)"
  done
  cmp -s rep/0001-expected-full.png b.png || fail "full-size expected is not the compared file"
  cmp -s rep/0001-actual-full.png a.png || fail "full-size actual is not the compared file"
  set -- $(png_size rep/0001-diff-full.png)
  [ "$1 $2" = "640 480" ] || fail "full-size diff is $1x$2"
  set -- $(png_size rep/0001-diff.png)
  [ "$1" -le 256 ] || fail "thumbnail is $1 wide"
  # Self-contained: every file index.html refers to lies in the folder.
  while read -r ref; do
    [ -f "rep/$ref" ] || fail "index.html refers to $ref, which is not in the folder"
  done < <(grep -o '\(src\|href\)="[^"]*"' rep/index.html | sed 's/.*="\(.*\)"/\1/')
  echo "ok: report"
}

run_case
