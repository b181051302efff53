#!/usr/bin/env bash
# evaluate's scale-out and resume, on a small protocol (chair, 1 kg, 2 goals; 1 real goal: 24
# episodes, every method): one run on 2 threads; the same protocol as 2 shards run by GNU
# parallel, merged; and a run killed part way then resumed. All three CSVs hold the same
# episodes with the same results, every column but wall_s (measured time) - in protocol order.
# Also: another protocol is refused in that directory, a shard out of range is an error, and
# merging a file twice with a changed result is refused.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
p=(--objects chair --masses 1 --goals 2 --real-goals 1)
"$bin" "${p[@]}" --jobs 2 --out "$dir/one" > "$dir/one.log"
n=$(($(wc -l < "$dir/one/episodes.csv") - 1))
[ "$n" = 24 ] || { echo "one run: $n episodes, expected 24"; exit 1; }

parallel --halt now,fail=1 "$bin" "${p[@]}" --jobs 1 --out "$dir/sh" --shard {} ::: 1/2 2/2 > "$dir/sh.log"
"$bin" "${p[@]}" --out "$dir/sh" --merge "$dir/sh/shard-1-of-2.csv,$dir/sh/shard-2-of-2.csv" | tee "$dir/merge.log"
grep -q "merged: 24 episodes.*0 of the protocol's 24 missing" "$dir/merge.log"

# Killed after a few episodes (SIGKILL mid-run, perhaps mid-row), then resumed.
"$bin" "${p[@]}" --jobs 1 --out "$dir/re" > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$dir/re/episodes.csv" ] && [ "$(wc -l < "$dir/re/episodes.csv")" -ge 6 ] && break
  sleep 0.1
done
kill -9 $pid; wait $pid 2>/dev/null || true
before=$(($(wc -l < "$dir/re/episodes.csv") - 1))
[ "$before" -ge 5 ] && [ "$before" -lt 24 ] || { echo "killed run held $before episodes"; exit 1; }
"$bin" "${p[@]}" --jobs 2 --out "$dir/re" > "$dir/re.log" 2>&1
grep -q "already in" "$dir/re.log"
strip() { cut -d, -f1-21,23- "$1"; }  # wall_s is column 22
diff <(strip "$dir/one/episodes.csv") <(strip "$dir/sh/episodes.csv")
diff <(strip "$dir/one/episodes.csv") <(strip "$dir/re/episodes.csv")

# Misuse is refused, naming the problem.
if "$bin" --objects chair --masses 1 --goals 3 --real-goals 1 --out "$dir/one" > "$dir/err" 2>&1; then
  echo "another protocol was accepted into the same directory"; exit 1
fi
grep -q "holds a run of another protocol" "$dir/err"
if "$bin" "${p[@]}" --out "$dir/x" --shard 3/2 > "$dir/err" 2>&1; then echo "shard 3/2 accepted"; exit 1; fi
grep -q "is not I/N" "$dir/err"
sed '2s/,0\.0[0-9]*,/,0.5,/' "$dir/one/episodes.csv" > "$dir/changed.csv"
if "$bin" "${p[@]}" --out "$dir/m2" --merge "$dir/one/episodes.csv,$dir/changed.csv" > "$dir/err" 2>&1; then
  echo "conflicting duplicates merged"; exit 1
fi
grep -q "appears twice with different results" "$dir/err"
echo "evaluate shards ok: 1 run == 2 shards merged == killed + resumed (24 episodes)"
