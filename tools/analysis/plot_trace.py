#!/usr/bin/python3
"""Stiffness and joint torques over an episode, from a trace CSV: the per-tick trace of
`evaluate --traces` or `log2csv` (a live run's lcm-logger file), or the per-decision trace of
`run_episodes --policy FILE --k-trace CSV` (K only). The plan's stages are shaded.
  K over time (paper Fig. 3):           --k-mass 5   -> OUT/k_<object>_<mass>kg.png
  joint torques at several masses (Fig. 4): --torque-masses 5,2.5,0.5 -> OUT/torque_<object>.png
usage: plot_trace.py TRACE.csv --object chair [--seed S] [--k-mass 5] [--torque-masses 5,2.5,0.5]
                     --out DIR [--title-suffix TEXT]"""
import argparse
import csv
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STAGES = ["grasp", "pick", "place", "settle"]


def shade(ax, t, rows, label):
    start = 0
    for i in range(1, len(rows) + 1):
        if i == len(rows) or rows[i]["stage"] != rows[start]["stage"]:
            st = int(rows[start]["stage"])
            if st < len(STAGES):
                ax.axvspan(t[start], t[i - 1], color="C%d" % (st + 4), alpha=0.08)
                if label:
                    ax.text((t[start] + t[i - 1]) / 2, 1.0, STAGES[st], ha="center", va="bottom", fontsize=8,
                            transform=ax.get_xaxis_transform())
            start = i


def episode(rows, obj, mass, seed):
    out = [r for r in rows if r["object"] == obj and float(r["mass"]) == mass and (seed is None or r["seed"] == seed)]
    if out and seed is None:  # the first episode of that object and mass
        out = [r for r in out if r["seed"] == out[0]["seed"]]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("--object", default="chair")
    ap.add_argument("--seed", default=None)
    ap.add_argument("--k-mass", type=float, default=5.0)
    ap.add_argument("--torque-masses", default="5,2.5,0.5")
    ap.add_argument("--out", required=True, help="directory")
    ap.add_argument("--title-suffix", default="")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.trace)))
    os.makedirs(a.out, exist_ok=True)
    ep = episode(rows, a.object, a.k_mass, a.seed)
    if not ep:
        raise SystemExit("plot_trace.py: no %s %.1f kg episode in %s" % (a.object, a.k_mass, a.trace))
    t = [int(r["tick"]) / 1000.0 for r in ep]
    fig, axes = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    for ax, keys, unit in [(axes[0], ["k_x", "k_y", "k_z"], "N/m"), (axes[1], ["k_phi", "k_theta", "k_psi"], "Nm/rad")]:
        for k in keys:
            ax.step(t, [float(r[k]) for r in ep], where="post", label=k)
        ax.set_yscale("log")
        ax.set_ylabel("stiffness (%s)" % unit)
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc="upper right", fontsize=8)
        shade(ax, t, ep, ax is axes[0])
    axes[1].set_xlabel("time (s)")
    fig.suptitle("K over time: %s, %g kg, seed %s%s" % (a.object, a.k_mass, ep[0]["seed"], a.title_suffix), y=0.995)
    fig.tight_layout()
    path = os.path.join(a.out, "k_%s_%gkg.png" % (a.object, a.k_mass))
    fig.savefig(path, dpi=110)
    print("wrote", path)

    if "tau_0" not in rows[0]:
        return
    masses = [float(m) for m in a.torque_masses.split(",") if m]
    fig, axes = plt.subplots(len(masses), 1, figsize=(9, 2.6 * len(masses) + 0.6), sharex=True, squeeze=False)
    for ax, mass in zip(axes[:, 0], masses):
        ep = episode(rows, a.object, mass, a.seed)
        if not ep:
            raise SystemExit("plot_trace.py: no %s %.1f kg episode in %s" % (a.object, mass, a.trace))
        t = [int(r["tick"]) / 1000.0 for r in ep]
        for j in range(7):
            ax.plot(t, [float(r["tau_%d" % j]) for r in ep], lw=0.8, label="left joint %d" % (j + 1))
        ax.set_ylabel("τ (Nm), %g kg" % mass)
        ax.grid(alpha=0.3)
        shade(ax, t, ep, ax is axes[0, 0])
    axes[0, 0].legend(loc="upper left", fontsize=7, ncol=4)
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("Commanded joint torques, left arm: %s, seed %s%s" % (a.object, ep[0]["seed"], a.title_suffix), y=0.995)
    fig.tight_layout()
    path = os.path.join(a.out, "torque_%s.png" % a.object)
    fig.savefig(path, dpi=110)
    print("wrote", path)


if __name__ == "__main__":
    main()
