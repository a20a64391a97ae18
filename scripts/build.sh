#!/usr/bin/env bash
# Sets up (scripts/setup.sh), configures and builds quatcam.
# Usage: scripts/build.sh [BUILD_DIR [extra cmake -D options...]]   (default BUILD_DIR: build)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-"$root/build"}
shift || true
"$root/scripts/setup.sh"
jobs=${QUATCAM_JOBS:-$(nproc)}
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j"$jobs"
