#!/usr/bin/env bash
# Fuzz over LCM: a 5 kg carry, once alone and once under a flood of more than 10,000 hostile
# messages a second on every channel for the whole carry (build/tools/bus_fuzz): synthetic ones
# (random bytes, truncated, NaN/Inf/huge/negative values, wrong sizes, foreign and missing run
# ids, far ticks) mixed with mutations of the group's own packets captured in its first second
# (byte-identical replays, bytes flipped after the fingerprint - length fields included -,
# truncations, appends).
#   fuzz_flood.sh OBJECT PORT            real time, the object's policy served (as in the demo):
#                                        no process dies (the launcher would exit 4), the object
#                                        is placed, tracking within 10 % of the calm run; the
#                                        flood's rate and duration and the sim's rejected
#                                        commands are asserted.
#   fuzz_flood.sh --replay OBJECT PORT   lockstep, replays only: the episode is bit-identical to
#                                        the calm one (torque digest and tracking error).
#   fuzz_flood.sh --lockstep OBJECT PORT lockstep with the object's policy, every kind above:
#                                        bit-identical too (no corrupted copy changes what the
#                                        lockstep group computes).
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
replay="" lockstep_kinds="replay"
[ "${1:-}" = "--replay" ] && { replay=1; shift; }
lockstep_policy=""
[ "${1:-}" = "--lockstep" ] && { replay=1; lockstep_kinds="synthetic,replay,flip,truncate,append" lockstep_policy=1; shift; }
object="${1:-crate}"
port="${2:-7835}"
dir="$(mktemp -d)"
fuzz=""
trap 'kill $fuzz 2>/dev/null; wait 2>/dev/null; [ -n "${KEEP:-}" ] && cp -r "$dir" /tmp/fuzzkeep; rm -rf "$dir"' EXIT
url="udpm://239.255.76.67:$port?ttl=0"
export DAVIL_SKIP_SETUP=1
args=(--lcm-url "$url" --object "$object" --mass 5 --seed 2 --timeout 120)
kinds="synthetic,replay,flip,truncate,append" capture=1 min_secs=8
# A lockstep episode runs faster than real time (about 4 s here): a shorter capture and flood.
if [ -n "$replay" ]; then args+=(--lockstep); kinds="$lockstep_kinds" capture=0.3 min_secs=2; fi
# Real time and --lockstep: with the object's policy, as the demo runs, so STIFFNESS is on the bus
# (in lockstep the controller waits for it). --replay: without (the fixed K).
[ -z "$replay" ] || [ -n "$lockstep_policy" ] && args+=(--policy "$here/policies/ideal/ours_$object.bin")
"$here/tools/launch/pick_place.sh" "${args[@]}" > "$dir/calm" 2>&1 || { echo "baseline failed"; tail "$dir/calm"; exit 1; }
"$here/tools/launch/pick_place.sh" "${args[@]}" > "$dir/flood" 2>&1 &
launcher=$!
for _ in $(seq 100); do grep -q "pick_place.sh: run id" "$dir/flood" && break; sleep 0.1; done
run_id=$(sed -n 's/^pick_place.sh: run id \([0-9a-f]*\) .*/\1/p' "$dir/flood")
# The flood starts after a second of capture, when the group is up, and lasts past the episode.
"$bin/tools/bus_fuzz" --lcm-url "$url" --run-id "$run_id" --kinds "$kinds" --capture "$capture" --rate 12000 --duration 120 > "$dir/fuzz" 2>&1 &
fuzz=$!
wait $launcher; code=$?
kill $fuzz 2>/dev/null; wait $fuzz 2>/dev/null
cat "$dir/fuzz"
grep -E "^object|ignored|commands rejected" "$dir/calm" "$dir/flood" | sed "s|$dir/||"
[ $code = 0 ] || { echo "flooded run: launcher exit $code"; tail -5 "$dir/flood"; exit 1; }
grep -q "placed," "$dir/flood" || { echo "not placed under the flood"; exit 1; }
# The flood itself: at least 10,000 messages a second, for at least the carry (in real time 8 s
# of the 9.7 s episode remain after the capture).
read -r sent secs rate < <(sed -n 's/^bus_fuzz: \([0-9]*\) messages in \([0-9.]*\) s (\([0-9]*\)\/s).*/\1 \2 \3/p' "$dir/fuzz")
[ -n "${rate:-}" ] || { echo "bus_fuzz printed no rate"; exit 1; }
awk -v r="$rate" -v s="$secs" -v m="$min_secs" 'BEGIN { exit !(r >= 10000 && s >= m) }' || { echo "flood too weak: $rate/s for $secs s"; exit 1; }
grep -q "replay [0-9]\{4,\}" "$dir/fuzz" || { echo "no replays sent"; exit 1; }
e0=$(sed -n 's/^tracking error: //p' "$dir/calm")
e1=$(sed -n 's/^tracking error: //p' "$dir/flood")
if [ -n "$replay" ]; then
  d0=$(grep -o "torque digest [0-9a-f]*" "$dir/calm")
  d1=$(grep -o "torque digest [0-9a-f]*" "$dir/flood")
  echo "calm: $e0 $d0; under $sent messages ($kinds): $e1 $d1"
  [ "$e0" = "$e1" ] && [ "$d0" = "$d1" ] || { echo "the replays changed the lockstep episode"; exit 1; }
  echo "fuzz replay ok"
  exit 0
fi
grep -q "ignored [0-9]\{4,\} messages of other runs" "$dir/flood" || { echo "foreign messages not counted"; exit 1; }
rejected=$(sed -n 's/.* \([0-9]*\) commands rejected;.*/\1/p' "$dir/flood" | tail -1)
[ "${rejected:-0}" -ge 100 ] || { echo "the sim rejected only ${rejected:-0} commands"; exit 1; }
awk -v a="$e0" -v b="$e1" 'BEGIN { d = (b - a) / a; printf "tracking error %.6f alone, %.6f under the flood (%+.1f %%)\n", a, b, 100 * d; exit (d > 0.1 || d < -0.1) }' || exit 1
echo "sim rejected $rejected commands; flood $rate/s for $secs s"
echo "fuzz flood ok"
