#!/usr/bin/env bash
# The cost of the ground truth (docs/ground-truth.md) beside the colour frame, measured in the
# same run: the glmark2-data bunny on a turntable-like camera path at WIDTHxHEIGHT, FRAMES
# frames, colour only against color,depth,normal,instance (with the per-object pass), RUNS
# times in turn; prints the median seconds of each and their ratio (the issue's target: <= 1.5).
#
#   bench/ground_truth.sh BUILD_DIR
#   RUNS=3 FRAMES=24 WIDTH=1920 HEIGHT=1080 bench/ground_truth.sh build
set -euo pipefail
build=${1:?usage: bench/ground_truth.sh BUILD_DIR}
quatcam=$(realpath "$build/quatcam")
runs=${RUNS:-3}
frames=${FRAMES:-24}
width=${WIDTH:-1920}
height=${HEIGHT:-1080}
bunny=${BUNNY:-/usr/share/glmark2/models/bunny.obj}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
duration=$(echo "scale=4; $frames / 24" | bc)
cat >"$work/scene.yaml" <<YAML
render: {width: $width, height: $height, samples: 1, fps: 24, duration: $duration}
camera: {fov_y_deg: 40, keyframes: [{t: 0, position: [0, 0.3, 1.6], orientation: {look_at: [0, 0.1, 0]}},
                                   {t: $duration, position: [0.6, 0.4, 1.5], orientation: {look_at: [0, 0.1, 0]}}]}
objects:
  - {name: bunny, model: $bunny}
  - {name: floor, primitive: plane, scale: 4, position: [0, -0.1, 0]}
YAML
timed() {
  local name=$1; shift
  rm -rf "$work/out"
  local start end
  start=$(date +%s.%N)
  "$quatcam" render "$work/scene.yaml" -o "$work/out" --quiet "$@" >/dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc >>"$work/$name"
}
for _ in $(seq "$runs"); do
  timed color
  timed gt --outputs color,depth,normal,instance
done
c=$(median <"$work/color")
g=$(median <"$work/gt")
echo "${width}x${height}, $frames frames, median of $runs: colour only $c s, colour+depth+normal+instance $g s, ratio $(echo "scale=2; $g / $c" | bc)"
