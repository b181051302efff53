#!/usr/bin/env bash
# The contract of --rt's fast bus (docs/processes.md ("Message contract")): ARM_STATE and TORQUE_CMD at 1 kHz
# and the full-rate CONTROLLER_STATUS on the fast bus (port + 1000) only; the main bus, where the
# policy, trajectory and tools listen, gets every 10th ARM_STATE and CONTROLLER_STATUS_10HZ, and
# no TORQUE_CMD or full-rate status. Read back from lcm-logger files of both buses with log_info.
# Port 7836 (fast bus 8836). Skipped where SCHED_FIFO is not permitted (no fast bus then).
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
chrt -f 1 true 2>/dev/null || { echo "fast bus skipped: chrt -f not permitted"; exit 0; }
dir="$(mktemp -d)"
url="udpm://239.255.76.67:7836?ttl=0" fast="udpm://239.255.76.67:8836?ttl=0"
loggers=()
cleanup() { for p in "${loggers[@]}"; do kill -INT "$p" 2>/dev/null; done; wait 2>/dev/null; rm -rf "$dir"; }
trap cleanup EXIT
for b in main fast; do
  u=$url; [ $b = fast ] && u=$fast
  timeout 60 chrt -f 20 lcm-logger --lcm-url="$u&recv_buf_size=4194304" --quiet --force "$dir/$b.lcm" &
  loggers+=($!)
done
DAVIL_SKIP_SETUP=1 "$here/tools/launch/pick_place.sh" --rt --lcm-url "$url" --object crate --timeout 60 > "$dir/run" 2>&1
code=$?
sleep 0.3
for p in "${loggers[@]}"; do kill -INT "$p" 2>/dev/null; done
wait "${loggers[@]}" 2>/dev/null
grep -E "tracking error|placed|dropped" "$dir/run"
[ $code = 0 ] || { echo "pick_place exit $code"; tail -5 "$dir/run"; exit 1; }
"$bin/tools/log_info" --log "$dir/main.lcm" > "$dir/main.txt" && "$bin/tools/log_info" --log "$dir/fast.lcm" > "$dir/fast.txt" || exit 1
sed 's/^/main: /' "$dir/main.txt"; sed 's/^/fast: /' "$dir/fast.txt"
count() { awk -v c="$2" '$1 == c { print $2 }' "$1"; }
steps() { awk -v c="$2" '$1 == c { for (i = 1; i <= NF; ++i) if ($i == "step") print $(i + 1) }' "$1"; }
fail=0
main_states=$(count "$dir/main.txt" ARM_STATE) fast_states=$(count "$dir/fast.txt" ARM_STATE)
[ -n "$main_states" ] && [ -n "$fast_states" ] || { echo "ARM_STATE missing on a bus"; exit 1; }
# Every 10th state, so the main bus's ticks step by exactly 10 (a lost datagram would show as 20).
[ "$(steps "$dir/main.txt" ARM_STATE)" = "10..10" ] || { echo "main bus ARM_STATE does not step by 10"; fail=1; }
# 1 kHz on the fast bus: ~10x the main bus's count (within 2 %: the loggers may miss a few).
awk -v m="$main_states" -v f="$fast_states" 'BEGIN { r = f / (10 * m); exit !(r > 0.98 && r < 1.02) }' ||
  { echo "fast/main ARM_STATE ratio not 10"; fail=1; }
for c in TORQUE_CMD CONTROLLER_STATUS; do
  [ -z "$(count "$dir/main.txt" $c)" ] || { echo "$c on the main bus"; fail=1; }
  [ -n "$(count "$dir/fast.txt" $c)" ] || { echo "$c missing on the fast bus"; fail=1; }
done
[ -n "$(count "$dir/main.txt" CONTROLLER_STATUS_10HZ)" ] || { echo "CONTROLLER_STATUS_10HZ missing on the main bus"; fail=1; }
[ $fail = 0 ] && echo "fast bus ok: $fast_states states at 1 kHz on the fast bus, $main_states on the main bus"
