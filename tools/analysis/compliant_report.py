#!/usr/bin/python3
"""The compliance-aware variant against the evaluation's methods on the same chair episodes
(tools/compliant.sh): per method the mean tracking error, peak internal force, infeasible ticks
and drops, and episode by episode against Ours.
  tools/analysis/compliant_report.py results/compliant/episodes.csv results/eval/episodes.csv"""
import csv
import os
import sys
from statistics import median

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from davil_common import boolean  # noqa: E402
from eval_report import mean, paired_summary  # noqa: E402  (the evaluation's statistics)

METHODS = [("ours-compliant", "Ours, compliance-aware (w_internal = 5)"), ("ours", "Ours"),
           ("best-fixed", "best fixed K"), ("ic", "IC")]


def main(argv):
    if len(argv) > 1 and argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    by = {}
    for path in argv[1:]:
        for r in csv.DictReader(open(path)):
            if r["object"] == "chair" and r["condition"] == "ideal":
                by[(r["method"], r["mass"], r["seed"])] = r
    keys = None
    for m, _ in METHODS:
        k = {(ms, s) for (mm, ms, s) in by if mm == m}
        keys = k if keys is None else keys & k
    keys = sorted(keys)
    if not keys:
        print("compliant_report: no chair episode that every method has", file=sys.stderr)
        return 1
    f = lambda m, col: [float(by[(m,) + k][col]) for k in keys]
    L = ["# A compliance-aware variant (chair, ideal condition)", "",
         "The same %d episodes (goals × masses of the evaluation) for every method. Mean of each episode's "
         "tracking error (all T) and of its maximum internal force; infeasible: QP ticks per episode." % len(keys), "",
         "| method | tracking error (m) | max internal force, mean (N) | max internal force, median (N) | max \\|τ\\| (Nm) | infeasible ticks | placed | dropped |",
         "|---|---|---|---|---|---|---|---|"]
    for m, name in METHODS:
        L.append("| %s | %.4f | %.1f | %.1f | %.1f | %.1f | %d | %d |" % (
            name, mean(f(m, "tracking_error")), mean(f(m, "max_internal_force")), median(f(m, "max_internal_force")),
            mean(f(m, "max_abs_torque")),
            mean(f(m, "infeasible_ticks")), sum(boolean(by[(m,) + k]["success"]) for k in keys),
            sum(boolean(by[(m,) + k]["dropped"]) for k in keys)))
    L += ["", "Episode by episode against Ours (share of episodes where the variant is lower; mean difference "
          "variant − Ours, 95 % interval):", ""]
    for col, unit in (("tracking_error", "m"), ("max_internal_force", "N")):
        share, m, lo, hi, _ = paired_summary([a - b for a, b in zip(f("ours-compliant", col), f("ours", col))])
        L.append("- %s: lower on %.0f %%; %+.4g %s [%+.4g, %+.4g]" % (col.replace("_", " "), 100.0 * share, m, unit, lo, hi))
    print("\n".join(L))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
