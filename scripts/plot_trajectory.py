#!/usr/bin/env python3
"""Plots closed-loop runs of hocbf-sim: true and estimated paths, the error
boxes around the estimate, the obstacles, the goal and where a run first
entered an obstacle (the paper's Figs. 1 to 3).

    plot_trajectory.py RUN_DIR [RUN_DIR...] -o OUT.png [--labels A,B,...]
                       [--box-every SECONDS] [--title T] [--panels]

Each RUN_DIR is the output of `hocbf-sim run`: trajectory.csv and summary.yaml
(whose `scenario` block gives the filter, epsilon, goal and obstacles).
Exit codes: 0 written, 2 bad input, 1 no usable Python (see find_python.sh).
"""
import os
import sys


from plot_interpreter import ensure_plotting_interpreter  # noqa: E402

ensure_plotting_interpreter(__file__)

import argparse  # noqa: E402
import csv  # noqa: E402
import math  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch, Rectangle  # noqa: E402

REQUIRED_COLUMNS = ("t", "x", "y", "x_hat", "y_hat", "h", "h_hat")


class InputError(Exception):
    """A problem with the user's input: reported in one line, exit code 2."""


def read_csv_columns(path):
    """Returns {column: float array}; empty cells and 'nan' become NaN."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    if not rows:
        raise InputError(f"{path}: empty file (a header line was expected)")
    header, body = rows[0], [r for r in rows[1:] if r]
    columns = {name: np.full(len(body), np.nan) for name in header}
    for line, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{line}: {len(row)} cells, the header has {len(header)}")
        for name, cell in zip(header, row):
            if cell.strip():
                try:
                    columns[name][line - 2] = float(cell)
                except ValueError:
                    raise InputError(f"{path}:{line}: {name}: '{cell}' is not a number")
    return columns


def read_yaml(path):
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}")
    except yaml.YAMLError as e:
        raise InputError(f"{path}: not valid YAML: {e}")
    if not isinstance(data, dict):
        raise InputError(f"{path}: a mapping was expected")
    return data


class Run:
    """One run directory's trajectory and the summary facts the plot needs."""

    def __init__(self, directory):
        self.directory = directory
        self.name = os.path.basename(os.path.normpath(directory))
        self.traj = read_csv_columns(os.path.join(directory, "trajectory.csv"))
        missing = [c for c in REQUIRED_COLUMNS if c not in self.traj]
        if missing:
            raise InputError(
                f"{directory}/trajectory.csv: missing column(s) {', '.join(missing)}")
        if len(self.traj["t"]) == 0:
            raise InputError(f"{directory}/trajectory.csv: no rows")
        summary_path = os.path.join(directory, "summary.yaml")
        self.summary = read_yaml(summary_path)
        scenario = self.summary.get("scenario")
        if not isinstance(scenario, dict):
            raise InputError(f"{summary_path}: no 'scenario' block (filter, epsilon, goal, "
                             "obstacles); rerun with a hocbf-sim that writes it")
        self.filter = str(scenario.get("filter", "?"))
        self.epsilon = float(scenario.get("epsilon", 0.0))
        self.goal = scenario.get("goal")
        self.obstacles = [tuple(float(v) for v in o) for o in scenario.get("obstacles") or []]

    def collision_point(self):
        """Where the true path first enters an obstacle, or None.

        The summary's collision_time is the integrator's exact entry time, so
        it is preferred to the first sampled row with h < 0, which can be a
        step late (or miss a brief entry altogether)."""
        t, x, y, h = (self.traj[c] for c in ("t", "x", "y", "h"))
        entry_time = self.summary.get("collision_time")
        if self.summary.get("collided") is True and isinstance(entry_time, (int, float)) \
                and entry_time >= 0 and math.isfinite(entry_time):
            return float(np.interp(entry_time, t, x)), float(np.interp(entry_time, t, y))
        inside = np.nonzero(h < 0)[0]
        if len(inside):
            return float(x[inside[0]]), float(y[inside[0]])
        return None

    def box_rows(self, every):
        """Row indices of the first sample at or after each multiple of `every` seconds."""
        t = self.traj["t"]
        if every <= 0:
            return np.array([], dtype=int)
        slots = np.floor((t - t[0]) / every + 1e-9)
        return np.nonzero(np.diff(np.concatenate(([-1.0], slots))) > 0)[0]


def unique_obstacles(runs):
    seen = []
    for run in runs:
        for o in run.obstacles:
            if not any(np.allclose(o, s) for s in seen):
                seen.append(o)
    return seen


def draw_paths(ax, runs, labels, box_every, box_eps=None):
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for o in unique_obstacles(runs):
        if len(o) == 5 and (o[3] != 0.0 or o[4] != 0.0):
            # A moving obstacle [xo, yo, D, vx, vy]: its centre's path over
            # the runs' time, the circle at t = 0 (faint) and at the end.
            t_end = max(float(r.traj["t"][-1]) for r in runs)
            end = (o[0] + o[3] * t_end, o[1] + o[4] * t_end)
            ax.plot([o[0], end[0]], [o[1], end[1]], linestyle=":", color="0.3", zorder=1)
            ax.add_patch(Circle((o[0], o[1]), o[2], facecolor="0.55", edgecolor="0.2",
                                linewidth=1.0, alpha=0.3, zorder=1))
            ax.add_patch(Circle(end, o[2], facecolor="0.55", edgecolor="0.2",
                                linewidth=1.0, alpha=0.8, zorder=1))
            continue
        ax.add_patch(Circle((o[0], o[1]), o[2], facecolor="0.55", edgecolor="0.2",
                            linewidth=1.0, alpha=0.8, zorder=1))
    goals = {tuple(r.goal) for r in runs if r.goal is not None}
    for g in goals:
        ax.plot(g[0], g[1], marker="*", markersize=16, color="gold", markeredgecolor="black",
                linestyle="none", zorder=6)

    handles = []
    for i, (run, label) in enumerate(zip(runs, labels)):
        c = colours[i % len(colours)]
        tr = run.traj
        # Boxes first so the paths stay visible on top of them.
        for k in run.box_rows(box_every):
            e = run.epsilon if box_eps is None else box_eps
            ax.add_patch(Rectangle((tr["x_hat"][k] - e, tr["y_hat"][k] - e), 2 * e, 2 * e,
                                   facecolor=c, edgecolor=c, alpha=0.12, linewidth=0.8,
                                   zorder=2))
        ax.plot(tr["x"], tr["y"], color=c, linewidth=1.8, zorder=4)
        ax.plot(tr["x_hat"], tr["y_hat"], color=c, linewidth=1.4, linestyle="--", zorder=4)
        hit = run.collision_point()
        if hit is not None:
            ax.plot(*hit, marker="X", markersize=11, color="red", markeredgecolor="black",
                    linestyle="none", zorder=7)
        handles.append(Line2D([], [], color=c, linewidth=2.5, label=label))

    # A key for the line styles and symbols, shared by every run.
    handles += [
        Line2D([], [], color="black", linewidth=1.8, label="true path"),
        Line2D([], [], color="black", linewidth=1.4, linestyle="--", label="estimated path"),
        Patch(facecolor="black", alpha=0.15, edgecolor="black",
              label=f"error box (every {box_every:g} s)"),
        Patch(facecolor="0.55", edgecolor="0.2", label="obstacle"),
        Line2D([], [], marker="*", markersize=12, color="gold", markeredgecolor="black",
               linestyle="none", label="goal"),
    ]
    if any(r.collision_point() is not None for r in runs):
        handles.append(Line2D([], [], marker="X", markersize=9, color="red",
                              markeredgecolor="black", linestyle="none",
                              label="first entry into obstacle"))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.grid(True, linewidth=0.4, alpha=0.5)
    ax.autoscale_view()
    return handles


def draw_barriers(ax, runs, labels):
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (run, label) in enumerate(zip(runs, labels)):
        c = colours[i % len(colours)]
        ax.plot(run.traj["t"], run.traj["h"], color=c, linewidth=1.5)
        ax.plot(run.traj["t"], run.traj["h_hat"], color=c, linewidth=1.2, linestyle="--")
    ax.axhline(0.0, color="red", linewidth=0.8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("h (solid), ĥ (dashed)")
    ax.grid(True, linewidth=0.4, alpha=0.5)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", metavar="RUN_DIR")
    p.add_argument("-o", "--output", required=True, metavar="OUT.png")
    p.add_argument("--labels", help="comma-separated legend labels, one per RUN_DIR")
    p.add_argument("--box-every", type=float, default=1.0, metavar="SECONDS",
                   help="draw an error box around the estimate every SECONDS (default 1; "
                        "0 draws none)")
    p.add_argument("--box-eps", type=float, default=None, metavar="M",
                   help="half-width of the error boxes for every run (default: each run's "
                        "filter epsilon; a plain HOCBF run has none, so give the real error "
                        "bound here to draw its boxes)")
    p.add_argument("--title")
    p.add_argument("--panels", action="store_true",
                   help="add a row below with h(t) and h_hat(t)")
    args = p.parse_args(argv)
    if args.box_every < 0:
        p.error("--box-every must be >= 0")
    return args


def main(argv):
    args = parse_args(argv)
    try:
        runs = [Run(d) for d in args.runs]
        if args.labels is not None:
            labels = args.labels.split(",")
            if len(labels) != len(runs):
                raise InputError(f"--labels has {len(labels)} label(s) for {len(runs)} run(s)")
        else:
            labels = [f"{r.name} ({r.filter})" for r in runs]
    except InputError as e:
        print(f"plot_trajectory: {e}", file=sys.stderr)
        return 2

    if args.panels:
        fig, (ax, ax_h) = plt.subplots(2, 1, figsize=(8, 8.5),
                                       gridspec_kw={"height_ratios": [3, 1.2]})
    else:
        fig, ax = plt.subplots(figsize=(8, 6.5))
    handles = draw_paths(ax, runs, labels, args.box_every, args.box_eps)
    ax.legend(handles=handles, loc="best", fontsize=8, framealpha=0.9)
    if args.title:
        ax.set_title(args.title)
    if args.panels:
        draw_barriers(ax_h, runs, labels)
    fig.tight_layout()
    try:
        fig.savefig(args.output, dpi=150)
    except OSError as e:
        print(f"plot_trajectory: {args.output}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
