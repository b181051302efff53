#!/usr/bin/env bash
# Frames of an in-process episode as PNG files (off-screen OpenGL; starts a virtual X server
# with xvfb-run when there is no display).
# usage: tools/render.sh [render_episode flags: --object --mass --seed --law --ticks --out ...]
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}/tools/render_episode"
if [ -n "${DISPLAY:-}" ]; then exec "$bin" "$@"; fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$bin" "$@"
