#!/usr/bin/env bash
# Plays a log recorded with `tools/pick_place.sh --log FILE` (lcm-logger) back onto an LCM bus,
# e.g. to watch it with tools/lcm-spy.sh. Logs decode with the message contract they were
# recorded with (the type fingerprints must match this build's lcmtypes).
# Refuses to play onto a bus where a process group is alive (its controller would take the log's
# states for its own) unless --force.
# usage: tools/replay.sh FILE [--lcm-url URL] [--speed FACTOR] [--force]
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: tools/replay.sh FILE [--lcm-url URL] [--speed FACTOR]" >&2; exit 2; }
file="$1"; shift
[ -f "$file" ] || { echo "replay.sh: no log file '$file'" >&2; exit 2; }
url="udpm://239.255.76.67:7667?ttl=0" speed=1 force=0
while [ $# -gt 0 ]; do
  case "$1" in
    --lcm-url) url="$2"; shift 2 ;;
    --speed) speed="$2"; shift 2 ;;
    --force) force=1; shift ;;
    *) echo "replay.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
. "$(cd "$(dirname "$0")" && pwd)/lcm_url.sh"
require_local_url "$url" replay.sh
bin="${DAVIL_BUILD_DIR:-$(cd "$(dirname "$0")/.." && pwd)/build}"
if [ "$force" = 0 ]; then
  if ! alive=$("$bin/tools/bus_probe" --lcm-url "$url" --ms 600); then
    if [ -n "$alive" ]; then
      echo "replay.sh: a process group is alive on $url ($(echo $alive | tr '\n' ' ')): its processes would take the log for live traffic; use another --lcm-url, or --force" >&2
      exit 2
    fi
  fi
fi
exec lcm-logplayer --lcm-url="$url" --speed="$speed" "$file"
