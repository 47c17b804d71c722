"""What a hostile or careless caller hands the module: override values that
contain themselves or nest without end (a crash until issue 22, A1), objects
made with __new__ and never initialised (A3), numpy values as overrides (A4),
bytes and embedded NULs in paths and overrides (A17). What used to crash
runs in a fresh interpreter, so that a crash fails the test instead of
killing the test runner."""
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import hocbf
from support import PAPER, SOURCE_DIR, temporary_directory

FIG2 = os.path.join(PAPER, "fig2_homrcbf.yaml")
LANDMARKS = os.path.join(SOURCE_DIR, "configs", "examples", "estimation_landmarks.yaml")
ESTIMATION = os.path.join(SOURCE_DIR, "configs", "examples", "estimation_ekf.yaml")

# Runs in a fresh interpreter: SETUP (statements), then each of EXPRESSIONS,
# one line each: "ok: repr(value)" or "ExceptionType: message".
RUNNER = r"""
import os, sys
import numpy as np
import hocbf
exec(sys.argv[1])
for expression in sys.argv[2:]:
    try:
        value = eval(expression)
    except Exception as e:
        print(type(e).__name__ + ": " + str(e).replace("\n", " "), flush=True)
    else:
        print("ok: " + repr(value), flush=True)
"""


def outcomes(setup, expressions, **names):
    """The outcome of each expression (see RUNNER), evaluated after SETUP
    with NAMES (repr'd) defined; a crash of the interpreter fails here,
    naming the last expression that finished."""
    prelude = "".join(f"{name} = {value!r}\n" for name, value in names.items())
    done = subprocess.run([sys.executable, "-c", RUNNER, prelude + setup, *expressions],
                          capture_output=True, text=True, timeout=240)
    lines = done.stdout.splitlines()
    at = expressions[len(lines)] if len(lines) < len(expressions) else "the end"
    assert done.returncode == 0, (
        f"the interpreter died (exit {done.returncode}) after {len(lines)} of "
        f"{len(expressions)} expressions, at {at!r}: {done.stderr[-2000:]}")
    assert len(lines) == len(expressions), done.stdout
    return lines


# --- A1: override values that contain themselves or nest without end ---------

def test_an_override_value_that_contains_itself_is_a_type_error_naming_the_key():
    lines = outcomes(
        "d = {}\nd['a'] = d\nl = []\nl.append(l)\na = []\nb = {'x': a}\na.append(b)\n",
        ["hocbf.load_scenario(FIG2, {'filter': d})",
         "hocbf.load_scenario(FIG2, {'obstacles': l})",
         "hocbf.load_scenario(FIG2, {'barriers': [a]})"],
        FIG2=FIG2)
    assert lines == [
        "TypeError: overrides['filter']: the value contains itself (a dict that refers to itself "
        "cannot be written as a scenario value)",
        "TypeError: overrides['obstacles']: the value contains itself (a list that refers to "
        "itself cannot be written as a scenario value)",
        "TypeError: overrides['barriers']: the value contains itself (a list that refers to "
        "itself cannot be written as a scenario value)"]


def test_override_values_nest_at_most_64_levels():
    lines = outcomes(
        "def nested(levels):\n"
        "    v = 1.0\n"
        "    for _ in range(levels):\n"
        "        v = [v]\n"
        "    return v\n",
        ["hocbf.load_scenario(FIG2, {'obstacles': nested(20000)})",
         "hocbf.load_scenario(FIG2, {'obstacles': nested(65)})",
         # 64 levels are written out: the reader then refuses the value itself.
         "hocbf.load_scenario(FIG2, {'obstacles': nested(64)})"],
        FIG2=FIG2)
    too_deep = ("TypeError: overrides['obstacles']: nested deeper than 64 levels of lists and "
                "dicts (the limit of an override value)")
    assert lines[0] == too_deep and lines[1] == too_deep
    assert lines[2].startswith("ScenarioError: --set:1:"), lines[2]
    assert "obstacles" in lines[2]


def test_a_key_whose_conversion_empties_its_dict_is_no_use_after_free():
    # Writing the key 1.0 calls its __float__, which drops the dict's hold on
    # the value about to be written. Until the converter held what the dict
    # lends it, the value was read after it was freed (a SEGV at exit under
    # ASan; the release build happened to survive).
    lines = outcomes(
        "d = {}\n"
        "class Key:\n"
        "    def __float__(self):\n"
        "        d.clear()\n"
        "        return 1.0\n"
        "d[Key()] = [[1.0, 2.0] * 3] * 2\n",
        ["hocbf.load_scenario(FIG2, {'obstacles': [d]})", "len(d)",
         # A list freed twice is handed out twice: new lists and a collection
         # then meet the damage.
         "len([[i] for i in range(100000)])", "__import__('gc').collect() >= 0"], FIG2=FIG2)
    assert "obstacles.0.1.0: unknown key (one of: center, radius, velocity)" in lines[0], lines[0]
    assert lines[1:] == ["ok: 0", "ok: 100000", "ok: True"]


def test_one_list_twice_in_a_value_is_no_cycle():
    center = [5.0, 6.0]
    s = hocbf.load_scenario(FIG2, {"obstacles": [{"center": center, "radius": 1.0},
                                                 {"center": center, "radius": 2.0}]})
    assert s.overrides == [
        "obstacles=[{center: [5.0, 6.0], radius: 1.0}, {center: [5.0, 6.0], radius: 2.0}]"]


# --- A3: objects made with __new__ and never initialised ---------------------

# The arguments each method is called with: right in type and shape, so that
# the only thing wrong is the object. Every method of every class must be
# here (the test fails for one that is not), the properties are read.
UNINITIALISED = r"""
import os, tempfile
import numpy as np
import hocbf
CLASSES = [hocbf.Scenario, hocbf.SafetyFilter, hocbf.Estimator, hocbf.Sensors, hocbf.SweepResult]
ARGUMENTS = {
    "__repr__": (), "__call__": (np.zeros(4), np.zeros(2)),
    "batch": (np.zeros((2, 4)), np.zeros((2, 2))), "reset": (), "predict": (np.zeros(2), 0.05),
    "update": (np.zeros(2), 0), "measurement_dim": (0,), "threshold": (1,),
    "read": (0, np.zeros(4)), "__len__": (),
    "write": (os.path.join(tempfile.mkdtemp(), "never.csv"),),
}
members = []
for cls in CLASSES:
    for name, member in vars(cls).items():
        # (newer pybind11 gives every class _pybind11_conduit_v1_, its own hook
        # across modules, which takes no instance of ours)
        if name == "__init__" or name.startswith("_pybind11"):
            continue
        if not (callable(member) or isinstance(member, property)):
            continue
        # (a static method, Scenario.from_dict and the like, takes no instance)
        if isinstance(member, staticmethod):
            continue
        members.append((cls, name, isinstance(member, property)))
def use(cls, name, is_property):
    obj = cls.__new__(cls)
    if is_property:
        return getattr(obj, name)
    if name not in ARGUMENTS:
        raise LookupError("no arguments known for " + cls.__name__ + "." + name)
    return getattr(obj, name)(*ARGUMENTS[name])
"""


def test_every_method_and_property_of_an_uninitialised_object_is_a_type_error():
    names = subprocess.run(
        [sys.executable, "-c", UNINITIALISED +
         "print('\\n'.join(f'{c.__name__} {n} {int(p)}' for c, n, p in members))"],
        capture_output=True, text=True, check=True).stdout.split("\n")
    members = [line.split() for line in names if line]
    # Every class has its methods and properties listed (not an empty loop).
    assert {cls for cls, _, _ in members} == {"Scenario", "SafetyFilter", "Estimator", "Sensors",
                                              "SweepResult"}
    assert len(members) >= 45, members
    lines = outcomes(UNINITIALISED, [
        f"use(hocbf.{cls}, {name!r}, {bool(int(prop))})" for cls, name, prop in members])
    made_by = {"Scenario": "hocbf.load_scenario(path, overrides), hocbf.Scenario.from_dict or "
                            "from_yaml",
               "SafetyFilter": "hocbf.SafetyFilter(scenario)",
               "Estimator": "hocbf.Estimator(scenario)", "Sensors": "hocbf.Sensors(scenario)",
               "SweepResult": "hocbf.sweep(path)"}
    for (cls, name, _), line in zip(members, lines):
        assert line == (f"TypeError: hocbf.{cls}: the object was never initialised (__new__ "
                        f"without __init__); make one with {made_by[cls]}"), f"{cls}.{name}: {line}"


def test_an_uninitialised_scenario_is_refused_by_everything_that_takes_one():
    lines = outcomes("s = hocbf.Scenario.__new__(hocbf.Scenario)\n",
                     ["hocbf.run(s)", "hocbf.SafetyFilter(s)", "hocbf.Estimator(s)",
                      "hocbf.Sensors(s)", "hocbf.bound_map(s)"])
    for line in lines:
        assert line == ("TypeError: hocbf.Scenario: the object was never initialised (__new__ "
                        "without __init__); make one with hocbf.load_scenario(path, "
                        "overrides), hocbf.Scenario.from_dict or from_yaml"), line


def test_a_subclass_made_with_new_alone_is_refused_too():
    lines = outcomes("class Mine(hocbf.SafetyFilter):\n    pass\n",
                     ["Mine.__new__(Mine).state_dim", "Mine.__new__(Mine).reset()"])
    for line in lines:
        assert line == ("TypeError: hocbf.SafetyFilter: the object was never initialised "
                        "(__new__ without __init__); make one with "
                        "hocbf.SafetyFilter(scenario)"), line


def test_initialised_objects_still_work():
    s = hocbf.load_scenario(ESTIMATION)
    assert hocbf.SafetyFilter(s).state_dim == 4
    est = hocbf.Estimator(s)
    assert est.mean.shape == (4,)
    assert hocbf.Sensors(s).read(0, s.initial_state).shape == (est.measurement_dim(0),)
    assert s.file == ESTIMATION


# --- A4: numpy values as overrides -------------------------------------------

def test_numpy_arrays_and_scalars_are_override_values():
    numpy_values = {"obstacles.0.center": np.array([5.0, 6.0]),
                    "obstacles.0.radius": np.array(1.5),  # 0-d: its scalar
                    "simulation.duration": np.float64(3.5),
                    "sensing.seed": np.int64(3),
                    "filter.epsilon": np.float32(0.5)}
    python_values = {"obstacles.0.center": [5.0, 6.0], "obstacles.0.radius": 1.5,
                     "simulation.duration": 3.5, "sensing.seed": 3, "filter.epsilon": 0.5}
    expected = ["obstacles.0.center=[5.0, 6.0]", "obstacles.0.radius=1.5",
                "simulation.duration=3.5", "sensing.seed=3", "filter.epsilon=0.5"]
    assert hocbf.load_scenario(FIG2, python_values).overrides == expected
    assert hocbf.load_scenario(FIG2, numpy_values).overrides == expected
    # A 2-d array is a list of lists; np.bool_ a bool (not the number 1.0).
    s = hocbf.load_scenario(LANDMARKS, {
        "sensing.measurements.0.landmarks": np.array([[0.0, 10.0], [5, 5]]),
        "estimator.draw_initial_error": np.bool_(False)})
    assert s.overrides == ["sensing.measurements.0.landmarks=[[0.0, 10.0], [5.0, 5.0]]",
                           "estimator.draw_initial_error=false"]
    # A numpy value the reader refuses is the reader's ScenarioError, at the key.
    with pytest.raises(hocbf.ScenarioError) as e:
        hocbf.load_scenario(FIG2, {"obstacles.0.center": np.zeros((2, 2))})
    assert e.value.key.startswith("obstacles.0.center")
    with pytest.raises(TypeError, match=r"overrides\['filter.epsilon'\]: cannot write a complex"):
        hocbf.load_scenario(FIG2, {"filter.epsilon": np.complex128(1 + 2j)})


# --- A17: bytes and embedded NULs --------------------------------------------

SWEEP = f"""base: {FIG2}
set:
  simulation.duration: 0.1
grid:
  filter.type: [none]
seeds: 1
"""


def test_a_path_with_an_embedded_null_byte_is_a_value_error():
    with pytest.raises(ValueError, match="^path: embedded null byte$"):
        hocbf.load_scenario(FIG2 + "\0.ignored")
    with temporary_directory() as tmp:
        sweep = os.path.join(tmp, "sweep.yaml")
        with open(sweep, "w") as f:
            f.write(SWEEP)
        with pytest.raises(ValueError, match="^path: embedded null byte$"):
            hocbf.sweep(sweep + "\0.ignored", jobs=1)
        result = hocbf.sweep(pathlib.Path(sweep), jobs=1)
        assert len(result) == 1
        with pytest.raises(ValueError, match="^path: embedded null byte$"):
            result.write(os.path.join(tmp, "out.csv\0.ignored"))
        with pytest.raises(TypeError, match="^path: a bytes path is not taken"):
            result.write(os.path.join(tmp, "out.csv").encode())
        assert sorted(os.listdir(tmp)) == ["sweep.yaml"]  # nothing written by the refusals
        result.write(pathlib.Path(tmp) / "out.csv")
        with open(os.path.join(tmp, "out.csv")) as f:
            assert f.read() == result.csv


def test_a_bytes_path_is_a_type_error_and_a_path_like_is_taken():
    for function in (hocbf.load_scenario, hocbf.sweep):
        with pytest.raises(TypeError, match="^path: a bytes path is not taken"):
            function(FIG2.encode())
    assert hocbf.load_scenario(pathlib.Path(FIG2)).file == FIG2


def test_bytes_values_and_embedded_nulls_in_overrides_are_refused():
    for value in (b"none", bytearray(b"none"), memoryview(b"none"), [b"5", 6.0]):
        with pytest.raises(TypeError, match=r"^overrides\['filter.type'\]: a (bytes|bytearray|"
                                            r"memoryview) is not a scenario value"):
            hocbf.load_scenario(FIG2, {"filter.type": value})
    with pytest.raises(ValueError, match=r"^overrides\['filter.type'\]: embedded null byte$"):
        hocbf.load_scenario(FIG2, {"filter.type": "no\0ne"})
    with pytest.raises(ValueError, match="^overrides: a key: embedded null byte$"):
        hocbf.load_scenario(FIG2, {"filter.type\0x": "none"})
    with pytest.raises(ValueError, match="^overrides: an item: embedded null byte$"):
        hocbf.load_scenario(FIG2, ["filter.type=no\0ne"])
    with pytest.raises(TypeError, match="^overrides must be a dict"):
        hocbf.load_scenario(FIG2, b"filter.type=none")
    # The same values as str are taken.
    assert hocbf.load_scenario(FIG2, {"filter.type": "none"}).filter_type == "none"


def test_a_file_name_that_is_not_utf8_is_taken_and_given_back_as_os_fsdecode_gives_it():
    with temporary_directory() as tmp:
        name = os.path.join(os.fsencode(tmp), b"fig2-\xff.yaml")  # Latin-1 y-umlaut: not UTF-8
        with open(FIG2, "rb") as f, open(name, "wb") as g:
            g.write(f.read())
        path = os.fsdecode(name)  # '...fig2-\udcff.yaml'
        # (a warning that names the file: filter.epsilon is ignored by hocbf)
        with pytest.warns(UserWarning) as warned:
            s = hocbf.load_scenario(path, {"filter.type": "hocbf"})
        assert str(warned[0].message).startswith(path + ":")
        assert s.warnings[0].startswith(path + ":")
        assert s.file == path and os.fsencode(s.file) == name
        assert path in repr(s)
        missing = os.fsdecode(os.path.join(os.fsencode(tmp), b"missing-\xff.yaml"))
        with pytest.raises(hocbf.ScenarioError) as e:
            hocbf.load_scenario(missing)
        assert e.value.file == missing and e.value.key == "(file)"
        assert str(e.value).startswith(missing + ":1:1: (file): cannot open the scenario file")
    # An override's text is handed on as the command line would get its bytes.
    with pytest.raises(hocbf.ScenarioError) as e:
        hocbf.load_scenario(FIG2, {"filter.type": os.fsdecode(b"h\xffcbf")})
    assert e.value.key == "filter.type" and os.fsdecode(b"'h\xffcbf'") in e.value.message
    # A lone surrogate no bytes make is no text: UnicodeEncodeError (a ValueError).
    with pytest.raises(ValueError):
        hocbf.load_scenario(FIG2, {"filter.type": "\ud800"})


# --- the sanitized suite: the interpreter really runs with the runtime --------

@pytest.mark.skipif(not os.environ.get("HOCBF_SANITIZER_PRELOAD"),
                    reason="not the sanitized build (tests/python/tests.cmake)")
def test_the_sanitized_interpreter_has_the_sanitizer_runtime_and_the_programs_do_not():
    with open("/proc/self/maps") as f:
        maps = f.read()
    for runtime in os.environ["HOCBF_SANITIZER_PRELOAD"].split(":"):
        assert runtime in maps, runtime
    assert os.environ.get("PYTHONMALLOC") == "malloc"
    assert os.environ["ASAN_OPTIONS"].endswith(":detect_leaks=0")
    # The project's programs get their own runtime only, and their leak checks.
    from support import tool_environment
    env = tool_environment()
    assert "LD_PRELOAD" not in env and not env.get("ASAN_OPTIONS", "").endswith(
        ":detect_leaks=0")
