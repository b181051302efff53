#!/usr/bin/env bash
# Two groups on one URL with the launcher's live-bus check bypassed (DAVIL_ALLOW_SHARED_BUS=1):
# the chair at 1 kg and the crate at 5 kg, in real time, side by side. Each group's processes
# carry their own run id and reject the other's messages, so each episode reports its own
# object, is placed, and says how many of the other group's messages it ignored.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
url="udpm://239.255.76.67:7833?ttl=0"
export DAVIL_SKIP_SETUP=1 DAVIL_ALLOW_SHARED_BUS=1
"$here/tools/launch/pick_place.sh" --lcm-url "$url" --object chair --mass 1 --timeout 90 > "$dir/a" 2>&1 &
a=$!
sleep 0.3
"$here/tools/launch/pick_place.sh" --lcm-url "$url" --object crate --mass 5 --seed 2 --timeout 90 > "$dir/b" 2>&1 &
b=$!
wait $a; ra=$?
wait $b; rb=$?
echo "== chair group (exit $ra)"; grep -E "tracking error|object|ignored|run id" "$dir/a"
echo "== crate group (exit $rb)"; grep -E "tracking error|object|ignored|run id" "$dir/b"
[ $ra = 0 ] && [ $rb = 0 ] || exit 1
grep -q "object chair 1.0 kg, seed 1: placed" "$dir/a" && grep -q "object crate 5.0 kg, seed 2: placed" "$dir/b" || exit 1
grep -q "ignored [1-9][0-9]* messages of other runs" "$dir/a" && grep -q "ignored [1-9][0-9]* messages of other runs" "$dir/b" || exit 1
echo "two groups ok: each placed its own object"
