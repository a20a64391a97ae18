#!/usr/bin/env bash
# Installs every build, runtime and test dependency of quatcam from Debian 12's packages.
# Idempotent: packages already present are left alone. Runs as root or through sudo.
set -euo pipefail

packages=(
  # build tools
  build-essential g++ cmake pkg-config
  # required libraries
  libeigen3-dev libassimp-dev libpng-dev
  # the GL context's backends (docs/backends.md): OSMesa, and EGL with Mesa's surfaceless
  # platform and device platform (libegl1-mesa), Mesa's drivers (llvmpipe) for both
  libosmesa6-dev libegl-dev libegl1-mesa libgl1-mesa-dri
  # libraries preferred to hand-written code
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  # text labels: FreeType and the DejaVu fonts (DejaVuSans.ttf)
  libfreetype-dev fonts-dejavu-core
  # tests and benchmarks; python3 (standard library only) is the tests' independent reader of
  # quatcam's files (.npy, .flo, 16-bit PNGs, the dataset layouts) — not in a bare Debian 12
  libgtest-dev libgmock-dev libbenchmark-dev python3
  # texture decoding of model files (stb_image.h)
  libstb-dev
  # ground truth: float depth and normals as OpenEXR files (docs/ground-truth.md)
  libopenexr-dev
  # PNG image data deflated 2-4x faster than zlib, as small (docs/performance.md)
  libdeflate-dev
  # video out (`render --video`) and its tests (ffprobe)
  ffmpeg
  # real models used by the tests
  assimp-testmodels glmark2-data
  # render farms, tested on a one-node cluster (tests/cli/farm_cli_test.sh): Slurm and its
  # munge authentication, GNU parallel; bc for bench/run.sh's arithmetic
  slurm-wlm munge parallel bc
  # fuzzing (scripts/fuzz.sh): clang with libFuzzer's runtime
  clang-14 libclang-rt-14-dev
)

# The ground truth's OpenEXR ZIP chunks deflated about 3x faster than by libdeflate (Intel
# ISA-L's igzip; Debian builds it for amd64 only: elsewhere libdeflate does it)
if [ "$(dpkg --print-architecture)" = amd64 ]; then packages+=(libisal-dev); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "quatcam setup: all ${#packages[@]} packages already installed" >&2
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "quatcam setup: error: not root and no sudo; install: ${missing[*]}" >&2; exit 2; }
  sudo_cmd=(sudo)
fi

echo "quatcam setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
