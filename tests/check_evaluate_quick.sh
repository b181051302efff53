#!/usr/bin/env bash
# tools/evaluate.sh --quick end to end (what CI runs): every method of the protocol on one goal
# per object, mass and condition (282 episodes), then the report and the figures. The report
# must hold a number for every method and object in Table I, the all-objects row and the real
# table, and the paper's numbers beside them; two of its cells are recomputed from the CSV.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;; esac  # usage: the lines above
here="$(cd "$(dirname "$0")/.." && pwd)"
build="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
DAVIL_SKIP_SETUP=1 DAVIL_BUILD_DIR="$build" "$here/tools/evaluate.sh" --quick --out "$dir" > "$dir/log" 2>&1 || { tail -20 "$dir/log"; exit 1; }
n=$(($(wc -l < "$dir/episodes.csv") - 1))
[ "$n" = 282 ] || { echo "quick run: $n episodes, expected 282"; exit 1; }
for f in report.md spread.png k_chair_5kg.png torque_chair.png trace_chair.csv; do test -s "$dir/$f" || { echo "no $f"; exit 1; }; done
/usr/bin/python3 - "$dir/report.md" "$dir/episodes.csv" <<'PY'
import csv, re, statistics, sys
text = open(sys.argv[1]).read()
table = text.split("## Table I")[1].split("\n## ")[0]
rows = [l for l in table.splitlines() if l.startswith("| ") and not l.startswith("| object")]
assert len(rows) == 7, rows  # six objects and the all-objects row
for l in rows:
    cells = [c.strip() for c in l.strip("|").split("|")]
    assert cells[1] in ("4", "6"), l  # goals x masses shared by every method (all-objects: 6 objects at 1 kg)
    nums = [c for c in cells[2:9] if re.match(r"^\**\d+\.\d{4} ± \d+\.\d{4}\**$", c)]
    assert len(nums) == 7, l      # the seven methods
    assert len(cells) == 14, l    # and the paper's five
real = text.split("## Real condition")[1].split("\n## ")[0]
assert sum(1 for l in real.splitlines() if re.match(r"^\| (chair|monitor|laptop|stockpot|stool|crate) \| 4 \|", l)) >= 6, real
# Two cells recomputed from episodes.csv by hand, not by eval_report.py: chair, ideal, over the
# episodes both methods share - mean ± sample standard deviation of the tracking error.
header = [c.strip() for c in [l for l in table.splitlines() if l.startswith("| object")][0].strip("|").split("|")]
chair = [c.strip().strip("*") for c in [l for l in rows if l.startswith("| chair ")][0].strip("|").split("|")]
eps = list(csv.DictReader(open(sys.argv[2])))
for method, column in (("ours", "Ours"), ("ic", "IC")):
    e = [float(r["tracking_error"]) for r in eps if r["method"] == method and r["object"] == "chair" and r["condition"] == "ideal"]
    want = "%.4f ± %.4f" % (statistics.mean(e), statistics.stdev(e))
    got = chair[header.index(column)]
    assert got == want, (method, got, want)
print("evaluate quick ok: 282 episodes, report and figures; chair Ours and IC cells recomputed from the CSV")
PY
