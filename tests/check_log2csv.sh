#!/usr/bin/env bash
# log2csv on a live run: a lockstep pick-and-place over LCM recorded with lcm-logger, turned into
# the trace CSV, equals the in-process trace of the same episode (run_episodes --trace) at every
# tick the log holds - stage, K, all 14 torques, object error - and ends where it ends. lcm-logger
# may miss a few messages of a lockstep flood (UDP); at least 90 % of the ticks must be there.
# Then plot_trace.py draws the K and torque figures from it.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
url="udpm://239.255.76.67:7827?ttl=0"
DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$build" "$here/tools/launch/pick_place.sh" --lockstep --object chair --mass 2.5 --seed 3 \
  --lcm-url "$url" --log "$dir/run.lcm" --timeout 150 > "$dir/run.out" 2>&1 || { cat "$dir/run.out"; exit 1; }
"$build/tools/log2csv" --log "$dir/run.lcm" --out "$dir/live.csv"
"$build/tools/run_episodes" --object chair --mass 2.5 --seed 3 --trace "$dir/inproc.csv" > /dev/null
/usr/bin/python3 - "$dir/live.csv" "$dir/inproc.csv" <<'PY'
import csv, sys
live = list(csv.DictReader(open(sys.argv[1])))
ref = {r["tick"]: r for r in csv.DictReader(open(sys.argv[2]))}
assert live and all(r["object"] == "chair" and r["mass"] == "2.5" and r["seed"] == "3" for r in live), live[:1]
missing = [r["tick"] for r in live if r["tick"] not in ref]
assert not missing, "log ticks the in-process episode does not have: %s" % missing[:5]
for r in live:
    assert r == ref[r["tick"]], (r, ref[r["tick"]])
assert len(live) >= 0.9 * len(ref), (len(live), len(ref))
assert any(float(r["k_x"]) > 0 for r in live) and max(float(r["object_error"]) for r in live) > 0
print("log2csv ok: %d of %d ticks, identical to the in-process trace" % (len(live), len(ref)))
PY
/usr/bin/python3 "$here/tools/analysis/plot_trace.py" "$dir/live.csv" --object chair --k-mass 2.5 --torque-masses 2.5 --out "$dir/fig" > /dev/null
test -s "$dir/fig/k_chair_2.5kg.png" && test -s "$dir/fig/torque_chair.png"
