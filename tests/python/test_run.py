"""hocbf.run against `hocbf-sim run`: the arrays, written in the file's
number format, are trajectory.csv byte for byte, and the summary dict has
summary.yaml's values (all but the measured timing block)."""
import math
import os

import numpy as np

import hocbf
from support import PAPER, SOURCE_DIR, cli, number, read, temporary_directory


def trajectory_text(trajectory):
    """trajectory.csv from the arrays (h and h_hat are inf without barriers: empty cells)."""
    names = list(trajectory)
    lines = [",".join(names)]
    for i in range(len(trajectory["t"])):
        cells = []
        for name in names:
            v = trajectory[name][i]
            if trajectory[name].dtype == bool:
                cells.append("1" if v else "0")
            else:
                cells.append(number(v) if math.isfinite(v) else "")
        lines.append(",".join(cells))
    return ("\n".join(lines) + "\n").encode()


def summary_values(path):
    """The scalars of summary.yaml before its timing block; those of the
    estimation block as "estimation.KEY"."""
    values = {}
    block = ""
    with open(path) as f:
        for line in f:
            if line.startswith("timing:"):
                break
            if line.rstrip("\n").endswith(":"):
                block = line.strip()[:-1] + "."
                continue
            key, value = line.rstrip("\n").split(": ", 1)
            values[(block if key.startswith("  ") else "") + key.strip()] = value
            if not key.startswith("  "):
                block = ""
    return values


def check_run_equals_cli(scenario_file, sets):
    args = [a for s in sets for a in ("--set", s)]
    with temporary_directory() as tmp:
        cli("run", scenario_file, "-o", os.path.join(tmp, "run"), "-q", *args)
        expected = read(os.path.join(tmp, "run", "trajectory.csv"))
        summary = summary_values(os.path.join(tmp, "run", "summary.yaml"))
    result = hocbf.run(hocbf.load_scenario(scenario_file, sets))
    assert trajectory_text(result["trajectory"]) == expected
    s = result["summary"]
    for key, text in summary.items():
        if key.startswith("estimation."):
            value = s["estimation"][key.split(".", 1)[1]]
            assert (value if isinstance(value, str) else
                    str(value) if isinstance(value, int) else number(value)) == text, key
        elif key == "final_state":
            assert "[" + ", ".join(number(v) for v in s[key]) + "]" == text
        elif isinstance(s[key], bool):
            assert ("true" if s[key] else "false") == text, key
        elif isinstance(s[key], int):
            assert str(s[key]) == text, key
        else:
            yaml = {".inf": "inf", "-.inf": "-inf"}.get(text, text)
            assert number(s[key]) == yaml, key
    assert set(s["timing"]) == {"filter_us_median", "filter_us_p99", "mpc_us_median",
                                "mpc_us_p99", "wall_s"}
    return result


def test_fig2_run_equals_the_cli_trajectory_csv():
    result = check_run_equals_cli(os.path.join(PAPER, "fig2_homrcbf.yaml"), [])
    t = result["trajectory"]
    assert list(t)[:5] == ["t", "x", "y", "v", "theta"] and t["x"].dtype == np.float64
    assert t["feasible"].dtype == bool and len(t["t"]) == result["summary"]["steps"] == 240
    assert result["summary"]["scenario"]["filter"] == "ho-mr-cbf"


def test_another_system_with_overrides_equals_the_cli():
    # ACC (CLF-QP, acc_headway barrier, an error on z) with a dict override.
    scenario = os.path.join(SOURCE_DIR, "configs", "benchmarks", "acc_gap_bias.yaml")
    sets = ["simulation.duration=5"]
    result = check_run_equals_cli(scenario, sets)
    assert "z_hat" in result["trajectory"] and "u_F" in result["trajectory"]
    same = hocbf.run(hocbf.load_scenario(scenario, {"simulation.duration": 5}))
    for name, column in result["trajectory"].items():
        assert np.array_equal(column, same["trajectory"][name]), name


def test_estimation_runs_equal_the_cli():
    # The estimator's columns (nis empty at a step without a measurement) and
    # summary block; the stealthy attacker's attack_bias column.
    examples = os.path.join(SOURCE_DIR, "configs", "examples")
    result = check_run_equals_cli(os.path.join(examples, "estimation_landmarks.yaml"),
                                  ["simulation.duration=3"])
    t = result["trajectory"]
    assert list(t)[-5:] == ["nis", "alarm", "nees", "cov_trace", "eps"]
    assert t["alarm"].dtype == bool and result["summary"]["estimation"]["estimator"] == "ekf"
    result = check_run_equals_cli(os.path.join(examples, "estimation_attack.yaml"),
                                  ["simulation.duration=3", "estimator.type=ukf"])
    assert "attack_bias" in result["trajectory"]
    assert "max_attack_bias" in result["summary"]["estimation"]


def test_scenario_object_describes_the_scenario():
    s = hocbf.load_scenario(os.path.join(PAPER, "fig1_hocbf.yaml"), {"filter.epsilon": 0.5})
    assert s.model == "unicycle" and s.states == ["x", "y", "v", "theta"]
    assert s.inputs == ["a", "omega"] and s.filter_type == "hocbf"
    assert s.overrides == ["filter.epsilon=0.5"] and s.steps > 0
    assert np.array_equal(s.input_lower, [-5.0, -1.0]) and s.initial_state.shape == (4,)
