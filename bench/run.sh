#!/usr/bin/env bash
# quatcam render beside its floor (bench/render_floor.cpp) on the jobs of issue 15, in turn, each
# RUNS times; prints the medians: frames per second, ratios to the floor, PNG bytes, peak memory
# (/usr/bin/time's maximum resident set) and quatcam's own per-stage times (--verbose).
#
#   bench/run.sh BUILD_DIR            (BUILD_DIR configured with -DQUATCAM_BUILD_BENCHMARKS=ON)
#   RUNS=3 FRAMES=120 ROWS="640x480 1920x1080 1m msaa one mem" bench/run.sh build
#
# Rows: the glmark2-data bunny (69,666 triangles), one turntable orbit of FRAMES frames,
# samples 1, at 640x480 and 1920x1080; "1m": 15 bunnies (1.04 M triangles) at 1920x1080;
# "msaa": the bunny at 1920x1080 with 4x MSAA; "one": one frame from the model file, start-up
# included; "mem": peak memory of 1000 frames against 10 (320x240).
set -euo pipefail
build=${1:?usage: bench/run.sh BUILD_DIR}
quatcam=$(realpath "$build/quatcam")
floor=$(realpath "$build/bench/render_floor")
runs=${RUNS:-3}
frames=${FRAMES:-120}
rows=${ROWS:-640x480 1920x1080 1m msaa one mem}
bunny=${BUNNY:-/usr/share/glmark2/models/bunny.obj}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

# timed NAME COMMAND...: runs COMMAND in a fresh folder $work/out, appends "seconds peak_kib
# png_bytes cpu_seconds" to $work/NAME (cpu: user + system of the whole process, every thread).
timed() {
  local name=$1; shift
  rm -rf "$work/out" && mkdir -p "$work/out"
  local start end
  start=$(date +%s.%N)
  /usr/bin/time -f '%M %U %S' -o "$work/rss" "$@" >"$work/stdout" 2>"$work/stderr"
  end=$(date +%s.%N)
  local bytes
  bytes=$(find "$work/out" -name '*.png' -printf '%s\n' | awk '{s += $1} END {print s + 0}')
  local rss user sys
  read -r rss user sys < <(tail -1 "$work/rss")
  echo "$(echo "$end - $start" | bc) $rss $bytes $(echo "$user + $sys" | bc)" >>"$work/$name"
  grep '^quatcam: timings' "$work/stderr" >"$work/$name.timings" || true
}

# col NAME N: the median of column N of $work/NAME.
col() { awk -v c="$2" '{print $c}' "$work/$1" | median; }

# row LABEL FRAMES ARGS...: the floor without and with PNG, quatcam with the default and the
# fast PNG compression, RUNS times in turn.
row() {
  local label=$1 n=$2; shift 2
  rm -f "$work"/r_*
  for _ in $(seq "$runs"); do
    timed r_gl "$floor" "$@" 
    timed r_png "$floor" "$@" --png "$work/out"
    timed r_q "$quatcam" render "$@" -o "$work/out" --quiet --verbose
    timed r_qfast "$quatcam" render "$@" -o "$work/out" --quiet --verbose --png-compression fast
  done
  local gl png q qfast
  gl=$(col r_gl 1); png=$(col r_png 1); q=$(col r_q 1); qfast=$(col r_qfast 1)
  fps() { echo "scale=2; $n / $1" | bc; }
  ratio() { echo "scale=2; $2 / $1" | bc; }
  printf '| %s | %s | %s | %s (%s×) | %s (%s×) | %s / %s / %s MB | %s / %s MiB |\n' "$label" \
    "$(fps "$gl")" "$(fps "$png")" "$(fps "$q")" "$(ratio "$q" "$png")" "$(fps "$qfast")" "$(ratio "$qfast" "$png")" \
    "$(echo "scale=1; $(col r_png 3) / 1000000" | bc)" "$(echo "scale=1; $(col r_q 3) / 1000000" | bc)" \
    "$(echo "scale=1; $(col r_qfast 3) / 1000000" | bc)" \
    "$(( $(col r_png 2) / 1024 ))" "$(( $(col r_q 2) / 1024 ))"
  echo "    $label CPU seconds (user + system, whole process): floor $(col r_gl 4), floor + PNG $(col r_png 4), quatcam default $(col r_q 4), fast $(col r_qfast 4)"
  sed "s/^quatcam: /    $label default: /" "$work/r_q.timings"
  sed "s/^quatcam: /    $label fast: /" "$work/r_qfast.timings"
}

many_bunnies() {
  {
    echo "render: {width: 1920, height: 1080, samples: 1, fps: 24, duration: $(echo "scale=4; $frames / 24" | bc)}"
    echo "camera: {fov_y_deg: 40, keyframes: [{t: 0, position: [0, 0.3, 1.6], orientation: {look_at: [0, 0.1, 0]}},"
    echo "         {t: $(echo "scale=4; $frames / 24" | bc), position: [0.6, 0.4, 1.5], orientation: {look_at: [0, 0.1, 0]}}]}"
    echo "objects:"
    for i in $(seq 0 14); do
      echo "  - {name: b$i, model: $bunny, position: [$(echo "scale=2; ($i % 5 - 2) * 0.25" | bc), $(echo "scale=2; ($i / 5) * 0.18 - 0.1" | bc), 0]}"
    done
    echo "lights: [{type: directional, direction: [-1, -2, -1], intensity: 3.0}]"
  } >"$work/many.yaml"
}

echo "quatcam $("$quatcam" --version 2>/dev/null | head -1), $(nproc) cores, LP_NUM_THREADS=${LP_NUM_THREADS:-unset}, $runs runs, medians"
echo
echo "| job | floor, no PNG (fps) | floor + libpng zlib 6 (fps) | quatcam default (fps, × floor+PNG) | quatcam fast (fps, ×) | PNG floor / default / fast | peak memory floor+PNG / quatcam |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for r in $rows; do
  case $r in
    640x480) row "bunny 640×480" "$frames" "$bunny" --turntable "$frames" --samples 1 --width 640 --height 480 ;;
    1920x1080) row "bunny 1920×1080" "$frames" "$bunny" --turntable "$frames" --samples 1 --width 1920 --height 1080 ;;
    msaa) row "bunny 1920×1080, 4× MSAA" "$frames" "$bunny" --turntable "$frames" --samples 4 --width 1920 --height 1080 ;;
    1m) many_bunnies; row "15 bunnies (1.04 M triangles) 1920×1080" "$frames" "$work/many.yaml" ;;
    one)
      rm -f "$work"/o_*
      for _ in $(seq "$runs"); do
        timed o_floor "$floor" "$bunny" --width 640 --height 480 --png "$work/out"
        timed o_q "$quatcam" render "$bunny" --width 640 --height 480 -o "$work/out" --quiet
      done
      echo
      echo "one frame from the model file, 640×480 (4× MSAA, whole process): floor $(col o_floor 1) s, quatcam $(col o_q 1) s ($(echo "scale=2; $(col o_q 1) / $(col o_floor 1)" | bc)×)"
      ;;
    mem)
      rm -f "$work"/m_*
      timed m_10 "$quatcam" render "$bunny" --turntable 10 --samples 1 --width 320 --height 240 -o "$work/out" --quiet
      timed m_1000 "$quatcam" render "$bunny" --turntable 1000 --samples 1 --width 320 --height 240 -o "$work/out" --quiet
      echo "peak memory, 320×240: 10 frames $(col m_10 2) KiB, 1000 frames $(col m_1000 2) KiB ($(echo "scale=3; $(col m_1000 2) / $(col m_10 2)" | bc)×)"
      ;;
    *) echo "unknown row $r" >&2; exit 2 ;;
  esac
done
