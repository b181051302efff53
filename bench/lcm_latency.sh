#!/usr/bin/env bash
# State->command latency over LCM in real-time mode: the full process group runs a 9.7 s
# pick-and-place at 1 kHz; sim_server reports, at exit, how long after publishing each state
# the command answering it arrived (p50, p99, p99.9, max) and how many ticks were late.
# usage: bench/lcm_latency.sh [pick_place.sh flags]
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/tools/launch/pick_place.sh" --object crate --lcm-url "udpm://239.255.76.67:7861?ttl=0" "$@" 2>&1 |
  grep -E "tracking error|state->command latency"
