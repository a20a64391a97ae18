#!/usr/bin/env bash
# Sets everything up, builds quatcam and renders the bundled demo scene to out/demo/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/build.sh" "$root/build"
cd "$root"
echo "quatcam demo: rendering assets/demo/demo.yaml" >&2
build/quatcam render assets/demo/demo.yaml -o out/demo
echo "quatcam demo: done; open the PNG above (out/demo/frame_0000.png)" >&2
