#!/usr/bin/env python3
"""Plots error-bound maps of hocbf-sim as heat maps (the paper's Figs. 4 and 5).

    plot_bound_map.py MAP_DIR [MAP_DIR...] -o OUT.png
                      [--column eps_prop2|eps_feasible|both] [--vmax V]

Each MAP_DIR is the output of `hocbf-sim bound-map`: bound_map.csv (header
x,y,eps_prop2,eps_feasible on a regular grid, empty cells inside an obstacle)
and bound_map.yaml (v, theta, obstacles, input_bounds). One row of panels per
MAP_DIR; `both` puts eps_prop2 and eps_feasible side by side. All panels share
one colour scale so that maps can be compared by colour.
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
from matplotlib import patheffects, transforms  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

BOUND_COLUMNS = ("eps_prop2", "eps_feasible")
TITLES = {"eps_prop2": "ε from Proposition 2", "eps_feasible": "largest feasible ε"}


class InputError(Exception):
    """A problem with the user's input: reported in one line, exit code 2."""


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
    for key in ("v", "theta"):
        if not isinstance(data.get(key), (int, float)):
            raise InputError(f"{path}: {key}: a number is required")
    return data


def cell_edges(centres):
    """Cell boundaries around sorted, evenly spaced centres (pcolormesh wants edges)."""
    if len(centres) == 1:
        return np.array([centres[0] - 0.5, centres[0] + 0.5])
    mid = (centres[:-1] + centres[1:]) / 2
    return np.concatenate(([2 * centres[0] - mid[0]], mid, [2 * centres[-1] - mid[-1]]))


class BoundMap:
    """One bound-map directory: grid axes, one masked 2-D array per column, metadata."""

    def __init__(self, directory):
        self.directory = directory
        self.name = os.path.basename(os.path.normpath(directory))
        csv_path = os.path.join(directory, "bound_map.csv")
        self.meta = read_yaml(os.path.join(directory, "bound_map.yaml"))
        self._read_grid(csv_path)

    def _read_grid(self, path):
        try:
            with open(path, newline="") as f:
                rows = [r for r in csv.reader(f) if r]
        except OSError as e:
            raise InputError(f"{path}: {e.strerror}")
        if not rows:
            raise InputError(f"{path}: empty file (a header line was expected)")
        header = rows[0]
        for name in ("x", "y") + BOUND_COLUMNS:
            if name not in header:
                raise InputError(f"{path}: missing column {name}")
        index = {name: header.index(name) for name in header}
        body = rows[1:]
        if not body:
            raise InputError(f"{path}: no rows")
        values = np.full((len(body), len(header)), np.nan)
        for line, row in enumerate(body, start=2):
            if len(row) != len(header):
                raise InputError(f"{path}:{line}: {len(row)} cells, the header has {len(header)}")
            for j, cell in enumerate(row):
                if cell.strip():
                    try:
                        values[line - 2, j] = float(cell)
                    except ValueError:
                        raise InputError(f"{path}:{line}: {header[j]}: '{cell}' is not a number")
        x, y = values[:, index["x"]], values[:, index["y"]]
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(y))):
            raise InputError(f"{path}: every row needs x and y")
        # Place each row by its own coordinates, so the writer's loop order
        # (x fastest or y fastest) does not matter; then insist that the
        # rows fill the grid exactly once, which is what "regular" means here.
        self.xs, ix = np.unique(x, return_inverse=True)
        self.ys, iy = np.unique(y, return_inverse=True)
        if len(body) != len(self.xs) * len(self.ys):
            raise InputError(f"{path}: {len(body)} rows do not form a grid of "
                             f"{len(self.xs)} x values by {len(self.ys)} y values")
        seen = np.zeros((len(self.ys), len(self.xs)), dtype=bool)
        seen[iy, ix] = True
        if not seen.all():
            raise InputError(f"{path}: some (x, y) cells appear twice and others never")
        self.grids = {}
        for name in BOUND_COLUMNS:
            grid = np.full((len(self.ys), len(self.xs)), np.nan)
            grid[iy, ix] = values[:, index[name]]
            self.grids[name] = np.ma.masked_invalid(grid)

    def obstacles(self):
        return [tuple(float(v) for v in o) for o in self.meta.get("obstacles") or []]

    def subtitle(self):
        theta = float(self.meta["theta"])
        text = f"v = {self.meta['v']:g} m/s, θ = {format_angle(theta)}"
        bounds = self.meta.get("input_bounds") or {}
        limits = []
        for key, symbol, unit in (("a", "a", "m/s²"), ("omega", "ω", "rad/s")):
            lo_hi = bounds.get(key)
            if isinstance(lo_hi, (list, tuple)) and len(lo_hi) == 2:
                limits.append(f"{symbol} ∈ [{lo_hi[0]:g}, {lo_hi[1]:g}] {unit}")
        return text + ("\n" + ", ".join(limits) if limits else "")


def format_angle(theta):
    """θ as a multiple of π when it is one of the usual headings, else in rad."""
    for num, den in ((0, 1), (1, 4), (1, 2), (3, 4), (1, 1), (-1, 4), (-1, 2), (-3, 4), (-1, 1),
                     (3, 2), (2, 1)):
        if math.isclose(theta, num * math.pi / den, abs_tol=1e-9):
            if num == 0:
                return "0"
            sign = "-" if num < 0 else ""
            n = abs(num)
            return f"{sign}{'' if n == 1 else n}π" + ("" if den == 1 else f"/{den}")
    return f"{theta:.3g} rad"


def draw_heading(ax, theta):
    """An arrow in the panel's upper-left corner pointing along the heading θ.

    Head and tail are offset in points from a fixed spot, so the arrow's angle
    is true on screen whatever the axes' aspect; a dark outline keeps it
    visible on any colour of the map."""
    half = 14.0  # points
    dx, dy = half * math.cos(theta), half * math.sin(theta)
    head = transforms.offset_copy(ax.transAxes, fig=ax.figure, x=dx, y=dy, units="points")
    ax.annotate("", xy=(0.12, 0.80), xycoords=head, xytext=(-2 * dx, -2 * dy),
                textcoords="offset points",
                arrowprops=dict(arrowstyle="-|>", color="white", linewidth=2.0,
                                mutation_scale=14, shrinkA=0, shrinkB=0,
                                path_effects=[patheffects.withStroke(linewidth=4,
                                                                     foreground="black")]))
    ax.text(0.03, 0.97, "heading", transform=ax.transAxes, ha="left", va="top", fontsize=7,
            color="white", path_effects=[patheffects.withStroke(linewidth=2, foreground="black")])


def draw_panel(ax, bmap, column, vmin, vmax, cmap):
    mesh = ax.pcolormesh(cell_edges(bmap.xs), cell_edges(bmap.ys), bmap.grids[column],
                         cmap=cmap, vmin=vmin, vmax=vmax, shading="flat")
    for xo, yo, r in bmap.obstacles():
        ax.add_patch(Circle((xo, yo), r, facecolor="0.35", edgecolor="white", linewidth=1.2,
                            zorder=3))
    draw_heading(ax, float(bmap.meta["theta"]))
    ax.set_aspect("equal")
    ax.set_xlim(cell_edges(bmap.xs)[[0, -1]])
    ax.set_ylim(cell_edges(bmap.ys)[[0, -1]])
    ax.set_xlabel("x̂ (m)")
    ax.set_ylabel("ŷ (m)")
    ax.set_title(f"{bmap.name}: {TITLES[column]}\n{bmap.subtitle()}", fontsize=9)
    return mesh


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("maps", nargs="+", metavar="MAP_DIR")
    p.add_argument("-o", "--output", required=True, metavar="OUT.png")
    p.add_argument("--column", choices=BOUND_COLUMNS + ("both",), default="eps_prop2")
    p.add_argument("--vmax", type=float,
                   help="top of the shared colour scale (default: the largest value shown)")
    return p.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    try:
        maps = [BoundMap(d) for d in args.maps]
    except InputError as e:
        print(f"plot_bound_map: {e}", file=sys.stderr)
        return 2
    columns = list(BOUND_COLUMNS) if args.column == "both" else [args.column]

    shown = [m.grids[c].compressed() for m in maps for c in columns]
    shown = np.concatenate(shown) if shown else np.array([])
    if shown.size == 0:
        print("plot_bound_map: every cell is empty (all inside obstacles?)", file=sys.stderr)
        return 2
    vmin = min(0.0, float(shown.min()))
    vmax = args.vmax if args.vmax is not None else float(shown.max())
    if vmax <= vmin:
        vmax = vmin + 1.0  # a constant map still needs a scale
    cmap = plt.get_cmap("viridis").copy()
    cmap.set_bad("0.85")  # cells without a value, outside the drawn obstacle

    # The panel size follows the grid's aspect so that tall maps are not squashed.
    span_x = np.ptp(cell_edges(maps[0].xs))
    span_y = np.ptp(cell_edges(maps[0].ys))
    panel_w = 5.0
    panel_h = min(8.0, max(2.5, panel_w * span_y / span_x)) + 0.9
    fig, axes = plt.subplots(len(maps), len(columns), squeeze=False,
                             figsize=(panel_w * len(columns) + 0.8, panel_h * len(maps)))
    for row, bmap in enumerate(maps):
        for col, column in enumerate(columns):
            ax = axes[row][col]
            mesh = draw_panel(ax, bmap, column, vmin, vmax, cmap)
            bar = fig.colorbar(mesh, ax=ax, fraction=0.046, pad=0.04,
                               extend="max" if args.vmax is not None else "neither")
            bar.set_label("error bound ε (m)")
    fig.tight_layout()
    try:
        fig.savefig(args.output, dpi=150)
    except OSError as e:
        print(f"plot_bound_map: {args.output}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
