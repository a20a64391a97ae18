#!/usr/bin/env bash
# Regenerates the README's figure thumbnails (assets/readme/figures/*.png, 480 px wide) from the
# goldens of the figures (golden_images/figures/*.png). Run after refreshing those goldens:
#   scripts/figure_thumbnails.sh
# Needs ffmpeg (Debian package ffmpeg). Each thumbnail stays well under 100 KB.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out="$root/assets/readme/figures"
mkdir -p "$out"
for golden in "$root"/golden_images/figures/*.png; do
  name=$(basename "$golden")
  # Area averaging (a box filter), 480 px wide, height in proportion.
  ffmpeg -loglevel error -y -i "$golden" -vf "scale=480:-2:flags=area" -pix_fmt rgb24 "$out/$name.tmp.png"
  mv "$out/$name.tmp.png" "$out/$name"
  echo "$out/$name ($(stat -c %s "$out/$name") bytes)"
done
