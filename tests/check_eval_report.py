#!/usr/bin/python3
"""tools/eval_report.py's statistics on a fabricated CSV whose answers are known: the paired
comparison (share of episodes, mean difference, its interval, the no-drop filter), the object
wins and the rule that a cell only averages episodes every method shares."""
import importlib.util
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
spec = importlib.util.spec_from_file_location("eval_report", os.path.join(here, "..", "tools", "eval_report.py"))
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
print("eval_report statistics ok")
