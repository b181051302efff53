#!/usr/bin/python3
"""The evaluation report (tools/evaluate.sh): our Table I beside the paper's, from DIR/episodes.csv.

Every figure is a mean over the episodes all methods of its table share (same object, mass,
goal), so a partial run compares like with like and says how many goals it holds. Writes
DIR/report.md (opening with Ours against the best fixed K, per object, both conditions),
DIR/spread.png (the paper's Fig. 5: spread of tracking error per method and mass) and
DIR/tracking_vs_force.png (per object, tracking error against peak internal force, drops marked). With --readme FILE it also rewrites FILE's generated results section (between the
`<!-- results:begin` and `<!-- results:end -->` markers) from the same numbers; --check-readme
only compares and exits 1 when the section is not what the CSV says."""
import argparse
import collections
import csv
import math
import os
import sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from davil_common import TABLE_I_ORDER, boolean  # noqa: E402

OBJECTS = TABLE_I_ORDER
MASSES = ["0.5", "1", "2.5", "5"]
PAPER_METHODS = ["ours", "oic", "ic", "rl+ic", "ours-no-ema"]
EXTRA = ["best-fixed", "ic-osc"]
IDEAL = PAPER_METHODS + EXTRA
REAL = ["ours", "oic", "best-fixed", "ic"]
NAMES = {"ours": "Ours", "oic": "OIC", "ic": "IC", "rl+ic": "RL+IC", "ours-no-ema": "Ours w/o EMA",
         "best-fixed": "best fixed K", "ic-osc": "ic-osc"}
PAPER = {  # Table I of the paper, metres
    "chair": [0.0131, 0.0166, 0.0598, 0.0612, 0.0227],
    "monitor": [0.0428, 0.0712, 0.1413, 0.1085, 0.1189],
    "laptop": [0.0406, 0.0555, 0.1564, 0.0696, 0.0721],
    "stockpot": [0.0277, 0.0384, 0.2201, 0.0642, 0.1153],
    "stool": [0.0172, 0.2547, 0.1451, 0.1074, 0.0444],
    "crate": [0.0310, 0.0378, 0.1415, 0.0760, 0.0950],
    "all": [0.0367, 0.0554, 0.1375, 0.0835, 0.0780],
}
# The all-objects row: the all-objects policies; the non-learned methods are their 1 kg episodes.
ALL_ROW = {"ours": "ours-all", "oic": "oic", "ic": "ic", "rl+ic": "rl+ic-all", "ours-no-ema": "ours-no-ema-all",
           "best-fixed": "best-fixed", "ic-osc": "ic-osc"}


def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")


def std(xs):
    if len(xs) < 2:
        return 0.0
    m = mean(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


class Data:
    def __init__(self, rows):
        self.by = collections.defaultdict(dict)  # (cond, obj, mass, method) -> seed -> row
        for r in rows:
            self.by[(r["condition"], r["object"], r["mass"], r["method"])][r["seed"]] = r

    def shared(self, cond, obj, masses, methods, alias=None):
        """{method: [rows]} over the (mass, seed) pairs every method has."""
        alias = alias or {}
        keys = None
        for mth in methods:
            k = set()
            for m in masses:
                k |= {(m, s) for s in self.by.get((cond, obj, m, alias.get(mth, mth)), {})}
            keys = k if keys is None else keys & k
        keys = sorted(keys or [])
        return {mth: [self.by[(cond, obj, m, alias.get(mth, mth))][s] for (m, s) in keys] for mth in methods}, keys


def col(rows, name):
    return [float(r[name]) for r in rows]


def cell(rows, name="tracking_error"):
    if not rows:
        return "-"
    x = col(rows, name)
    return "%.4f ± %.4f" % (mean(x), std(x))


def rate(rows):
    if not rows:
        return "-"
    return "%d %% / %d" % (round(100.0 * sum(boolean(r["success"]) for r in rows) / len(rows)),
                           sum(boolean(r["dropped"]) for r in rows))


def table(data, cond, methods, objects, metric, lines, with_paper=False, all_row=False):
    head = "| object | goals × masses |" + "".join(" %s |" % NAMES[m] for m in methods)
    if with_paper:
        head += "".join(" paper %s |" % NAMES[m] for m in PAPER_METHODS)
    lines += [head, "|" + "---|" * (2 + len(methods) + (len(PAPER_METHODS) if with_paper else 0))]
    pooled = collections.defaultdict(list)
    rows_for = []
    for obj in objects:
        got, keys = data.shared(cond, obj, MASSES, methods)
        rows_for.append((obj, got, keys))
    if all_row:
        for_all = collections.defaultdict(list)
        n = 0
        for obj in OBJECTS:
            got, keys = data.shared(cond, obj, ["1"], methods, ALL_ROW)
            for m in methods:
                for_all[m] += got[m]
            n += len(keys)
        rows_for.append(("all objects, 1 kg", for_all, [None] * n))
    for obj, got, keys in rows_for:
        if not keys:
            lines.append("| %s | 0 |" % obj + " - |" * len(methods))
            continue
        best = min(methods, key=lambda m: mean(col(got[m], metric)))
        line = "| %s | %d |" % (obj, len(keys))
        for m in methods:
            c = cell(got[m], metric)
            line += (" **%s** |" % c) if m == best else (" %s |" % c)
            if obj != "all objects, 1 kg":
                pooled[m] += got[m]
        if with_paper:
            line += "".join(" %.4f |" % v for v in PAPER["all" if obj.startswith("all") else obj])
        lines.append(line)
    return pooled


def spread_figure(data, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.5), sharey=True)
    for ax, m in zip(axes, MASSES):
        vals, labels = [], []
        for mth in IDEAL:
            x = []
            for obj in OBJECTS:
                got, _ = data.shared("ideal", obj, [m], IDEAL)
                x += col(got[mth], "tracking_error")
            vals.append(x if x else [float("nan")])
            labels.append(NAMES[mth])
        ax.boxplot(vals, labels=labels, showfliers=True, flierprops={"markersize": 2})
        ax.set_yscale("log")
        ax.set_title("%s kg (all objects, %d episodes per method)" % (m, len(vals[0])))
        ax.tick_params(axis="x", rotation=60)
        ax.grid(True, axis="y", alpha=0.3)
    axes[0].set_ylabel("object tracking error, all T (m)")
    fig.suptitle("Spread of tracking error per method and mass (ideal condition; paper Fig. 5)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "spread.png"), dpi=110)


def force_figure(data, out):
    """Per object: each episode's tracking error against its peak internal force, every method,
    drops marked (x); ideal condition, the episodes every method shares."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 3, figsize=(16, 9))
    colors = dict(zip(IDEAL, ["tab:red", "tab:blue", "tab:gray", "tab:green", "tab:orange", "black", "tab:purple"]))
    for ax, obj in zip(axes.flat, OBJECTS):
        got, keys = data.shared("ideal", obj, MASSES, IDEAL)
        for mth in IDEAL:
            held = [(float(r["max_internal_force"]), float(r["tracking_error"])) for r in got[mth] if not boolean(r["dropped"])]
            drop = [(float(r["max_internal_force"]), float(r["tracking_error"])) for r in got[mth] if boolean(r["dropped"])]
            if held:
                ax.scatter([max(f, 0.1) for f, _ in held], [e for _, e in held], s=6, alpha=0.45, color=colors[mth],
                           label="%s (%d dropped)" % (NAMES[mth], len(drop)))
            if drop:
                ax.scatter([max(f, 0.1) for f, _ in drop], [e for _, e in drop], s=30, marker="x", color=colors[mth])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title("%s (%d episodes per method)" % (obj, len(keys)))
        ax.set_xlabel("peak internal force (N)")
        ax.set_ylabel("tracking error, all T (m)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, markerscale=2)
    fig.suptitle("Tracking error against peak internal force per episode, ideal condition (x: dropped)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tracking_vs_force.png"), dpi=100)


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return float("nan") if n == 0 else (xs[n // 2] if n % 2 else 0.5 * (xs[n // 2 - 1] + xs[n // 2]))


def ours_vs_best_fixed(data, L):
    """The first screen: is a learned K better than the best fixed one, object by object?"""
    L += ["## Ours against the best fixed K, per object", "",
          "Episode by episode on the shared goals (A = Ours, B = the best fixed K per object of the landscape the run was made with; its episodes' k_x column says which): "
          "on what share Ours tracks lower, and the mean paired difference Ours − best fixed with its 95 % interval, "
          "over all episodes and over those neither dropped; then drops and the median peak internal force.", "",
          "| condition | object | Ours lower on; mean Ours − best [95 %] | without drops | dropped: Ours / best | "
          "median peak internal force (N): Ours / best | mean tracking Ours / best |",
          "|---|---|---|---|---|---|---|"]
    for cond, methods in (("ideal", IDEAL), ("real", REAL)):
        for obj in OBJECTS:
            got, keys = data.shared(cond, obj, MASSES, methods)
            if not keys:
                continue
            o, b = got["ours"], got["best-fixed"]
            L.append("| %s | %s | %s | %s | %d / %d | %.1f / %.1f | %.4f / %.4f |" % (
                cond, obj, paired_cell(paired(data, cond, methods, "ours", "best-fixed", [obj])),
                paired_cell(paired(data, cond, methods, "ours", "best-fixed", [obj], kept=True)),
                sum(boolean(r["dropped"]) for r in o), sum(boolean(r["dropped"]) for r in b),
                median(col(o, "max_internal_force")), median(col(b, "max_internal_force")),
                mean(col(o, "tracking_error")), mean(col(b, "tracking_error"))))
    L.append("")


AIM_RATIO, AIM_ALL_RATIO = 1.05, 1.10  # issue 16's aim: Ours <= 1.05x the best fixed K; all-objects <= 1.10x


def aim_object(ours, best):
    """Issue 16's aim on one object and condition, over the same episodes: (mean ratio Ours / best,
    drops Ours, drops best, median peak internal force Ours, best, met). Met: the ratio is at most
    AIM_RATIO, Ours drops no more often, and its median peak internal force is lower."""
    r = mean(col(ours, "tracking_error")) / mean(col(best, "tracking_error"))
    do, db = sum(boolean(x["dropped"]) for x in ours), sum(boolean(x["dropped"]) for x in best)
    fo, fb = median(col(ours, "max_internal_force")), median(col(best, "max_internal_force"))
    return r, do, db, fo, fb, r <= AIM_RATIO and do <= db and fo < fb


def aim_all_objects(data):
    """The all-objects policy against the per-object ones on the same 1 kg episodes (ideal):
    (ratio of the means, episodes), or None when they share none."""
    a, o = [], []
    for obj in OBJECTS:
        got, keys = data.shared("ideal", obj, ["1"], ["ours", "ours-all"])
        a += got["ours-all"]
        o += got["ours"]
    if not a:
        return None
    return mean(col(a, "tracking_error")) / mean(col(o, "tracking_error")), len(a)


def aim_check(data, L):
    """Issue 16's aim, checked object by object in both conditions; the verdict counts the checks met."""
    L += ["## The aim, checked", "",
          "Per object and condition, over the shared episodes: Ours' mean tracking error at most %.2f× the best "
          "fixed K's, no more drops, and a lower median peak internal force; the all-objects Ours within %.2f× of "
          "the per-object policies on the same 1 kg episodes (ideal)." % (AIM_RATIO, AIM_ALL_RATIO), "",
          "| condition | object | episodes | Ours / best (mean) | drops Ours / best | median force Ours / best (N) | met |",
          "|---|---|---|---|---|---|---|"]
    met, n = 0, 0
    for cond, methods in (("ideal", IDEAL), ("real", REAL)):
        for obj in OBJECTS:
            got, keys = data.shared(cond, obj, MASSES, ["ours", "best-fixed"])
            if not keys:
                continue
            r, do, db, fo, fb, ok = aim_object(got["ours"], got["best-fixed"])
            met, n = met + ok, n + 1
            L.append("| %s | %s | %d | %.2f | %d / %d | %.1f / %.1f | %s |" % (cond, obj, len(keys), r, do, db, fo, fb,
                                                                              "yes" if ok else "no"))
    al = aim_all_objects(data)
    if al is not None:
        ok = al[0] <= AIM_ALL_RATIO
        met, n = met + ok, n + 1
        L.append("| ideal | all-objects policy | %d | %.2f (against per-object Ours) | | | %s |" % (
            al[1], al[0], "yes" if ok else "no"))
    L += ["", "**Aim met on %d of %d checks%s.**" % (met, n, "" if met < n or n == 0 else ": all"), ""]
    return met, n


N_PROTOCOL = 21000  # the protocol's size (env/evaluation.h): a smaller CSV is a partial run
BEGIN, END = "<!-- results:begin", "<!-- results:end -->"


def ordering_wins(data, cond, methods, a_, b_):
    wins, n = 0, 0
    for obj in OBJECTS:
        got, keys = data.shared(cond, obj, MASSES, methods)
        if keys:
            n += 1
            wins += mean(col(got[a_], "tracking_error")) < mean(col(got[b_], "tracking_error"))
    return wins, n


def paired(data, cond, methods, a_, b_, objects=OBJECTS, kept=False):
    """a_ against b_ on the same episodes (object, mass, goal): the share of pairs where a_'s
    tracking error is lower, and the mean difference a_ - b_ with its 95 % interval (normal
    approximation of the paired mean: n is hundreds here). kept: only the pairs where neither
    method dropped the object."""
    d = []
    for obj in objects:
        got, keys = data.shared(cond, obj, MASSES, methods)
        for ra, rb in zip(got[a_], got[b_]):
            if not kept or (not boolean(ra["dropped"]) and not boolean(rb["dropped"])):
                d.append(float(ra["tracking_error"]) - float(rb["tracking_error"]))
    return paired_summary(d)


def paired_summary(d):
    """Paired differences -> (share below 0, mean, 95 % low, 95 % high, n); None when empty."""
    if not d:
        return None
    m = mean(d)
    h = 1.96 * std(d) / math.sqrt(len(d))
    return sum(x < 0 for x in d) / len(d), m, m - h, m + h, len(d)


def paired_cell(p):
    if p is None:
        return "-"
    share, m, lo, hi, n = p
    return "%.0f %% of %d; %+.4f m [%+.4f, %+.4f]" % (100 * share, n, m, lo, hi)


ORDERINGS = [("ours", "oic"), ("ours", "ic"), ("ours", "rl+ic"), ("ours", "ours-no-ema"), ("oic", "ic"),
             ("rl+ic", "ic"), ("ours", "best-fixed")]


def paired_table(data, L):
    L += ["| A < B | ideal: A lower on; mean A − B [95 %] | real: A lower on; mean A − B [95 %] |", "|---|---|---|"]
    for a_, b_ in ORDERINGS:
        real = paired(data, "real", REAL, a_, b_) if a_ in REAL and b_ in REAL else None
        L.append("| %s < %s | %s | %s |" % (NAMES[a_], NAMES[b_], paired_cell(paired(data, "ideal", IDEAL, a_, b_)),
                                          paired_cell(real)))
    # Where a drop's large error decides the mean: the same comparison without dropped episodes.
    a_, b_ = "ours", "best-fixed"
    L.append("| %s < %s, neither dropped | %s | %s |" % (
        NAMES[a_], NAMES[b_], paired_cell(paired(data, "ideal", IDEAL, a_, b_, kept=True)),
        paired_cell(paired(data, "real", REAL, a_, b_, kept=True))))


def readme_section(data, rows, csv_name):
    """The README's results: Table I beside the paper's, the real table, the orderings and the
    figures the narrative cites, every number computed here from the CSV."""
    n_ideal = sum(r["condition"] == "ideal" for r in rows)
    n = len(rows)
    L = [BEGIN + " generated by `tools/analysis/eval_report.py results/eval --readme README.md`; edit the script, not this -->", ""]
    if n < N_PROTOCOL:
        L += ["**Partial run.** `%s` holds %d of the protocol's %d episodes (%d ideal, %d real). The order is "
              "goal-major, so every cell has the first goals; `goals × masses` says how many each cell averages, "
              "over the episodes all methods of its table share. `tools/evaluate.sh` continues the run from the "
              "committed CSV." % (csv_name, n, N_PROTOCOL, n_ideal, n - n_ideal), ""]
    else:
        L += ["**Full run**: `%s` holds all %d episodes (%d ideal, %d real). Each cell averages the episodes all "
              "methods of its table share." % (csv_name, n, n_ideal, n - n_ideal), ""]
    aim_check(data, L)
    L += ["Our Table I beside the paper's. Tracking error over all T, metres, mean ± standard deviation "
          "(**bold**: lowest in the row); the paper's numbers are means:", ""]
    pooled = table(data, "ideal", IDEAL, OBJECTS, "tracking_error", L, with_paper=True, all_row=True)
    L += ["", "The real condition (joint friction, state noise, one tick of delay):", ""]
    pooled_real = table(data, "real", REAL, OBJECTS, "tracking_error", L)
    L += ["", "The paper's orderings, object by object (lower mean tracking error over the object's goals × masses):", "",
          "| ordering | ideal | real |", "|---|---|---|"]
    for a_, b_ in ORDERINGS:
        w, k = ordering_wins(data, "ideal", IDEAL, a_, b_)
        real = "-"
        if a_ in REAL and b_ in REAL:
            wr, kr = ordering_wins(data, "real", REAL, a_, b_)
            real = "%d of %d" % (wr, kr)
        L.append("| %s < %s | %d of %d | %s |" % (NAMES[a_], NAMES[b_], w, k, real))
    L += ["", "The same orderings episode by episode, pooled over the objects: on how many of the shared episodes "
          "(same object, mass and goal) A's tracking error is lower, and the mean paired difference A − B with its "
          "95 % interval (negative: A lower):", ""]
    paired_table(data, L)
    L += ["", "Per method, over the same episodes as the tables above (mean of each episode's maximum; "
          "infeasible: QP ticks per episode; placed and dropped: counts):", "",
          "| condition | method | episodes | tracking error (m) | max internal force (N) | max \\|τ\\| (Nm) "
          "| infeasible ticks | placed | dropped |", "|---|---|---|---|---|---|---|---|---|"]
    for cond, methods, pool in (("ideal", IDEAL, pooled), ("real", REAL, pooled_real)):
        for m in methods:
            rs = pool[m]
            if rs:
                L.append("| %s | %s | %d | %.4f | %.1f | %.1f | %.1f | %d | %d |" % (
                    cond, NAMES[m], len(rs), mean(col(rs, "tracking_error")), mean(col(rs, "max_internal_force")),
                    mean(col(rs, "max_abs_torque")), mean(col(rs, "infeasible_ticks")),
                    sum(boolean(r["success"]) for r in rs), sum(boolean(r["dropped"]) for r in rs)))
    wall = sum(float(r["wall_s"]) for r in rows)
    L += ["", "Compute: the episodes' wall times (`wall_s`, each measured in its worker thread, so it includes time "
          "the machine gave to other work) sum to %.2f h, %.2f s per episode." % (wall / 3600.0, wall / max(n, 1)), "", END]
    return "\n".join(L) + "\n"


def splice(text, section):
    b, e = text.find(BEGIN), text.find(END)
    if b < 0 or e < b:
        raise SystemExit("eval_report: the README has no '%s ... %s' section" % (BEGIN, END))
    return text[:b] + section + text[e + len(END) + 1:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--no-figures", action="store_true")
    ap.add_argument("--readme", help="rewrite this README's generated results section")
    ap.add_argument("--check-readme", help="exit 1 unless this README's results section matches the CSV; writes nothing")
    a = ap.parse_args()
    path = os.path.join(a.dir, "episodes.csv")
    rows = list(csv.DictReader(open(path)))
    data = Data(rows)
    if a.check_readme:
        text = open(a.check_readme).read()
        want = splice(text, readme_section(data, rows, "results/eval/episodes.csv"))
        if want != text:
            print("eval_report: %s's results section is not what %s says: run tools/analysis/eval_report.py %s --readme %s"
                  % (a.check_readme, path, a.dir, a.check_readme))
            return 1
        print("readme results in sync (%d episodes)" % len(rows))
        return 0
    n_ideal = sum(r["condition"] == "ideal" for r in rows)
    n_real = len(rows) - n_ideal
    L = ["# Evaluation: Table I and beyond", "",
         "Produced by `tools/evaluate.sh` from `%s` (%d episodes: %d ideal, %d real). Every cell is the mean ± "
         "standard deviation over the episodes every method of its table shares (same object, mass and goal); "
         "`goals × masses` is how many. **Bold**: the lowest mean in the row." % (os.path.basename(path), len(rows),
                                                                                   n_ideal, n_real), ""]
    aim_check(data, L)
    ours_vs_best_fixed(data, L)
    L += ["## Table I: object tracking error over all T (m), ideal condition", ""]
    pooled = table(data, "ideal", IDEAL, OBJECTS, "tracking_error", L, with_paper=True, all_row=True)
    L += ["", "Pooled over the six objects: " + ", ".join("%s %.4f" % (NAMES[m], mean(col(pooled[m], "tracking_error")))
                                                         for m in IDEAL if pooled[m]), ""]
    L += ["## Carry-only tracking error (m), ideal condition", "",
          "The object error while it is carried (pick and place stages), the metric before the Task issue.", ""]
    table(data, "ideal", IDEAL, OBJECTS, "carry_error", L, all_row=True)
    L += ["", "## Placed (success rate) / dropped, ideal condition", ""]
    L += ["| object | goals × masses |" + "".join(" %s |" % NAMES[m] for m in IDEAL), "|" + "---|" * (2 + len(IDEAL))]
    for obj in OBJECTS:
        got, keys = data.shared("ideal", obj, MASSES, IDEAL)
        L.append("| %s | %d |" % (obj, len(keys)) + "".join(" %s |" % rate(got[m]) for m in IDEAL))
    L += ["", "## Per object and mass: tracking error over all T (m), ideal condition", ""]
    L += ["| object | kg | goals |" + "".join(" %s |" % NAMES[m] for m in IDEAL), "|" + "---|" * (3 + len(IDEAL))]
    for obj in OBJECTS:
        for m in MASSES:
            got, keys = data.shared("ideal", obj, [m], IDEAL)
            if not keys:
                continue
            best = min(IDEAL, key=lambda x: mean(col(got[x], "tracking_error")))
            L.append("| %s | %s | %d |" % (obj, m, len(keys)) + "".join(
                (" **%.4f** |" if x == best else " %.4f |") % mean(col(got[x], "tracking_error")) for x in IDEAL))
    L += ["", "## Real condition (joint friction, state noise, one tick of delay): tracking error over all T (m)", ""]
    table(data, "real", REAL, OBJECTS, "tracking_error", L)
    L += ["", "| object | goals × masses |" + "".join(" %s placed / dropped |" % NAMES[m] for m in REAL),
          "|" + "---|" * (2 + len(REAL))]
    for obj in OBJECTS:
        got, keys = data.shared("real", obj, MASSES, REAL)
        L.append("| %s | %d |" % (obj, len(keys)) + "".join(" %s |" % rate(got[m]) for m in REAL))
    L += ["", "## Internal force and peak torque per method (mean over episodes of each episode's maximum)", "",
          "| condition | method | episodes | max internal force (N) | max \\|τ\\| (Nm) | infeasible ticks |",
          "|---|---|---|---|---|---|"]
    for cond, methods in (("ideal", IDEAL), ("real", REAL)):
        for m in methods:
            rs = [r for r in rows if r["condition"] == cond and r["method"] == m]
            if rs:
                L.append("| %s | %s | %d | %.1f | %.1f | %.1f |" % (cond, NAMES[m], len(rs), mean(col(rs, "max_internal_force")),
                                                               mean(col(rs, "max_abs_torque")), mean(col(rs, "infeasible_ticks"))))
    L += ["", "## The paper's orderings, checked", ""]
    for a_, b_ in ORDERINGS:
        wins, n = ordering_wins(data, "ideal", IDEAL, a_, b_)
        L.append("- %s < %s: %d of %d objects" % (NAMES[a_], NAMES[b_], wins, n))
    L += ["", "Episode by episode, pooled over the objects (A lower on what share of the shared episodes; mean "
          "paired difference A − B, 95 % interval):", ""]
    paired_table(data, L)
    L += ["", "Per object, ideal condition:", "",
          "| A < B |" + "".join(" %s |" % o for o in OBJECTS), "|" + "---|" * (1 + len(OBJECTS))]
    for a_, b_ in ORDERINGS:
        L.append("| %s < %s |" % (NAMES[a_], NAMES[b_]) + "".join(
            " %s |" % paired_cell(paired(data, "ideal", IDEAL, a_, b_, [o])) for o in OBJECTS))
    open(os.path.join(a.dir, "report.md"), "w").write("\n".join(L) + "\n")
    if not a.no_figures:
        spread_figure(data, a.dir)
        force_figure(data, a.dir)
    if a.readme:
        text = open(a.readme).read()
        open(a.readme, "w").write(splice(text, readme_section(data, rows, "results/eval/episodes.csv")))
        print("readme: %s results section rewritten" % a.readme)
    print("report: %s (%d episodes)" % (os.path.join(a.dir, "report.md"), len(rows)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
