"""Scenarios with no file (hocbf.Scenario.from_dict, from_yaml) against the
same scenario from its file: the same runs to the byte (hocbf.run and, through
the command line, trajectory.csv), the same messages, and the Scenario's
properties against the file's own values (read independently with PyYAML)."""
import json
import os

import numpy as np
import yaml

import hocbf
from support import PAPER, SOURCE_DIR, cli, read, temporary_directory
from test_run import trajectory_text

FIG2 = os.path.join(PAPER, "fig2_homrcbf.yaml")
ACC = os.path.join(SOURCE_DIR, "configs", "benchmarks", "acc_gap_bias.yaml")
LANDMARKS = os.path.join(SOURCE_DIR, "configs", "examples", "estimation_landmarks.yaml")
COVARIANCE_EPS = os.path.join(SOURCE_DIR, "configs", "examples", "estimation_ekf.yaml")


def file_dict(path):
    with open(path) as f:
        return yaml.safe_load(f)


def file_text(path):
    with open(path) as f:
        return f.read()


def same_trajectories(a, b):
    assert list(a) == list(b)
    for name in a:
        # nan (nis at a step without a measurement) equals nan here
        assert np.array_equal(a[name], b[name], equal_nan=a[name].dtype != bool), name


def error_of(make):
    try:
        make()
    except hocbf.ScenarioError as e:
        return e
    raise AssertionError("no ScenarioError")


def type_error_of(make):
    try:
        make()
    except TypeError as e:
        return str(e)
    raise AssertionError("no TypeError")


def value_error_of(make):
    try:
        make()
    except ValueError as e:
        return str(e)
    raise AssertionError("no ValueError")


# --- the same bytes -----------------------------------------------------------

def check_sources_run_the_same(path, sets):
    d = file_dict(path)
    from_file = hocbf.load_scenario(path, sets)
    from_dict = hocbf.Scenario.from_dict(d, sets)
    from_yaml = hocbf.Scenario.from_yaml(file_text(path), sets)
    runs = [hocbf.run(s)["trajectory"] for s in (from_file, from_dict, from_yaml)]
    same_trajectories(runs[0], runs[1])
    same_trajectories(runs[0], runs[2])
    args = [a for s in sets for a in ("--set", s)]
    with temporary_directory() as tmp:
        # The dict written by json (JSON is YAML), not by the module's own
        # writer; and the text from_dict read (Scenario.text).
        as_json = os.path.join(tmp, "dict.json.yaml")
        with open(as_json, "w") as f:
            json.dump(d, f)
        as_text = os.path.join(tmp, "dict.yaml")
        with open(as_text, "w") as f:
            f.write(from_dict.text)
        csv = []
        for k, scenario_file in enumerate((path, as_json, as_text)):
            out = os.path.join(tmp, f"run{k}")
            cli("run", scenario_file, "-o", out, "-q", *args)
            csv.append(read(os.path.join(out, "trajectory.csv")))
    assert csv[1] == csv[0] and csv[2] == csv[0]
    assert trajectory_text(runs[1]) == csv[0]
    return from_dict


def test_a_dict_and_a_text_run_as_their_file_to_the_byte():
    s = check_sources_run_the_same(FIG2, [])
    assert s.file == "<dict>" and s.overrides == []
    assert "<hocbf.Scenario <dict> (unicycle" in repr(s)


def test_another_system_and_a_list_of_dicts_run_as_their_file():
    # ACC (acc_headway barrier, CLF-QP) and an EKF with a list of measurement dicts.
    check_sources_run_the_same(ACC, ["simulation.duration=5"])
    check_sources_run_the_same(LANDMARKS, ["simulation.duration=3"])


def test_overrides_apply_to_a_dict_and_a_text_as_to_a_file():
    d = file_dict(FIG2)
    for s in (hocbf.Scenario.from_dict(d, {"filter.epsilon": 0.25}),
              hocbf.Scenario.from_yaml(file_text(FIG2), ["filter.epsilon=0.25"])):
        assert s.epsilon == 0.25 and s.overrides == ["filter.epsilon=0.25"]
    assert d["filter"]["epsilon"] == 1.0  # the caller's dict is left alone


def test_from_yaml_names_the_text_as_told():
    text = file_text(FIG2)
    s = hocbf.Scenario.from_yaml(text)
    assert s.file == "<string>" and s.text == text
    assert hocbf.Scenario.from_yaml(text, name="mine.yaml").file == "mine.yaml"
    assert hocbf.load_scenario(FIG2).text is None


# --- the same messages ---------------------------------------------------------

def test_a_texts_problem_is_the_files_problem_under_its_name():
    text = file_text(FIG2).replace("radius: 2.0", "radius: -2.0")
    assert "radius: -2.0" in text
    with temporary_directory() as tmp:
        path = os.path.join(tmp, "bad.yaml")
        with open(path, "w") as f:
            f.write(text)
        expected = error_of(lambda: hocbf.load_scenario(path))
        on_cli = cli("validate", path, check=False)
    e = error_of(lambda: hocbf.Scenario.from_yaml(text, name="mine.yaml"))
    assert str(e) == str(expected).replace(path, "mine.yaml")
    assert on_cli.returncode == 2 and on_cli.stderr.strip() == str(expected)
    assert (e.file, e.line, e.column, e.key) == ("mine.yaml", expected.line, expected.column,
                                                 "obstacles.0.radius")


def test_a_dicts_problem_names_its_key_and_its_line_in_dict_to_yaml():
    d = file_dict(FIG2)
    d["obstacles"][0]["radius"] = 0
    d["filter"]["epsilonn"] = 1.0
    e = error_of(lambda: hocbf.Scenario.from_dict(d))
    text = hocbf.Scenario.dict_to_yaml(d)
    lines = text.split("\n")
    assert [p["key"] for p in e.problems] == ["obstacles.0.radius", "filter.epsilonn"]
    for p, word in zip(e.problems, ("radius: 0", "epsilonn: 1.0")):
        assert p["file"] == "<dict>"
        assert lines[p["line"] - 1].strip().lstrip("- ") == word, (p, text)
    # The file's words: the same dict written as JSON and read by the command line.
    with temporary_directory() as tmp:
        path = os.path.join(tmp, "bad.json")
        with open(path, "w") as f:
            json.dump(d, f)
        from_file = error_of(lambda: hocbf.load_scenario(path))
    assert [p["message"] for p in e.problems] == [p["message"] for p in from_file.problems]
    assert e.problems[0]["message"] == "out of range, found '0' (a finite number > 0)"


def test_a_str_in_a_dict_is_a_string_as_a_quoted_one_in_a_file():
    # Not YAML text, as it is in an override: "12" is the quoted string a file's "12" is.
    e = error_of(lambda: hocbf.Scenario.from_dict({"simulation": {"duration": "12"}}))
    assert str(e).startswith("<dict>:2:13: simulation.duration: expected a number, found the "
                             "quoted string '12'"), str(e)
    e = error_of(lambda: hocbf.Scenario.from_dict({"filter": {"type": "[hocbf]"}}))
    assert e.key == "filter.type" and "unknown value the quoted string '[hocbf]'" in str(e)
    d = {"model": {"type": "unicycle"}, "filter": {"type": "hocbf"}}
    assert hocbf.Scenario.from_dict(d).filter_type == "hocbf"


# --- the values: the override converter's rules --------------------------------

def test_numpy_values_are_the_numbers_they_hold():
    d = file_dict(FIG2)
    plain = hocbf.run(hocbf.Scenario.from_dict(d, {"simulation.duration": 2}))["trajectory"]
    d["initial_state"] = {k: np.float64(v) for k, v in d["initial_state"].items()}
    d["input_bounds"]["a"] = np.array([-5, 5])  # int64: written as ints, read as numbers
    d["obstacles"][0]["center"] = np.array([10.0, 12.0])
    d["sensing"]["seed"] = np.int64(1)
    d["filter"]["class_k"]["penalty"] = np.array(1.5)  # 0-d
    s = hocbf.Scenario.from_dict(d, {"simulation.duration": 2})
    same_trajectories(hocbf.run(s)["trajectory"], plain)
    assert "  a: [-5, 5]\n" in s.text and "  - center: [10.0, 12.0]\n" in s.text


def test_what_is_no_scenario_value_is_a_type_error_naming_its_key():
    def with_value(path, value):
        d = file_dict(FIG2)
        node = d
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
        return lambda: hocbf.Scenario.from_dict(d)

    assert type_error_of(with_value(["filter", "epsilon"], b"1")) == (
        "from_dict: filter.epsilon: a bytes is not a scenario value (decode it to a str)")
    assert type_error_of(with_value(["obstacles", 0, "center"], {1.0, 2.0})).startswith(
        "from_dict: obstacles.0.center: cannot write a set as a scenario value")
    cycle = [1.0]
    cycle.append(cycle)
    # (the path of the item that is the list itself)
    assert "from_dict: obstacles.0.center.1: the value contains itself" in type_error_of(
        with_value(["obstacles", 0, "center"], cycle))
    loop = {}
    loop["x"] = loop
    assert type_error_of(lambda: hocbf.Scenario.from_dict(loop)).startswith(
        "from_dict: x: the value contains itself (a dict")
    deep = 1.0
    for _ in range(70):
        deep = [deep]
    assert "nested deeper than 64 levels of lists and dicts (the limit of a scenario value)" in (
        type_error_of(with_value(["obstacles", 0, "center"], deep)))
    assert type_error_of(lambda: hocbf.Scenario.from_dict({"filter": {1: "x"}})) == (
        "from_dict: filter: a key is a int, not a str (the scenario's keys are names)")
    assert type_error_of(lambda: hocbf.Scenario.from_dict([("filter", {})])).startswith(
        "from_dict: the scenario is a list, not a dict")
    assert value_error_of(with_value(["model", "type"], "uni\0cycle")) == (
        "from_dict: model.type: embedded null byte")


def test_from_yaml_takes_a_str_and_a_one_line_name():
    text = file_text(FIG2)
    assert type_error_of(lambda: hocbf.Scenario.from_yaml(text.encode())).startswith(
        "text: a bytes is not YAML text")
    assert value_error_of(lambda: hocbf.Scenario.from_yaml(text + "\0")) == (
        "text: embedded null byte")
    assert value_error_of(lambda: hocbf.Scenario.from_yaml(text, name="")).startswith(
        "name: empty")
    assert value_error_of(lambda: hocbf.Scenario.from_yaml(text, name="a\nb")).startswith(
        "name: a line break")
    assert type_error_of(lambda: hocbf.Scenario.from_yaml(text, name=None)) == (
        "name: a NoneType, not a str")


def test_dict_to_yaml_reads_back_as_the_dict():
    # PyYAML, not the module, reads the text back.
    for path in (FIG2, ACC, LANDMARKS):
        d = file_dict(path)
        assert yaml.safe_load(hocbf.Scenario.dict_to_yaml(d)) == d, path
    tricky = {"quoted": ['"', "\\", "a\nb\tc", "1", "true", "~", "", "é"],
              "on": {"y": 1e-8, "n": [[1, 2], [{}], []], "e": {}},
              "1x": None, "big": 1e300, "flag": False}
    text = hocbf.Scenario.dict_to_yaml(tricky)
    assert yaml.safe_load(text) == tricky, text
    assert hocbf.Scenario.dict_to_yaml({}) == "{}\n"


# --- the Scenario's properties -------------------------------------------------

def test_the_properties_are_the_files_values():
    d = file_dict(FIG2)
    s = hocbf.Scenario.from_dict(d)
    assert s.control_period == d["simulation"]["control_period"] == 0.05
    assert s.duration == d["simulation"]["duration"]
    assert s.steps == round(s.duration / s.control_period)
    assert np.array_equal(s.goal, d["controller"]["goal"])
    assert s.epsilon == d["filter"]["epsilon"] and s.filter_type == d["filter"]["type"]
    assert np.array_equal(s.initial_state, [d["initial_state"][k] for k in s.states])
    assert np.array_equal(s.input_lower, [d["input_bounds"][k][0] for k in s.inputs])
    assert np.array_equal(s.input_upper, [d["input_bounds"][k][1] for k in s.inputs])
    assert s.states == ["x", "y", "v", "theta"] and s.inputs == ["a", "omega"]
    # README's table of the unicycle's states and inputs
    assert s.state_units == ["m", "m", "m/s", "rad"] and s.input_units == ["m/s^2", "rad/s"]
    assert s.barriers == [dict(type="circle", **d["obstacles"][0], velocity=[0.0, 0.0],
                               key="obstacles.0")]
    assert s.goal_tolerance == 0.5  # the default (the file does not set it)


def test_every_barrier_kind_is_described_with_its_defaults():
    d = file_dict(FIG2)
    d["obstacles"].append({"center": [15.0, 8.0], "radius": 1.0})
    d["barriers"] = [
        {"type": "ellipse", "center": [10, 14], "semi_axes": [3, 1.5], "angle": 0.4},
        {"type": "ellipse", "center": [30, 30], "semi_axes": [1, 1]},
        {"type": "half_plane", "normal": [0, 1], "offset": 2},
        {"type": "state_bound", "state": "v", "max": 6},
        {"type": "state_bound", "state": "theta", "min": -1.2},
    ]
    # (the analytic MR-CBF constants are the unicycle's circles' only)
    d["filter"]["type"] = "hocbf"
    del d["filter"]["epsilon"]
    s = hocbf.Scenario.from_dict(d)
    assert s.barriers == [
        {"type": "circle", "center": [10.0, 12.0], "radius": 2.0, "velocity": [0.0, 0.0],
         "key": "obstacles.0"},
        {"type": "circle", "center": [15.0, 8.0], "radius": 1.0, "velocity": [0.0, 0.0],
         "key": "obstacles.1"},
        {"type": "ellipse", "center": [10.0, 14.0], "semi_axes": [3.0, 1.5], "angle": 0.4,
         "key": "barriers.0"},
        {"type": "ellipse", "center": [30.0, 30.0], "semi_axes": [1.0, 1.0], "angle": 0.0,
         "key": "barriers.1"},
        {"type": "half_plane", "normal": [0.0, 1.0], "offset": 2.0, "key": "barriers.2"},
        {"type": "state_bound", "state": "v", "max": 6.0, "key": "barriers.3"},
        {"type": "state_bound", "state": "theta", "min": -1.2, "key": "barriers.4"},
    ]
    # in the filter's order: one margin each
    assert hocbf.SafetyFilter(s).barrier_count == len(s.barriers)


def test_an_expression_barrier_is_described_with_its_text_and_parameters():
    s = hocbf.load_scenario(os.path.join(SOURCE_DIR, "configs", "examples",
                                         "expression_barrier.yaml"))
    assert s.barriers == [{"type": "expression", "h": "((x - cx)/a)^2 + ((y - cy)/b)^2 - 1",
                           "parameters": {"cx": 10.0, "cy": 12.5, "a": 3.0, "b": 1.5},
                           "key": "barriers.0"}]


def test_a_moving_obstacle_is_described_with_its_velocity():
    # A user's own loop must see that the obstacle moves (c(t) = center + velocity t).
    d = file_dict(FIG2)
    d["obstacles"][0]["velocity"] = [0.5, -0.25]
    s = hocbf.Scenario.from_dict(d)
    assert s.barriers == [{"type": "circle", "center": [10.0, 12.0], "radius": 2.0,
                           "velocity": [0.5, -0.25], "key": "obstacles.0"}]
    d["simulation"]["duration"] = 0.5
    summary = hocbf.run(hocbf.Scenario.from_dict(d))["summary"]
    assert summary["scenario"]["obstacles"] == [
        {"center": (10.0, 12.0), "radius": 2.0, "velocity": (0.5, -0.25)}]


def test_a_system_without_a_position_and_an_eps_from_the_covariance():
    d = file_dict(ACC)
    s = hocbf.Scenario.from_dict(d)
    assert s.goal is None and s.goal_tolerance is None
    assert d["barriers"][0]["type"] == "acc_headway"
    assert s.barriers == [{**d["barriers"][0], "key": "barriers.0"}]
    assert s.states == ["p", "v", "z"] and s.state_units == ["m", "m/s", "m"]
    assert s.inputs == ["F"] and s.input_units == ["N"]
    del d["barriers"][0]["cd"]
    assert hocbf.Scenario.from_dict(d).barriers[0]["cd"] == 0.3  # its default
    d = file_dict(COVARIANCE_EPS)
    assert d["filter"]["epsilon"] == {"from": "covariance", "sigma": 3}
    assert hocbf.Scenario.from_dict(d).epsilon == {"from": "covariance", "sigma": 3.0}


def test_a_value_that_empties_its_dict_while_written_is_no_crash():
    d = {}

    class Emptying:
        def __float__(self):
            inner.clear()
            d.clear()
            return 0.05

    inner = {"control_period": 0.05, "duration": Emptying(), "class": "x"}
    d.update({"simulation": inner, "filter": {"type": "hocbf"}})
    # The items were taken before any was written: all of them are.
    assert hocbf.Scenario.dict_to_yaml(d) == (
        "simulation:\n  control_period: 0.05\n  duration: 0.05\n  class: \"x\"\nfilter:\n"
        "  type: \"hocbf\"\n")
    assert d == {} and inner == {}


def test_load_scenario_points_a_dict_to_from_dict():
    assert type_error_of(lambda: hocbf.load_scenario(file_dict(FIG2))) == (
        "path: a dict is no path (hocbf.Scenario.from_dict takes a scenario as a dict, "
        "from_yaml as YAML text)")
