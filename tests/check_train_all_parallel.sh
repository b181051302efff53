#!/usr/bin/env bash
# tools/train_all.sh --parallel 2 (GNU parallel, one thread each) gives every policy bit for bit
# what it gives one run at a time on both cores (tools/policy_diff.py). Two short runs (one
# update each) of the real chair and the ideal crate.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
runs="real/ours_chair,ideal/ours_crate"
"$here/tools/train_all.sh" --dest "$dir/together" --steps 300 --only "$runs" --parallel 2 > "$dir/together.log" 2>&1 || { tail "$dir/together.log"; fail "parallel run"; }
"$here/tools/train_all.sh" --dest "$dir/alone" --steps 300 --only "$runs" > "$dir/alone.log" 2>&1 || { tail "$dir/alone.log"; fail "serial run"; }
for p in real/ours_chair ideal/ours_crate; do
  [ -f "$dir/together/$p.bin" ] && [ -f "$dir/alone/$p.bin" ] || fail "$p.bin missing"
  /usr/bin/python3 "$here/tools/policy_diff.py" "$dir/together/$p.bin" "$dir/alone/$p.bin" > "$dir/diff" || { cat "$dir/diff"; fail "$p differs"; }
  grep -q "identical" "$dir/diff" || fail "$(cat "$dir/diff")"
  grep -q "^threads: 1" "$dir/together/${p}.manifest" || fail "$p did not run on one thread under parallel"
done
# A second invocation finds both done.
"$here/tools/train_all.sh" --dest "$dir/together" --steps 300 --only "$runs" --parallel 2 | grep -c ": done" | grep -q 2 || fail "finished runs not skipped"
echo "train_all parallel ok"
