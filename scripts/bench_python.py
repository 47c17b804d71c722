#!/usr/bin/env python3
"""The cost of hocbf.SafetyFilter from Python (docs/performance.md), not a test:

  1. per call: f(x_hat, u_perf) one row at a time, against the same rows in
     one f.batch (the library's own cost per row: the difference is what
     Python and the binding add), and f.type none (almost no library work);
  2. batched throughput: f.batch over N rows, threads 1 and 2;
  3. against scipy.optimize.minimize(method="SLSQP") on the same problem: the
     HOCBF of Fig. 1 (unicycle, obstacle at (10, 12), D = 2, p = 1.5; eps = 0,
     so the condition is linear in u) written out in numpy, min 1/2 |u - u_perf|^2
     over the input box. The two answers are compared row by row first.

The estimates are drawn as bench/filter_bench_cases.hpp draws them (outside
the obstacle within 8 m of its centre, 0.5..10 m/s, heading roughly at it,
u_perf in a(-2..4), omega(-0.5..0.5)), from numpy's generator.

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench_python.py [--rows 4096] [--repeat 5]
"""
import argparse
import os
import time

import numpy as np

import hocbf

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
FIG1 = os.path.join(ROOT, "configs", "paper", "fig1_hocbf.yaml")
CENTER, RADIUS, P = np.array([10.0, 12.0]), 2.0, 1.5
LO, HI = np.array([-5.0, -1.0]), np.array([5.0, 1.0])


def cases(n, seed=2024):
    rng = np.random.default_rng(seed)
    phi, rho = rng.uniform(-np.pi, np.pi, n), rng.uniform(2.3, 8.0, n)
    x = np.column_stack([CENTER[0] + rho * np.cos(phi), CENTER[1] + rho * np.sin(phi),
                         rng.uniform(0.5, 10.0, n), phi + np.pi + rng.uniform(-1.0, 1.0, n)])
    u = np.column_stack([rng.uniform(-2.0, 4.0, n), rng.uniform(-0.5, 0.5, n)])
    return x, u


def hocbf_condition(x):
    """F, G of the HOCBF condition F + G u >= 0 for the unicycle and the circle
    (docs/math.md: psi_1 = h' + p h, c = psi_1' + p psi_1)."""
    dx, dy, v, th = x[0] - CENTER[0], x[1] - CENTER[1], x[2], x[3]
    c, s = np.cos(th), np.sin(th)
    h = dx * dx + dy * dy - RADIUS * RADIUS
    hdot = 2.0 * v * (dx * c + dy * s)
    F = 2.0 * v * v + P * hdot + P * (hdot + P * h)
    G = np.array([2.0 * (dx * c + dy * s), 2.0 * v * (-dx * s + dy * c)])
    return F, G


def scipy_filter(x, u_perf):
    from scipy.optimize import minimize
    F, G = hocbf_condition(x)
    start = np.clip(u_perf, LO, HI)
    if F + G @ start >= 0.0:
        return start  # the fast path, as the library's
    result = minimize(lambda u: 0.5 * np.sum((u - u_perf) ** 2), start,
                      jac=lambda u: u - u_perf, method="SLSQP", bounds=list(zip(LO, HI)),
                      constraints=[{"type": "ineq", "fun": lambda u: F + G @ u,
                                    "jac": lambda u: G}],
                      options={"ftol": 1e-10, "maxiter": 200})
    return result.x


def best_of(repeat, function):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        function()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    parser = argparse.ArgumentParser(description="hocbf.SafetyFilter's cost from Python")
    parser.add_argument("--rows", type=int, default=4096)
    parser.add_argument("--repeat", type=int, default=5, help="best of this many passes")
    parser.add_argument("--json", help="also write the figures to this file "
                        "(scripts/bench_report.py's table)")
    args = parser.parse_args()
    figures = {"rows": args.rows, "repeat": args.repeat, "filters": {}}
    x, u = cases(args.rows)
    n = args.rows
    print(f"hocbf {hocbf.__version__}, numpy {np.__version__}, {n} rows, best of {args.repeat}, "
          f"load average {os.getloadavg()[0]:.2f}")

    hocbf_fig1 = hocbf.SafetyFilter(hocbf.load_scenario(FIG1))
    none = hocbf.SafetyFilter(hocbf.load_scenario(FIG1, {"filter.type": "none"}))
    homr = hocbf.SafetyFilter(hocbf.load_scenario(os.path.join(ROOT, "configs", "paper",
                                                               "fig2_homrcbf.yaml")))
    rows = [(x[i], u[i]) for i in range(n)]
    print("per row, microseconds (calls warm-start from the previous row, as in a loop):")
    for name, f in [("hocbf (Fig. 1)", hocbf_fig1), ("ho-mr-cbf (Fig. 2)", homr),
                    ("none", none)]:
        calls = best_of(args.repeat, lambda: [f(a, b) for a, b in rows]) / n * 1e6
        batch = best_of(args.repeat, lambda: f.batch(x, u, warm_start=True)) / n * 1e6
        cold = best_of(args.repeat, lambda: f.batch(x, u)) / n * 1e6
        cold2 = best_of(args.repeat, lambda: f.batch(x, u, threads=2)) / n * 1e6
        print(f"  {name:20s} f(x_hat, u_perf) {calls:7.2f}   batch warm {batch:6.2f}   "
              f"batch cold {cold:6.2f}   batch cold threads=2 {cold2:6.2f}   "
              f"call overhead {calls - batch:5.2f}")
        figures["filters"][name] = {"call_us": calls, "batch_warm_us": batch,
                                    "batch_cold_us": cold, "batch_cold_threads2_us": cold2}
    throughput = {f"{name}, threads={t}": n / best_of(args.repeat, lambda: f.batch(x, u, threads=t))
                  for name, f in [("hocbf", hocbf_fig1), ("ho-mr-cbf", homr)] for t in (1, 2)}
    figures["throughput_rows_per_s"] = throughput
    print("batched throughput, rows/s: " + ", ".join(f"{k} {v:,.0f}" for k, v in throughput.items()))

    # scipy SLSQP on the same HOCBF problem, after checking it agrees.
    u_hocbf, info = hocbf.SafetyFilter(hocbf.load_scenario(FIG1)).batch(x, u)
    u_scipy = np.array([scipy_filter(a, b) for a, b in rows])
    feasible = info["feasible"]
    gap = np.abs(u_hocbf - u_scipy)[feasible].max()
    print(f"scipy SLSQP against hocbf on the {int(feasible.sum())} feasible rows: "
          f"largest |u_scipy - u_hocbf| {gap:.2e}")
    scipy_us = best_of(max(1, args.repeat // 2),
                       lambda: [scipy_filter(a, b) for a, b in rows]) / n * 1e6
    hocbf_us = best_of(args.repeat, lambda: hocbf_fig1.batch(x, u)) / n * 1e6
    call_us = best_of(args.repeat, lambda: [hocbf_fig1(a, b) for a, b in rows]) / n * 1e6
    print(f"scipy SLSQP filter: {scipy_us:.1f} us/row ({n / scipy_us * 1e6 / n:,.0f} rows/s); "
          f"hocbf f(x_hat, u_perf) {call_us:.2f} us/row ({scipy_us / call_us:.0f}x faster), "
          f"hocbf batch {hocbf_us:.2f} us/row ({scipy_us / hocbf_us:.0f}x faster)")
    figures.update(feasible_rows=int(feasible.sum()), largest_gap=float(gap), scipy_us=scipy_us,
                   hocbf_call_us=call_us, hocbf_batch_us=hocbf_us)
    if args.json:
        import json
        with open(args.json, "w") as out:
            json.dump(figures, out)


if __name__ == "__main__":
    main()
