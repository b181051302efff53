#!/usr/bin/python3
"""tools/analysis/eval_report.py's statistics on a fabricated CSV whose answers are known: the paired
comparison (share of episodes, mean difference, its interval, the no-drop filter), the object
wins, the rule that a cell only averages episodes every method shares, and exact Table I cells
(mean ± sample std, the bold lowest, the success / drop column)."""
import importlib.util
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("eval_report", os.path.join(here, "..", "tools", "analysis", "eval_report.py"))
er = importlib.util.module_from_spec(spec)
spec.loader.exec_module(er)


def row(obj, mass, seed, method, err, dropped=0):
    return {"condition": "ideal", "object": obj, "mass": mass, "seed": str(seed), "method": method,
            "tracking_error": repr(err), "dropped": str(dropped), "success": str(1 - dropped)}


rows = []
for seed in range(10):
    for m in er.IDEAL:
        err = 0.010
        if m == "ours":
            err = 0.010 - (0.002 if seed < 7 else -0.001)  # lower on 7 of 10: mean diff -0.0011
        if m == "best-fixed":
            err = 0.005 if seed else 0.500  # drops the first goal
        rows.append(row("chair", "1", seed, m, err, dropped=int(m == "best-fixed" and seed == 0)))
# A goal only some methods have must not enter any comparison.
rows.append(row("chair", "1", 99, "ours", 9.0))
data = er.Data(rows)

share, m, lo, hi, n = er.paired(data, "ideal", er.IDEAL, "ours", "ic")
assert n == 10, n
assert abs(share - 0.7) < 1e-12, share
assert abs(m - (-0.0011)) < 1e-12, m
d = [-0.002] * 7 + [0.001] * 3
h = 1.96 * er.std(d) / math.sqrt(10)
assert abs(lo - (m - h)) < 1e-12 and abs(hi - (m + h)) < 1e-12, (lo, hi)

# The drop decides the mean: with it Ours looks better on average, without it worse everywhere.
share, m, lo, hi, n = er.paired(data, "ideal", er.IDEAL, "ours", "best-fixed")
assert n == 10 and m < 0, (n, m)
share, m, lo, hi, n = er.paired(data, "ideal", er.IDEAL, "ours", "best-fixed", kept=True)
assert n == 9 and share < 0.5 and m > 0, (n, share, m)

wins, k = er.ordering_wins(data, "ideal", er.IDEAL, "ours", "ic")
assert (wins, k) == (1, 1), (wins, k)
assert er.paired(data, "ideal", er.IDEAL, "ours", "ic", objects=["stool"]) is None
# Table I's cells, exactly: mean ± sample standard deviation over the episodes every method of
# the table shares (the extra seed-99 episode of Ours must not enter), bold on the row's lowest.
lines = []
er.table(data, "ideal", er.IDEAL, ["chair"], "tracking_error", lines)
chair = next(l for l in lines if l.startswith("| chair |"))
cells = [c.strip().strip("*") for c in chair.strip("|").split("|")]
ours = [0.008] * 7 + [0.011] * 3
mu = sum(ours) / 10
sd = math.sqrt(sum((x - mu) ** 2 for x in ours) / 9)
assert cells[1] == "10", cells
assert cells[2 + er.IDEAL.index("ours")] == "%.4f ± %.4f" % (mu, sd) == "0.0089 ± 0.0014", cells
best = [0.500] + [0.005] * 9
mb, sb = sum(best) / 10, math.sqrt(sum((x - sum(best) / 10) ** 2 for x in best) / 9)
assert cells[2 + er.IDEAL.index("best-fixed")] == "%.4f ± %.4f" % (mb, sb), cells
others = [m for m in er.IDEAL if m not in ("ours", "best-fixed")]
assert all(cells[2 + er.IDEAL.index(m)] == "0.0100 ± 0.0000" for m in others), cells
assert "**0.0089 ± 0.0014**" in chair, chair  # the lowest mean of the row is Ours'
# The success / drop column: 9 of 10 placed and 1 dropped for the best fixed K.
got, keys = data.shared("ideal", "chair", er.MASSES, er.IDEAL)
assert er.rate(got["best-fixed"]) == "90 % / 1" and er.rate(got["ours"]) == "100 % / 0", (er.rate(got["best-fixed"]),)

# Issue 16's aim on known episodes: each of its three parts can fail on its own.
def frow(obj, seed, method, err, force, dropped=0, mass="1"):
    r = row(obj, mass, seed, method, err, dropped)
    r["max_internal_force"] = repr(force)
    return r


def aim(ours, best):
    return er.aim_object([frow("crate", i, "ours", e, f, d) for i, (e, f, d) in enumerate(ours)],
                         [frow("crate", i, "best-fixed", e, f, d) for i, (e, f, d) in enumerate(best)])


base = [(0.010, 20.0, 0), (0.010, 30.0, 0), (0.010, 40.0, 0)]
r, do, db, fo, fb, ok = aim([(0.0104, 10.0, 0)] * 3, base)
assert abs(r - 1.04) < 1e-12 and (do, db) == (0, 0) and (fo, fb) == (10.0, 30.0) and ok, (r, do, db, fo, fb, ok)
assert not aim([(0.0106, 10.0, 0)] * 3, base)[5]  # 1.06x the best fixed K's mean
assert not aim([(0.0100, 10.0, 0), (0.0100, 10.0, 1), (0.0100, 10.0, 0)], base)[5]  # one more drop
assert not aim([(0.0100, 30.0, 0)] * 3, base)[5]  # median force not lower (30 against 30)
# The all-objects policy against the per-object one, on the 1 kg episodes both have only.
rows = [frow("chair", s, "ours", 0.010, 1.0) for s in range(4)] + \
       [frow("chair", s, "ours-all", 0.0112, 1.0) for s in range(3)] + \
       [frow("chair", s, "ours-all", 0.5, 1.0, mass="5") for s in range(3)]
ratio, n = er.aim_all_objects(er.Data(rows))
assert n == 3 and abs(ratio - 1.12) < 1e-12, (ratio, n)  # the 5 kg episodes do not enter
L = []
met, n = er.aim_check(er.Data(rows + [frow("chair", s, "best-fixed", 0.010, 2.0) for s in range(4)]), L)
assert (met, n) == (1, 2), (met, n, L)  # chair met (1.00x, less force); the all-objects policy at 1.12x is not
assert L[-2] == "**Aim met on 1 of 2 checks.**", L
print("eval_report statistics ok")
