#!/usr/bin/env bash
# Gravity-compensation check over LCM: sim_server in real time and the controller in hold mode;
# both arms are held at their start posture for 5 s and the joint drift is printed.
# usage: tools/launch/hold.sh [--lcm-url URL] [--object NAME] [--mass KG]
. "$(cd "$(dirname "$0")" && pwd)/signals.sh" "$0" "$@"  # Ctrl-C and kill -INT reach us also when started with &
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
url="udpm://239.255.76.67:7667?ttl=0" object=chair mass=1
while [ $# -gt 0 ]; do
  case "$1" in
    --lcm-url) url="$2"; shift 2 ;;
    --object) object="$2"; shift 2 ;;
    --mass) mass="$2"; shift 2 ;;
    *) echo "hold.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
. "$here/tools/launch/lcm_url.sh"
require_local_url "$url" hold.sh
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT INT TERM
"$bin/sim_server/sim_server" --lcm-url "$url" --object "$object" --mass "$mass" --duration 6 &
pids+=($!)
"$bin/controller/controller" --lcm-url "$url" --mode hold --duration 5 --state-timeout-ms 5000
