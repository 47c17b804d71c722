"""hocbf.System and hocbf.Barrier: an expression system and barrier from
Python, with no file, from strings and from sympy. Checked against the same
scenario from its file (the bytes of a run, the command line's messages),
the compiled unicycle (filter, estimator, bound map), sympy's own evaluation
of the printed text (lambdify against the h column of a run) and sympy's
reading of it back (parse_expr)."""
import math
import os

import numpy as np
import pytest
import yaml

import hocbf
from support import SOURCE_DIR, cli, read, temporary_directory
from test_run import trajectory_text

try:
    import sympy
except ImportError:
    sympy = None
needs_sympy = pytest.mark.skipif(
    sympy is None, reason="python3-sympy is not installed (scripts/setup.sh installs it)")

EXAMPLE = os.path.join(SOURCE_DIR, "configs", "examples", "expression", "unicycle.yaml")
FIG2 = os.path.join(SOURCE_DIR, "configs", "paper", "fig2_homrcbf.yaml")

UNICYCLE_STRINGS = dict(
    states=[("x", "m", "position"), ("y", "m", "position"),
            {"name": "v", "unit": "m/s", "description": "speed along the heading"},
            ("theta", "rad", "heading")],
    inputs=[("a", "m/s^2", "acceleration"), ("omega", "rad/s", "turn rate")],
    f=["v*cos(theta)", "v*sin(theta)", "0", "0"],
    g=[[0, 0], [0, 0], [1, 0], [0, 1]],
    position=["x", "y"], speed="v")


def file_dict(path):
    with open(path) as f:
        return yaml.safe_load(f)


def expected_model():
    """The example file's model: with its g's numbers as the texts a System keeps."""
    model = file_dict(EXAMPLE)["model"]
    model["g"] = [[str(c) for c in row] for row in model["g"]]
    return model


def example_with(model, **changes):
    """The example's scenario as a dict with MODEL (a System or a dict) in it."""
    d = file_dict(EXAMPLE)
    d["model"] = model
    d.update(changes)
    return d


def scenario_error(make):
    with pytest.raises(hocbf.ScenarioError) as caught:
        make()
    return caught.value


def same_trajectories(a, b):
    assert list(a) == list(b)
    for name in a:
        assert np.array_equal(a[name], b[name], equal_nan=a[name].dtype != bool), name


def sympy_unicycle():
    x, y, v, theta = sympy.symbols("x y v theta")
    return dict(UNICYCLE_STRINGS,
                f=sympy.Matrix([v * sympy.cos(theta), v * sympy.sin(theta), 0, 0]),
                g=sympy.Matrix([[0, 0], [0, 0], [1, 0], [0, 1]]),
                position=[x, y], speed=v)


# --- the same scenario as the file --------------------------------------------

def test_a_system_from_strings_runs_as_the_file_to_the_byte():
    system = hocbf.System(**UNICYCLE_STRINGS)
    assert system.to_dict() == expected_model()
    scenario = hocbf.Scenario.from_dict(example_with(system))
    run = hocbf.run(scenario)["trajectory"]
    same_trajectories(run, hocbf.run(hocbf.load_scenario(EXAMPLE))["trajectory"])
    with temporary_directory() as tmp:
        as_text = os.path.join(tmp, "from_python.yaml")
        with open(as_text, "w") as f:
            f.write(scenario.text)
        csv = []
        for k, path in enumerate((EXAMPLE, as_text)):
            cli("run", path, "-o", os.path.join(tmp, f"run{k}"), "-q")
            csv.append(read(os.path.join(tmp, f"run{k}", "trajectory.csv")))
    assert csv[1] == csv[0]
    assert trajectory_text(run) == csv[0]


def test_the_scenario_exposes_the_systems_names_units_and_texts():
    s = hocbf.Scenario.from_dict(example_with(hocbf.System(**UNICYCLE_STRINGS)))
    assert s.model == "expression"
    assert s.states == ["x", "y", "v", "theta"] and s.inputs == ["a", "omega"]
    assert s.state_units == ["m", "m", "m/s", "rad"]
    assert s.input_units == ["m/s^2", "rad/s"]
    assert s.control_period == 0.05
    assert list(s.goal) == [20.0, 13.0] and list(s.input_lower) == [-5.0, -1.0]
    assert s.barriers[0]["type"] == "circle"
    system = s.system
    assert isinstance(system, hocbf.System)
    assert system.to_dict() == expected_model()
    assert hocbf.load_scenario(FIG2).system is None  # a compiled system


def test_an_expression_barrier_from_python_is_the_files():
    barrier = hocbf.Barrier(h="(x - 10)^2 + (y - 12)^2 - r^2", parameters={"r": 2.0})
    assert barrier.to_dict() == {"type": "expression", "h": "(x - 10)^2 + (y - 12)^2 - r^2",
                                 "parameters": {"r": 2.0}}
    d = example_with(hocbf.System(**UNICYCLE_STRINGS), obstacles=[], barriers=[barrier])
    s = hocbf.Scenario.from_dict(d)
    assert s.barriers == [{"type": "expression", "h": "(x - 10)^2 + (y - 12)^2 - r^2",
                           "parameters": {"r": 2.0}, "key": "barriers.0"}]
    d["model"] = d["model"].to_dict()
    d["barriers"] = [barrier.to_dict()]
    same_trajectories(hocbf.run(s)["trajectory"],
                      hocbf.run(hocbf.Scenario.from_dict(d))["trajectory"])


# --- every binding on such a scenario -----------------------------------------

def test_the_safety_filter_of_an_expression_system_is_the_compiled_ones():
    # The compiled unicycle (fig2's filter) and its expression form, on the
    # same states: the same filter problem, the derivatives from another
    # evaluator (AD through the expression engine), so equal to rounding.
    compiled = hocbf.SafetyFilter(hocbf.load_scenario(EXAMPLE, {"model": "{type: unicycle}"}))
    expression = hocbf.SafetyFilter(hocbf.Scenario.from_dict(
        example_with(hocbf.System(**UNICYCLE_STRINGS))))
    rng = np.random.default_rng(4)
    X = np.column_stack([rng.uniform(0, 20, 200), rng.uniform(5, 20, 200),
                         rng.uniform(0, 4, 200), rng.uniform(-3, 3, 200)])
    U = np.column_stack([rng.uniform(-5, 5, 200), rng.uniform(-1, 1, 200)])
    a, info_a = compiled.batch(X, U)
    b, info_b = expression.batch(X, U)
    assert np.array_equal(info_a["feasible"], info_b["feasible"])
    np.testing.assert_allclose(b, a, rtol=0, atol=1e-9)
    np.testing.assert_allclose(info_b["margins"], info_a["margins"], rtol=1e-9, atol=1e-9)
    assert (~info_a["feasible"]).sum() < 200 and info_a["feasible"].sum() > 0


def test_the_estimator_of_an_expression_system_is_the_compiled_ones():
    est = file_dict(os.path.join(SOURCE_DIR, "configs", "examples", "estimation_ekf.yaml"))
    blocks = {k: est[k] for k in ("sensing", "estimator")}
    expression = hocbf.Estimator(hocbf.Scenario.from_dict(
        example_with(hocbf.System(**UNICYCLE_STRINGS), **blocks)))
    compiled = hocbf.Estimator(hocbf.Scenario.from_dict(
        example_with({"type": "unicycle"}, **blocks)))
    assert expression.type == compiled.type == "ekf"
    np.testing.assert_array_equal(expression.mean, compiled.mean)
    for k in range(20):
        u = [math.sin(k), 0.5 * math.cos(k)]
        for e in (expression, compiled):
            e.predict(u, 0.05)
            e.update([0.1 * k, 10.0 + 0.01 * k], k)
        np.testing.assert_allclose(expression.mean, compiled.mean, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(expression.covariance, compiled.covariance, rtol=1e-10,
                                   atol=1e-14)
        assert expression.nis == pytest.approx(compiled.nis, rel=1e-9)


def test_bound_map_of_an_expression_system_is_the_command_lines():
    bound_map = {"x": [0.0, 20.0, 11], "y": [2.0, 22.0, 9], "v": 2.5, "theta": 0.0,
                 "eps_max": 10.0}
    d = example_with(hocbf.System(**UNICYCLE_STRINGS), bound_map=bound_map)
    s = hocbf.Scenario.from_dict(d)
    grid = hocbf.bound_map(s, jobs=2)
    assert len(grid["x"]) == 99
    with temporary_directory() as tmp:
        path = os.path.join(tmp, "map.yaml")
        with open(path, "w") as f:
            f.write(s.text)
        cli("bound-map", path, "-o", os.path.join(tmp, "out"), "-q")
        with open(os.path.join(tmp, "out", "bound_map.csv")) as f:
            lines = f.read().splitlines()
    header = lines[0].split(",")
    assert header == list(grid)
    for i, line in enumerate(lines[1:]):
        for name, cell in zip(header, line.split(",")):
            value = grid[name][i]
            assert (cell == "" and math.isnan(value)) or float(cell) == pytest.approx(
                value, rel=1e-11, abs=1e-300), (i, name)
    assert np.isfinite(grid["eps_prop2"]).any()


def test_a_sweep_over_an_expression_scenario_is_the_command_lines():
    s = hocbf.Scenario.from_dict(example_with(hocbf.System(**UNICYCLE_STRINGS),
                                              simulation={"duration": 2.0,
                                                          "control_period": 0.05}))
    with temporary_directory() as tmp:
        base = os.path.join(tmp, "base.yaml")
        with open(base, "w") as f:
            f.write(s.text)
        sweep = os.path.join(tmp, "sweep.yaml")
        with open(sweep, "w") as f:
            f.write("base: base.yaml\ngrid:\n  filter.epsilon: [0.0, 1.0]\n"
                    "  filter.class_k.penalty: [1.0, 2.0]\nseeds: 1\nseed: 1\n")
        table = hocbf.sweep(sweep, jobs=2)
        cli("sweep", sweep, "-o", os.path.join(tmp, "out"), "-q", "-j", "2")
        assert table.csv.encode() == read(os.path.join(tmp, "out", "sweep.csv"))
    assert table.failed == 0 and len(table) == 4


# --- sympy --------------------------------------------------------------------

@needs_sympy
def test_sympy_and_strings_give_the_same_filter_outputs():
    x, y, r = sympy.symbols("x y r")
    from_sympy = hocbf.Barrier(h=(x - 10)**2 + (y - 12)**2 - r**2, parameters={r: 2.0})
    assert from_sympy.h == "-r^2 + (x - 10)^2 + (y - 12)^2"  # sympy's str() order
    system = hocbf.System(**sympy_unicycle())
    assert system.to_dict() == hocbf.System(**UNICYCLE_STRINGS).to_dict()
    filters = []
    for model, barrier in ((system, from_sympy),
                           (hocbf.System(**UNICYCLE_STRINGS),
                            hocbf.Barrier(h="-r^2 + (x - 10)^2 + (y - 12)^2",
                                          parameters={"r": 2.0}))):
        d = example_with(model, obstacles=[], barriers=[barrier])
        filters.append(hocbf.SafetyFilter(hocbf.Scenario.from_dict(d)))
    rng = np.random.default_rng(5)
    X = np.column_stack([rng.uniform(0, 20, 100), rng.uniform(5, 20, 100),
                         rng.uniform(0, 4, 100), rng.uniform(-3, 3, 100)])
    U = np.column_stack([rng.uniform(-5, 5, 100), rng.uniform(-1, 1, 100)])
    a, info_a = filters[0].batch(X, U)
    b, info_b = filters[1].batch(X, U)
    assert np.array_equal(a, b) and np.array_equal(info_a["margins"], info_b["margins"])
    # The text in another order of terms is the same function, rounded
    # differently: the same inputs and margins to rounding.
    other = example_with(hocbf.System(**UNICYCLE_STRINGS), obstacles=[],
                         barriers=[hocbf.Barrier(h="(x - 10)^2 + (y - 12)^2 - r^2",
                                                 parameters={"r": 2.0})])
    c, info_c = hocbf.SafetyFilter(hocbf.Scenario.from_dict(other)).batch(X, U)
    np.testing.assert_allclose(c, a, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(info_c["margins"], info_a["margins"], rtol=1e-12, atol=1e-9)
    for row in range(5):  # the object's own calls too
        ua, ia = filters[0](X[row], U[row])
        ub, ib = filters[1](X[row], U[row])
        assert np.array_equal(ua, ub) and np.array_equal(ia["margins"], ib["margins"])


PRINTED = [
    # sympy's str() with ^ for ** (the order of terms and factors is sympy's)
    ("x**2 + 3*y", "x^2 + 3*y"),
    ("-x", "-x"),
    ("x - y", "x - y"),
    ("x/y", "x/y"),
    ("2*x/(3*y*z)", "2*x/(3*y*z)"),
    ("1/x", "1/x"),
    ("x**(-2)", "x^(-2)"),
    ("sqrt(x)", "sqrt(x)"),
    ("1/sqrt(x + 1)", "1/sqrt(x + 1)"),
    ("x**Rational(3, 2)", "x^(3/2)"),
    ("(x + 1)**y", "(x + 1)^y"),
    ("(-x)**y", "(-x)^y"),
    ("x**(y**z)", "x^(y^z)"),
    ("(x**y)**z", "(x^y)^z"),
    ("-x**2", "-x^2"),
    ("Rational(1, 3)", "1/3"),
    ("-Rational(1, 3)*x", "-x/3"),
    ("pi*x", "pi*x"),
    ("E**x", "exp(x)"),
    ("E", "exp(1)"),
    ("Float(0.1)*x", "0.1*x"),
    ("Float(1e-8) + x", "x + 1e-08"),
    ("Abs(x) + Min(x, y, z) + Max(x, 1)", "abs(x) + max(1, x) + min(min(x, y), z)"),
    ("atan2(y, x)", "atan2(y, x)"),
    ("log(x, 2)", "log(x)/log(2)"),
    ("sec(x)", "1/cos(x)"),
    ("(x + y)*(x - y)", "(x - y)*(x + y)"),
    ("exp(-t)*sin(x)", "exp(-t)*sin(x)"),
    ("x - (y - z)", "x - y + z"),
]


@needs_sympy
def test_sympy_prints_to_the_grammar():
    names = {n: sympy.Symbol(n) for n in ("x", "y", "z", "t")}
    for source, expected in PRINTED:
        expression = eval(source, vars(sympy), dict(names))
        assert hocbf.expression_text(expression) == expected, source


@needs_sympy
def test_the_printed_text_is_the_same_function_for_sympy_and_for_the_engine():
    # Each expression, as a barrier h + C on the compiled unicycle with the
    # filter off, is the h column of a run; sympy's lambdify of the sympy
    # expression at the run's states and times is the same number.
    x, y, v, theta, t = sympy.symbols("x y v theta t")
    expressions = [
        (x - 10)**2 + (y - 12)**2 - 4,
        sympy.sqrt(x**2 + 1) / (v + 3) - sympy.Rational(2, 7) * sympy.exp(-t) * sympy.cos(theta),
        sympy.atan2(y, x + 20) + sympy.tanh(v) * sympy.sinh(theta / 3) - x**sympy.Rational(3, 2),
        # (abs at theta = 0.3, off the start's theta = 0: the reader refuses a
        # kink at the initial state)
        sympy.log(y) ** 2 - sympy.Abs(theta - 0.3) + sympy.Max(x, 2 * v, 1) - sympy.Min(y, 3) / 4,
        sympy.asin(sympy.sin(theta) / 2) + sympy.acos(sympy.cos(theta) / 3) * sympy.atan(v)
        - sympy.tan(theta / 4) + sympy.cosh(v / 5) + sympy.pi * sympy.sec(theta / 5),
        (v + 1) ** (-3) * x - (x + 1) ** (y / 20) + 1 / (x + 2) - sympy.E ** (-v),
    ]
    d = file_dict(FIG2)
    d["filter"] = {"type": "none"}
    d["obstacles"] = []
    d["simulation"] = {"duration": 3.0, "control_period": 0.05}
    for e in expressions:
        h = e + 1000  # positive at the start
        d["barriers"] = [hocbf.Barrier(h=h)]
        run = hocbf.run(hocbf.Scenario.from_dict(d))["trajectory"]
        f = sympy.lambdify((x, y, v, theta, t), h, modules="math")
        expected = [f(*(float(run[c][k]) for c in ("x", "y", "v", "theta", "t")))
                    for k in range(len(run["t"]))]
        np.testing.assert_allclose(run["h"], expected, rtol=1e-13, atol=0), str(e)


@needs_sympy
def test_sympy_reads_the_printed_text_back_as_the_same_expression():
    from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations
    x, y, z = sympy.symbols("x y z")
    rng = np.random.default_rng(6)
    atoms = [x, y, z, sympy.Integer(2), sympy.Rational(3, 4), sympy.pi, sympy.Float(0.25)]
    unary = [sympy.sin, sympy.cos, sympy.exp, sympy.sqrt, sympy.Abs, sympy.atan, sympy.tanh,
             lambda a: -a, lambda a: 1 / (a + 5), lambda a: a**2, lambda a: a**sympy.Rational(1, 3)]
    binary = [lambda a, b: a + b, lambda a, b: a - b, lambda a, b: a * b, lambda a, b: a / (b + 7),
              lambda a, b: (a + 2)**b, sympy.atan2, sympy.Min, sympy.Max]
    transformations = standard_transformations + (convert_xor,)
    local = {"abs": sympy.Abs, "min": sympy.Min, "max": sympy.Max, "atan2": sympy.atan2}

    def random_expression(depth):
        if depth == 0:
            return atoms[rng.integers(len(atoms))]
        if rng.random() < 0.4:
            return unary[rng.integers(len(unary))](random_expression(depth - 1))
        return binary[rng.integers(len(binary))](random_expression(depth - 1),
                                                 random_expression(depth - 1))

    for _ in range(300):
        e = random_expression(int(rng.integers(1, 5)))
        if not e.free_symbols or e.has(sympy.zoo, sympy.nan, sympy.oo, sympy.I):
            continue
        if e.atoms(sympy.re, sympy.im, sympy.arg, sympy.sign):
            continue  # sympy's own rewriting (Abs of a power) left the grammar
        text = hocbf.expression_text(e)
        back = parse_expr(text, local_dict=local, transformations=transformations)
        if back == e:
            continue
        # Not the same tree (sympy may canonicalise the text's reading
        # differently): the same function, at points where it is real.
        f = sympy.lambdify((x, y, z), e, modules="math")
        g = sympy.lambdify((x, y, z), back, modules="math")
        compared = 0
        for point in rng.uniform(-3, 3, (20, 3)):
            try:
                a = f(*point)
            except (ValueError, ZeroDivisionError, OverflowError, TypeError):
                continue
            if not isinstance(a, float) or not math.isfinite(a):
                continue
            assert g(*point) == pytest.approx(a, rel=1e-12, abs=1e-12), (e, text, back)
            compared += 1
        assert compared > 0 or not e.is_real, (e, text, back)


@needs_sympy
def test_what_the_grammar_cannot_say_is_refused():
    x, y = sympy.symbols("x y")
    for e, words in [(sympy.Piecewise((x, x > 0), (0, True)), "Piecewise"),
                     (sympy.sign(x), "sign"),
                     (sympy.asinh(x), "asinh"),
                     (sympy.Function("q")(x), "undefined sympy function q(x)"),
                     (sympy.I * x, "imaginary unit"),
                     (x + sympy.oo, "Infinity"),
                     (sympy.Symbol("x'") + 1, "'x''"),
                     (sympy.Symbol("θ"), "not a name"),
                     (sympy.Derivative(sympy.Function("q")(x), x), "Derivative"),
                     (sympy.Integer(10)**400 * x, "too large")]:
        with pytest.raises(ValueError) as caught:
            hocbf.expression_text(e)
        assert words in str(caught.value), (e, str(caught.value))
        assert str(caught.value).startswith("expression: ")
    for e in (sympy.Eq(x, 1), x > 1, sympy.Matrix([x]), sympy.true, sympy.FiniteSet(1)):
        with pytest.raises(TypeError) as caught:
            hocbf.expression_text(e)
        assert "is not a scalar expression" in str(caught.value)
    with pytest.raises(ValueError) as caught:
        hocbf.System(states=["x"], inputs=["u"], f=[sympy.sign(x)], g=[[1]])
    assert str(caught.value).startswith("f[0]: ")
    with pytest.raises(ValueError) as caught:
        hocbf.Barrier(h=sympy.Piecewise((x, x > 0), (0, True)))
    assert str(caught.value).startswith("h: ")


@needs_sympy
def test_a_deep_sympy_expression_is_refused_not_a_crash():
    x = sympy.Symbol("x")
    e = x
    for _ in range(1000):  # unevaluated: sympy's own assumptions recurse on a deep tree
        e = sympy.sin(e, evaluate=False)
    with pytest.raises(ValueError) as caught:
        hocbf.expression_text(e)
    assert "nests deeper than" in str(caught.value)
    # within the printer's depth, beyond the grammar's: the parser's own limit
    e = x
    for _ in range(100):
        e = sympy.sin(e, evaluate=False)
    with pytest.raises(hocbf.ScenarioError) as caught:
        hocbf.Barrier(h=e)
    assert caught.value.key == "h"


# --- bad input: the command line's messages -----------------------------------

@needs_sympy
def test_a_sympy_symbol_named_pi_is_refused_not_read_as_the_constant():
    p, x = sympy.Symbol("pi"), sympy.Symbol("x")
    with pytest.raises(ValueError) as caught:
        hocbf.expression_text(p * x)
    assert "would be read as the constant pi" in str(caught.value)
    assert hocbf.expression_text(sympy.pi * x) == "pi*x"  # the constant itself


def test_an_int_subclass_is_its_digits_not_its_str():
    class Sneaky(int):
        def __str__(self):
            return "x*1000"
    assert hocbf.expression_text(Sneaky(2)) == "2"
    s = hocbf.System(states=["x"], inputs=["u"], f=[Sneaky(2)], g=[[1]])
    assert s.f == ["2"]


@needs_sympy
def test_a_state_dict_changed_while_its_name_is_read_does_not_crash():
    from test_hostile import outcomes
    lines = outcomes(
        "import sympy\nd = {}\nclass Evil(sympy.Basic):\n"
        "    @property\n    def is_Symbol(self):\n        d.clear(); return True\n"
        "    @property\n    def name(self): return 'x'\n"
        "d['name'] = Evil()\n",
        ["hocbf.System(states=[d, 'y'], inputs=['u'], f=['0', '0'], g=[['1'], ['0']]).states"])
    assert lines[0] in ("ok: ['x', 'y']",) or lines[0].split(":")[0] in ("TypeError", "ValueError"), lines


def test_objects_alone_are_not_checked_at_a_start_they_do_not_have():
    # A System or a Barrier has no initial state of its own: f = 1/x, a kink
    # of abs and log(x) at the scaffolding's x = 0 are the scenario's to
    # check, at the start it gives.
    s = hocbf.System(states=["x"], inputs=["u"], f=["1/x"], g=[["1"]])
    hocbf.Barrier(h="abs(x) - 1", system=s)
    hocbf.Barrier(h="log(x) + 5", system=s)
    d = {"model": s, "barriers": [hocbf.Barrier(h="x - 1")],
         "input_bounds": {"u": [-1.0, 1.0]}, "controller": {"type": "mpc"},
         "filter": {"type": "hocbf"}}
    e = scenario_error(lambda: hocbf.Scenario.from_dict(d))
    assert e.key == "model.f.0" and "at the initial state" in str(e)
    d["initial_state"] = {"x": 3.0}
    assert hocbf.Scenario.from_dict(d).initial_state.tolist() == [3.0]


def test_a_bad_expression_is_the_command_lines_message_with_its_key_and_column():
    model = {"type": "expression", "states": ["x", "v"], "inputs": ["u"],
             "f": ["v", "-x +* 2"], "g": [["0"], ["1"]]}
    e = scenario_error(lambda: hocbf.System(states=["x", "v"], inputs=["u"],
                                            f=["v", "-x +* 2"], g=[["0"], ["1"]]))
    assert e.file == "<System>" and e.key == "model.f.1"
    text = hocbf.Scenario.dict_to_yaml({"model": model})
    assert text.splitlines()[e.line - 1][e.column - 1:].startswith("* 2")
    with temporary_directory() as tmp:
        path = os.path.join(tmp, "bad.yaml")
        with open(path, "w") as f:
            f.write(text)
        on_cli = cli("validate", path, check=False)
    assert on_cli.returncode == 2
    assert str(e) == on_cli.stderr.strip().replace(path, "<System>")
    assert len(e.problems) == 1


def test_each_fault_of_a_system_names_its_key():
    base = dict(states=["x", "v"], inputs=["u"], f=["v", "-x"], g=[["0"], ["1"]])
    cases = [
        (dict(f=["v", "-x + q"]), "model.f.1", "unknown name 'q'"),
        (dict(g=[["0"], ["1", "2"]]), "model.g.1", "a row of 2 expressions for 1 inputs"),
        (dict(f=["v"]), "model.f", "a list of 1 expressions for 2 states"),
        (dict(states=["x", "x"]), "model.states.1", "x"),
        (dict(states=["x", "sin"]), "model.states.1", "sin"),
        (dict(parameters={"x": 1.0}), "model.parameters.x", "x"),
        (dict(position=["x", "w"]), "model.position.1", "'w' is not a state"),
        (dict(speed="u"), "model.speed", "inputs"),
        (dict(f=["v", "t"]), "model.f.1", "time"),
        (dict(states=["x", "2v"]), "model.states.1", "2v"),
    ]
    for change, key, words in cases:
        e = scenario_error(lambda: hocbf.System(**dict(base, **change)))
        assert e.key == key and words in str(e), (change, str(e))
        assert e.file == "<System>" and e.line is not None and e.column is not None


def test_a_barriers_syntax_is_checked_alone_and_its_names_with_a_system():
    e = scenario_error(lambda: hocbf.Barrier(h="(x - 1)^2 + (y - 2"))
    assert (e.file, e.line, e.key) == ("<Barrier>", 1, "h")
    assert e.column == len("(x - 1)^2 + (y - 2") + 1
    e = scenario_error(lambda: hocbf.Barrier(h="x ** 2"))
    assert (e.key, e.column) == ("h", 4)
    hocbf.Barrier(h="(q - 1)^2 - r")  # any names without a system
    system = hocbf.System(**UNICYCLE_STRINGS)
    e = scenario_error(lambda: hocbf.Barrier(h="(q - 1)^2 - r", parameters={"r": 1},
                                             system=system))
    assert e.key == "barriers.0.h" and "unknown name 'q'" in str(e)
    assert "states: x, y, v, theta" in str(e)
    hocbf.Barrier(h="(x - 1)^2 - r", parameters={"r": 1}, system=system)
    # in a scenario, the same message as the file's
    d = example_with(system, obstacles=[], barriers=[hocbf.Barrier(h="(q - 1)^2")])
    e = scenario_error(lambda: hocbf.Scenario.from_dict(d))
    assert e.file == "<dict>" and e.key == "barriers.0.h"


def test_every_argument_is_checked():
    base = dict(states=["x"], inputs=["u"], f=["0"], g=[["1"]])
    type_errors = [
        dict(states="x"), dict(states=None), dict(states=5), dict(states=[b"x"]),
        dict(states=[{"name": 1}]), dict(states=[("x", 2)]), dict(states=[{"name": "x", "unit": 3}]),
        dict(f="0"), dict(f={"x": "0"}), dict(f=[None]), dict(f=[True]), dict(f=[b"0"]),
        dict(g=["1"]), dict(g=[[object()]]), dict(g=5),
        dict(parameters=[("a", 1)]), dict(parameters={1: 2.0}), dict(parameters={"a": "1"}),
        dict(parameters={"a": True}), dict(parameters={"a": None}),
        dict(position="x"), dict(position=[1, 2]), dict(speed=[1]),
    ]
    for change in type_errors:
        with pytest.raises(TypeError):
            hocbf.System(**dict(base, **change))
    value_errors = [
        dict(states=[()]), dict(states=[("x", "m", "d", "extra")]),
        dict(states=[{"unit": "m"}]), dict(states=[{"name": "x", "color": "red"}]),
        dict(f=[""]), dict(f=["x\0"]), dict(f=[float("nan")]), dict(f=[10**400]),
        dict(parameters={"a": float("inf")}), dict(states=["x\0"]),
    ]
    for change in value_errors:
        with pytest.raises(ValueError):
            hocbf.System(**dict(base, **change))
    for bad in (dict(h=None), dict(h=b"x"), dict(h="x", parameters=[1]),
                dict(h="x", system="not a system"), dict(h="x", system=hocbf.Barrier(h="x"))):
        with pytest.raises(TypeError):
            hocbf.Barrier(**bad)
    with pytest.raises(TypeError):
        hocbf.expression_text(object())


def test_a_number_is_an_expression():
    assert hocbf.expression_text(2) == "2" and hocbf.expression_text(-0.5) == "-0.5"
    assert hocbf.expression_text(1e-8) == "1e-08"
    system = hocbf.System(states=["x"], inputs=["u"], f=[-1.5], g=[[2]])
    assert system.f == ["-1.5"] and system.g == [["2"]]


# --- docs/python.md -----------------------------------------------------------

@needs_sympy
def test_the_docs_example_runs():
    # The block after the marker, run from the source folder; what it prints
    # is the "It printed:" block after it.
    import contextlib
    import io
    with open(os.path.join(SOURCE_DIR, "docs", "python.md")) as f:
        doc = f.read()
    after = doc.split("(test_the_docs_example_runs)", 1)[1]
    code = after.split("```python\n", 1)[1].split("```\n", 1)[0]
    printed = after.split("It printed:\n\n```text\n", 1)[1].split("```\n", 1)[0]
    out = io.StringIO()
    cwd = os.getcwd()
    try:
        os.chdir(SOURCE_DIR)
        with contextlib.redirect_stdout(out):
            exec(compile(code, "docs/python.md", "exec"), {})
    finally:
        os.chdir(cwd)
    assert out.getvalue() == printed


def test_uninitialised_and_hostile_objects_raise_in_a_fresh_interpreter():
    from test_hostile import outcomes
    lines = outcomes(
        "s = hocbf.System.__new__(hocbf.System)\nb = hocbf.Barrier.__new__(hocbf.Barrier)\n"
        "class Evil:\n    def __float__(self): raise ZeroDivisionError('no')\n"
        "class BadList(list):\n    def __iter__(self): raise KeyError('no')\n"
        "d = {}\nd['a'] = d\n",
        ["s.to_dict()", "s.f", "s.states", "repr(s)", "b.h", "b.to_dict()",
         "hocbf.Scenario.from_dict({'model': s})", "hocbf.Scenario.from_dict({'barriers': [b]})",
         "hocbf.Barrier(h='x', system=s)",
         "hocbf.System(states=['x'], inputs=['u'], f=['0'], g=[['1']], parameters={'a': Evil()})",
         "hocbf.System(states=BadList(['x']), inputs=['u'], f=['0'], g=[['1']])",
         "hocbf.System(states=['x'], inputs=['u'], f=[d], g=[['1']])",
         "hocbf.System(states=['x'], inputs=['u'], f=['0'], g=[[d]])",
         "hocbf.System(states=[d], inputs=['u'], f=['0'], g=[['1']])",
         "hocbf.Barrier(h='x', parameters={'a': Evil()})",
         "hocbf.expression_text('x' * 100000)",
         "hocbf.Barrier(h='(' * 100000)",
         "hocbf.System(states=['x'] * 100000, inputs=['u'], f=['0'], g=[['1']])"])
    kinds = [line.split(":")[0] for line in lines]
    assert kinds[:9] == ["TypeError"] * 9, lines
    assert all("never initialised" in line for line in lines[:9]), lines
    # A list subclass whose __iter__ raises: pybind11 reads a list's items
    # directly, so it is taken as the list it is (no crash either way).
    assert kinds[9] == "TypeError" and kinds[10] in ("KeyError", "ok"), lines
    assert kinds[11:13] == ["TypeError"] * 2, lines
    assert kinds[13] == "ValueError" and "unknown key 'a'" in lines[13], lines  # a dict state
    assert kinds[14] == "TypeError", lines
    assert lines[15].startswith("ok: "), lines  # a str is taken as written
    assert kinds[16] == "ScenarioError" and ": h: " in lines[16], lines
    assert kinds[17] == "ScenarioError" and "model.states" in lines[17], lines
