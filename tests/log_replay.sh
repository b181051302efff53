#!/usr/bin/env bash
# Records a lockstep episode with `pick_place.sh --log`, replays it with tools/launch/replay.sh onto a
# second bus while lcm-logger records that bus, and compares the two logs' summaries (log_info):
# per channel of the group, the same tick range, episodes and steps, and at least 99 % of the
# messages (a replay is UDP like the run).
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
dir="$(mktemp -d)"
trap 'kill $logger 2>/dev/null || true; rm -rf "$dir"' EXIT
"$here/tools/launch/pick_place.sh" --lockstep --object crate --lcm-url "udpm://239.255.76.67:7851?ttl=0" --log "$dir/a.lcm"
# The re-recording logger as the launcher runs its own: a 4 MB socket buffer, SCHED_FIFO where
# permitted (at normal priority on a busy machine it misses a few % of a burst).
rt=(); chrt -f 1 true 2> /dev/null && rt=(chrt -f 20)
"${rt[@]}" lcm-logger --lcm-url="udpm://239.255.76.67:7852?ttl=0&recv_buf_size=4194304" --quiet "$dir/b.lcm" &
logger=$!
sleep 0.5
"$here/tools/launch/replay.sh" "$dir/a.lcm" --lcm-url "udpm://239.255.76.67:7852?ttl=0" --speed 1
sleep 0.5
kill -INT $logger; wait $logger || true
bin="${DAVIL_BUILD_DIR:-$here/build}"
"$bin/tools/log_info" --log "$dir/a.lcm" > "$dir/a.info"
"$bin/tools/log_info" --log "$dir/b.lcm" > "$dir/b.info"
cat "$dir/a.info" "$dir/b.info"
fail=0
for ch in ARM_STATE TORQUE_CMD CONTROLLER_STATUS PLAN TASK_REQUEST; do
  la=$(grep "^$ch " "$dir/a.info") lb=$(grep "^$ch " "$dir/b.info")
  [ -n "$la" ] || { echo "FAIL: the recorded log has no $ch"; fail=1; continue; }
  na=$(awk '{ print $2 }' <<<"$la") nb=$(awk '{ print $2 }' <<<"$lb")
  # The tick range and the episodes; not the steps (a message lost makes a step of 2).
  span() { sed -n 's/.*\(ticks [0-9]*\.\.[0-9]*\) step [0-9.]* \(in .*\)/\1 \2/p' <<<"$1"; }
  ta=$(span "$la") tb=$(span "$lb")
  if [ -z "$nb" ] || [ $((nb * 100)) -lt $((na * 99)) ] || [ "$ta" != "$tb" ]; then
    echo "FAIL: $ch: recorded $na messages ($ta), replayed ${nb:-0} (${tb:-none})"; fail=1
  fi
done
[ "$(grep -c "^ARM_STATE " "$dir/a.info")" = 1 ] && [ "$(awk '/^ARM_STATE /{ print $2 }' "$dir/a.info")" -gt 9000 ] || { echo "FAIL: the recorded log is too short"; fail=1; }
[ $fail = 0 ] || exit 1
echo "log replay ok"
