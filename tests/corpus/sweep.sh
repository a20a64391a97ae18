#!/usr/bin/env bash
# The corpus sweep (docs/reliability.md): `quatcam info FILE` and a one-frame 160x120
# `quatcam render FILE` (one sample per pixel) over every file under the given folders (assimp-testmodels,
# glmark2-data's models: models, textures and side files alike, invalid/ included), each
# command under a time and a memory cap, in parallel. A file passes when
#   - no command crashed (signal), hung (time cap) or ran out of memory (memory cap);
#   - each exited 0 or 2; on 2, stderr is exactly one line starting `quatcam: error:` and stdout
#     is empty; on 0, every stderr line is quatcam's own (`quatcam: ...`);
#   - when assimp alone loads the file (assimp_check, quatcam's import flags), `info` exits 0,
#     and so does `render` unless the file holds nothing to draw (no triangles, lines or points: said in one line).
#
# sweep.sh QUATCAM ASSIMP_CHECK RESULTS DIR...
#   Writes one line per file to RESULTS (verdict, assimp, info and render exit codes, outcome,
#   file), prints the outcome table of docs/reliability.md and exits 1 when a file failed.
# sweep.sh --check-doc DOC RESULTS: exits 1 unless DOC's table (between the sweep-table markers)
#   is the table of RESULTS, so the published counts are those of a real run.
# Environment: SWEEP_JOBS (parallel files, default: the number of CPUs), SWEEP_TIME_CAP
# (seconds per command, default 60), SWEEP_MEMORY_CAP_KB (virtual memory per command, default
# 4 GiB).
set -u

time_cap=${SWEEP_TIME_CAP:-60}
memory_cap_kb=${SWEEP_MEMORY_CAP_KB:-4194304}

# capped COMMAND...: runs COMMAND with the time and memory caps; its exit code, 124 after the
# time cap, 128+N after signal N.
capped() {
  ( ulimit -v "$memory_cap_kb"; exec timeout -k 5 "$time_cap" "$@" )
}

# outcome_of ERR_FILE: the outcome class of a quatcam error line (the rows of the table).
outcome_of() {
  local line
  line=$(head -n 1 "$1")
  case $line in
    *"unsupported model format"*) echo "refused: no assimp reader takes it (textures, buffers, text, formats assimp 5.2 lacks)" ;;
    *"holds nothing to draw"*) echo "refused: nothing to draw (cameras, invalid meshes or an empty scene only)" ;;
    *"assimp cannot load"*) echo "refused: assimp rejects it (its reason in the line)" ;;
    *"exceeds the model limit"*) echo "refused: more geometry than the model limit" ;;
    *"memory a model import may use"*) echo "refused: declares more data than an import may take (memory cap)" ;;
    *) echo "refused: other: ${line#quatcam: error: }" ;;
  esac
}

# check_command NAME RC OUT ERR: the verdict on one command ("" when it behaved).
check_command() {
  local name=$1 rc=$2 out=$3 err=$4
  case $rc in
    0) if grep -qv '^quatcam: ' "$err"; then echo "$name: foreign text on stderr: $(head -c 300 "$err")"; fi ;;
    2) if [ "$(wc -l <"$err")" -ne 1 ] || ! grep -q '^quatcam: error: ' "$err"; then
         echo "$name: exit 2 without exactly one 'quatcam: error:' line: $(head -c 300 "$err")"
       elif [ -s "$out" ]; then
         echo "$name: exit 2 with output on stdout"
       fi ;;
    124 | 137) echo "$name: hung (over ${time_cap} s)" ;;
    *) if [ "$rc" -gt 128 ]; then echo "$name: killed by signal $((rc - 128)): $(tail -c 300 "$err")"
       else echo "$name: exit $rc: $(head -c 300 "$err")"; fi ;;
  esac
}

# sweep_one QUATCAM ASSIMP_CHECK FILE: one result line for FILE.
sweep_one() {
  local quatcam=$1 checker=$2 file=$3 work assimp info_rc render_rc verdict outcome problem
  work=$(mktemp -d) || exit 1
  capped "$checker" "$file" >/dev/null 2>&1 && assimp=loads || assimp=refuses
  capped "$quatcam" info "$file" >"$work/info.out" 2>"$work/info.err"
  info_rc=$?
  capped "$quatcam" render "$file" -o "$work/frames" --frames 0:1 --width 160 --height 120 --samples 1 \
    >"$work/render.out" 2>"$work/render.err"
  render_rc=$?
  verdict=""
  problem=$(check_command info "$info_rc" "$work/info.out" "$work/info.err"); verdict+=${problem:+$problem; }
  problem=$(check_command render "$render_rc" "$work/render.out" "$work/render.err"); verdict+=${problem:+$problem; }
  if [ "$render_rc" -eq 0 ] && [ ! -s "$work/frames/frame_0000.png" ]; then verdict+="render: exit 0 without frame_0000.png; "; fi
  if [ "$info_rc" -eq 0 ] && [ "$render_rc" -eq 0 ]; then
    outcome="loads: info and render"
  elif [ "$info_rc" -eq 0 ] && [ "$render_rc" -eq 2 ]; then
    outcome="info only; render $(outcome_of "$work/render.err")"
  elif [ "$info_rc" -eq 2 ]; then
    outcome=$(outcome_of "$work/info.err")
  else
    outcome="broken"
  fi
  if [ "$assimp" = loads ]; then
    [ "$info_rc" -eq 0 ] || verdict+="assimp loads it, quatcam info does not; "
    if [ "$render_rc" -ne 0 ] && ! grep -q "holds nothing to draw" "$work/render.err"; then
      verdict+="assimp loads it, quatcam render does not: $(head -c 300 "$work/render.err"); "
    fi
  fi
  rm -rf "$work"
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "${verdict:-ok}" "$assimp" "$info_rc" "$render_rc" "$outcome" "$file"
}

# table RESULTS: the outcome table, rows by count (then name), as docs/reliability.md shows it.
table() {
  local total
  total=$(wc -l <"$1")
  echo "| outcome | files |"
  echo "|---|---:|"
  cut -f5 "$1" | sort | uniq -c | sort -k1,1nr -k2 |
    while read -r count outcome; do echo "| $outcome | $count |"; done
  echo "| **all files** | **$total** |"
  echo
  echo "assimp alone loads $(cut -f2 "$1" | grep -c '^loads$') of them; quatcam info loads" \
       "$(awk -F'\t' '$2 == "loads" && $3 == 0' "$1" | wc -l) of those."
}

if [ "${1:-}" = "--one" ]; then
  shift
  sweep_one "$@"
  exit 0
fi

if [ "${1:-}" = "--check-doc" ]; then
  doc=$2 results=$3
  published=$(sed -n '/<!-- sweep-table:begin -->/,/<!-- sweep-table:end -->/p' "$doc" | sed '1d;$d')
  measured=$(table "$results")
  if [ "$published" != "$measured" ]; then
    echo "FAIL: $doc's table is not the sweep's; replace it with:" >&2
    echo "$measured" >&2
    diff <(echo "$published") <(echo "$measured") >&2
    exit 1
  fi
  echo "ok: $doc's table is the sweep's"
  exit 0
fi

[ "$#" -ge 4 ] || { echo "usage: sweep.sh QUATCAM ASSIMP_CHECK RESULTS DIR..." >&2; exit 2; }
quatcam=$1 checker=$2 results=$3
shift 3
for dir in "$@"; do
  [ -d "$dir" ] || { echo "FAIL: corpus folder '$dir' is missing (scripts/setup.sh installs it)" >&2; exit 1; }
done
# llvmpipe draws on the calling thread: the sweep already runs a file per CPU.
export LP_NUM_THREADS=0
find "$@" -type f -print0 | sort -z |
  xargs -0 -n 1 -P "${SWEEP_JOBS:-$(nproc)}" bash "${BASH_SOURCE[0]}" --one "$quatcam" "$checker" |
  sort -t $'\t' -k6 >"$results.tmp" && mv "$results.tmp" "$results"
table "$results"
failed=$(grep -vc $'^ok\t' "$results")
if [ "$failed" -gt 0 ]; then
  echo
  echo "FAIL: $failed of $(wc -l <"$results") files:"
  grep -v $'^ok\t' "$results" | awk -F'\t' '{print "  " $6 ": " $1}'
  exit 1
fi
echo "ok: $(wc -l <"$results") files, results in $results"
