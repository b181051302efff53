#!/usr/bin/env bash
# Records a lockstep episode with `pick_place.sh --log`, replays it with tools/replay.sh onto a
# second bus while lcm-logger records that bus, and checks the replay carried the messages.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
dir="$(mktemp -d)"
trap 'kill $logger 2>/dev/null || true; rm -rf "$dir"' EXIT
"$here/tools/pick_place.sh" --lockstep --object crate --lcm-url "udpm://239.255.76.67:7851?ttl=0" --log "$dir/a.lcm"
lcm-logger --lcm-url="udpm://239.255.76.67:7852?ttl=0" --quiet "$dir/b.lcm" &
logger=$!
sleep 0.5
"$here/tools/replay.sh" "$dir/a.lcm" --lcm-url "udpm://239.255.76.67:7852?ttl=0" --speed 2
sleep 0.5
kill -INT $logger; wait $logger || true
a=$(stat -c %s "$dir/a.lcm"); b=$(stat -c %s "$dir/b.lcm")
echo "recorded $a bytes, replayed and re-recorded $b bytes"
[ "$a" -gt 1000000 ] || { echo "log too small"; exit 1; }
[ "$b" -gt $((a * 9 / 10)) ] || { echo "replay lost messages"; exit 1; }
echo "log replay ok"
