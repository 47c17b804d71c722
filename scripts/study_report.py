#!/usr/bin/env python3
"""Report of a Monte Carlo study: study_report.py SWEEP_CSV [--sweep FILE] [--expect ...]

Prints, for each grid point of the sweep (normally each filter.type):
runs, collision rate with a 95 % Wilson interval, the closest-approach
distribution (min, 5th percentile, median, max of min_distance), infeasible
steps (total, runs with any), MPC fallback steps and failed runs.

Then it CHECKS the expectation of issue 6 and prints PASS or FAIL for each
point it applies to:
  - ho-mr-cbf / mr-cbf whose real error is within the eps it assumes: no
    collision in any run (and no failed run, which would hide one);
  - hocbf / cbf under a non-zero error: at least one collision.
A robust filter facing an error larger than its eps gets no expectation (the
guarantee does not cover it); its numbers are printed as INFO.

Whether the error is within eps is read from the sweep: the sweep file named
in shard.yaml beside SWEEP_CSV (or --sweep), its base scenario, its `set:`
overrides and the row's grid values. --expect within|beyond|none overrides
that. Exit status: 0 when every check passed, 1 when one failed, 2 on bad
input. Needs only the Python standard library, plus PyYAML to read the sweep
file (not needed with --expect).
"""
import argparse
import csv
import math
import os
import sys

ROBUST = ("ho-mr-cbf", "mr-cbf")
NOMINAL = ("hocbf", "cbf")


def wilson(k, n, z=1.959963984540054):
    """95 % Wilson score interval of a binomial proportion k/n."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def percentile(sorted_values, q):
    """Linear-interpolation percentile (numpy's default) of sorted values."""
    if not sorted_values:
        return float("nan")
    pos = q * (len(sorted_values) - 1)
    lo = int(math.floor(pos))
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (sorted_values[hi] - sorted_values[lo]) * (pos - lo)


# --- reading the sweep's scenario keys -------------------------------------


def set_path(tree, path, value):
    """Applies a dotted override like `hocbf-sim --set` (replaces the subtree)."""
    keys = path.split(".")
    node = tree
    for k in keys[:-1]:
        if isinstance(node, list):
            node = node[int(k)]
        else:
            node = node.setdefault(k, {})
    last = keys[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def get_path(tree, path, default=None):
    node = tree
    for k in path.split("."):
        if isinstance(node, list):
            try:
                node = node[int(k)]
            except (ValueError, IndexError):
                return default
        elif isinstance(node, dict) and k in node:
            node = node[k]
        else:
            return default
    return node


def load_sweep(sweep_file):
    import yaml  # only needed here

    with open(sweep_file) as f:
        sweep = yaml.safe_load(f)
    base = os.path.join(os.path.dirname(sweep_file), sweep["base"])
    with open(base) as f:
        scenario = yaml.safe_load(f) or {}
    for key, value in (sweep.get("set") or {}).items():
        set_path(scenario, key, value)
    return sweep, scenario


def error_norm(scenario):
    """Largest norm the scenario's sensing error can reach (m)."""
    error = get_path(scenario, "sensing.error", {}) or {}
    kind = error.get("type", "none")
    if kind == "none":
        return 0.0
    if kind == "constant_bias":
        bias = error.get("bias", {}) or {}
        return math.hypot(float(bias.get("x", 0.0)), float(bias.get("y", 0.0)))
    return float(error.get("magnitude", 0.0))


def find_sweep_file(csv_path):
    manifest = os.path.join(os.path.dirname(os.path.abspath(csv_path)), "shard.yaml")
    if not os.path.exists(manifest):
        return None
    with open(manifest) as f:
        for line in f:
            if line.startswith("sweep:"):
                path = line.split(":", 1)[1].strip().strip('"')
                return path if os.path.exists(path) else None
    return None


# --- the report -------------------------------------------------------------


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_csv")
    ap.add_argument("--sweep", help="the sweep file (default: the one shard.yaml names)")
    ap.add_argument("--expect", choices=["auto", "within", "beyond", "none"], default="auto",
                    help="whether the real error is within the robust filter's eps "
                    "(default: read from the sweep file)")
    ap.add_argument("--title", default=None)
    args = ap.parse_args()

    try:
        with open(args.sweep_csv, newline="") as f:
            rows = list(csv.DictReader(f))
            header = rows[0].keys() if rows else []
    except OSError as e:
        print(f"study_report: {e}", file=sys.stderr)
        return 2
    if not rows:
        print(f"study_report: {args.sweep_csv}: no runs", file=sys.stderr)
        return 2
    header = list(header)
    if "run" not in header or "seed" not in header:
        print(f"study_report: {args.sweep_csv}: not a sweep.csv (no run/seed columns)",
              file=sys.stderr)
        return 2
    grid_keys = header[header.index("run") + 1:header.index("seed")]

    scenario = None
    if args.expect == "auto":
        sweep_file = args.sweep or find_sweep_file(args.sweep_csv)
        if sweep_file is None:
            print("study_report: cannot find the sweep file (no shard.yaml beside the csv); "
                  "pass --sweep FILE or --expect", file=sys.stderr)
            return 2
        try:
            _, scenario = load_sweep(sweep_file)
        except ImportError:
            print("study_report: PyYAML is needed to read the sweep file; use "
                  "scripts/find_python.sh's interpreter or pass --expect", file=sys.stderr)
            return 2

    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in grid_keys), []).append(r)

    title = args.title or args.sweep_csv
    print(f"study: {title}")
    print(f"runs: {len(rows)}, grid: {', '.join(grid_keys) or '(none)'}")
    checks = []
    for key, runs in groups.items():
        label = ", ".join(f"{k}={v}" for k, v in zip(grid_keys, key)) or "all runs"
        ok = [r for r in runs if not r["error"]]
        failed = len(runs) - len(ok)
        n = len(ok)
        collisions = sum(1 for r in ok if r["collided"] == "1")
        lo, hi = wilson(collisions, n)
        dist = sorted(float(r["min_distance"]) for r in ok)
        infeasible = [int(r["infeasible_steps"]) for r in ok]
        fallback = [int(r["mpc_fallback_steps"]) for r in ok]
        goal = sum(1 for r in ok if r["reached_goal"] == "1")
        print()
        print(f"[{label}]")
        print(f"  runs                 {len(runs)} ({failed} failed)")
        print(f"  collisions           {collisions} of {n}: rate {collisions / n if n else float('nan'):.4f}"
              f", 95% Wilson interval [{lo:.4f}, {hi:.4f}]")
        if dist:
            print(f"  min_distance (m)     min {dist[0]:.4f}, p5 {percentile(dist, 0.05):.4f}, "
                  f"median {percentile(dist, 0.5):.4f}, max {dist[-1]:.4f}")
        print(f"  infeasible steps     {sum(infeasible)} total, {sum(1 for v in infeasible if v)} runs with any")
        print(f"  MPC fallback steps   {sum(fallback)} total, {sum(1 for v in fallback if v)} runs with any")
        print(f"  reached goal         {goal} of {n}")
        if n > 1 and len({(r["min_distance"], r["collided"], r["steps"]) for r in ok}) == 1:
            print("  note                 every run has the same outcome (a deterministic error "
                  "makes the seed irrelevant):\n"
                  f"                       this is one run repeated {n} times; the interval does "
                  "not describe a population")

        # Which expectation applies to this point.
        ftype = dict(zip(grid_keys, key)).get("filter.type")
        point = None
        if scenario is not None:
            import copy
            import yaml

            point = copy.deepcopy(scenario)
            for k, v in zip(grid_keys, key):
                set_path(point, k, yaml.safe_load(v))
            ftype = ftype or get_path(point, "filter.type", "none")
        if ftype in ROBUST:
            if args.expect == "auto":
                err = error_norm(point)
                eps = float(get_path(point, "filter.epsilon", 0.0))
                within = err <= eps + 1e-12
                why = f"error norm {err:g} m {'<=' if within else '>'} eps {eps:g} m"
            else:
                within = args.expect == "within"
                why = f"--expect {args.expect}"
            if args.expect == "none" or not within:
                verdict = "INFO"
                text = f"no guarantee ({why}): {collisions} collisions"
            else:
                passed = collisions == 0 and failed == 0
                verdict = "PASS" if passed else "FAIL"
                text = f"expected no collision ({why}): {collisions} collisions, {failed} failed runs"
                checks.append(passed)
        elif ftype in NOMINAL:
            err = error_norm(point) if point is not None else None
            if args.expect == "none" or err == 0.0:
                verdict, text = "INFO", f"{collisions} collisions"
            else:
                passed = collisions > 0
                verdict = "PASS" if passed else "FAIL"
                text = f"expected collisions (the filter ignores the error): {collisions} collisions"
                checks.append(passed)
        else:
            verdict, text = "INFO", f"no expectation for filter.type {ftype}"
        print(f"  expectation          {verdict}: {text}")

    print()
    if not checks:
        print("result: no expectation checked")
        return 0
    print(f"result: {'PASS' if all(checks) else 'FAIL'} ({sum(checks)} of {len(checks)} checks passed)")
    return 0 if all(checks) else 1


if __name__ == "__main__":
    sys.exit(main())
