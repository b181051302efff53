#!/usr/bin/python3
"""Summary of the reward audit (tools/reward_audit.sh): per condition and object, the trained
policy's return under its own training reward (greedy, as evaluated; sampled, as trained)
against the best fixed K's on the same goals, with tracking and drops. A constant whose return is
higher on most goals means PPO stopped short of its own reward. Writes summary.md next to the CSV."""
import argparse
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from davil_common import OBJECTS, read_rows  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    out = a.out or os.path.dirname(a.csv)
    rows = read_rows(a.csv)
    lines = ["# Reward audit: the policies' own reward, policy against the best fixed K", "",
             "Produced by `tools/reward_audit.sh` from `audit.csv` (held-out goals from seed 5001, training's rules: "
             "an episode ends at a drop). `best above` is how many goals the best fixed K scores a higher return on "
             "than the greedy policy. Tracking is over the ticks run (an episode that drops ends there).", ""]
    for cond in ["ideal", "real"]:
        lines += ["## %s condition" % cond, "",
                  "| object | goals | return: greedy / sampled / best fixed K | tracking (m): greedy / best | drops: greedy / sampled / best | best above |",
                  "|---|---|---|---|---|---|"]
        for obj in OBJECTS:
            got = {r["source"]: r for r in rows if r["condition"] == cond and r["object"] == obj}
            g, s = got.get("policy greedy"), got.get("policy sampled")
            b = next((r for k, r in got.items() if k.startswith("K ")), None)
            if not (g and s and b):
                lines.append("| %s | - | not audited yet | | | |" % obj)
                continue
            lines.append("| %s | %s | %.2f / %.2f / %.2f | %.5f / %.5f | %s / %s / %s | %s of %s |" % (
                obj, g["goals"], float(g["return"]), float(s["return"]), float(b["return"]), float(g["tracking_error"]),
                float(b["tracking_error"]), g["drops"], s["drops"], b["drops"], b["return_above_greedy"], b["goals"]))
        lines.append("")
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(lines))
    print("wrote", os.path.join(out, "summary.md"))


if __name__ == "__main__":
    main()
