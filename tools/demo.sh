#!/usr/bin/env bash
# Main demo: the chair (1 kg) picked and placed by both arms over LCM - sim_server, trajectory
# and the QP variable impedance controller as separate processes at 1 kHz in real time, the
# stiffness chosen by the trained chair policy (policy_server, policies/ideal/ours_chair.bin) -
# and its object tracking error printed. Sets up and builds first.
# usage: tools/demo.sh [pick_place.sh flags, e.g. --view (the viewer in a window), --lockstep,
#                      --object crate, --mass 5, --log FILE]
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
[ -n "${DAVIL_SKIP_SETUP:-}" ] || "$here/tools/setup.sh" > /dev/null
exec "$here/tools/launch/pick_place.sh" --object chair --mass 1 --policy "$here/policies/ideal/ours_chair.bin" "$@"
