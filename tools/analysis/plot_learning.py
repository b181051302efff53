#!/usr/bin/python3
"""Learning curves of the trained policies (tools/train_all.sh).

Reads every policies/<condition>/<variant>_<object>.log.csv (one row per PPO update) and
draws, per condition, one panel per object: the mean tracking error of the training
episodes (thin, sampled K) and of the validation goals with the greedy policy (markers),
against policy decisions, one colour per variant (Ours, Ours w/o EMA, RL+IC), with the OIC
baseline on the same validation goals dashed and the object's best fixed K on them dotted
(results/landscape/best_fixed_validation.csv, tools/validate_best_fixed.sh); a star marks the
network the run exported (its manifest's exported_update). Writes
docs/learning/learning_<condition>.png and docs/learning/policies.md (every policy's manifest
in one table).
"""
import argparse
import csv
import glob
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from davil_common import OBJECTS as COMMON_OBJECTS, read_rows  # noqa: E402

VARIANTS = {"ours": ("Ours (QP)", "tab:blue"), "ours-no-ema": ("Ours w/o EMA", "tab:orange"),
            "rl-ic": ("RL+IC", "tab:green")}
OBJECTS = COMMON_OBJECTS + ["all"]


def read(path):
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r.get("update")]


def num(v):
    try:
        x = float(v)
        return x if math.isfinite(x) else None
    except (TypeError, ValueError):
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policies", default="policies")
    ap.add_argument("--out", default="docs/learning")
    ap.add_argument("--best-fixed", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                                         "results", "landscape", "best_fixed_validation.csv"),
                    help="the best fixed K's validation scores (tools/validate_best_fixed.sh); drawn when the file exists")
    a = ap.parse_args()
    best = {}
    if os.path.exists(a.best_fixed):
        best = {(r["condition"], r["object"]): (float(r["validation_tracking"]), r["k_z"]) for r in read_rows(a.best_fixed)}
    os.makedirs(a.out, exist_ok=True)
    for cond in sorted(os.listdir(a.policies)):
        logs = sorted(glob.glob(os.path.join(a.policies, cond, "*.log.csv")))
        if not logs:
            continue
        objs = [o for o in OBJECTS if any(os.path.basename(p).endswith("_%s.log.csv" % o) for p in logs)]
        cols = min(4, len(objs))
        rows = (len(objs) + cols - 1) // cols
        fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
        for ax, obj in zip(axes.flat, objs):
            oic = None
            for var, (label, colour) in VARIANTS.items():
                p = os.path.join(a.policies, cond, "%s_%s.log.csv" % (var, obj))
                if not os.path.exists(p):
                    continue
                rs = read(p)
                x = [int(r["env_steps"]) / 1000 for r in rs]
                ax.plot(x, [num(r["tracking_error"]) for r in rs], color=colour, lw=0.7, alpha=0.45)
                ev = [(int(r["env_steps"]) / 1000, num(r["eval_tracking"])) for r in rs if num(r["eval_tracking"]) is not None]
                if ev:
                    ax.plot(*zip(*ev), "o-", color=colour, ms=3.5, lw=1.4, label=label + " (validation, greedy)")
                exported = manifest_value(p[:-len(".log.csv")] + ".manifest", "exported_update")
                star = [(int(r["env_steps"]) / 1000, num(r["eval_tracking"])) for r in rs if r["update"] == exported]
                if star and star[0][1] is not None:
                    ax.plot(*star[0], "*", color=colour, ms=11, mec="k", mew=0.6, label="exported network")
                for r in rs:
                    if num(r["oic_tracking"]) is not None and var == "ours":
                        oic = num(r["oic_tracking"])
            if oic is not None:
                ax.axhline(oic, color="k", ls="--", lw=1, label="OIC (validation)")
            if (cond, obj) in best:
                v, kz = best[(cond, obj)]
                ax.axhline(v, color="tab:red", ls=":", lw=1.4, label="best fixed K (validation)")
                ax.annotate("best fixed K %s N/m" % kz, (0.99, v), xycoords=("axes fraction", "data"), ha="right",
                            va="bottom", fontsize=7, color="tab:red")
            ax.set_title("%s, %s condition" % (obj if obj != "all" else "all objects (1 kg)", cond))
            ax.set_xlabel("policy decisions (thousands)")
            ax.set_ylabel("mean tracking error (m)")
            ax.set_yscale("log")
            ax.grid(alpha=0.3, which="both")
        for ax in list(axes.flat)[len(objs):]:
            ax.axis("off")
        handles, labels = [], []
        for ax in axes.flat:  # every label any panel has, once
            for h, lab in zip(*ax.get_legend_handles_labels()):
                if lab not in labels:
                    handles.append(h)
                    labels.append(lab)
        if handles:
            fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8)
        fig.suptitle("Learning curves (%s): thin = training episodes (sampled K), markers = 8 validation goals" % cond)
        fig.tight_layout(rect=(0, 0.05, 1, 0.96))
        out = os.path.join(a.out, "learning_%s.png" % cond)
        fig.savefig(out, dpi=110)
        print("wrote", out)
    manifest_table(a.policies, a.out, best)


def manifest_value(path, key):
    """One key of a policy's manifest, or None (no manifest yet, or no such key)."""
    if not os.path.exists(path):
        return None
    for line in open(path):
        k, _, v = line.partition(":")
        if k.strip() == key:
            return v.strip()
    return None


def manifest_table(policies, out, best):
    rows = []
    for man in sorted(glob.glob(os.path.join(policies, "*", "*.manifest"))):
        kv = {}
        for line in open(man):
            if ":" in line and not line.startswith("#"):
                k, _, v = line.partition(":")
                kv[k.strip()] = v.strip()
        rows.append((man[len(policies) + 1:-len(".manifest")], kv))
    lines = ["# Trained policies", "", "From each policy's manifest (`policies/<condition>/<name>.manifest`); "
             "validation = 8 fixed goals never drawn in training (greedy policy), OIC and the object's best fixed K "
             "on the same goals.", "",
             "| policy | steps | updates | stopped by | wall (s) | validation (m) | OIC validation (m) | best fixed K validation (m) | command |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, kv in rows:
        cond, _, base = name.partition("/")
        b = best.get((cond, base.rpartition("_")[2]))
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | `%s` |" % (
            name, kv.get("steps"), kv.get("updates"), kv.get("stopped_by", "-"), kv.get("wall_s"),
            kv.get("validation_tracking_m"), kv.get("oic_validation_tracking_m"), "%.6f" % b[0] if b else "-",
            kv.get("command")))
    path = os.path.join(out, "policies.md")
    open(path, "w").write("\n".join(lines) + "\n")
    print("wrote", path)


if __name__ == "__main__":
    main()
