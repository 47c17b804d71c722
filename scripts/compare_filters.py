#!/usr/bin/env python3
"""Table and figure of the baseline comparison (docs/baselines.md).

  compare_filters.py DIR [--figure FILE.png] [--markdown]

DIR holds one sweep output per system (DIR/unicycle/sweep.csv,
DIR/double_integrator/sweep.csv, DIR/acc/sweep.csv: what
`scripts/study.sh baselines` writes); every sweep's grid is sensing.error x
filter.type. For each system, error model and filter it prints:
  runs, collisions (true h < 0 entered) with the rate's 95 % Wilson interval,
  closest approach (median and minimum of min_distance, m),
  conservativeness: the median final distance to the goal minus that of the
    unfiltered (`none`) runs under the same error model (m; planar systems),
    or for ACC (no goal) the median smallest true barrier value min_h (m,
    the gap kept beyond the headway: larger is more conservative),
  mean |u - u_perf| over the steps of the kept trajectories (DIR/SYSTEM/runs/,
    when the sweep kept them; else '-'),
  infeasible steps (mean per run) and failed runs.
The figure (needs matplotlib): one panel per system, collision rate (with its
Wilson interval) against the conservativeness, one point per filter and error
model. Exit status 0, or 2 on bad input.
"""
import argparse
import csv
import math
import os
import statistics
import sys

SYSTEMS = ["unicycle", "double_integrator", "acc"]
FILTER_ORDER = ["none", "hocbf", "ho-mr-cbf", "inflated", "issf", "tissf", "rcbf", "trcbf"]


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def error_label(text):
    """'{type: random_bias, magnitude: 1.0}' -> 'random_bias 1.0'."""
    t = text.strip("{} ")
    kind = t.split(",")[0].split(":", 1)[1].strip() if t.startswith("type") else t
    if "magnitude" in t:
        return kind + " " + t.split("magnitude:")[1].strip(" }")
    if "bias" in t:
        return kind + " " + t.split("bias:")[1].strip(" {}").replace(" ", "")
    return kind


def mean_correction(run_dir):
    """Mean |u - u_perf| over the steps of one kept trajectory."""
    path = os.path.join(run_dir, "trajectory.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return float("nan")
    names = [c[len("u_perf_"):] for c in rows[0] if c.startswith("u_perf_")]
    total = 0.0
    for r in rows:
        total += math.sqrt(sum((float(r["u_" + n]) - float(r["u_perf_" + n])) ** 2
                               for n in names))
    return total / len(rows)


def read_system(directory):
    path = os.path.join(directory, "sweep.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or "filter.type" not in rows[0] or "sensing.error" not in rows[0]:
        raise ValueError(f"{path}: not a sweep over sensing.error x filter.type")
    groups = {}
    for r in rows:
        groups.setdefault((r["sensing.error"], r["filter.type"]), []).append(r)
    runs_dir = os.path.join(directory, "runs")
    return groups, runs_dir if os.path.isdir(runs_dir) else None


def summarise(system, groups, runs_dir):
    out = []
    errors = []
    for (err, _ftype) in groups:
        if err not in errors:
            errors.append(err)
    planar = system != "acc"
    for err in errors:
        ref = groups.get((err, "none"), [])
        ref_goal = [float(r["final_goal_distance"]) for r in ref if r["error"] == ""]
        ref_median = statistics.median(ref_goal) if ref_goal else float("nan")
        for ftype in FILTER_ORDER:
            rows = groups.get((err, ftype))
            if not rows:
                continue
            ok = [r for r in rows if r["error"] == ""]
            n = len(rows)
            k = sum(1 for r in ok if r["collided"] == "1")
            lo, hi = wilson(k, n)
            dist = [float(r["min_distance"]) for r in ok]
            if planar:
                goal = [float(r["final_goal_distance"]) for r in ok]
                cons = statistics.median(goal) - ref_median if goal else float("nan")
            else:
                hs = [float(r["min_h"]) for r in ok]
                cons = statistics.median(hs) if hs else float("nan")
            corr = "-"
            if runs_dir:
                vals = []
                for r in ok:
                    d = os.path.join(runs_dir, "run-%06d" % int(r["run"]))
                    if os.path.isfile(os.path.join(d, "trajectory.csv")):
                        vals.append(mean_correction(d))
                if vals:
                    corr = "%.4g" % statistics.mean(vals)
            infeasible = statistics.mean(int(r["infeasible_steps"]) for r in ok) if ok else 0.0
            out.append({
                "system": system, "error": error_label(err), "filter": ftype, "runs": n,
                "collisions": k, "rate": k / n if n else float("nan"), "lo": lo, "hi": hi,
                "closest_median": statistics.median(dist) if dist else float("nan"),
                "closest_min": min(dist) if dist else float("nan"),
                "conservativeness": cons, "correction": corr, "infeasible": infeasible,
                "failed": n - len(ok),
            })
    return out


def print_table(entries, markdown):
    head = ["system", "error model", "filter", "runs", "collisions", "rate [95% CI]",
            "closest med / min (m)", "conservativeness", "mean |u-u_perf|",
            "infeasible/run", "failed"]
    lines = []
    for e in entries:
        lines.append([e["system"], e["error"], e["filter"], str(e["runs"]), str(e["collisions"]),
                      "%.3f [%.3f, %.3f]" % (e["rate"], e["lo"], e["hi"]),
                      "%.3g / %.3g" % (e["closest_median"], e["closest_min"]),
                      "%+.3g" % e["conservativeness"], e["correction"],
                      "%.1f" % e["infeasible"], str(e["failed"])])
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for l in lines:
            print("| " + " | ".join(l) + " |")
    else:
        widths = [max(len(r[i]) for r in lines + [head]) for i in range(len(head))]
        for r in [head] + lines:
            print("  ".join(c.ljust(w) for c, w in zip(r, widths)))


def plot(entries, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("compare_filters.py: no matplotlib, no figure (scripts/find_python.sh)",
              file=sys.stderr)
        return
    systems = [s for s in SYSTEMS if any(e["system"] == s for e in entries)]
    fig, axes = plt.subplots(1, len(systems), figsize=(5.5 * len(systems), 4.5), squeeze=False)
    markers = dict(zip(FILTER_ORDER, "os^vDPX*"))
    for ax, system in zip(axes[0], systems):
        errs = []
        for e in entries:
            if e["system"] == system and e["error"] not in errs:
                errs.append(e["error"])
        colours = {err: "C%d" % i for i, err in enumerate(errs)}
        for e in entries:
            if e["system"] != system:
                continue
            ax.errorbar(e["conservativeness"], e["rate"],
                        yerr=[[e["rate"] - e["lo"]], [e["hi"] - e["rate"]]],
                        marker=markers.get(e["filter"], "o"), color=colours[e["error"]],
                        linestyle="none", capsize=2)
        for f, m in markers.items():
            ax.plot([], [], marker=m, color="k", linestyle="none", label=f)
        for err, c in colours.items():
            ax.plot([], [], marker="s", color=c, linestyle="none", label=err)
        ax.set_title(system)
        ax.set_xlabel("median min_h (m)" if system == "acc"
                      else "final goal distance - unfiltered's (m)")
        ax.set_ylabel("collision rate (95 % Wilson)")
        ax.set_ylim(-0.05, 1.05)
        ax.grid(True, alpha=0.3)
    axes[0][-1].legend(fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--figure")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    entries = []
    found = False
    for system in SYSTEMS:
        d = os.path.join(a.dir, system)
        if not os.path.isfile(os.path.join(d, "sweep.csv")):
            continue
        found = True
        try:
            groups, runs_dir = read_system(d)
        except (ValueError, KeyError) as err:
            print(f"compare_filters.py: {err}", file=sys.stderr)
            return 2
        entries += summarise(system, groups, runs_dir)
    if not found:
        print(f"compare_filters.py: no SYSTEM/sweep.csv under {a.dir}", file=sys.stderr)
        return 2
    print_table(entries, a.markdown)
    if a.figure:
        plot(entries, a.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
