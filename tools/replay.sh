#!/usr/bin/env bash
# Plays a log recorded with `tools/pick_place.sh --log FILE` (lcm-logger) back onto an LCM bus,
# e.g. to watch it with tools/lcm-spy.sh. Logs decode with the message contract they were
# recorded with (the type fingerprints must match this build's lcmtypes).
# usage: tools/replay.sh FILE [--lcm-url URL] [--speed FACTOR]
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: tools/replay.sh FILE [--lcm-url URL] [--speed FACTOR]" >&2; exit 2; }
file="$1"; shift
[ -f "$file" ] || { echo "replay.sh: no log file '$file'" >&2; exit 2; }
url="udpm://239.255.76.67:7667?ttl=0" speed=1
while [ $# -gt 0 ]; do
  case "$1" in
    --lcm-url) url="$2"; shift 2 ;;
    --speed) speed="$2"; shift 2 ;;
    *) echo "replay.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
. "$(cd "$(dirname "$0")" && pwd)/lcm_url.sh"
require_local_url "$url" replay.sh
exec lcm-logplayer --lcm-url="$url" --speed="$speed" "$file"
