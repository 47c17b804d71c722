"""hocbf.SafetyFilter against the `filter` command's golden CSVs
(tests/regression/golden/filter_*.csv, the cases of golden.sh) and against the
command itself. The Python outputs are written in the files' number format
and compared by hocbf-csv-compare, golden.sh's tool, at 1e-12 (abs and rel)
instead of golden.sh's 1e-6; `feasible` exactly."""
import os
import subprocess

import numpy as np

import hocbf
from support import (CSV_COMPARE, FIXTURES, GOLDEN, PAPER, cli, number, read, tool_environment,
                     temporary_directory)

# golden.sh's cases: scenario and --set overrides (baseline_sets).
CASES = {
    "filter_hocbf": ("fig1_hocbf.yaml", []),
    "filter_homrcbf": ("fig2_homrcbf.yaml", []),
    "filter_inflated": ("fig2_homrcbf.yaml", ["filter.type=inflated"]),
    "filter_issf": ("fig2_homrcbf.yaml",
                    ["filter.type=issf", "filter.epsilon=0", "filter.issf.epsilon=20"]),
    "filter_tissf": ("fig2_homrcbf.yaml", ["filter.type=tissf", "filter.epsilon=0",
                                           "filter.tissf.eps0=20", "filter.tissf.beta=0.1"]),
    "filter_rcbf": ("fig2_homrcbf.yaml", ["filter.type=rcbf", "filter.epsilon=0",
                                          "filter.rcbf.k1=0.5", "filter.rcbf.k2=0.02"]),
    "filter_trcbf": ("fig2_homrcbf.yaml",
                     ["filter.type=trcbf", "filter.epsilon=0", "filter.trcbf.k1=0.5",
                      "filter.trcbf.k2=0.02", "filter.trcbf.eps0=1", "filter.trcbf.beta=0.1"]),
}
STATES = os.path.join(FIXTURES, "filter_states.csv")


def fixture_rows():
    table = np.genfromtxt(STATES, delimiter=",", names=True)
    x_hat = np.column_stack([table[c] for c in ("x_hat", "y_hat", "v_hat", "theta_hat")])
    u_perf = np.column_stack([table[c] for c in ("u_perf_a", "u_perf_omega")])
    return x_hat, u_perf


def filter_csv(x_hat, u_perf, u, feasible):
    """OUT.csv of the `filter` command for these rows."""
    lines = ["x_hat,y_hat,v_hat,theta_hat,u_perf_a,u_perf_omega,u_a,u_omega,feasible"]
    for x, up, us, ok in zip(x_hat, u_perf, u, feasible):
        lines.append(",".join([number(v) for v in (*x, *up, *us)] + ["1" if ok else "0"]))
    return ("\n".join(lines) + "\n").encode()


def compare_with_golden(name, text):
    with temporary_directory() as tmp:
        out = os.path.join(tmp, name + ".csv")
        with open(out, "wb") as f:
            f.write(text)
        done = subprocess.run([CSV_COMPARE, os.path.join(GOLDEN, name + ".csv"), out,
                               "--abs", "1e-12", "--rel", "1e-12"], capture_output=True, text=True,
                              env=tool_environment())
        assert done.returncode == 0, f"{name}: {done.stdout}{done.stderr}"


def test_batch_equals_every_golden_filter_csv():
    x_hat, u_perf = fixture_rows()
    for name, (scenario, sets) in CASES.items():
        f = hocbf.SafetyFilter(hocbf.load_scenario(os.path.join(PAPER, scenario), sets))
        u, info = f.batch(x_hat, u_perf)
        assert u.shape == (80, 2) and info["feasible"].shape == (80,)
        assert info["margins"].shape == (80, 1)
        compare_with_golden(name, filter_csv(x_hat, u_perf, u, info["feasible"]))


def test_calls_with_reset_equal_the_golden_and_the_batch():
    x_hat, u_perf = fixture_rows()
    scenario = hocbf.load_scenario(os.path.join(PAPER, "fig2_homrcbf.yaml"))
    f = hocbf.SafetyFilter(scenario)
    rows, feasible = [], []
    for x, up in zip(x_hat, u_perf):
        f.reset()
        u, info = f(x, up)
        assert set(info) == {"feasible", "status", "stage", "iterations", "margins"}
        assert info["status"] in hocbf.FILTER_STATUS and info["stage"] in hocbf.FILTER_STAGES
        assert info["feasible"] == (info["status"] == "solved")
        rows.append(u)
        feasible.append(info["feasible"])
    compare_with_golden("filter_homrcbf", filter_csv(x_hat, u_perf, rows, feasible))
    u_batch, info_batch = hocbf.SafetyFilter(scenario).batch(x_hat, u_perf)
    assert np.array_equal(np.array(rows), u_batch)
    assert np.array_equal(np.array(feasible), info_batch["feasible"])
    # Threads split cold rows; each row is the same solve.
    u_threads, info_threads = hocbf.SafetyFilter(scenario).batch(x_hat, u_perf, threads=2)
    assert np.array_equal(u_threads, u_batch)
    assert np.array_equal(info_threads["iterations"], info_batch["iterations"])
    assert np.array_equal(info_threads["margins"], info_batch["margins"], equal_nan=True)


def test_warm_calls_equal_the_command_with_warm_start_byte_for_byte():
    x_hat, u_perf = fixture_rows()
    scenario = os.path.join(PAPER, "fig1_hocbf.yaml")
    with temporary_directory() as tmp:
        out = os.path.join(tmp, "warm.csv")
        cli("filter", scenario, "--states", STATES, "-o", out, "--warm-start")
        expected = read(out)
    f = hocbf.SafetyFilter(hocbf.load_scenario(scenario))
    calls = [f(x, up) for x, up in zip(x_hat, u_perf)]
    text = filter_csv(x_hat, u_perf, [u for u, _ in calls], [i["feasible"] for _, i in calls])
    assert text == expected
    u_batch, info = hocbf.SafetyFilter(hocbf.load_scenario(scenario)).batch(
        x_hat, u_perf, warm_start=True)
    assert filter_csv(x_hat, u_perf, u_batch, info["feasible"]) == expected


def test_margins_are_the_conditions_at_u():
    # A solved row's margins are >= 0 (every condition holds at u) and the
    # iterations count SLSQP's evaluations; the fast path needs none.
    x_hat, u_perf = fixture_rows()
    f = hocbf.SafetyFilter(hocbf.load_scenario(os.path.join(PAPER, "fig2_homrcbf.yaml")))
    u, info = f.batch(x_hat, u_perf)
    solved = info["status"] == 0
    assert solved.any() and (info["margins"][solved] >= -1e-9).all()
    fast = info["stage"] == hocbf.FILTER_STAGES.index("fast_path")
    assert fast.any() and (info["iterations"][fast] == 0).all()
    assert np.array_equal(u[fast], u_perf[fast])  # u_perf was in the box and safe
