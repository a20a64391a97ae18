#!/usr/bin/env bash
# The doc tests: every example of README.md and docs/*.md runs word for word, output included.
# One case per Markdown file (cli.docs.readme, cli.docs.quat, ...); the rules, also in
# docs/regression-testing.md ("The docs' examples are tests"):
#
# - A ```console block holds commands and their output. A line that starts with "$ " is a
#   command (a line ending in "\" continues on the next one); the lines after it, up to the
#   next "$ " or the end of the block, are what it prints on stdout, compared exactly.
#   A line that is only "…" matches any number of lines (none included).
# - A command ends in "# exit N" when it must exit with N (default 0). For exit 2 (bad input)
#   the lines shown are its stderr and stdout must be empty, as CONVENTIONS requires. Any
#   other comment is only a comment (bash ignores it).
# - A fenced block whose info string names a file, ```yaml ex.yaml, is written to that file
#   before the commands that follow it run, so an example can show its input.
# - The commands of one file run in order, by bash, in one fresh temporary folder in which
#   `assets`, `tests` and `golden_images` are links to the repository's, so the paths of the
#   README work; `quatcam` is the executable under test (first on PATH), and the path
#   /usr/share/assimp/models (assimp-testmodels) stands for the models folder the test is
#   given.
# - A file with a case here that has no console block, a console block without a command, or a
#   Markdown file with console blocks and no case fails the test.
#
# Arguments, as for every script of tests/cli: QUATCAM CASE ASSETS ASSIMP_MODELS GLMARK2 DATA.
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
begin_case "$1" "$2"
ASSIMP_MODELS=$4

# matches EXPECTED_INDEX ACTUAL_INDEX: the expected lines from EXPECTED_INDEX on match the
# actual lines from ACTUAL_INDEX on ("…" matches any number of lines). Uses the arrays
# `expected` and `actual`.
matches() {
  local e=$1 a=$2 k
  if [ "$e" -eq "${#expected[@]}" ]; then
    [ "$a" -eq "${#actual[@]}" ]
    return
  fi
  if [ "${expected[$e]}" = "…" ]; then
    for ((k = a; k <= ${#actual[@]}; k++)); do
      matches $((e + 1)) "$k" && return 0
    done
    return 1
  fi
  [ "$a" -lt "${#actual[@]}" ] && [ "${expected[$e]}" = "${actual[$a]}" ] && matches $((e + 1)) $((a + 1))
}

# check_command FILE LINE COMMAND: runs COMMAND and compares what it prints with the array
# `expected`, as the rules say.
check_command() {
  local file=$1 line=$2 command=$3 code=0 shown
  if [[ "$command" =~ \#[[:space:]]*exit[[:space:]]+([0-9]+)[[:space:]]*$ ]]; then
    code=${BASH_REMATCH[1]}
  fi
  command=${command//\/usr\/share\/assimp\/models/$ASSIMP_MODELS}
  bash -c "$command" >out.txt 2>err.txt
  rc=$?
  [ "$rc" -eq "$code" ] || fail "$file:$line: '$command' exited $rc, expected $code; stdout: $(cat out.txt); stderr: $(cat err.txt)"
  shown=out.txt
  if [ "$code" -eq 2 ]; then
    [ ! -s out.txt ] || fail "$file:$line: '$command' failed but wrote on stdout: $(cat out.txt)"
    shown=err.txt
  fi
  mapfile -t actual <"$shown"
  if ! matches 0 0; then
    printf '%s\n' "${expected[@]}" >expected.txt
    fail "$file:$line: '$command' printed other than the example shows (- example, + actual):
$(diff -u expected.txt "$shown" | tail -n +3)"
  fi
  echo "ok: $file:$line: $command"
}

# run_doc FILE: the examples of FILE (relative to the repository), as the rules at the top say.
run_doc() {
  local file=$1 path="$REPO/$1" n=0 state=text command="" command_line=0 block_line=0
  local block_commands=0 target="" line text
  [ -f "$path" ] || fail "$file does not exist"
  mkdir bin
  ln -s "$QUATCAM" bin/quatcam
  ln -s "$REPO/assets" assets
  ln -s "$REPO/tests" tests
  ln -s "$REPO/golden_images" golden_images
  export PATH="$PWD/bin:$PATH"
  finish() {
    if [ -n "$command" ]; then
      check_command "$file" "$command_line" "$command"
      command=""
    fi
  }
  while IFS= read -r text || [ -n "$text" ]; do
    n=$((n + 1))
    case $state in
      text)
        if [ "$text" = '```console' ]; then
          state=console
          block_line=$n
          block_commands=0
        elif [[ "$text" =~ ^\`\`\`[a-z]+\ ([A-Za-z0-9_./-]+)$ ]]; then
          state=file
          target=${BASH_REMATCH[1]}
          mkdir -p "$(dirname "$target")"
          : >"$target"
        elif [[ "$text" == '```'* ]]; then
          state=other
        fi
        ;;
      file)
        if [ "$text" = '```' ]; then state=text; else printf '%s\n' "$text" >>"$target"; fi
        ;;
      other)
        [ "$text" = '```' ] && state=text
        ;;
      console)
        if [ "$text" = '```' ]; then
          finish
          [ "$block_commands" -gt 0 ] || fail "$file:$block_line: a console block without a command (\$ ...)"
          state=text
        elif [[ "$text" == '$ '* ]]; then
          finish
          command=${text#'$ '}
          command_line=$n
          expected=()
          block_commands=$((block_commands + 1))
          blocks_seen=$((blocks_seen + 1))
          while [[ "$command" == *'\' ]]; do
            IFS= read -r line || break
            n=$((n + 1))
            command="${command%\\}"$'\n'"$line"
          done
        elif [ -n "$command" ]; then
          expected+=("$text")
        else
          fail "$file:$n: output before the first command of the block: $text"
        fi
        ;;
    esac
  done <"$path"
  [ "$state" = text ] || fail "$file: a code block is not closed"
  [ "${blocks_seen:-0}" -gt 0 ] || fail "$file has no \`\`\`console block with a command: its examples are not tested"
}

case_readme() { run_doc README.md; }
case_cli() { run_doc docs/cli.md; }
case_backends() { run_doc docs/backends.md; }
case_figures() { run_doc docs/figures.md; }
case_formats() { run_doc docs/formats.md; }
case_ground_truth() { run_doc docs/ground-truth.md; }
case_quat() { run_doc docs/quat.md; }
case_datasets() { run_doc docs/datasets.md; }
case_rigs() { run_doc docs/rigs.md; }
case_regression_testing() { run_doc docs/regression-testing.md; }
case_lighting() { run_doc docs/lighting.md; }

# Every Markdown file with a console block has its case above, so no example goes untested.
case_every_file_with_examples_has_a_case() {
  local path name
  for path in "$REPO"/README.md "$REPO"/docs/*.md; do
    grep -q '^```console$' "$path" || continue
    name=$(basename "$path" .md | tr 'A-Z-' 'a-z_')
    declare -F "case_$name" >/dev/null || fail "${path#"$REPO"/} has console blocks but no case_$name in $(basename "${BASH_SOURCE[0]}")"
  done
  echo "ok: every file with examples has a case"
}

# The examples at the end of each subcommand's --help are doc-tested commands, word for word.
case_help_examples_are_doc_tested() {
  local sub example count=0
  # The $ commands of every page, without a trailing comment ("  # exit 1").
  sed -n 's/^\$ //p' "$REPO"/README.md "$REPO"/docs/*.md | sed 's/[[:space:]]\{1,\}# .*$//' >doc_commands.txt
  for sub in render poses info compare quat figure imu help; do
    run "$sub" --help
    [ "$rc" -eq 0 ] || fail "$sub --help: exit $rc"
    while IFS= read -r example; do
      count=$((count + 1))
      grep -qxF -- "$example" doc_commands.txt ||
        fail "the example '$example' of '$sub --help' is not a \$ command of a console block of the README or docs/"
    done < <(sed -n '/^Examples/,/^More:/s/^  \(quatcam .*\)$/\1/p' out.txt)
  done
  [ "$count" -ge 7 ] || fail "only $count examples in the --help texts"
  echo "ok: $count examples"
}

run_case
