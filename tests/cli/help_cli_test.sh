#!/usr/bin/env bash
# The command line's own manners: no subcommand, an unknown one, `quatcam help [TOPIC]`, the
# examples of --help, and the global flags after `quat`'s arguments (docs/cli.md, "quatcam help").
# Arguments, as for every script of tests/cli: QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2 DATA.
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
begin_case "$1" "$2"

SUBCOMMANDS="render, poses, info, compare, quat, figure, imu, help"

# Bare `quatcam` (or only global flags) prints the usage on stderr, with every subcommand, and
# exits 2; stdout stays empty.
case_no_subcommand_prints_usage() {
  local flags
  for flags in "" "-q" "--verbose"; do
    # shellcheck disable=SC2086  # no flags at all is the first case
    run $flags
    [ "$rc" -eq 2 ] || fail "quatcam $flags: exit $rc, expected 2"
    [ ! -s out.txt ] || fail "quatcam $flags: stdout should be empty: $(cat out.txt)"
    grep -q '^Usage: ' err.txt || fail "quatcam $flags: no usage on stderr: $(cat err.txt)"
    ! grep -q 'A subcommand is required' err.txt || fail "quatcam $flags: CLI11's error instead of the usage"
    for sub in render poses info compare quat figure imu help; do
      grep -q "^  $sub " err.txt || fail "quatcam $flags: usage lacks subcommand $sub: $(cat err.txt)"
    done
    grep -qF "Run 'quatcam help'" err.txt || fail "quatcam $flags: usage lacks the pointer to quatcam help"
  done
  # The same one level down: quat without its subcommand prints quat's usage.
  run quat
  [ "$rc" -eq 2 ] && [ ! -s out.txt ] || fail "quatcam quat: exit $rc, stdout $(cat out.txt)"
  grep -q '^Usage: quatcam quat ' err.txt || fail "quatcam quat: no usage: $(cat err.txt)"
  grep -q '^  from-euler ' err.txt || fail "quatcam quat: usage lacks from-euler: $(cat err.txt)"
  echo "ok: usage on stderr, exit 2"
}

case_unknown_subcommand_suggests_and_lists() {
  run rendr assets/demo/demo.yaml -o out
  expect_error 2 "" "unknown subcommand 'rendr' (did you mean 'render'?); the subcommands are $SUBCOMMANDS" out
  run --quiet compar a.png b.png
  expect_error 2 "" "unknown subcommand 'compar' (did you mean 'compare'?)"
  # Far from every name: no guess, still the list.
  run frobnicate
  expect_error 2 "" "unknown subcommand 'frobnicate'; the subcommands are $SUBCOMMANDS"
  run quat shw 1
  expect_error 2 "" "unknown subcommand 'shw' of quat (did you mean 'show'?); the subcommands of quat are show, mul,"
}

case_help_overview() {
  run help
  [ "$rc" -eq 0 ] || fail "help: exit $rc: $(cat err.txt)"
  [ ! -s err.txt ] || fail "help: stderr: $(cat err.txt)"
  grep -q '^Usage: ' out.txt || fail "help: no usage: $(cat out.txt)"
  for topic in scene orientation formats conventions figure quat compare cli backends; do
    grep -q "^  $topic " out.txt || fail "help: topic $topic not listed: $(cat out.txt)"
  done
  echo "ok: help lists the topics"
}

# Each topic is its page of the docs as plain text: headings underlined, no Markdown marks, no
# marker comments; the orientation topic holds every notation.
case_help_topics_are_the_docs() {
  run help orientation
  [ "$rc" -eq 0 ] || fail "help orientation: exit $rc: $(cat err.txt)"
  [ "$(head -n 1 out.txt | cut -c1-40)" = "Orientations. Every orientation is one o" ] || fail "first line: $(head -n 1 out.txt)"
  for notation in '{w: ' '{wxyz: [' '{xyzw: [' '{axis: [0.35' '{axis: [0.7075' '{euler_deg: [' '{look_at: [' '{matrix: [['; do
    grep -qF "    orientation: $notation" out.txt || fail "help orientation lacks $notation: $(cat out.txt)"
  done
  ! grep -q '<!--\|\*\*\|```' out.txt || fail "markup left in help orientation: $(cat out.txt)"
  ! grep -q 'Motion' out.txt || fail "help orientation runs past its marked part"
  run help scene
  [ "$(sed -n 1,2p out.txt)" = "Scene files
===========" ] || fail "help scene heading: $(head -n 2 out.txt)"
  # Every line of the page's first YAML block, word for word, indented as code.
  while IFS= read -r line; do
    grep -qxF "    $line" out.txt || fail "help scene lacks the line '$line'"
  done < <(sed -n '/^```yaml$/,/^```$/p' "$REPO/docs/scene-files.md" | sed '1d;$d' | head -n 30)
  run help formats
  grep -qF '| tum | one line per frame: time tx ty tz qx qy qz qw' out.txt || fail "help formats: $(head -n 30 out.txt)"
  run help conventions
  grep -q '^- Quaternions are Hamilton' out.txt || fail "help conventions: $(cat out.txt)"
  for topic in figure quat compare cli backends; do
    run help $topic
    [ "$rc" -eq 0 ] && [ -s out.txt ] || fail "help $topic: exit $rc: $(cat err.txt)"
  done
  # A subcommand and a topic at once: the subcommand's --help, then the page.
  run help quat
  grep -q '^The quaternion calculator$' out.txt || fail "help quat lacks the page: $(cat out.txt)"
  grep -q 'SUBCOMMANDS\|Subcommands:' out.txt || fail "help quat lacks the --help: $(cat out.txt)"
  echo "ok: topics"
}

case_help_subcommand_is_its_help() {
  run render --help
  cp out.txt render_help.txt
  run help render
  [ "$rc" -eq 0 ] || fail "help render: exit $rc: $(cat err.txt)"
  cmp -s out.txt render_help.txt || fail "help render differs from render --help: $(diff out.txt render_help.txt)"
  echo "ok: help render = render --help"
}

case_help_unknown_topic() {
  run help orientaton
  expect_error 2 "" "unknown help topic 'orientaton' (did you mean 'orientation'?); the topics are scene, orientation, formats, conventions, figure, quat, compare, cli, backends"
  run help nothing-like-it
  expect_error 2 "" "unknown help topic 'nothing-like-it'; the topics are"
}

# Every subcommand's --help ends with examples and the topic that says more.
case_subcommand_help_has_examples() {
  local sub
  for sub in render poses info compare quat figure help; do
    run "$sub" --help
    grep -q '^Examples' out.txt || fail "$sub --help has no examples: $(cat out.txt)"
    grep -q "^  quatcam $sub" out.txt || fail "$sub --help: no example of quatcam $sub: $(cat out.txt)"
  done
  run render --help
  grep -q '^More: quatcam help scene$' out.txt || fail "render --help: no pointer to help scene"
  echo "ok: examples"
}

# -q/-v (--quiet/--verbose) after quat's arguments are the global flags, not quaternions, as
# the README says of every subcommand; -i and -0.5+0.5i stay arguments.
case_quat_global_flags_after_arguments() {
  local flag
  for flag in -q --quiet -v --verbose; do
    run quat show 1 "$flag"
    [ "$rc" -eq 0 ] || fail "quat show 1 $flag: exit $rc: $(cat err.txt)"
    grep -q '^quaternion   1 + 0i + 0j + 0k$' out.txt || fail "quat show 1 $flag: $(cat out.txt)"
  done
  run quat conj -i -q
  [ "$rc" -eq 0 ] && [ "$(head -n 1 out.txt)" = "0 + 1i + 0j + 0k" ] || fail "quat conj -i -q: $rc $(cat out.txt) $(cat err.txt)"
  run quat mul -0.5+0.5i -1 -v
  [ "$rc" -eq 0 ] && [ "$(head -n 1 out.txt)" = "0.5 - 0.5i + 0j + 0k" ] || fail "quat mul -0.5+0.5i -1 -v: $rc $(cat out.txt) $(cat err.txt)"
  run quat rotate 1 -1 -2.5 -3 --quiet
  [ "$rc" -eq 0 ] && [ "$(cat out.txt)" = "[-1, -2.5, -3]" ] || fail "negative numbers: $rc $(cat out.txt) $(cat err.txt)"
  run -q quat show 1
  [ "$rc" -eq 0 ] || fail "-q before: exit $rc"
  echo "ok: global flags after quat's arguments"
}

run_case
