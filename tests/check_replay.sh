#!/usr/bin/env bash
# replay.sh --check, the controller regression check: a lockstep log (crate 5 kg over LCM, port
# 7832, the chair policy choosing K, which moves during the episode: checked in the log) replayed
# through a fresh controller gives every torque bit for bit (at least 9,000); through a controller
# with another law (IC) the first differing tick is reported and the exit code is 1. A log that
# misses states (exit 3: inconclusive) is a CTest skip, not a pass.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
export DAVIL_BUILD_DIR="$build" DAVIL_SKIP_SETUP=1
"$here/tools/launch/pick_place.sh" --lockstep --object crate --mass 5 --seed 4 --lcm-url "udpm://239.255.76.67:7832?ttl=0" \
  --policy "$here/policies/ideal/ours_chair.bin" --log "$dir/run.lcm" --timeout 150 > "$dir/run.out" 2>&1 || { cat "$dir/run.out"; exit 1; }
# K must move, or a controller that ignored STIFFNESS would pass too.
kinds=$(python3 - "$dir/run.lcm" "$here/tools" <<'PY'
import struct, sys
sys.path.insert(0, sys.argv[2])
import lcm_log
seen = set()
for _, ch, data in lcm_log.events(sys.argv[1]):
    if ch == "STIFFNESS":
        seen.add(struct.unpack(">12d", data[8 + 40:8 + 40 + 96]))
print(len(seen))
PY
)
echo "distinct K in the log's STIFFNESS: $kinds"
[ "$kinds" -ge 3 ] || { echo "the policy's K did not move: the check would not see STIFFNESS handling"; exit 1; }
rc=0
"$here/tools/launch/replay.sh" "$dir/run.lcm" --check > "$dir/same.out" 2>&1 || rc=$?
cat "$dir/same.out"
n=$(sed -n 's/.* \([0-9]*\) logged torque commands compared, \([0-9]*\) bit-identical.*/\1 \2/p' "$dir/same.out")
read -r compared identical <<<"$n"
if [ $rc = 3 ]; then
  # Where chrt is not permitted lcm-logger may miss a state; identical up to it is all a log
  # with a hole can show: inconclusive, so a skip.
  echo "skipped: the log misses states (identical up to the first one): inconclusive"
  exit 3
elif [ $rc = 0 ]; then
  [ "$compared" -ge 9000 ] && [ "$compared" = "$identical" ] || { echo "compared $compared, identical $identical"; exit 1; }
else
  echo "an unchanged controller was reported different (exit $rc)"; exit 1
fi
rc=0
"$here/tools/launch/replay.sh" "$dir/run.lcm" --check --controller "--mode ic" > "$dir/diff.out" 2>&1 || rc=$?
cat "$dir/diff.out"
[ "$rc" = 1 ] || { echo "a different controller was not reported (exit $rc)"; exit 1; }
grep -q "first difference at state tick" "$dir/diff.out"
echo "replay check ok: $compared torques identical; a changed controller is caught"
