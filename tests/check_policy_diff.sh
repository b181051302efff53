#!/usr/bin/env bash
# tools/policy_diff.py: a re-run's file (another --out path and wall time) is the same policy;
# one changed parameter, or a changed header line, is not; a truncated file is refused.
set -uo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
diff_py="$here/tools/policy_diff.py"
p="$here/policies/ideal/ours_chair.bin"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
/usr/bin/python3 - "$p" "$dir" <<'PY'
import sys
raw = open(sys.argv[1], "rb").read()
d = sys.argv[2]
rerun = raw.replace(b"--out policies/ideal/ours_chair.bin", b"--out /elsewhere/x.bin")
i = rerun.index(b"meta wall_s "); j = rerun.index(b"\n", i)
rerun = rerun[:i] + b"meta wall_s 1.5" + rerun[j:]
open(d + "/rerun.bin", "wb").write(rerun)
k = raw.index(b"\ndata "); k = raw.index(b"\n", k + 1) + 1 + 8 * 1000  # the 1001st parameter
flipped = bytearray(raw); flipped[k] ^= 1
open(d + "/param.bin", "wb").write(bytes(flipped))
open(d + "/header.bin", "wb").write(raw.replace(b"meta seed 1\n", b"meta seed 2\n"))
open(d + "/short.bin", "wb").write(raw[:-100])
PY
/usr/bin/python3 "$diff_py" "$p" "$dir/rerun.bin" > "$dir/out" || fail "a re-run's file: $(cat "$dir/out")"
grep -q "all [0-9]* identical" "$dir/out" || fail "no parameter count: $(cat "$dir/out")"
/usr/bin/python3 "$diff_py" "$p" "$dir/param.bin" > "$dir/out"; [ $? = 1 ] || fail "one flipped parameter bit passed"
grep -q "^parameters: 1 of [0-9]* differ" "$dir/out" || fail "$(cat "$dir/out")"
/usr/bin/python3 "$diff_py" "$p" "$dir/header.bin" > "$dir/out"; [ $? = 1 ] || fail "another seed passed"
grep -q "header (differs): meta seed 1" "$dir/out" || fail "$(cat "$dir/out")"
/usr/bin/python3 "$diff_py" "$p" "$dir/short.bin" > "$dir/out" 2>&1; [ $? = 2 ] || fail "a truncated file was read"
echo "policy_diff ok"
