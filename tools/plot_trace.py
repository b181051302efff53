#!/usr/bin/python3
"""K chosen by a policy over one episode (run_episodes --policy FILE --k-trace CSV): the three
translational and the three rotational stiffnesses against time, the plan's stages shaded.
usage: plot_k_trace.py TRACE.csv --object chair --mass 5 --seed 5001 --out FILE.png [--title T]"""
import argparse
import csv

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGES = ["grasp", "pick", "place", "settle"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("--object", required=True)
    ap.add_argument("--mass", type=float, required=True)
    ap.add_argument("--seed", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    rows = [r for r in csv.DictReader(open(a.trace))
            if r["object"] == a.object and float(r["mass"]) == a.mass and r["seed"] == a.seed]
    if not rows:
        raise SystemExit("plot_k_trace.py: no decisions for %s %.1f kg seed %s in %s" % (a.object, a.mass, a.seed, a.trace))
    t = [int(r["tick"]) / 1000.0 for r in rows]
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for ax, keys, unit in [(axes[0], ["k_x", "k_y", "k_z"], "N/m"), (axes[1], ["k_phi", "k_theta", "k_psi"], "Nm/rad")]:
        for k in keys:
            ax.step(t, [float(r[k]) for r in rows], where="post", label=k)
        ax.set_yscale("log")
        ax.set_ylabel("stiffness (%s)" % unit)
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc="upper right", fontsize=8)
        start = 0
        for i in range(1, len(rows) + 1):
            if i == len(rows) or rows[i]["stage"] != rows[start]["stage"]:
                st = int(rows[start]["stage"])
                if st < len(STAGES):
                    ax.axvspan(t[start], t[i - 1] + 0.05, color="C%d" % (st + 4), alpha=0.08)
                    if ax is axes[0]:
                        ax.text((t[start] + t[i - 1]) / 2, ax.get_ylim()[1], STAGES[st], ha="center", va="bottom", fontsize=8)
                start = i
    axes[1].set_xlabel("time (s)")
    fig.suptitle(a.title or "K chosen by the policy: %s, %.1f kg, seed %s" % (a.object, a.mass, a.seed), y=0.995)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
