#!/usr/bin/env python3
"""The performance report of docs/performance.md, docs/mpc.md and
docs/estimation.md: runs the Google Benchmark programs and a few commands,
and prints every table the docs quote, each with a header that says when,
at which commit, on which machine and at which load it was measured.

  bench_report.py run BUILD_DIR [-o OUT.md] [--raw DIR] [--update-docs]
      run the benchmarks of BUILD_DIR/bin (configured with
      -DHOCBF_BUILD_BENCH=ON) and print the report (to OUT.md with -o);
      --update-docs also rewrites the marked blocks of the docs in place.
      scripts/bench.sh --report is the way to call it (it builds first).
  bench_report.py render RAW [-o OUT.md] [--update-docs]
      print the report again from the --raw folder of an earlier run.
  bench_report.py update REPORT.md
      rewrite the docs' marked blocks from a report printed earlier.
  bench_report.py selftest
      check's checks on planted documents (ctest docs.bench_report_selftest).
  bench_report.py check
      run nothing: check that every marked block of the docs is one this
      script prints, that it carries the header, and that no table of
      timings is left outside a marked block (ctest bench_report.docs).

A marked block in a doc is

  <!-- bench-report: NAME -->
  ...what the report printed for NAME...
  <!-- /bench-report -->

Times are absolute: they are this machine's at the load of the header, and
move with it. A ratio is computed from two benchmarks of the same run (with
repetitions: the median of the per-repetition ratios), and moves much less.
Needs only the Python standard library.
"""
import argparse
import datetime
import json
import math
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DOCS = ["README.md"] + sorted(
    os.path.join("docs", f) for f in os.listdir(os.path.join(ROOT, "docs")) if f.endswith(".md"))
BEGIN = re.compile(r"^<!-- bench-report: ([a-z0-9-]+) -->$")
END = "<!-- /bench-report -->"
HEADER_PREFIX = "Measured by `scripts/bench.sh --report`"
HEADER = re.compile(
    r"^_Measured by `scripts/bench\.sh --report` on \d{4}-\d\d-\d\d \d\d:\d\d UTC "
    r"\(commit `[0-9a-f]{7,}`(, modified tree)?\), \d+ cores? \([^)]*\), "
    r"load average [0-9.]+ before, [0-9.]+ after; .*_$")

# What each benchmark program runs. Repetitions are interleaved at random
# (--benchmark_enable_random_interleaving), so that a change in the load
# falls on both sides of a ratio; --benchmark_min_time keeps the run short.
RUNS = [
    ("bench_loop", ["--benchmark_repetitions=3", "--benchmark_enable_random_interleaving=true",
                    "--benchmark_min_time=0.3"]),
    ("bench_mpc", ["--benchmark_filter=BM_MpcWarmSolve"]),
    ("bench_mpc", ["--benchmark_filter=in_the_loop|BM_MpcEvaluate", "--benchmark_repetitions=3",
                   "--benchmark_enable_random_interleaving=true"]),
    ("bench_filter", ["--benchmark_repetitions=3", "--benchmark_enable_random_interleaving=true",
                      "--benchmark_min_time=0.3"]),
    ("bench_bound_map", ["--benchmark_repetitions=3",
                         "--benchmark_enable_random_interleaving=true",
                         "--benchmark_min_time=0.3"]),
    ("bench_estimation", ["--benchmark_repetitions=3",
                          "--benchmark_enable_random_interleaving=true",
                          "--benchmark_min_time=0.3"]),
    ("bench_expression", ["--benchmark_repetitions=3",
                          "--benchmark_enable_random_interleaving=true",
                          "--benchmark_min_time=0.3"]),
]


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def git(*args):
    return subprocess.run(["git", "-C", ROOT, *args], capture_output=True, text=True,
                          check=False).stdout.strip()


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


# ---------------------------------------------------------------- results


class Results:
    """Google Benchmark JSON of every program, looked up by run name."""

    def __init__(self):
        self.runs = {}  # run_name -> list of iteration entries (one per repetition)

    def add(self, data):
        for b in data.get("benchmarks", []):
            if b.get("run_type", "iteration") != "iteration" or b.get("error_occurred"):
                continue
            self.runs.setdefault(b["run_name"], []).append(b)

    def find(self, pattern):
        """The repetitions of the one run whose name matches pattern (re.fullmatch)."""
        names = [n for n in self.runs if re.fullmatch(pattern, n)]
        if len(names) != 1:
            raise KeyError(f"bench_report: {len(names)} benchmarks match '{pattern}': {names}")
        return self.runs[names[0]]

    def has(self, pattern):
        return any(re.fullmatch(pattern, n) for n in self.runs)

    def value(self, pattern, key):
        """The median over the repetitions of key (real_time, cpu_time in us, or a counter)."""
        return statistics.median(_get(b, key) for b in self.find(pattern))

    def ratio(self, num, den, key="real_time", key_den=None):
        """The median over repetitions of num's key / den's key, repetition by repetition."""
        a = sorted(self.find(num), key=lambda b: b.get("repetition_index", 0))
        b = sorted(self.find(den), key=lambda b: b.get("repetition_index", 0))
        return statistics.median(_get(x, key) / _get(y, key_den or key) for x, y in zip(a, b))

    def repetitions(self, pattern):
        return len(self.find(pattern))


def _get(b, key):
    if key in ("real_time", "cpu_time"):
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
        return b[key] * scale
    return b[key]


def fmt(v, digits=3):
    """A time or a count to `digits` significant digits, without an exponent."""
    if v == 0:
        return "0"
    decimals = max(0, digits - 1 - math.floor(math.log10(abs(v))))
    return f"{v:.{decimals}f}"


def x(v):
    return f"{v:.1f}x" if v >= 10 else f"{v:.2f}x"


def pct(v):
    return f"{100 * v:.0f} %" if v >= 0.1 else f"{100 * v:.1f} %" if v >= 0.001 else f"{100 * v:.3f} %"


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


# ---------------------------------------------------------------- blocks


def block_loop_step(r):
    fig2, slsqp = "BM_ClosedLoopStepFig2", "BM_ClosedLoopStepFig2Slsqp"
    rows = []
    for name, label in [(fig2, "box_ddp (the default)"), (slsqp, "LD_SLSQP")]:
        t = r.value(name, "real_time")
        parts = [r.value(name, k) for k in ("mpc_us", "cvode_us", "filter_us", "sensing_us")]
        rows.append([f"`{name}`, {label}", fmt(t), fmt(r.value(name, "cpu_time"))] +
                    [f"{fmt(p)} ({pct(p / t)})" for p in parts])
    text = table(["benchmark (one warm closed-loop step of Fig. 2)", "wall (us)", "CPU (us)",
                  "MPC (us, share)", "CVODE", "filter", "sensing + estimate"], rows)
    text += (f"\n\nRatio LD_SLSQP / box_ddp, one step: **{x(r.ratio(slsqp, fig2))}** wall, "
             f"{x(r.ratio(slsqp, fig2, 'cpu_time'))} CPU. The parts are wall-clock "
             "averages per step (`steady_clock`).\n\n")
    rows = []
    for name, what in [("BM_AdvanceOnePeriod", "CVODE `advance()` over one 0.05 s period"),
                       ("BM_AdvanceOnePeriodWithRoot",
                        "the same, through the obstacle's closest point (a root return)")]:
        extra = f"{r.value(name, 'cvode_steps'):.0f} CVODE steps" if name == "BM_AdvanceOnePeriod" else ""
        rows.append([f"`{name}`", what, fmt(r.value(name, "real_time")), extra])
    text += table(["benchmark", "one iteration", "wall (us)", ""], rows)
    return text, "bench_loop"


DDP20 = r"BM_MpcWarmSolve/box_ddp/20/iterations:\d+/manual_time"


def block_mpc_horizon(r):
    rows = []
    algos = [("box_ddp", "box_ddp"), ("slsqp", "LD_SLSQP"), ("lbfgs", "LD_LBFGS")]
    for key, label in algos:
        for n in (10, 20, 40, 80):
            name = f"BM_MpcWarmSolve/{key}/{n}/iterations:\\d+/manual_time"
            sweeps = f"{r.value(name, 'ddp_iterations_per_solve'):.2f}" if key == "box_ddp" else ""
            rows.append([f"**{label}**" if key == "box_ddp" else label, n,
                         fmt(r.value(name, "median_us")), fmt(r.value(name, "p99_us")),
                         fmt(r.value(name, "median_cpu_us")), fmt(r.value(name, "p99_cpu_us")),
                         sweeps,
                         f"{r.value(name, 'evals_per_solve'):.2f} ({r.value(name, 'max_evals'):.0f})",
                         f"{r.value(name, 'fallback_fraction'):.3f}"])
    text = table(["algorithm", "N", "median wall (us)", "p99 wall (us)", "median CPU (us)",
                  "p99 CPU (us)", "sweeps / solve", "evals / solve (max)", "fallback share"], rows)
    rows = []
    for n in (10, 20, 40, 80):
        d = f"BM_MpcWarmSolve/box_ddp/{n}/iterations:\\d+/manual_time"
        s = f"BM_MpcWarmSolve/slsqp/{n}/iterations:\\d+/manual_time"
        l = f"BM_MpcWarmSolve/lbfgs/{n}/iterations:\\d+/manual_time"
        rows.append([n, f"**{x(r.ratio(s, d, 'median_cpu_us'))}**", x(r.ratio(s, d, "p99_cpu_us")),
                     x(r.ratio(s, d, "median_us")), f"**{x(r.ratio(l, d, 'median_cpu_us'))}**",
                     x(r.ratio(l, d, "p99_cpu_us")), x(r.ratio(l, d, "median_us"))])
    text += ("\n\nRatios to box_ddp, same run (thread CPU, which preemption does not inflate; "
             "wall for comparison):\n\n") + table(
        ["N", "LD_SLSQP / box_ddp, median CPU", "p99 CPU", "median wall",
         "LD_LBFGS / box_ddp, median CPU", "p99 CPU", "median wall"], rows)
    overhead = r.value(DDP20, "cpu_clock_overhead_us")
    text += ("\n\n(CPU times net of the thread-CPU clock's own cost, `cpu_clock_overhead_us` "
             f"{overhead:.2f} us.)")
    return text, "bench_mpc --benchmark_filter=BM_MpcWarmSolve"


SYSTEMS = [("fig2_unicycle", "Fig. 2 (unicycle)"), ("double_integrator", "double integrator"),
           ("double_integrator_bias", "double integrator, bias"), ("dubins_car", "Dubins car"),
           ("dubins_car_bias", "Dubins car, bias"), ("acc", "ACC"), ("acc_gap_bias", "ACC, gap bias")]


def block_mpc_systems(r):
    rows = []
    for key, label in SYSTEMS:
        d = f"in_the_loop/{key}_box_ddp/iterations:\\d+/manual_time"
        s = f"in_the_loop/{key}_slsqp/iterations:\\d+/manual_time"
        rows.append([label,
                     f"{fmt(r.value(d, 'median_cpu_us'))} / {fmt(r.value(d, 'p99_cpu_us'))}",
                     f"{fmt(r.value(s, 'median_cpu_us'))} / {fmt(r.value(s, 'p99_cpu_us'))}",
                     f"**{x(r.ratio(s, d, 'median_cpu_us'))}** / **{x(r.ratio(s, d, 'p99_cpu_us'))}**",
                     f"{fmt(r.value(d, 'median_us'))} / {fmt(r.value(s, 'median_us'))}",
                     f"{x(r.ratio(s, d, 'median_us'))}",
                     f"{r.value(d, 'evals_per_solve'):.2f}"])
    reps = r.repetitions(f"in_the_loop/{SYSTEMS[0][0]}_box_ddp/iterations:\\d+/manual_time")
    text = table(["scenario", "box_ddp median / p99 (us, thread CPU)",
                  "LD_SLSQP median / p99 (us, thread CPU)", "ratio median / p99 (CPU)",
                  "wall median, box_ddp / LD_SLSQP (us)", "ratio median (wall)",
                  "box_ddp rollouts / solve"], rows)
    text += f"\n\n({reps} repetitions of 2000 solves each; a time is the median over the " \
            "repetitions, a ratio the median of the per-repetition ratios.)"
    return text, "bench_mpc --benchmark_filter=in_the_loop"


def block_mpc_evaluate(r):
    g = "BM_MpcEvaluate/cost_and_gradient/20"
    c = "BM_MpcEvaluate/cost_only/20"
    text = table(["benchmark (unicycle, N = 20)", "wall (us)", "CPU (us)"],
                 [["`BM_MpcEvaluate/cost_and_gradient` (cost and adjoint gradient)",
                   fmt(r.value(g, "real_time")), fmt(r.value(g, "cpu_time"))],
                  ["`BM_MpcEvaluate/cost_only`", fmt(r.value(c, "real_time")),
                   fmt(r.value(c, "cpu_time"))]])
    text += f"\n\nRatio cost and gradient / cost only: {x(r.ratio(g, c))}."
    return text, "bench_mpc --benchmark_filter=BM_MpcEvaluate"


FILTERS = [("BM_FilterHocbf", "HOCBF, 4096 estimates near the obstacle"),
           ("BM_FilterHocbfActive", "HOCBF, only where SLSQP runs and a solution exists"),
           ("BM_FilterHoMrCbf", "HO-MR-CBF (eps = 1), 4096 estimates"),
           ("BM_FilterHoMrCbfActive", "HO-MR-CBF, active and feasible only"),
           ("BM_FilterHoMrCbfSmallEps", "HO-MR-CBF, small eps"),
           ("BM_CascadeOneInput", "the one-input cascade (ACC's force), closed forms")]


def block_filter(r):
    rows = []
    for name, what in FILTERS:
        cells = [f"`{name}`", what, fmt(r.value(name, "real_time")),
                 f"{fmt(r.value(name, 'median_us'))} / {fmt(r.value(name, 'p99_us'))}"]
        exact = name + "Exact"
        if r.has(exact):
            cells += [f"{fmt(r.value(exact, 'median_us'))} / {fmt(r.value(exact, 'p99_us'))}",
                      ("**{}**" if "Active" in name else "{}").format(x(r.ratio(name, exact, "median_us")))
                      + f" / {x(r.ratio(name, exact, 'p99_us'))}"]
        else:
            cells += ["", ""]
        if "slsqp_frac" in r.find(name)[0]:
            cells.append(f"{pct(r.value(name, 'slsqp_frac'))}")
        else:
            cells.append("")
        rows.append(cells)
    return table(["benchmark", "estimates", "SLSQP mean wall (us)", "SLSQP median / p99 (us)",
                  "`solver: exact` median / p99 (us)", "ratio SLSQP / exact, median / p99",
                  "solves needing SLSQP"], rows), "bench_filter"


def block_bound_map(r):
    rows = []
    for name, what in [("BM_BoundMapCell", "one cell: `eps_prop2` + `eps_feasible` (Brent, terms cached)"),
                       ("BM_BoundMapCellBisection", "the same by bisection"),
                       ("BM_EpsFeasible", "`eps_feasible` alone"),
                       ("BM_EpsFeasibleBisection", "`eps_feasible` by bisection"),
                       ("BM_EpsProp2", "`eps_prop2` alone")]:
        rows.append([f"`{name}`", what, fmt(r.value(name, "real_time")),
                     f"{fmt(r.value(name, 'median_us'))} / {fmt(r.value(name, 'p99_us'))}"])
    text = table(["benchmark", "one iteration", "mean (us)", "median / p99 (us)"], rows)
    text += ("\n\nRatio bisection / Brent, median: cell "
             f"{x(r.ratio('BM_BoundMapCellBisection', 'BM_BoundMapCell', 'median_us'))}, `eps_feasible` "
             f"{x(r.ratio('BM_EpsFeasibleBisection', 'BM_EpsFeasible', 'median_us'))}.")
    return text, "bench_bound_map"


PER_SYSTEM = [("unicycle", "mpc, ho-mr-cbf"), ("double_integrator", "mpc, hocbf"),
              ("double_integrator_bias", "mpc, ho-mr-cbf"), ("dubins_car", "go_to_goal, hocbf"),
              ("dubins_car_bias", "go_to_goal, ho-mr-cbf (sampled constants)"),
              ("acc", "clf_qp, cbf"), ("acc_gap_bias", "clf_qp, mr-cbf")]


def block_per_system(r):
    rows = []
    for key, what in PER_SYSTEM:
        n = f"closed_loop_step/{key}"
        rows.append([key, what, fmt(r.value(n, "real_time")), fmt(r.value(n, "cpu_time")),
                     fmt(r.value(n, "mpc_us")), fmt(r.value(n, "filter_us")),
                     fmt(r.value(n, "cvode_us"))])
    text = table(["scenario", "controller, filter", "step wall (us)", "step CPU (us)",
                  "controller (`mpc_us`)", "filter_us", "cvode_us"], rows)
    rows = []
    for key, what in PER_SYSTEM:
        n = f"filter_solve/{key}"
        rows.append([key, fmt(r.value(n, "real_time")), fmt(r.value(n, "median_us")),
                     fmt(r.value(n, "p99_us")), f"{r.value(n, 'binding_frac'):.2f}"])
    text += "\n\n`filter_solve/<scenario>`, one filter solve on the states of the scenario's own run:\n\n"
    text += table(["scenario", "mean (us)", "median (us)", "p99 (us)", "binding share"], rows)
    return text, "bench_loop --benchmark_filter='closed_loop_step|filter_solve'"


ESTIMATORS = [("unicycle_position", "`estimation_ekf.yaml`, position (2)"),
              ("unicycle_range_bearing", "`estimation_landmarks.yaml`, 2 landmarks (4), heading every 2nd step"),
              ("double_integrator", "`estimation_double_integrator.yaml`, position (2)"),
              ("dubins_car", "`estimation_dubins_car.yaml`, position, heading every 2nd step"),
              ("acc", "`estimation_acc.yaml`, gap and speed (2)")]


def block_estimation(r):
    rows = [["`none_fig2`", "Fig. 2, `estimator.type: none`",
             fmt(r.value("estimator_step/none_fig2", "real_time")), "", ""]]
    for key, what in ESTIMATORS:
        e, u = f"estimator_step/ekf_{key}", f"estimator_step/ukf_{key}"
        rows.append([f"`ekf_{key}` / `ukf_{key}`", what, fmt(r.value(e, "real_time")),
                     fmt(r.value(u, "real_time")), x(r.ratio(u, e))])
    text = table(["benchmark (`estimator_step/...`)", "scenario, measured", "EKF (us)", "UKF (us)",
                  "ratio UKF / EKF"], rows)
    rows = []
    for name, what in [("BM_ClosedLoopStepFig2", "estimator none"),
                       ("closed_loop_step/estimation_ekf", "EKF, eps from the covariance"),
                       ("closed_loop_step/estimation_ukf", "UKF")]:
        t = r.value(name, "real_time")
        s = r.value(name, "sensing_us")
        rows.append([f"`{name}`", what, fmt(t), fmt(r.value(name, "mpc_us")),
                     fmt(r.value(name, "cvode_us")), fmt(r.value(name, "filter_us")),
                     f"{fmt(s)} ({pct(s / t)})"])
    text += "\n\nSide by side with the closed-loop step (`bench_loop`, `sensing_us` is the estimate's share):\n\n"
    text += table(["benchmark", "estimator", "step (us)", "mpc_us", "cvode_us", "filter_us",
                   "sensing_us (share)"], rows)
    return text, "bench_estimation, bench_loop"


def block_chi_squared(r):
    rows = []
    for dof in (2, 4):
        for e in (2, 3, 6, 9):
            n = f"chi_squared_threshold/dof:{dof}/rate_exp:{e}"
            rows.append([dof, f"1e-{e}", f"{r.value(n, 'threshold'):.12g}",
                         f"{r.value(n, 'rel_error'):.2g}", fmt(r.value(n, "real_time"))])
    return table(["dof", "false-alarm rate", "threshold chi2(1 - rate)",
                  "relative error", "time (us)"], rows), "bench_estimation --benchmark_filter=chi_squared"


def block_commands(c):
    rows = [["`hocbf-sim run configs/paper/fig2_homrcbf.yaml -q` (240 steps), `wall_s` of summary.yaml",
             ", ".join(f"{v * 1e3:.1f} ms" for v in c["run_wall_s"])],
            ["the same, the whole process (wall, start to exit)",
             ", ".join(f"{v * 1e3:.0f} ms" for v in c["run_process_s"])],
            ["`hocbf-sim bound-map configs/paper/fig4a_bound_map.yaml -j 1` (201 x 201), the map's own time",
             ", ".join(f"{v:.3f} s" for v in c["bound_map_s"])]]
    for d, kb in c["rss_kb"]:
        rows.append([f"peak resident memory of `run` Fig. 2, `simulation.duration={d}` "
                     f"({int(round(d / 0.05))} steps)", f"{kb} kB"])
    j1, j2 = c["sweep_j1_s"], c["sweep_j2_s"]
    rows.append(["`hocbf-sim sweep configs/studies/throughput/fig2_40runs.yaml -q` (40 runs), -j 1",
                 ", ".join(f"{v:.2f} s" for v in j1)])
    rows.append(["the same, -j 2", ", ".join(f"{v:.2f} s" for v in j2)])
    rows.append(["speed-up -j 2 against -j 1 (alternated, median of the pairs)",
                 x(statistics.median(a / b for a, b in zip(j1, j2)))])
    big = c.get("sweep_1e5", {"s": float("nan"), "kb": 0})
    rows.append(["a sweep of 10^5 one-step runs of one point (Fig. 2, `go_to_goal`, "
                 "`simulation.duration: 0.05`), -j 1: whole command, peak resident memory",
                 f"{big['s']:.2f} s, {big['kb']} kB"])
    return table(["command", "measured"], rows), "hocbf-sim run, bound-map, sweep"


def block_python(p):
    if p is None:
        return "(not measured: the Python module was not built)", "scripts/bench_python.py"
    rows = []
    for name, f in p["filters"].items():
        rows.append([name, fmt(f["call_us"]), fmt(f["batch_warm_us"]), fmt(f["batch_cold_us"]),
                     fmt(f["batch_cold_threads2_us"]), fmt(f["call_us"] - f["batch_warm_us"])])
    text = table(["filter", "`f(x_hat, u_perf)`, one call a row (us)", "`f.batch` warm (us/row)",
                  "`f.batch` cold", "cold, `threads=2`", "what a call adds (us)"], rows)
    text += "\n\nBatched throughput, rows/s: " + ", ".join(
        f"{k} {v:,.0f}" for k, v in p["throughput_rows_per_s"].items()) + "."
    text += (f"\n\nAgainst `scipy.optimize.minimize(method=\"SLSQP\")` on the HOCBF of Fig. 1: "
             f"largest `|u_scipy - u_hocbf|` over the {p['feasible_rows']} feasible rows "
             f"{p['largest_gap']:.2e}; scipy {fmt(p['scipy_us'])} us a row, `hocbf` one call a row "
             f"{fmt(p['hocbf_call_us'])} us (**{x(p['scipy_us'] / p['hocbf_call_us'])}** faster), "
             f"`hocbf` batch {fmt(p['hocbf_batch_us'])} us "
             f"(**{x(p['scipy_us'] / p['hocbf_batch_us'])}** faster). {p['rows']} rows, best of "
             f"{p['repeat']} passes.")
    return text, "scripts/bench_python.py"


EXPRESSIONS = [
    ("BM_UnicycleCompiledDouble", "unicycle f + g, compiled, double"),
    ("BM_UnicycleExpressionDouble", "unicycle f + g, expressions, double"),
    ("BM_UnicycleCompiledDual", "unicycle f + g, compiled, `Dual<double>`"),
    ("BM_UnicycleExpressionDual", "unicycle f + g, expressions, `Dual<double>`"),
    ("BM_SevenStateParse", "7-state, 2-input system (362 instructions): parse of f and g"),
    ("BM_SevenStateEvaluateDouble", "the same: one f + g evaluation, double"),
    ("BM_SevenStateEvaluateDual", "the same, `Dual<double>`"),
    ("BM_SevenStateEvaluateDual2", "the same, `Dual<Dual<double>>`"),
    ("BM_SevenStateEvaluateTreeDouble", "the same in double through a compact tree"),
]


def block_expression(r):
    rows = [[f"`{name}`", what, fmt(r.value(name, "real_time")), fmt(r.value(name, "cpu_time"))]
            for name, what in EXPRESSIONS]
    text = table(["benchmark", "case", "wall (us)", "CPU (us)"], rows)
    text += ("\n\nRatios expressions / compiled, unicycle f + g: "
             f"{x(r.ratio('BM_UnicycleExpressionDouble', 'BM_UnicycleCompiledDouble'))} in double, "
             f"{x(r.ratio('BM_UnicycleExpressionDual', 'BM_UnicycleCompiledDual'))} in `Dual`; "
             "flat program / tree, 7-state system: "
             f"{x(r.ratio('BM_SevenStateEvaluateDouble', 'BM_SevenStateEvaluateTreeDouble'))}.")
    return text + "\n\n" + expression_targets(r), "bench_expression, bench_loop, bench_filter"


# Issue 23's speed targets, side by side: (label, expression run, compiled
# run, the key compared, the most the ratio may be).
EXPRESSION_SIDE_BY_SIDE = [
    ("one warm closed-loop step of Fig. 2 (`bench_loop`), wall",
     "BM_ClosedLoopStepFig2Expression", "BM_ClosedLoopStepFig2Sampled", "real_time"),
    ("one HOCBF filter solve, 4096 estimates (`bench_filter`), median",
     "BM_FilterFig2HocbfExpression", "BM_FilterFig2HocbfCompiled", "median_us"),
    ("one HO-MR-CBF filter solve (eps = 1), 4096 estimates, median",
     "BM_FilterFig2HoMrCbfExpression", "BM_FilterFig2HoMrCbfCompiled", "median_us"),
]
# (label, run, key, its unit, the most it may be in that unit)
EXPRESSION_ABSOLUTE = [
    ("loading the 7-state, 2-input scenario (`sim::load_scenario_text`)",
     "BM_SevenStateLoadScenario", "real_time", "ms", 500.0),
    ("one f + g evaluation of its `ExpressionSystemModel` (`drift` + `input_matrix`)",
     "BM_SevenStateModelDriftInputMatrix", "real_time", "us", 5.0),
]


def expression_targets(r):
    """The side-by-side ratios and the absolute times against issue 23's targets."""
    rows = []
    for label, expr, compiled, key in EXPRESSION_SIDE_BY_SIDE:
        ratio = r.ratio(expr, compiled, key)
        rows.append([label, fmt(r.value(compiled, key)), fmt(r.value(expr, key)),
                     f"**{x(ratio)}**", "yes" if ratio <= 2.0 else "**no**"])
    text = ("The unicycle written as an expression system (`configs/examples/expression/"
            "unicycle.yaml`) against the compiled unicycle in the same Fig. 2 scenario, both with "
            "`filter.lipschitz.mode: sampled` (target: at most 2x):\n\n")
    text += table(["what", "compiled (us)", "expression (us)", "ratio", "within 2x"], rows)
    rows = []
    for label, name, key, unit, most in EXPRESSION_ABSOLUTE:
        v = r.value(name, key) / (1e3 if unit == "ms" else 1.0)
        rows.append([label, f"{fmt(v)} {unit}", f"{fmt(most)} {unit}",
                     "yes" if v <= most else "**no**"])
    text += "\n\n" + table(["7-state system", "measured", "target", "within"], rows)
    return text


BLOCKS = {
    "loop-step": block_loop_step,
    "mpc-horizon": block_mpc_horizon,
    "mpc-systems": block_mpc_systems,
    "mpc-evaluate": block_mpc_evaluate,
    "filter": block_filter,
    "bound-map": block_bound_map,
    "per-system": block_per_system,
    "estimation": block_estimation,
    "chi-squared": block_chi_squared,
    "expression": block_expression,
    "commands": None,  # from the commands, not the benchmarks
    "python": None,  # from scripts/bench_python.py
}


# ---------------------------------------------------------------- running


def run_program(build, program, extra, raw):
    path = os.path.join(build, "bin", program)
    out = os.path.join(raw, f"{program}.{len(os.listdir(raw))}.json")
    cmd = [path, f"--benchmark_out={out}", "--benchmark_out_format=json", *extra]
    print("bench_report: " + " ".join([program, *extra]), file=sys.stderr, flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, cwd=ROOT)
    with open(out) as f:
        return json.load(f)


def run_commands(build, tmp):
    b = os.path.join(build, "bin", "hocbf-sim")
    fig2 = os.path.join(ROOT, "configs", "paper", "fig2_homrcbf.yaml")
    print("bench_report: hocbf-sim run / bound-map / sweep", file=sys.stderr, flush=True)
    c = {"run_wall_s": [], "run_process_s": [], "bound_map_s": [], "rss_kb": [],
         "sweep_j1_s": [], "sweep_j2_s": []}
    for i in range(3):
        o = os.path.join(tmp, f"run{i}")
        t0 = time.perf_counter()
        subprocess.run([b, "run", fig2, "-o", o, "-q"], check=True)
        c["run_process_s"].append(time.perf_counter() - t0)
        with open(os.path.join(o, "summary.yaml")) as f:
            m = re.search(r"wall_s:\s*([0-9.eE+-]+)", f.read())
        c["run_wall_s"].append(float(m.group(1)))
    for i in range(3):
        p = subprocess.run([b, "bound-map", os.path.join(ROOT, "configs/paper/fig4a_bound_map.yaml"),
                            "-j", "1", "-o", os.path.join(tmp, f"map{i}")],
                           check=True, capture_output=True, text=True)
        m = re.search(r"cells in ([0-9.eE+-]+) s", p.stdout + p.stderr)
        c["bound_map_s"].append(float(m.group(1)))
    for d in (20, 2000):
        p = subprocess.run(["/usr/bin/time", "-f", "%M", b, "run", fig2, "-q", "-o",
                            os.path.join(tmp, f"mem{d}"), "--set", f"simulation.duration={d}"],
                           check=True, capture_output=True, text=True)
        c["rss_kb"].append((d, int(p.stderr.strip().splitlines()[-1])))
    sweep = os.path.join(ROOT, "configs/studies/throughput/fig2_40runs.yaml")
    for i in range(3):
        for j in (1, 2):
            t0 = time.perf_counter()
            subprocess.run([b, "sweep", sweep, "-j", str(j), "-q", "-o",
                            os.path.join(tmp, f"sweep{i}_{j}")], check=True)
            c[f"sweep_j{j}_s"].append(time.perf_counter() - t0)
    big = os.path.join(tmp, "seeds_1e5.yaml")
    with open(big, "w") as f:
        f.write(f"base: {fig2}\nset: {{simulation.duration: 0.05, controller.type: go_to_goal}}\n"
                "seeds: 100000\n")
    p = subprocess.run(["/usr/bin/time", "-f", "%M %e", b, "sweep", big, "-j", "1", "-q", "-o",
                        os.path.join(tmp, "seeds_1e5")], check=True, capture_output=True, text=True)
    kb, seconds = p.stderr.strip().splitlines()[-1].split()
    c["sweep_1e5"] = {"kb": int(kb), "s": float(seconds)}
    module = os.path.join(build, "python")
    if os.path.isdir(module):
        print("bench_report: scripts/bench_python.py", file=sys.stderr, flush=True)
        out = os.path.join(tmp, "python.json")
        env = dict(os.environ, PYTHONPATH=module)
        subprocess.run([sys.executable, "-W", "ignore", os.path.join(ROOT, "scripts/bench_python.py"),
                        "--repeat", "3", "--json", out], check=True, env=env,
                       stdout=subprocess.DEVNULL)
        with open(out) as f:
            c["python"] = json.load(f)
    return c


def header(meta, source):
    dirty = ", modified tree" if meta["dirty"] else ""
    return (f"_Measured by `scripts/bench.sh --report` on {meta['date']} UTC (commit "
            f"`{meta['commit']}`{dirty}), {meta['nproc']} cores ({meta['cpu']}), load average "
            f"{meta['load_before']:.2f} before, {meta['load_after']:.2f} after; "
            f"`{source}`. Times are absolute (this machine at this load); ratios are "
            "side by side in the same run._")


def render(meta, results, commands):
    parts = [f"# Performance report\n\n{meta['date']} UTC to {meta['date_end']} UTC "
             f"({meta['duration_s']:.0f} s), commit `{meta['commit']}`"
             f"{' (modified tree)' if meta['dirty'] else ''}, {meta['nproc']} cores, "
             f"{meta['cpu']}, load average {meta['load_before']:.2f} before and "
             f"{meta['load_after']:.2f} after (`/proc/loadavg`, 1 minute), {meta['build']}.\n"]
    for name, fn in BLOCKS.items():
        if name == "commands":
            text, source = block_commands(commands)
        elif name == "python":
            text, source = block_python(commands.get("python"))
        else:
            text, source = fn(results)
        parts.append(f"## {name}\n\n<!-- bench-report: {name} -->\n{header(meta, source)}\n\n"
                     f"{text}\n{END}\n")
    return "\n".join(parts)


def report_blocks(report_text):
    blocks, name, lines = {}, None, []
    for line in report_text.splitlines():
        m = BEGIN.match(line)
        if m:
            name, lines = m.group(1), []
        elif line == END and name:
            blocks[name] = "\n".join(lines)
            name = None
        elif name:
            lines.append(line)
    return blocks


def update_docs(report_text):
    """Rewrites every marked block of the docs; writes nothing when one cannot be."""
    blocks = report_blocks(report_text)
    rewritten = {}
    for doc in DOCS:
        path = os.path.join(ROOT, doc)
        with open(path) as f:
            lines = f.read().split("\n")
        out, i, changed = [], 0, False
        while i < len(lines):
            m = BEGIN.match(lines[i])
            out.append(lines[i])
            i += 1
            if not m:
                continue
            if m.group(1) not in blocks:
                sys.exit(f"{doc}:{i}: bench-report block '{m.group(1)}' is not in the report")
            while i < len(lines) and lines[i] != END:
                i += 1
            if i == len(lines):
                sys.exit(f"{doc}: bench-report block '{m.group(1)}' has no {END}")
            out.extend(blocks[m.group(1)].split("\n"))
            changed = True
        if changed:
            rewritten[path] = "\n".join(out)
    for path, text in rewritten.items():
        with open(path, "w") as f:
            f.write(text)
        print(f"bench_report: updated {os.path.relpath(path, ROOT)}", file=sys.stderr)


# The docs whose timings are the report's (docs/testing.md's suite times are
# .ci/run's, not a benchmark's). In these, a table whose header names a time
# or a speed must come from the report.
TIMING_DOCS = ["README.md", "docs/performance.md", "docs/mpc.md", "docs/filters.md",
               "docs/estimation.md", "docs/benchmarks.md", "docs/extending.md"]
TIMING_HEADER = re.compile(r"\(us\b|\bus\)|\(ms\b|\bms\)|\bwall\b|\bCPU\b|runs/s|speed-up|"
                           r"\bp99\b|\bus / step\b|\bratio\b|(?<![-\w])time(?![-\w])", re.IGNORECASE)


def check_docs(root=ROOT, docs=None, timing_docs=None):
    timing_docs = TIMING_DOCS if timing_docs is None else timing_docs
    problems = []
    seen = set()
    runs = {}  # (date, commit) of each block's header -> first place seen
    for doc in docs if docs is not None else DOCS:
        with open(os.path.join(root, doc)) as f:
            lines = f.read().split("\n")
        inside, start, fence = None, 0, False
        for n, line in enumerate(lines, 1):
            if line.startswith("```"):
                fence = not fence
            m = BEGIN.match(line)
            if m:
                if inside:
                    problems.append(f"{doc}:{n}: block '{m.group(1)}' opens inside '{inside}'")
                inside, start = m.group(1), n
                if inside not in BLOCKS:
                    problems.append(f"{doc}:{n}: unknown bench-report block '{inside}' "
                                    f"(known: {', '.join(BLOCKS)})")
                if n >= len(lines) or not HEADER.match(lines[n]):
                    problems.append(f"{doc}:{n + 1}: block '{inside}' does not start with the "
                                    f"report's header line ({HEADER_PREFIX} on DATE UTC ...)")
                else:
                    run = re.search(r"on (.* UTC) \(commit `([0-9a-f]+)`", lines[n]).groups()
                    runs.setdefault(run, f"{doc}:{n + 1}")
                seen.add(inside)
                continue
            if line == END:
                if not inside:
                    problems.append(f"{doc}:{n}: {END} without an opening marker")
                inside = None
                continue
            if (doc in timing_docs and not inside and not fence and line.startswith("|") and n < len(lines)
                    and re.match(r"^\|[-:| ]+\|$", lines[n]) and TIMING_HEADER.search(line)):
                problems.append(f"{doc}:{n}: a table of timings outside a bench-report block: "
                                f"{line[:80]}")
        if inside:
            problems.append(f"{doc}:{start}: block '{inside}' is never closed")
    if len(runs) > 1:
        # --update-docs rewrites every block from one run: blocks of different
        # runs mean one was edited by hand or left behind
        problems.append("the marked blocks come from different report runs: " + "; ".join(
            f"{where}: {date}, commit {commit}" for (date, commit), where in sorted(runs.items())))
    return problems, seen


def self_test():
    """check_docs on planted documents: each defect is caught, a good one passes."""
    good_header = ("_Measured by `scripts/bench.sh --report` on 2026-01-02 03:04 UTC (commit "
                   "`abcdef1`), 2 cores (CPU), load average 0.10 before, 0.20 after; `bench_x`. "
                   "Times are absolute._")
    block = f"<!-- bench-report: filter -->\n{good_header}\n\n| a | b |\n|---|---|\n{END}\n"
    cases = {
        "good": (block + "\n| filter | min_h (m) |\n|---|---|\n| x | 1 |\n", False),
        "timing table outside a block": (block + "\n| benchmark | time (us) |\n|---|---|\n", True),
        "ratio table outside a block": ("| scenario | ratio |\n|---|---|\n| a | 2x |\n", True),
        "no header": ("<!-- bench-report: filter -->\n| a |\n|---|\n" + END + "\n", True),
        "unknown block": (block.replace("bench-report: filter", "bench-report: nonesuch"), True),
        "never closed": ("<!-- bench-report: filter -->\n" + good_header + "\n", True),
        "two runs": (block + block.replace("03:04 UTC", "05:06 UTC"), True),
    }
    failures = expression_self_test()
    with tempfile.TemporaryDirectory(prefix="bench_report_selftest.") as tmp:
        for name, (text, should_fail) in cases.items():
            with open(os.path.join(tmp, "docs.md"), "w") as f:
                f.write(text)
            problems, _ = check_docs(tmp, ["docs.md"], ["docs.md"])
            if bool(problems) != should_fail:
                failures.append(f"{name}: expected {'a problem' if should_fail else 'none'}, "
                                f"got {problems}")
    for f in failures:
        print("bench_report selftest: " + f, file=sys.stderr)
    print(f"bench_report selftest: {len(cases) - len(failures)} of {len(cases)} cases as expected")
    return 1 if failures else 0


def expression_self_test():
    """expression_targets on planted results: the ratio is taken repetition by
    repetition on the key named, and each verdict follows its target."""
    r = Results()
    planted = {  # name -> (real_time per repetition in ns, median_us per repetition)
        "BM_ClosedLoopStepFig2Sampled": ([100e3, 200e3, 100e3], [0, 0, 0]),
        "BM_ClosedLoopStepFig2Expression": ([150e3, 300e3, 150e3], [0, 0, 0]),  # 1.5x
        "BM_FilterFig2HocbfCompiled": ([1e3] * 3, [10.0, 20.0, 10.0]),
        "BM_FilterFig2HocbfExpression": ([1e3] * 3, [25.0, 50.0, 25.0]),  # 2.5x on the median
        "BM_FilterFig2HoMrCbfCompiled": ([1e3] * 3, [10.0] * 3),
        "BM_FilterFig2HoMrCbfExpression": ([9e3] * 3, [20.0] * 3),  # exactly 2x: holds
        "BM_SevenStateLoadScenario": ([600e6] * 3, [0] * 3),  # 600 ms: misses 500 ms
        "BM_SevenStateModelDriftInputMatrix": ([1e3] * 3, [0] * 3),  # 1 us: holds
    }
    r.add({"benchmarks": [
        {"run_name": name, "repetition_index": i, "time_unit": "ns", "real_time": t[i],
         "cpu_time": t[i], "median_us": m[i]}
        for name, (t, m) in planted.items() for i in range(3)]})
    text = expression_targets(r)
    expected = ["| **1.50x** | yes |", "| **2.50x** | **no** |", "| **2.00x** | yes |",
                "| 600 ms | 500 ms | **no** |", "| 1.00 us | 5.00 us | yes |"]
    return [f"expression targets: '{e}' not in the planted block:\n{text}"
            for e in expected if e not in text]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("build")
    r.add_argument("-o", "--out")
    r.add_argument("--raw", help="keep the programs' JSON here")
    r.add_argument("--update-docs", action="store_true")
    r.add_argument("--build-info", default="Release build")
    rr = sub.add_parser("render")
    rr.add_argument("raw", help="the --raw folder of an earlier run")
    rr.add_argument("-o", "--out")
    rr.add_argument("--update-docs", action="store_true")
    u = sub.add_parser("update")
    u.add_argument("report")
    sub.add_parser("check")
    sub.add_parser("selftest")
    args = ap.parse_args()

    if args.cmd == "selftest":
        return self_test()

    if args.cmd == "check":
        problems, seen = check_docs()
        for p in problems:
            print(p, file=sys.stderr)
        if problems:
            return 1
        print(f"bench_report: {len(seen)} kinds of marked blocks, every one with its header; "
              "no timing table outside them")
        return 0
    if args.cmd == "render":
        results = Results()
        for name in sorted(os.listdir(args.raw)):
            if name.startswith("bench_"):
                with open(os.path.join(args.raw, name)) as f:
                    results.add(json.load(f))
        with open(os.path.join(args.raw, "meta.json")) as f:
            saved = json.load(f)
        emit(args, render(saved["meta"], results, saved["commands"]))
        return 0
    if args.cmd == "update":
        with open(args.report) as f:
            update_docs(f.read())
        return 0

    with tempfile.TemporaryDirectory(prefix="bench_report.") as tmp:
        raw = args.raw or os.path.join(tmp, "raw")
        os.makedirs(raw, exist_ok=True)
        start = time.time()
        meta = {
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
            "commit": git("rev-parse", "--short", "HEAD") or "unknown",
            "dirty": bool(git("status", "--porcelain", "--untracked-files=no")),
            "nproc": os.cpu_count(), "cpu": cpu_model(), "load_before": loadavg(),
            "build": args.build_info,
        }
        results = Results()
        for program, extra in RUNS:
            results.add(run_program(args.build, program, extra, raw))
        commands = run_commands(args.build, tmp)
        meta["load_after"] = loadavg()
        meta["date_end"] = datetime.datetime.now(datetime.timezone.utc).strftime("%H:%M")
        meta["duration_s"] = time.time() - start
        with open(os.path.join(raw, "meta.json"), "w") as f:
            json.dump({"meta": meta, "commands": commands}, f)
        text = render(meta, results, commands)
    emit(args, text)
    return 0


def emit(args, text):
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
        print(f"bench_report: wrote {args.out}", file=sys.stderr)
    else:
        sys.stdout.write(text)
    if args.update_docs:
        update_docs(text)


if __name__ == "__main__":
    sys.exit(main())
