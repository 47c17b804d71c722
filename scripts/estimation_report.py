#!/usr/bin/env python3
"""The estimation study's report (docs/estimation.md).

  estimation_report.py DIR

DIR holds the sweeps of configs/studies/estimation/ as `scripts/study.sh
estimation` writes them: DIR/nees, DIR/gaussian, DIR/attack, each with its
sweep.csv and kept runs (runs/run-NNNNNN/{trajectory.csv,summary.yaml}).
Prints
  1. per estimator (nees): runs, the time-averaged NEES over every run and
     step against the two-sided 95 % chi-squared band chi2(N n) / N (N runs,
     n states), the share of steps whose run-averaged NEES lies in that band,
     the mean NIS, and the detector's alarms over its tests with the rate's
     95 % Wilson interval against the false-alarm key;
  2. per study (gaussian, attack) and filter: collisions with the rate's 95 %
     Wilson interval, the closest approach (min / 5th percentile / median of
     min_distance, m), conservativeness (median final distance to the goal,
     m, and mean |u - u_perf| over every step), the eps the filter used
     (median over runs of the run's mean), alarms over tests, and under the
     attack the median of the bias's largest progress along its direction.
Exit status 0, or 2 on bad input. Standard library only.
"""
import csv
import math
import os
import statistics
import sys


def gamma_p(a, x):
    """Regularised lower incomplete gamma P(a, x) (series / continued fraction)."""
    if x <= 0:
        return 0.0
    if x < a + 1:
        term = total = 1.0 / a
        n = 1
        while abs(term) > abs(total) * 1e-17 and n < 100000:
            term *= x / (a + n)
            total += term
            n += 1
        return total * math.exp(-x + a * math.log(x) - math.lgamma(a))
    tiny = 1e-300
    b = x + 1 - a
    c = 1 / tiny
    d = 1 / b
    h = d
    for i in range(1, 100000):
        an = -i * (i - a)
        b += 2
        d = an * d + b
        d = d if abs(d) > tiny else tiny
        c = b + an / c
        c = c if abs(c) > tiny else tiny
        d = 1 / d
        delta = d * c
        h *= delta
        if abs(delta - 1) < 1e-16:
            break
    return 1 - math.exp(-x + a * math.log(x) - math.lgamma(a)) * h


def chi2_quantile(p, dof):
    lo, hi = 0.0, dof + 10.0
    while gamma_p(dof / 2, hi / 2) < p:
        lo, hi = hi, hi * 2
    for _ in range(200):
        mid = (lo + hi) / 2
        if gamma_p(dof / 2, mid / 2) < p:
            lo = mid
        else:
            hi = mid
    return hi


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def read_summary(path):
    """The flat keys of summary.yaml (nested blocks as block.key)."""
    out, block = {}, ""
    with open(path) as f:
        for line in f:
            if not line.strip() or ":" not in line:
                continue
            key, _, value = line.partition(":")
            if not line.startswith(" "):
                block = key.strip() if not value.strip() else ""
                if value.strip():
                    out[key.strip()] = value.strip()
            else:
                out[(block + "." if block else "") + key.strip()] = value.strip()
    return out


def read_sweep(directory):
    path = os.path.join(directory, "sweep.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    runs = []
    for r in rows:
        run_dir = os.path.join(directory, "runs", "run-%06d" % int(r["run"]))
        if not os.path.isdir(run_dir):
            raise ValueError(f"{run_dir}: missing (the sweep must keep its trajectories)")
        with open(os.path.join(run_dir, "trajectory.csv")) as f:
            traj = list(csv.DictReader(f))
        runs.append((r, read_summary(os.path.join(run_dir, "summary.yaml")), traj))
    return runs


def filter_label(text):
    t = text.replace(" ", "")
    if "type:hocbf" in t:
        return "hocbf"
    if "from:covariance" in t:
        sigma = t.split("sigma:")[1].split("}")[0]
        return f"ho-mr-cbf, eps = {sigma} sqrt(lambda_max(P))"
    if "epsilon:" in t:
        return "ho-mr-cbf, eps = " + t.split("epsilon:")[1].split(",")[0] + " m"
    return text


def nees_report(directory):
    runs = read_sweep(directory)
    groups = {}
    for r, s, traj in runs:
        groups.setdefault(r["estimator.type"], []).append((r, s, traj))
    print("NEES and false alarms (%s, position measured, sigma 0.1 m):" % directory)
    print("| estimator | runs | time-averaged NEES | 95 % band | inside | steps in band | mean NIS |"
          " alarms / tests | rate [95 % Wilson] | key |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, members in groups.items():
        n_states = len([c for c in members[0][2][0] if c.endswith("_hat") and c != "h_hat"])
        nruns = len(members)
        steps = min(len(t) for _, _, t in members)
        lo = chi2_quantile(0.025, nruns * n_states) / nruns
        hi = chi2_quantile(0.975, nruns * n_states) / nruns
        per_step = [statistics.fmean(float(t[k]["nees"]) for _, _, t in members)
                    for k in range(steps)]
        inside = sum(lo <= v <= hi for v in per_step)
        mean_nees = statistics.fmean(float(row["nees"]) for _, _, t in members for row in t)
        alarms = sum(int(s["estimation.alarms"]) for _, s, _ in members)
        tests = sum(int(s["estimation.tested_steps"]) for _, s, _ in members)
        nis = statistics.fmean(float(row["nis"]) for _, _, t in members for row in t if row["nis"])
        key = float(members[0][1]["estimation.false_alarm_rate"])
        wl, wh = wilson(alarms, tests)
        print(f"| {name} | {nruns} | {mean_nees:.4f} | [{lo:.4f}, {hi:.4f}] | "
              f"{'yes' if lo <= mean_nees <= hi else 'NO'} | {inside}/{steps} | {nis:.4f} | "
              f"{alarms} / {tests} | {alarms / tests:.5f} [{wl:.5f}, {wh:.5f}] | {key:g} "
              f"{'inside' if wl <= key <= wh else 'OUTSIDE'} |")
    print()


def study_report(directory, title):
    runs = read_sweep(directory)
    groups = {}
    for r, s, traj in runs:
        groups.setdefault(filter_label(r["filter"]), []).append((r, s, traj))
    print(f"{title} ({directory}):")
    attack = "estimation.max_attack_bias" in runs[0][1]
    print("| filter | runs | collisions [95 % Wilson] | min_distance min / p5 / median (m) |"
          " median final goal distance (m) | mean abs(u - u_perf) | median eps (m) |"
          " alarms / tests |" + (" median largest bias (m) |" if attack else ""))
    print("|---|---|---|---|---|---|---|---|" + ("---|" if attack else ""))
    for label, members in groups.items():
        n = len(members)
        collided = sum(int(r["collided"]) for r, _, _ in members)
        lo, hi = wilson(collided, n)
        d = sorted(float(r["min_distance"]) for r, _, _ in members)
        p5 = d[int(0.05 * (n - 1))]
        goal = statistics.median(float(r["final_goal_distance"]) for r, _, _ in members)
        inputs = [c[len("u_perf_"):] for c in members[0][2][0] if c.startswith("u_perf_")]
        corr = statistics.fmean(
            math.sqrt(sum((float(row["u_" + i]) - float(row["u_perf_" + i])) ** 2 for i in inputs))
            for _, _, t in members for row in t)
        eps = statistics.median(statistics.fmean(float(row["eps"]) for row in t)
                                for _, _, t in members)
        alarms = sum(int(s["estimation.alarms"]) for _, s, _ in members)
        tests = sum(int(s["estimation.tested_steps"]) for _, s, _ in members)
        line = (f"| {label} | {n} | {collided}/{n} = {collided / n:.3f} [{lo:.4f}, {hi:.4f}] | "
                f"{d[0]:.3f} / {p5:.3f} / {statistics.median(d):.3f} | {goal:.3f} | {corr:.4f} | "
                f"{eps:.4f} | {alarms} / {tests} |")
        if attack:
            line += " %.3f |" % statistics.median(
                float(s["estimation.max_attack_bias"]) for _, s, _ in members)
        print(line)
    print()


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    root = sys.argv[1]
    try:
        if os.path.isdir(os.path.join(root, "nees")):
            nees_report(os.path.join(root, "nees"))
        if os.path.isdir(os.path.join(root, "gaussian")):
            study_report(os.path.join(root, "gaussian"), "Gaussian noise, no attack")
        if os.path.isdir(os.path.join(root, "attack")):
            study_report(os.path.join(root, "attack"), "Stealthy attack")
    except (OSError, ValueError, KeyError) as e:
        print(f"estimation_report.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
