#!/usr/bin/python3
"""Top views of each object's goal workspace: the reachable candidates measure_workspace found
(grey) and 100 goals sampled from it (coloured by height), with the arm bases and the start.
  python3 tools/analysis/plot_workspace.py docs/workspace   (reads workspace_<object>.csv, writes .png)"""
import csv
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help"):
    print(__doc__.strip())
    sys.exit(0)
d = sys.argv[1] if len(sys.argv) > 1 else "docs/workspace"
files = sorted(glob.glob(os.path.join(d, "workspace_*.csv")))
if not files:
    sys.exit("plot_workspace.py: no workspace_<object>.csv in " + d)
for f in files:
    obj = os.path.basename(f)[len("workspace_"):-4]
    rows = list(csv.DictReader(open(f)))
    reach = [r for r in rows if r["kind"] == "reachable"]
    goals = [r for r in rows if r["kind"] == "goal"]
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.scatter([float(r["x"]) for r in reach], [float(r["y"]) for r in reach], s=6, c="0.75", label="reachable candidates (%d)" % len(reach))
    sc = ax.scatter([float(r["x"]) for r in goals], [float(r["y"]) for r in goals], s=18, c=[float(r["z"]) for r in goals], cmap="viridis", label="100 sampled goals")
    fig.colorbar(sc, ax=ax, label="goal height above rest (m)")
    ax.plot([0, 0], [0.45, -0.45], "ks", markersize=10, label="arm bases")
    ax.plot([0.5], [0], "r*", markersize=14, label="start")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.set_title("%s: goal workspace, top view" % obj)
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    out = f[:-4] + ".png"
    fig.savefig(out, dpi=80)
    plt.close(fig)
    print("wrote", out)
