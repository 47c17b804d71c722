"""hocbf.SafetyFilter is one class for every system and filter type, and
wrong shapes or types raise Python exceptions naming the expected shape;
nothing crashes the interpreter."""
import os
import threading

import numpy as np

import hocbf
from support import PAPER, SOURCE_DIR

FIG2 = os.path.join(PAPER, "fig2_homrcbf.yaml")
BENCHMARKS = os.path.join(SOURCE_DIR, "configs", "benchmarks")


def raises(kind, text, function, *args, **kwargs):
    try:
        function(*args, **kwargs)
    except kind as e:
        assert text in str(e), f"{text!r} not in {str(e)!r}"
        return
    raise AssertionError(f"no {kind.__name__}")


def test_wrong_shapes_name_the_expected_shape():
    f = hocbf.SafetyFilter(hocbf.load_scenario(FIG2))
    raises(ValueError, "x_hat: shape (3,), expected (4,) (x, y, v, theta)", f, [1, 2, 3], [0, 0])
    raises(ValueError, "u_perf: shape (2, 1), expected (2,) (a, omega)", f, np.zeros(4),
           np.zeros((2, 1)))
    raises(ValueError, "x_hat: shape (), expected (4,)", f, 1.0, [0, 0])
    raises(ValueError, "x_hat: shape (4,), expected (N, 4)", f.batch, np.zeros(4), np.zeros(2))
    raises(ValueError, "u_perf: shape (3, 2), expected (5, 2) (one row per row of x_hat)",
           f.batch, np.zeros((5, 4)), np.zeros((3, 2)))
    raises(ValueError, "threads > 1 needs warm_start=False", f.batch, np.zeros((5, 4)),
           np.zeros((5, 2)), warm_start=True, threads=2)


def test_wrong_types_raise_type_error():
    f = hocbf.SafetyFilter(hocbf.load_scenario(FIG2))
    raises(TypeError, "x_hat: dtype <U1 is not real numbers (expected shape (4,)", f,
           ["a", "b", "c", "d"], [0, 0])
    raises(TypeError, "is not real numbers", f, np.zeros(4, dtype=complex), [0, 0])
    raises(TypeError, "u_perf: dtype object is not real numbers (expected shape (2,)", f, np.zeros(4), {})
    raises(TypeError, "", hocbf.SafetyFilter, "not a scenario")
    # None is not a scenario (pybind11 would pass it as a null pointer).
    for function in (hocbf.run, hocbf.SafetyFilter, hocbf.bound_map):
        raises(TypeError, "", function, None)


def test_non_finite_and_extreme_inputs_give_an_answer_in_the_box():
    s = hocbf.load_scenario(FIG2)
    f = hocbf.SafetyFilter(s)
    for x, u in [([np.nan, 0, 1, 0], [0, 0]), ([0, 0, 1, 0], [np.inf, 0]),
                 ([1e300, -1e300, 1e300, 1e300], [1e300, -1e300]), ([10, 12, 0, 0], [0, 0])]:
        u_safe, info = f(np.array(x, dtype=float), np.array(u, dtype=float))
        assert np.isfinite(u_safe).all()
        assert (u_safe >= s.input_lower).all() and (u_safe <= s.input_upper).all()
        assert info["status"] in hocbf.FILTER_STATUS
    u_safe, info = f.batch(np.zeros((0, 4)), np.zeros((0, 2)))
    assert u_safe.shape == (0, 2) and info["margins"].shape == (0, 1)
    # Integer and non-contiguous arrays are converted, not misread.
    x = np.array([[6, 9, 3, 1, 0, 0]], dtype=np.int64)[:, :4]
    assert np.array_equal(f.batch(x, np.zeros((1, 2)))[0], f.batch(x.astype(float), np.zeros((1, 2)))[0])


def test_one_class_for_every_system_and_filter_type():
    cases = [(FIG2, {}), (FIG2, {"filter.type": "none"}), (FIG2, {"filter.type": "issf"}),
             (FIG2, {"filter.solver": "exact"})]
    for system in ("acc", "double_integrator", "dubins_car"):
        cases.append((os.path.join(BENCHMARKS, system + ".yaml"), {}))
    for path, overrides in cases:
        s = hocbf.load_scenario(path, overrides)
        f = hocbf.SafetyFilter(s)
        assert type(f) is hocbf.SafetyFilter
        assert (f.state_dim, f.input_dim) == (len(s.states), len(s.inputs))
        x = np.tile(s.initial_state, (3, 1))
        u_perf = np.tile(s.input_upper, (3, 1))
        u, info = f.batch(x, u_perf)
        assert u.shape == (3, len(s.inputs))
        assert info["margins"].shape == (3, f.barrier_count)
        single, single_info = f(x[0], u_perf[0])
        assert np.array_equal(single, u[0])
        assert len(single_info["margins"]) == f.barrier_count
    assert hocbf.SafetyFilter(hocbf.load_scenario(FIG2, {"filter.type": "none"})).barrier_count == 0


def test_calls_from_threads_are_serialised():
    f = hocbf.SafetyFilter(hocbf.load_scenario(FIG2))
    x = np.tile([6.5, 8.6, 3.1, 0.7], (400, 1))
    u = np.tile([2.8, 0.7], (400, 1))
    expected = f.batch(x, u)[0]
    results = []

    def worker():
        results.append(f.batch(x, u)[0])
        for _ in range(50):
            f(x[0], u[0])

    threads = [threading.Thread(target=worker) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4 and all(np.array_equal(r, expected) for r in results)
