#!/usr/bin/env bash
# pick_place.sh --limit-rows braking in lockstep equals the in-process episode with the same rows
# (run_episodes --limit-rows braking): the same tracking error and every torque (the digest). And
# the choice reached the controller: the paper's rows give other torques on this stiff 5 kg crate
# carry (their commands break the torque rate limit the braking rows hold; on seed 30001 they no
# longer do since the pick's lift-off, so this is 30002). Port 7872.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
args=(--object crate --mass 5 --seed 30002 --k 100000,100000,100000,10000,10000,10000)
DAVIL_BUILD_DIR="$build" timeout 120 "$here/tools/launch/pick_place.sh" --lockstep --limit-rows braking "${args[@]}" \
  --lcm-url "udpm://239.255.76.67:7872?ttl=0" > "$dir/lcm.out" 2>&1
live=$(sed -n 's/^tracking error: //p' "$dir/lcm.out")
[ -n "$live" ] || { echo "no tracking error over LCM"; tail -20 "$dir/lcm.out"; exit 1; }
digest() { sed -n 's/.*torque digest \([0-9a-f]*\).*/\1/p' "$1" | head -1; }
"$build/tools/run_episodes" --limit-rows braking "${args[@]}" --csv "$dir/in.csv" > "$dir/in.out" || exit 1
"$build/tools/run_episodes" --limit-rows paper "${args[@]}" > "$dir/paper.out" || exit 1
inproc=$(awk -F, 'NR == 2 { print $12 }' "$dir/in.csv")
# The episode prints 6 decimals of the double, the CSV 7: equal within the two roundings (the
# torque digest below is the bit-for-bit check). Re-rounding the CSV's to 6 could differ by one.
same() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(d <= 5.5e-7 && d >= -5.5e-7) }'; }
echo "braking over LCM $live (torque digest $(digest "$dir/lcm.out")), braking in-process $inproc ($(digest "$dir/in.out")), paper in-process ($(digest "$dir/paper.out"))"
same "$live" "$inproc" || { echo "lockstep run differs from the in-process one"; exit 1; }
[ -n "$(digest "$dir/lcm.out")" ] && [ "$(digest "$dir/lcm.out")" = "$(digest "$dir/in.out")" ] || { echo "the torques differ from the in-process run"; exit 1; }
[ "$(digest "$dir/in.out")" != "$(digest "$dir/paper.out")" ] || { echo "the braking rows made no difference: did the flag reach the controller?"; exit 1; }
echo "pick_place braking ok"
