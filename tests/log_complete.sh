#!/usr/bin/env bash
# A recorded log loses nothing, also with both cores busy: pick_place.sh --log stops the
# publishers first and the logger only once its file stops growing (lcm-logger 1.3.1 drops what
# it has queued when signalled). In real time and in lockstep, the log's TORQUE_CMD must reach
# the episode's end: past the last decimated status (the done stage, ~tick 9700). Port 7871.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
dir="$(mktemp -d)"
load=()
trap 'kill "${load[@]}" 2>/dev/null; wait 2>/dev/null; rm -rf "$dir"' EXIT
for _ in 1 2; do (while :; do :; done) & load+=($!); done
export DAVIL_SKIP_SETUP=1
fail=0
for mode in realtime lockstep; do
  extra=()
  [ $mode = lockstep ] && extra=(--lockstep)
  "$here/tools/launch/pick_place.sh" --lcm-url "udpm://239.255.76.67:7871?ttl=0" --object crate --mass 5 "${extra[@]}" \
    --log "$dir/$mode.log" --timeout 120 > "$dir/$mode.out" 2>&1 || { echo "$mode: launcher failed"; tail -5 "$dir/$mode.out"; fail=1; continue; }
  "$bin/tools/log_info" --log "$dir/$mode.log" > "$dir/$mode.info"
  cmd=$(awk '$1 == "TORQUE_CMD" { for (i = 1; i <= NF; ++i) if ($i == "ticks") { split($(i + 1), r, "\\.\\."); print r[2] } }' "$dir/$mode.info")
  status=$(awk '$1 == "CONTROLLER_STATUS_10HZ" { for (i = 1; i <= NF; ++i) if ($i == "ticks") { split($(i + 1), r, "\\.\\."); print r[2] } }' "$dir/$mode.info")
  echo "$mode: last TORQUE_CMD tick ${cmd:-none}, last 10 Hz status tick ${status:-none}"
  if [ -z "$cmd" ] || [ -z "$status" ] || [ "$cmd" -lt "$status" ] || [ "$status" -lt 9600 ]; then
    echo "$mode: the log misses the episode's end"; cat "$dir/$mode.info"; fail=1
  fi
done
[ $fail = 0 ] && echo "log complete ok"
exit $fail
