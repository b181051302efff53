#!/usr/bin/env bash
# Fuzz over LCM in real time: the crate at 5 kg, once alone and once under a flood of more than
# 10,000 hostile messages a second on every channel (build/tools/bus_fuzz: random bytes,
# truncated, NaN/Inf/huge/negative values, wrong sizes, foreign and missing run ids, far ticks;
# the group's own run id only on invalid messages). No process may die (the launcher would exit
# 4), the object must be placed, the tracking error within 10 % of the run without the flood,
# and the rejections counted. Port 7835.
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${DAVIL_BUILD_DIR:-$here/build}"
dir="$(mktemp -d)"
fuzz=""
trap 'kill $fuzz 2>/dev/null; wait 2>/dev/null; [ -n "${KEEP:-}" ] && cp -r "$dir" /tmp/fuzzkeep; rm -rf "$dir"' EXIT
url="udpm://239.255.76.67:7835?ttl=0"
export DAVIL_SKIP_SETUP=1
args=(--lcm-url "$url" --object crate --mass 5 --seed 2 --timeout 90)
"$here/tools/pick_place.sh" "${args[@]}" > "$dir/calm" 2>&1 || { echo "baseline failed"; tail "$dir/calm"; exit 1; }
"$here/tools/pick_place.sh" "${args[@]}" > "$dir/flood" 2>&1 &
launcher=$!
for _ in $(seq 100); do grep -q "pick_place.sh: run id" "$dir/flood" && break; sleep 0.1; done
run_id=$(sed -n 's/^pick_place.sh: run id \([0-9a-f]*\) .*/\1/p' "$dir/flood")
"$bin/tools/bus_fuzz" --lcm-url "$url" --run-id "$run_id" --rate 12000 --duration 20 > "$dir/fuzz" 2>&1 &
fuzz=$!
wait $launcher; code=$?
kill $fuzz 2>/dev/null; wait $fuzz 2>/dev/null
cat "$dir/fuzz"
e0=$(sed -n 's/^tracking error: //p' "$dir/calm")
e1=$(sed -n 's/^tracking error: //p' "$dir/flood")
grep -E "^object|ignored|commands rejected" "$dir/calm" "$dir/flood" | sed "s|$dir/||"
[ $code = 0 ] || { echo "flooded run: launcher exit $code"; tail -5 "$dir/flood"; exit 1; }
grep -q "placed," "$dir/flood" || { echo "not placed under the flood"; exit 1; }
grep -q "ignored [0-9]\{4,\} messages of other runs" "$dir/flood" || { echo "foreign messages not counted"; exit 1; }
awk -v a="$e0" -v b="$e1" 'BEGIN { d = (b - a) / a; printf "tracking error %.6f alone, %.6f under the flood (%+.1f %%)\n", a, b, 100 * d; exit (d > 0.1 || d < -0.1) }' || exit 1
echo "fuzz flood ok"
