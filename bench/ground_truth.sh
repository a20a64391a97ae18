#!/usr/bin/env bash
# The cost of the ground truth (docs/ground-truth.md) beside the colour frame, measured in the
# same run: the glmark2-data bunny on a turntable-like camera path at WIDTHxHEIGHT, FRAMES
# frames, colour only against color,depth,normal,instance (with the per-object pass), and the
# same with ground_truth.exr_compression: none, RUNS times in turn; prints the median CPU seconds
# (user + system, all threads: a loaded machine's wall clock says little) of each, and per frame:
# the colour frame's cost (colour only, less a one-frame run's: start-up excluded), the ground
# truth's own (a run with it less colour only) and their ratio (the issue's target: the
# ground-truth passes cost at most 1.5x the colour frame), and the whole runs' ratio.
#
#   bench/ground_truth.sh BUILD_DIR
#   RUNS=3 FRAMES=24 WIDTH=1920 HEIGHT=1080 SAMPLES=1 bench/ground_truth.sh build
set -euo pipefail
build=${1:?usage: bench/ground_truth.sh BUILD_DIR}
quatcam=$(realpath "$build/quatcam")
runs=${RUNS:-3}
frames=${FRAMES:-24}
width=${WIDTH:-1920}
height=${HEIGHT:-1080}
samples=${SAMPLES:-1}  # the colour frame's multisamples (render.samples defaults to 4; the ground truth is single-sample)
bunny=${BUNNY:-/usr/share/glmark2/models/bunny.obj}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
duration=$(echo "scale=4; $frames / 24" | bc)
cat >"$work/scene.yaml" <<YAML
render: {width: $width, height: $height, samples: $samples, fps: 24, duration: $duration}
camera: {fov_y_deg: 40, keyframes: [{t: 0, position: [0, 0.3, 1.6], orientation: {look_at: [0, 0.1, 0]}},
                                   {t: $duration, position: [0.6, 0.4, 1.5], orientation: {look_at: [0, 0.1, 0]}}]}
objects:
  - {name: bunny, model: $bunny}
  - {name: floor, primitive: plane, scale: 4, position: [0, -0.1, 0]}
YAML
sed "s/samples: $samples,/samples: $samples, ground_truth: {exr_compression: none},/" "$work/scene.yaml" >"$work/raw.yaml"
timed() {  # NAME SCENE ARGS...: appends the run's CPU seconds to $work/NAME
  local name=$1 scene=$2; shift 2
  rm -rf "$work/out"
  /usr/bin/time -f '%U %S' -o "$work/cpu" "$quatcam" render "$scene" -o "$work/out" --verbose "$@" >/dev/null 2>"$work/log"
  awk '{print $1 + $2}' "$work/cpu" >>"$work/$name"
  # --verbose's per-frame clock times on the rendering thread: the colour frame (draw calls,
  # read-back, which includes llvmpipe's drawing, and sRGB) and the ground-truth passes.
  tail -n 1 "$work/log" | sed -n 's/.* draw \([0-9.]*\), readback \([0-9.]*\), sRGB \([0-9.]*\),.*/\1 \2 \3/p' |
    awk '{print $1 + $2 + $3}' >>"$work/$name.colour_ms"
  tail -n 1 "$work/log" | sed -n 's/.*ground-truth passes \([0-9.]*\),.*/\1/p' >>"$work/$name.passes_ms"
}
for _ in $(seq "$runs"); do
  timed one "$work/scene.yaml" --frames 0
  timed color "$work/scene.yaml"
  timed gt "$work/scene.yaml" --outputs color,depth,normal,instance
  timed raw "$work/raw.yaml" --outputs color,depth,normal,instance
done
c=$(median <"$work/color")
o=$(median <"$work/one")
g=$(median <"$work/gt")
r=$(median <"$work/raw")
calc() { echo "scale=6; $1" | bc; }
fmt() { printf '%.3f' "$1"; }
frame=$(calc "($c - $o) / ($frames - 1)")  # one colour frame, start-up excluded
own() { calc "($1 - $c) / $frames"; }        # the ground truth's own cost a frame
echo "${width}x${height}, samples $samples, $frames frames, median CPU s of $runs: one frame $o, colour only $c, colour+depth+normal+instance $g," \
     "the same with exr_compression none $r"
echo "rendering thread, clock ms a frame (medians): colour frame $(median <"$work/color.colour_ms") (draw, read-back, sRGB);" \
     "ground-truth passes $(median <"$work/gt.passes_ms") (with ZIP), $(median <"$work/raw.passes_ms") (none)"
echo "CPU s a frame: colour $(fmt "$frame"); ground truth's own with ZIP $(fmt "$(own "$g")") = $(fmt "$(calc "$(own "$g") / $frame")")x the colour frame" \
     "(whole runs $(fmt "$(calc "$g / $c")")x); with none $(fmt "$(own "$r")") = $(fmt "$(calc "$(own "$r") / $frame")")x (whole runs $(fmt "$(calc "$r / $c")")x)"
