#!/usr/bin/env bash
# Plays a log recorded with `tools/launch/pick_place.sh --log FILE` (lcm-logger) back onto an LCM bus,
# e.g. to watch it with tools/launch/lcm-spy.sh. Logs decode with the message contract they were
# recorded with (the type fingerprints must match this build's lcmtypes).
# Refuses to play onto a bus where a process group is alive (its controller would take the log's
# states for its own) unless --force.
# --check: the controller regression check instead - the log's PLAN, STIFFNESS and ARM_STATE are
# fed to a fresh controller (build/controller/controller with --controller FLAGS, e.g. "--mode
# ic", and --await-stiffness set from the log's decisions) on a private bus, and every torque it
# sends is compared with the logged one (build/tools/replay_check): exit 0 when all are
# bit-identical (a lockstep log through an unchanged controller), 1 with the first differing tick.
# usage: tools/launch/replay.sh FILE [--lcm-url URL] [--speed FACTOR] [--force]
#        tools/launch/replay.sh FILE --check [--controller "FLAGS"]
. "$(cd "$(dirname "$0")" && pwd)/signals.sh" "$0" "$@"  # Ctrl-C and kill -INT reach us also when started with &
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
[ $# -ge 1 ] || { echo "usage: tools/launch/replay.sh FILE [--lcm-url URL] [--speed FACTOR] | FILE --check [--controller FLAGS]" >&2; exit 2; }
file="$1"; shift
[ -f "$file" ] || { echo "replay.sh: no log file '$file'" >&2; exit 2; }
url="udpm://239.255.76.67:7667?ttl=0" speed=1 force=0 check=0 ctl_flags=""
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=1; shift ;;
    --controller) ctl_flags="$2"; shift 2 ;;
    --lcm-url) url="$2"; shift 2 ;;
    --speed) speed="$2"; shift 2 ;;
    --force) force=1; shift ;;
    *) echo "replay.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
. "$(cd "$(dirname "$0")" && pwd)/lcm_url.sh"
require_local_url "$url" replay.sh
bin="${DAVIL_BUILD_DIR:-$(cd "$(dirname "$0")/../.." && pwd)/build}"
if [ "$check" = 1 ]; then
  # A private bus: a port no group is on (HEALTH not heard), TTL 0.
  for _ in 1 2 3 4 5 6 7 8; do
    priv="udpm://239.255.76.67:$((20000 + RANDOM % 10000))?ttl=0"
    "$bin/tools/bus_probe" --lcm-url "$priv" --ms 300 > /dev/null && break
  done
  period=$("$bin/tools/replay_check" --log "$file" --print-await)
  # shellcheck disable=SC2086
  "$bin/controller/controller" --lcm-url "$priv" --await-stiffness "$period" $ctl_flags > /dev/null 2>&1 &
  ctl=$!
  trap 'kill $ctl 2>/dev/null; wait $ctl 2>/dev/null' EXIT
  sleep 0.5
  kill -0 $ctl 2>/dev/null || { echo "replay.sh: the controller did not start (flags: --await-stiffness $period $ctl_flags)" >&2; exit 2; }
  rc=0
  "$bin/tools/replay_check" --log "$file" --lcm-url "$priv" || rc=$?
  exit $rc
fi
if [ "$force" = 0 ]; then
  if ! alive=$("$bin/tools/bus_probe" --lcm-url "$url" --ms 600); then
    if [ -n "$alive" ]; then
      echo "replay.sh: a process group is alive on $url ($(echo $alive | tr '\n' ' ')): its processes would take the log for live traffic; use another --lcm-url, or --force" >&2
      exit 2
    fi
  fi
fi
exec lcm-logplayer --lcm-url="$url" --speed="$speed" "$file"
