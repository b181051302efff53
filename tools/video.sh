#!/usr/bin/env bash
# A short video of Ours carrying each object at 5 kg (docs/evaluation.md): every object's
# episode on the first evaluation goal (seed 20001), the stiffness from its trained policy
# (policies/ideal/ours_<object>.bin), rendered off screen at 25 frames per simulated second and
# joined with ffmpeg (installed if missing) into one H.264 file.
#   tools/video.sh [--out docs/video/ours_5kg.mp4] [--seed 20001] [--mass 5] [--objects "chair ..."]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${DAVIL_BUILD_DIR:-$here/build}"
out="$here/docs/video/ours_5kg.mp4" seed=20001 mass=5 objects="chair monitor laptop stockpot stool crate"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --mass) mass="$2"; shift 2 ;;
    --objects) objects="$2"; shift 2 ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "video.sh: unknown flag '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if ! command -v ffmpeg > /dev/null; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends ffmpeg
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$(dirname "$out")"
: > "$tmp/list.txt"
for o in $objects; do
  mkdir -p "$tmp/$o"
  "$here/tools/render.sh" --object "$o" --mass "$mass" --seed "$seed" --every 40 --width 640 --height 480 \
    --policy "$here/policies/ideal/ours_$o.bin" --out "$tmp/$o" | tail -n 1 | sed "s|^|$o: |"
  ffmpeg -loglevel error -y -framerate 25 -pattern_type glob -i "$tmp/$o/*.png" -c:v libx264 -pix_fmt yuv420p \
    -crf 28 "$tmp/$o.mp4"
  echo "file '$tmp/$o.mp4'" >> "$tmp/list.txt"
done
ffmpeg -loglevel error -y -f concat -safe 0 -i "$tmp/list.txt" -c copy "$out"
echo "video: $out ($(du -h "$out" | cut -f1))"
