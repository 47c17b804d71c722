"""Bad input raises hocbf.ScenarioError with the command line's exact
message (its stderr, one line a problem) and the first problem's file,
line, column and key."""
import os

import hocbf
from support import PAPER, cli, temporary_directory

FIG2 = os.path.join(PAPER, "fig2_homrcbf.yaml")


def raised(function, *args, **kwargs):
    try:
        function(*args, **kwargs)
    except hocbf.ScenarioError as e:
        return e
    raise AssertionError("no ScenarioError")


def test_a_bad_file_raises_the_cli_message():
    with temporary_directory() as tmp:
        bad = os.path.join(tmp, "bad.yaml")
        with open(bad, "w") as f:
            f.write("simulation: {duration: 10, control_period: 0}\nfilter: {epsilno: 1}\n")
        done = cli("validate", bad, check=False)
        assert done.returncode == 2
        e = raised(hocbf.load_scenario, bad)
        assert str(e) + "\n" == done.stderr
        assert isinstance(e, ValueError)
        assert (e.file, e.line, e.column) == (bad, 1, 44)
        assert e.key == "simulation.control_period"
        assert e.message == "out of range, found '0' (a finite number > 0)"
        assert [p["key"] for p in e.problems] == ["simulation.control_period", "filter.epsilno"]
        assert e.problems[1]["line"] == 2


def test_bad_overrides_raise_the_cli_message_at_set():
    sets = ["obstacles.0.radius=0", "filter.epsilno=1"]
    done = cli("validate", FIG2, "--set", sets[0], "--set", sets[1], check=False)
    assert done.returncode == 2
    for overrides in (sets, {"obstacles.0.radius": 0, "filter.epsilno": 1}):
        e = raised(hocbf.load_scenario, FIG2, overrides)
        assert str(e) + "\n" == done.stderr
        assert (e.file, e.line, e.column, e.key) == ("--set", 1, 20, "obstacles.0.radius")


def test_the_math_checks_and_missing_files_raise_the_cli_message():
    # A check that needs the math (robust start with p = 0.5, README's Fig. 3 note),
    # a missing file, and a file that is not YAML.
    with temporary_directory() as tmp:
        missing = os.path.join(tmp, "missing.yaml")
        broken = os.path.join(tmp, "broken.yaml")
        with open(broken, "w") as f:
            f.write("filter: [1, 2\n")
        for path, sets in [(FIG2, ["filter.class_k.penalty=0.5"]), (missing, []), (broken, [])]:
            done = cli("validate", path, *[a for s in sets for a in ("--set", s)], check=False)
            assert done.returncode == 2, done
            e = raised(hocbf.load_scenario, path, sets)
            assert str(e) + "\n" == done.stderr
            assert e.line is not None and e.key is not None


def test_a_bad_sweep_raises_the_cli_message():
    with temporary_directory() as tmp:
        sweep = os.path.join(tmp, "s.yaml")
        with open(sweep, "w") as f:
            f.write(f"base: {FIG2}\ngrid:\n  filter.epsilon: [1, -1]\n")
        done = cli("sweep", sweep, "-o", os.path.join(tmp, "out"), "-q", check=False)
        assert done.returncode == 2
        e = raised(hocbf.sweep, sweep, jobs=1)
        assert str(e) + "\n" == done.stderr
        assert e.file == sweep and e.line == 3 and e.key == "filter.epsilon"


def test_override_values_of_the_wrong_type_raise_type_error():
    for overrides in ({"filter.epsilon": object()}, {1: 2}, "filter.epsilon=1", [3]):
        try:
            hocbf.load_scenario(FIG2, overrides)
        except TypeError:
            continue
        raise AssertionError(f"{overrides!r} did not raise TypeError")
