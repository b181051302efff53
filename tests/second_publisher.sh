#!/usr/bin/env bash
# Two live publishers of one run's ARM_STATE (a second sim_server started with the group's run
# id, as a duplicated driver or a replay of this run's own log would be): the controller reports
# it on HEALTH, the episode tool stops, and the launcher stops the group saying so (exit 5), no
# process left behind. Port 7834.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
dir="$(mktemp -d)"
url="udpm://239.255.76.67:7834?ttl=0"
cleanup() { kill $dup 2>/dev/null; wait 2>/dev/null; rm -rf "$dir"; }
dup=""
trap cleanup EXIT
DAVIL_SKIP_SETUP=1 "$here/tools/launch/pick_place.sh" --lcm-url "$url" --object crate --timeout 60 > "$dir/log" 2>&1 &
launcher=$!
for _ in $(seq 100); do grep -q "pick_place.sh: run id" "$dir/log" && break; sleep 0.1; done
run_id=$(sed -n 's/^pick_place.sh: run id \([0-9a-f]*\) .*/\1/p' "$dir/log")
[ -n "$run_id" ] || { echo "no run id printed"; cat "$dir/log"; exit 1; }
sleep 3
"$bin/sim_server/sim_server" --run-id "$run_id" --lcm-url "$url" --object crate --duration 30 > "$dir/dup" 2>&1 &
dup=$!
# From the moment the duplicate is up (it prints its run id once its scene is loaded, just
# before its first state) to the launcher's exit.
for _ in $(seq 200); do grep -q "run id" "$dir/dup" && break; sleep 0.01; done
start=$(date +%s%N)
wait $launcher; code=$?
took=$(( ($(date +%s%N) - start) / 1000000 ))
kill $dup 2>/dev/null
grep -E "second ARM_STATE publisher|stopped the group" "$dir/log"
[ $code = 5 ] || { echo "launcher exit $code, expected 5"; tail -5 "$dir/log"; exit 1; }
[ $took -le 1000 ] || { echo "took ${took} ms to stop, more than 1 s"; exit 1; }
grep -q "pick_place.sh: stopped the group: another process publishes this run's ARM_STATE" "$dir/log" || exit 1
sleep 0.5
left=$(pgrep -f "239.255.76.67:7834" || true)
[ -z "$left" ] || { echo "processes left: $left"; exit 1; }
echo "second publisher ok: group stopped ${took} ms after the duplicate came up (exit 5)"
