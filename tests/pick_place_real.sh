#!/usr/bin/env bash
# pick_place.sh --condition real in lockstep with a real-condition policy equals the in-process
# episode (run_episodes --condition real): the sim's friction, noise and delay are the same
# over LCM as in one process: the same tracking error and every torque (the digest). A seed no
# other test uses; port 7866.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
args=(--policy "$here/policies/real/ours_stool.bin" --object stool --mass 5 --seed 31337)
DAVIL_BUILD_DIR="$build" timeout 120 "$here/tools/launch/pick_place.sh" --lockstep --condition real "${args[@]}" \
  --lcm-url "udpm://239.255.76.67:7866?ttl=0" > "$dir/lcm.out" 2>&1
live=$(sed -n 's/^tracking error: //p' "$dir/lcm.out")
[ -n "$live" ] || { echo "no tracking error over LCM"; tail -20 "$dir/lcm.out"; exit 1; }
"$build/tools/run_episodes" --condition real "${args[@]}" --csv "$dir/in.csv" > "$dir/in.out" || exit 1
inproc=$(awk -F, 'NR == 2 { print $12 }' "$dir/in.csv")
# The episode prints 6 decimals of the double, the CSV 7: equal within the two roundings (the
# torque digest below is the bit-for-bit check). Re-rounding the CSV's to 6 could differ by one.
same() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(d <= 5.5e-7 && d >= -5.5e-7) }'; }
live_digest=$(sed -n 's/.*torque digest \([0-9a-f]*\).*/\1/p' "$dir/lcm.out" | head -1)
in_digest=$(sed -n 's/.*torque digest \([0-9a-f]*\).*/\1/p' "$dir/in.out" | head -1)
# The ideal condition would differ: the test must see the condition reach the sim.
"$build/tools/run_episodes" --condition ideal "${args[@]}" --csv "$dir/ideal.csv" > /dev/null || exit 1
ideal=$(awk -F, 'NR == 2 { print $12 }' "$dir/ideal.csv")
echo "real over LCM $live (torque digest $live_digest), real in-process $inproc ($in_digest), ideal in-process $ideal"
same "$live" "$inproc" || { echo "lockstep real run differs from the in-process one"; exit 1; }
[ -n "$live_digest" ] && [ "$live_digest" = "$in_digest" ] || { echo "the torques differ from the in-process run"; exit 1; }
! same "$live" "$ideal" || { echo "the real condition did not reach the sim"; exit 1; }
echo "pick_place real ok"
