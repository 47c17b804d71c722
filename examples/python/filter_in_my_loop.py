#!/usr/bin/env python3
"""hocbf.SafetyFilter inside a simulation of your own (docs/python.md).

The loop here is plain Python and numpy: the paper's unicycle integrated with
RK4, a naive go-to-goal controller that drives straight at the obstacle, and
a position estimate biased by 1 m towards it. Only the safety filter comes
from hocbf-sim: the scenario file gives the obstacle, the input box and the
HO-MR-CBF with eps = 1 m, and `u, info = f(x_hat, u_perf)` is called once a
control period. The same loop is run without the filter for comparison, and
both are plotted with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/filter_in_my_loop.py -o loop.png
"""
import argparse
import os

import numpy as np

import hocbf

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "configs", "paper", "fig2_homrcbf.yaml")


def unicycle(x, u):
    """x = [x, y, v, theta], u = [a, omega] (eq. 17 of the paper)."""
    return np.array([x[2] * np.cos(x[3]), x[2] * np.sin(x[3]), u[0], u[1]])


def rk4(x, u, dt):
    k1 = unicycle(x, u)
    k2 = unicycle(x + dt / 2 * k1, u)
    k3 = unicycle(x + dt / 2 * k2, u)
    k4 = unicycle(x + dt * k3, u)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def go_to_goal(x_hat, goal, speed=2.5):
    """A performance controller that knows nothing of the obstacle: full
    speed at the goal, slowing down over its last 2 m."""
    distance = np.hypot(goal[0] - x_hat[0], goal[1] - x_hat[1])
    heading = np.arctan2(goal[1] - x_hat[1], goal[0] - x_hat[0])
    error = np.arctan2(np.sin(heading - x_hat[3]), np.cos(heading - x_hat[3]))
    return np.array([1.0 * (speed * min(1.0, distance / 2.0) - x_hat[2]), 2.0 * error])


def simulate(safety_filter, steps, dt, x0, goal, bias):
    x = np.array(x0, dtype=float)
    path, margins, feasible = [x.copy()], [], []
    for _ in range(steps):
        x_hat = x + bias                # what the controller and the filter see
        u = go_to_goal(x_hat, goal)
        if safety_filter is not None:
            u, info = safety_filter(x_hat, u)
            margins.append(info["margins"][0])
            feasible.append(info["feasible"])
        for _ in range(10):             # the input held over the period
            x = rk4(x, u, dt / 10)
        path.append(x.copy())
    return np.array(path), np.array(margins), np.array(feasible)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="filter_in_my_loop.png", help="figure file")
    args = parser.parse_args()

    scenario = hocbf.load_scenario(SCENARIO)
    f = hocbf.SafetyFilter(scenario)
    x0, goal, dt, steps = [0.0, 10.0, 2.5, 0.0], (20.0, 13.0), 0.05, 240
    bias = np.array([0.0, -1.0, 0.0, 0.0])   # 1 m, within the filter's eps
    filtered, margins, feasible = simulate(f, steps, dt, x0, goal, bias)
    unfiltered, _, _ = simulate(None, steps, dt, x0, goal, bias)

    center, radius = np.array([10.0, 12.0]), 2.0
    def distance(path):
        return np.linalg.norm(path[:, :2] - center, axis=1) - radius
    print(f"with the filter: closest approach {distance(filtered).min():.3f} m, "
          f"{int((~feasible).sum())} infeasible steps, smallest margin {margins.min():.3g}")
    print(f"without it:      closest approach {distance(unfiltered).min():.3f} m")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.5))
    ax.add_patch(plt.Circle(center, radius, color="0.8", label="obstacle"))
    ax.plot(unfiltered[:, 0], unfiltered[:, 1], "--", color="tab:red", label="no filter")
    ax.plot(filtered[:, 0], filtered[:, 1], color="tab:blue", label="hocbf.SafetyFilter")
    ax.plot(*goal, "k*", markersize=10, label="goal")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="lower right")
    bx.plot(np.arange(len(margins)) * dt, margins, color="tab:blue")
    bx.axhline(0.0, color="k", linewidth=0.8)
    bx.set_xlabel("t [s]")
    bx.set_ylabel("margin of the HO-MR-CBF condition")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
