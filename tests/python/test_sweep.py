"""hocbf.sweep against `hocbf-sim sweep`: sweep.csv byte for byte, whole and
sharded, and hocbf.bound_map against bound_map.csv."""
import math
import os

import numpy as np

import hocbf
from support import PAPER, cli, number, read, temporary_directory

# Four short runs of the Fig. 2 set-up: two filters x two seeds, under a
# random bias (so the seeds matter), plus a run that fails while running
# (max_internal_steps 1 cannot integrate a period) to check the error rows.
SWEEP = f"""base: {os.path.join(PAPER, "fig2_homrcbf.yaml")}
set:
  simulation.duration: 1.0
  sensing.error: {{type: random_bias, magnitude: 0.5}}
grid:
  filter.type: [hocbf, ho-mr-cbf]
  simulation.max_internal_steps: [10000, 1]
seeds: 2
seed: 7
"""


def write_sweep(tmp):
    path = os.path.join(tmp, "tiny.yaml")
    with open(path, "w") as f:
        f.write(SWEEP)
    return path


def test_sweep_equals_the_cli_sweep_csv_byte_for_byte():
    with temporary_directory() as tmp:
        sweep = write_sweep(tmp)
        cli_run = cli("sweep", sweep, "-o", os.path.join(tmp, "cli"), "-q", "-j", "2", check=False)
        assert cli_run.returncode == 1  # the failing runs
        expected = read(os.path.join(tmp, "cli", "sweep.csv"))
        result = hocbf.sweep(sweep, jobs=2)
        assert result.csv.encode() == expected
        result.write(os.path.join(tmp, "python.csv"))
        assert read(os.path.join(tmp, "python.csv")) == expected
        assert len(result) == result.total == 8 and result.failed == 4
        assert result.header == expected.decode().splitlines()[0].split(",")
        columns = result.columns
        assert list(columns["run"]) == list(range(8))
        assert columns["filter.type"][:4] == ["hocbf"] * 4
        failed = np.array([e != "" for e in columns["error"]])
        assert (failed == np.isnan(columns["min_distance"])).all() and failed.sum() == 4
        ok = ~failed
        lines = expected.decode().splitlines()[1:]
        at = result.header.index("min_distance")
        assert [number(v) for v in columns["min_distance"][ok]] == \
            [line.split(",")[at] for line, good in zip(lines, ok) if good]


def test_a_shard_equals_the_cli_shard_and_one_job_equals_two():
    with temporary_directory() as tmp:
        sweep = write_sweep(tmp)
        cli("sweep", sweep, "-o", os.path.join(tmp, "cli"), "-q", "--shard", "1/3", "-j", "1",
            check=False)
        expected = read(os.path.join(tmp, "cli", "sweep.csv"))
        result = hocbf.sweep(sweep, jobs=1, shard="1/3")
        assert result.csv.encode() == expected
        assert (result.begin, result.end) == (2, 5)
        assert hocbf.sweep(sweep, jobs=2, shard=(1, 3)).csv == result.csv


def test_bad_jobs_and_shards_raise():
    for kwargs, kind in [({"jobs": 0}, ValueError), ({"shard": "3/3"}, ValueError),
                         ({"shard": "1-3"}, ValueError), ({"shard": 5}, TypeError)]:
        try:
            hocbf.sweep(os.path.join(PAPER, "fig3_penalty_sweep.yaml"), **kwargs)
        except kind:
            continue
        raise AssertionError(f"{kwargs} did not raise {kind.__name__}")


def test_bound_map_equals_the_cli_bound_map_csv():
    scenario = os.path.join(PAPER, "fig4a_bound_map.yaml")
    sets = ["bound_map.x=[0, 20, 11]", "bound_map.y=[2, 22, 9]"]
    with temporary_directory() as tmp:
        cli("bound-map", scenario, "-o", os.path.join(tmp, "map"), "-q",
            *[a for s in sets for a in ("--set", s)])
        expected = read(os.path.join(tmp, "map", "bound_map.csv"))
    columns = hocbf.bound_map(hocbf.load_scenario(scenario, sets), jobs=2)
    assert list(columns) == ["x", "y", "eps_prop2", "eps_feasible"]
    lines = [",".join(columns)]
    for row in zip(*columns.values()):
        lines.append(",".join("" if math.isnan(v) else number(v) for v in row))
    assert ("\n".join(lines) + "\n").encode() == expected
    assert np.isnan(columns["eps_prop2"]).any()  # cells inside the obstacle
