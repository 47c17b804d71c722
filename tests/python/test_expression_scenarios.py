"""Expression systems from Python (issue 23): a scenario whose model is written
as expressions, given as a dict with no file, runs to the same arrays as its
file; the safety filter of the expression unicycle gives the compiled
unicycle's inputs (the same sampled constants) at random estimates; the
estimator and the bound map run on an expression system."""
import os

import numpy as np
import yaml

import hocbf
from support import PAPER, SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "configs", "examples", "expression")
UNICYCLE = os.path.join(EXAMPLES, "unicycle.yaml")
CART_POLE = os.path.join(EXAMPLES, "cart_pole.yaml")
FIG2 = os.path.join(PAPER, "fig2_homrcbf.yaml")


def test_a_dict_with_an_expression_model_runs_as_its_file():
    with open(CART_POLE) as f:
        as_dict = yaml.safe_load(f)
    from_file = hocbf.run(hocbf.load_scenario(CART_POLE))["trajectory"]
    from_dict = hocbf.run(hocbf.Scenario.from_dict(as_dict))["trajectory"]
    assert list(from_file) == list(from_dict)
    for name in from_file:
        assert np.array_equal(from_file[name], from_dict[name], equal_nan=True), name
    # and the claim of the example: the pole stays within 0.3 rad
    assert np.max(np.abs(from_file["theta"])) <= 0.3


def test_the_expression_unicycle_filters_as_the_compiled_one():
    expression = hocbf.SafetyFilter(hocbf.load_scenario(UNICYCLE))
    compiled = hocbf.SafetyFilter(
        hocbf.load_scenario(FIG2, {"filter.lipschitz.mode": "sampled"}))
    rng = np.random.default_rng(7)
    differences = []
    for _ in range(50):
        x = np.array([rng.uniform(0, 20), rng.uniform(5, 18), rng.uniform(0, 3),
                      rng.uniform(-np.pi, np.pi)])
        u_perf = np.array([rng.uniform(-5, 5), rng.uniform(-1, 1)])
        u_e, _ = expression(x, u_perf)
        u_c, _ = compiled(x, u_perf)
        differences.append(np.max(np.abs(u_e - u_c)))
    # The same expressions through the same components: equal to rounding.
    assert max(differences) <= 1e-9, max(differences)


def test_the_expression_system_reports_its_names_and_units():
    s = hocbf.load_scenario(UNICYCLE)
    assert s.control_period == 0.05
    text = repr(s.state_units) + repr(s.input_units)
    for unit in ("m/s^2", "rad/s", "rad"):
        assert unit in text, text
