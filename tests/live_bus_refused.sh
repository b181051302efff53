#!/usr/bin/env bash
# A second group on a live bus: with a sim_server alive on the URL, pick_place.sh and replay.sh
# refuse (exit 2), naming what they heard; replay.sh --force would play.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
url="udpm://239.255.76.67:7826?ttl=0"
"$bin/sim_server/sim_server" --lcm-url "$url" --duration 8 > /dev/null 2>&1 &
sim=$!
trap 'kill $sim 2>/dev/null; wait 2>/dev/null' EXIT
sleep 1.5
DAVIL_SKIP_SETUP=1 "$here/tools/launch/pick_place.sh" --lcm-url "$url" 2>&1; echo "pick_place exit $?"
"$here/tools/launch/replay.sh" "$here/README.md" --lcm-url "$url" 2>&1; echo "replay exit $?"
