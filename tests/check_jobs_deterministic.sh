#!/usr/bin/env bash
# run_episodes --jobs 2 prints the same episode lines as --jobs 1 (timing columns aside), both
# runs exit 0 and every object is placed.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
"$bin" --object all --mass 2.5 --jobs 1 > "$dir/serial.txt"
"$bin" --object all --mass 2.5 --jobs 2 > "$dir/parallel.txt"
strip() { sed 's/, qp .*//' "$1"; }
diff <(strip "$dir/serial.txt") <(strip "$dir/parallel.txt")
n=$(grep -c ': tracking .* success' "$dir/parallel.txt")
[ "$n" = 6 ] || { echo "expected 6 placed episodes, got $n"; exit 1; }
echo "jobs deterministic: 6 episodes, identical lines"
