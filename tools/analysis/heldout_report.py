#!/usr/bin/python3
"""Summary of the held-out comparison (tools/heldout.sh): per condition and object, each
method's mean tracking error (all T, the paper's metric) and carry error, placed and dropped
counts, and the mean K of the policy, on the same goals; whether Ours beats OIC and the best
fixed K (mean over the same episodes, and the share of goals where it is lower), and issue 16's
aim per object (eval_report.aim_object). Writes
summary.md next to the CSV."""
import argparse
import collections
import csv
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from davil_common import OBJECTS, boolean  # noqa: E402
from eval_report import AIM_RATIO, aim_object  # noqa: E402

METHODS = ["ours", "oic", "best-fixed"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    out = a.out or os.path.dirname(a.csv)
    rows = list(csv.DictReader(open(a.csv)))
    by = collections.defaultdict(dict)  # (cond, obj) -> method -> {(mass, seed): row}
    for r in rows:
        by[(r["condition"], r["object"])].setdefault(r["method"], {})[(r["mass"], r["seed"])] = r
    lines = ["# Held-out comparison: per-object policies vs OIC and the best fixed K", "",
             "Produced by `tools/heldout.sh` (13 goals per mass, seeds 5001-5013, never used in training, "
             "validation or the landscape). Mean over the goals the three methods share; `< OIC` and `< best` "
             "are the share of those goals where Ours has the lower tracking error.", ""]
    for cond in ["ideal", "real"]:
        lines += ["## %s condition" % cond, "",
                  "| object | goals | Ours (m) | OIC (m) | best fixed K (m) | Ours carry | Ours placed/dropped | "
                  "OIC placed/dropped | best placed/dropped | < OIC | < best | Ours mean K (kx ky kz / kφ kθ kψ) | "
                  "aim (≤ %.2f× best, drops ≤, median force <) |" % AIM_RATIO,
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for obj in OBJECTS:
            m = by.get((cond, obj), {})
            if "ours" not in m:
                lines.append("| %s | - | not evaluated yet | | | | | | | | | |" % obj)
                continue
            keys = sorted(set.intersection(*[set(m.get(k, {})) for k in METHODS if k in m]))
            if not keys:
                continue
            def mean(method, col):
                return sum(float(m[method][k][col]) for k in keys) / len(keys)
            def pd(method):
                if method not in m:
                    return "-"
                return "%d/%d" % (sum(boolean(m[method][k]["success"]) for k in keys),
                                  sum(boolean(m[method][k]["dropped"]) for k in keys))
            def fmt(method):
                return "%.4f" % mean(method, "tracking_error") if method in m else "-"
            def share(other):
                if other not in m:
                    return "-"
                w = sum(float(m["ours"][k]["tracking_error"]) < float(m[other][k]["tracking_error"]) for k in keys)
                return "%d %%" % round(100.0 * w / len(keys))
            kt = " ".join("%.0f" % mean("ours", c) for c in ["k_x", "k_y", "k_z"])
            kr = " ".join("%.0f" % mean("ours", c) for c in ["k_phi", "k_theta", "k_psi"])
            aim = "-"
            if "best-fixed" in m:
                r, do, db, fo, fb, ok = aim_object([m["ours"][k] for k in keys], [m["best-fixed"][k] for k in keys])
                aim = "%s: %.2f×, %d/%d drops, %.1f/%.1f N" % ("met" if ok else "not met", r, do, db, fo, fb)
            lines.append("| %s | %d | %s | %s | %s | %.4f | %s | %s | %s | %s | %s | %s / %s | %s |" % (
                obj, len(keys), fmt("ours"), fmt("oic"), fmt("best-fixed"), mean("ours", "carry_error"), pd("ours"),
                pd("oic"), pd("best-fixed"), share("oic"), share("best-fixed"), kt, kr, aim))
        lines.append("")
    path = os.path.join(out, "summary.md")
    open(path, "w").write("\n".join(lines) + "\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
