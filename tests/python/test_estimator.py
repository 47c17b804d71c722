"""hocbf.Estimator and hocbf.Sensors: the Python EKF and UKF equal the
closed-form linear Kalman filter on the double integrator, and a Python loop
of read/predict/update over a run's true states and inputs reproduces the
estimate columns of the CLI's trajectory.csv; wrong shapes and numerical
failures raise Python exceptions."""
import csv
import io
import math
import os

import numpy as np

import hocbf
from support import PAPER, SOURCE_DIR, cli, number, read, temporary_directory

EXAMPLES = os.path.join(SOURCE_DIR, "configs", "examples")
DOUBLE_INTEGRATOR = os.path.join(EXAMPLES, "estimation_double_integrator.yaml")


def raises(kind, text, function, *args, **kwargs):
    try:
        function(*args, **kwargs)
    except kind as e:
        assert text in str(e), f"{text!r} not in {str(e)!r}"
        return
    raise AssertionError(f"no {kind.__name__}")


def linear_scenario(estimator_type):
    """The double integrator, its full state measured every second step."""
    return hocbf.load_scenario(DOUBLE_INTEGRATOR, {
        "estimator.type": estimator_type,
        "sensing.measurements": "[{type: full_state, noise_std: [0.1, 0.3, 0.2, 0.25], every: 2}]",
        "estimator.process_noise_std": "{x: 0.01, y: 0.02, vx: 0.05, vy: 0.04}",
    })


def check_equals_the_linear_kalman_filter(estimator_type):
    est = hocbf.Estimator(linear_scenario(estimator_type))
    assert est.type == estimator_type
    dt = 0.05
    f = np.eye(4)
    f[0, 2] = f[1, 3] = dt
    g = np.zeros((4, 2))
    g[0, 0] = g[1, 1] = 0.5 * dt * dt
    g[2, 0] = g[3, 1] = dt
    q = np.diag([0.01, 0.02, 0.05, 0.04]) ** 2
    r = np.diag([0.1, 0.3, 0.2, 0.25]) ** 2
    x = np.array([1.0, -1.0, 0.5, 2.0])
    p = np.array([[0.3, 0.05, 0.01, 0.0], [0.05, 0.2, 0.0, 0.02], [0.01, 0.0, 0.4, 0.1],
                  [0.0, 0.02, 0.1, 0.5]])
    est.reset(x, p)
    rng = np.random.default_rng(9)
    updates = 0
    for k in range(60):
        u = np.array([math.sin(0.1 * k), math.cos(0.07 * k)])
        if k > 0:
            est.predict(u, dt)
            x = f @ x + g @ u
            p = f @ p @ f.T + q
        if k % 2 == 0:
            assert est.measurement_dim(k) == 4
            z = x + rng.normal(size=4) * np.sqrt(np.diag(r))
            est.update(z, k)
            innovation = z - x
            s = p + r
            gain = p @ np.linalg.inv(s)
            x = x + gain @ innovation
            p = (np.eye(4) - gain) @ p
            nis = innovation @ np.linalg.solve(s, innovation)
            assert abs(est.nis - nis) <= 1e-10, (k, est.nis, nis)
            assert np.max(np.abs(est.innovation - innovation)) <= 1e-10
            assert np.max(np.abs(est.innovation_covariance - s)) <= 1e-10
            assert est.dof == 4 and est.alarm == (est.nis > est.threshold(4))
            updates += 1
        else:
            assert est.measurement_dim(k) == 0
        assert np.max(np.abs(est.mean - x)) <= 1e-10, k
        assert np.max(np.abs(est.covariance - p)) <= 1e-10, k
    assert updates == 30
    assert abs(est.time - 59 * dt) < 1e-12


def test_ekf_equals_the_linear_kalman_filter():
    check_equals_the_linear_kalman_filter("ekf")


def test_ukf_equals_the_linear_kalman_filter():
    check_equals_the_linear_kalman_filter("ukf")


def test_detector_threshold_is_the_chi_squared_quantile():
    est = hocbf.Estimator(linear_scenario("ekf"))
    # chi-squared with 2 degrees of freedom: P(X > x) = exp(-x / 2).
    assert abs(est.threshold(2) - (-2.0 * math.log(est.false_alarm_rate))) < 1e-12
    raises(ValueError, "dof: 0, expected 1..16", est.threshold, 0)


def cli_trajectory(scenario_file, sets):
    args = [a for s in sets for a in ("--set", s)]
    with temporary_directory() as tmp:
        cli("run", scenario_file, "-o", os.path.join(tmp, "run"), "-q", *args)
        text = read(os.path.join(tmp, "run", "trajectory.csv")).decode()
    return list(csv.DictReader(io.StringIO(text)))


def check_loop_reproduces_the_cli(name, sets, error_components, sigma=3.0):
    """The true states and applied inputs of the run (hocbf.run: the doubles
    the CLI prints) through hocbf.Sensors and hocbf.Estimator, as the run
    does at each step; the estimate columns against the CLI's file."""
    path = os.path.join(EXAMPLES, name)
    scenario = hocbf.load_scenario(path, sets)
    rows = cli_trajectory(path, sets)
    trajectory = hocbf.run(scenario)["trajectory"]
    states = scenario.states
    hat = [s + "_hat" for s in states]
    period = 0.05  # simulation.control_period of the examples
    est, sensors = hocbf.Estimator(scenario), hocbf.Sensors(scenario)
    assert len(rows) == scenario.steps == len(trajectory["t"])
    measured = alarms = 0
    for k, row in enumerate(rows):
        x = np.array([trajectory[s][k] for s in states])
        if k > 0:
            est.predict(np.array([trajectory["u_" + u][k - 1] for u in scenario.inputs]), period)
        z = sensors.read(k, x)
        assert len(z) == est.measurement_dim(k) == sensors.measurement_dim(k)
        if len(z):
            est.update(z, k)
            measured += 1
            alarms += est.alarm
            assert number(est.nis) == row["nis"], (k, est.nis, row["nis"])
            assert ("1" if est.alarm else "0") == row["alarm"], k
        else:
            assert row["nis"] == "" and row["alarm"] == "0", k
        mean, p = est.mean, est.covariance
        # The estimate, to the bit (hocbf.run's arrays) and to the byte (the CLI's).
        assert np.array_equal(mean, np.array([trajectory[h][k] for h in hat])), k
        assert [number(v) for v in mean] == [row[h] for h in hat], k
        block = p[np.ix_(error_components, error_components)]
        assert number(sum(block[i, i] for i in range(len(error_components)))) == row["cov_trace"]
        eps = sigma * math.sqrt(max(np.linalg.eigvalsh(block).max(), 0.0))
        assert number(eps) == row["eps"], (k, eps, row["eps"])
        nees = (x - mean) @ np.linalg.solve(p, x - mean)
        assert abs(nees - float(row["nees"])) <= 1e-9 * max(nees, 1.0), (k, nees, row["nees"])
    assert measured > 0
    return measured, alarms


def test_ekf_loop_reproduces_the_cli_estimate():
    measured, _ = check_loop_reproduces_the_cli("estimation_ekf.yaml",
                                                ["simulation.duration=4"], [0, 1])
    assert measured == 80


def test_ukf_loop_reproduces_the_cli_estimate():
    check_loop_reproduces_the_cli("estimation_ekf.yaml",
                                  ["simulation.duration=4", "estimator.type=ukf"], [0, 1])


def test_landmark_loop_reproduces_the_cli_estimate():
    # Range and bearing (angles wrapped) every step, the heading every second
    # step: 4 and 5 degrees of freedom in turn.
    check_loop_reproduces_the_cli("estimation_landmarks.yaml", ["simulation.duration=4"], [0, 1])


def test_wrong_shapes_and_values_raise():
    scenario = hocbf.load_scenario(os.path.join(EXAMPLES, "estimation_ekf.yaml"))
    est, sensors = hocbf.Estimator(scenario), hocbf.Sensors(scenario)
    raises(ValueError, "u: shape (3,), expected (2,) (a, omega)", est.predict, [0, 0, 0], 0.05)
    raises(ValueError, "dt: -0.050000, expected a finite time > 0", est.predict, [0, 0], -0.05)
    raises(ValueError, "u: element 1 is nan, expected finite", est.predict, [0, math.nan], 0.05)
    raises(TypeError, "u: dtype <U2 is not real numbers", est.predict, "ab", 0.05)
    raises(TypeError, "u: dtype object is not real numbers", est.predict, {}, 0.05)
    raises(ValueError, "z: shape (3,), expected (2,) (the measurements due at step 0",
           est.update, [1, 2, 3], 0)
    raises(ValueError, "step: -1, expected >= 0", est.update, [1, 2], -1)
    raises(ValueError, "mean: shape (2,), expected (4,) (x, y, v, theta)", est.reset, [0, 0],
           np.eye(4))
    raises(ValueError, "covariance: shape (4, 3), expected (4, 4)", est.reset, np.zeros(4),
           np.zeros((4, 3)))
    raises(ValueError, "covariance: shape (3, 4), expected (4, 4)", est.reset, np.zeros(4),
           np.zeros((3, 4)))
    bad = np.eye(4)
    bad[0, 1] = bad[1, 0] = 2.0
    raises(ValueError, "covariance: not positive definite", est.reset, np.zeros(4), bad)
    bad[0, 1] = 0.5
    raises(ValueError, "covariance: not symmetric", est.reset, np.zeros(4), bad)
    raises(ValueError, "give both mean and covariance", est.reset, np.zeros(4))
    raises(ValueError, "x: shape (2,), expected (4,)", sensors.read, 0, [0, 0])
    # Nothing due: landmarks' heading every second step is due at even steps only.
    landmarks = hocbf.load_scenario(os.path.join(EXAMPLES, "estimation_landmarks.yaml"),
                                    ["sensing.measurements=[{type: heading, noise_std: 0.02, "
                                     "every: 2}]"])
    raises(ValueError, "step 1: no measurement is due", hocbf.Estimator(landmarks).update, [0.0],
           1)
    assert len(hocbf.Sensors(landmarks).read(1, np.zeros(4))) == 0
    raises(ValueError, "has estimator.type none", hocbf.Estimator,
           hocbf.load_scenario(os.path.join(PAPER, "fig2_homrcbf.yaml")))
    raises(ValueError, "has estimator.type none", hocbf.Sensors,
           hocbf.load_scenario(os.path.join(PAPER, "fig2_homrcbf.yaml")))


def test_numerical_failure_is_a_runtime_error_and_keeps_the_belief():
    est = hocbf.Estimator(hocbf.load_scenario(os.path.join(EXAMPLES, "estimation_ekf.yaml")))
    huge = np.eye(4) * 1e308
    est.reset(np.zeros(4), huge)
    raises(RuntimeError, "estimator ekf: non-finite covariance after the prediction at t = 1 s",
           est.predict, [0.0, 0.0], 1.0)
    assert np.array_equal(est.covariance, huge) and np.array_equal(est.mean, np.zeros(4))
    assert est.time == 0.0
    assert not np.isnan(est.covariance).any()


def test_an_overflowing_measurement_is_a_runtime_error_and_keeps_the_belief():
    # Issue 22, A11: z = [1e308, 10] gave a finite residual whose NIS
    # overflowed (nan, no alarm) and a mean of 1e306, accepted.
    for estimator_type in ("ekf", "ukf"):
        est = hocbf.Estimator(hocbf.load_scenario(os.path.join(EXAMPLES, "estimation_ekf.yaml"),
                                                  {"estimator.type": estimator_type}))
        est.update(np.array([0.05, 10.02]), 0)
        mean, covariance, nis = est.mean, est.covariance, est.nis
        for z in ([1e308, 10.0], [-1e300, 1e300], [10.0, -1e308]):
            raises(RuntimeError, f"estimator {estimator_type}: the normalised innovation squared "
                   "overflows", est.update, np.array(z), 0)
            assert np.array_equal(est.mean, mean) and np.array_equal(est.covariance, covariance)
            assert est.nis == nis and not math.isnan(est.nis)
        est.update(np.array([0.0, 10.0]), 0)  # an ordinary one is taken as usual
        assert np.isfinite(est.mean).all() and not np.array_equal(est.mean, mean)
