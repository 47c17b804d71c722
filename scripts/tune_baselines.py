#!/usr/bin/env python3
"""Tunes the baselines' parameters of the comparison study (docs/baselines.md).

  tune_baselines.py SYSTEM [--seeds 20] [--seed 777] [-j 2] [--out DIR] [--bin HOCBF_SIM]

SYSTEM is unicycle, double_integrator or acc (the sweeps of
configs/studies/baselines/). The rule, for each baseline parameter on its own:
run the study's base scenario under a random bias of norm eps (the error the
robust filters are meant for) for every candidate value on --seeds seeds of
the master seed --seed (not the study's seeds), and keep the LEAST
CONSERVATIVE candidate with no collision and no failed run:
  issf   filter.issf.epsilon   the largest safe eps_issf
  tissf  filter.tissf.eps0     the largest safe eps0 (beta = 0.1)
  rcbf   filter.rcbf.k1        the smallest safe k1 (k2 = 0)
  trcbf  filter.trcbf.k1       the smallest safe k1 (k2 = 0, eps0 = 1, beta = 0.1)
When no candidate is safe, the most conservative one is kept and the line
says so. Prints one line per parameter (collisions per candidate) and the
chosen values. Needs only the Python standard library.
"""
import argparse
import csv
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# base scenario, the tuning error, candidates (most conservative first)
SYSTEMS = {
    "unicycle": {
        "base": "configs/paper/fig2_homrcbf.yaml",
        "error": "{type: random_bias, magnitude: 1.0}",
        "eps": [1, 3, 10, 30, 100, 300],
        "k1": [10, 3, 1, 0.3, 0.1, 0.03],
    },
    "double_integrator": {
        "base": "configs/benchmarks/double_integrator_bias.yaml",
        "error": "{type: random_bias, magnitude: 1.0}",
        "eps": [1, 3, 10, 30, 100, 300],
        "k1": [10, 3, 1, 0.3, 0.1, 0.03],
    },
    "acc": {
        "base": "configs/benchmarks/acc_gap_bias.yaml",
        "error": "{type: random_bias, magnitude: 5.0}",
        "eps": [1e-9, 3e-9, 1e-8, 3e-8, 1e-7, 3e-7],
        "k1": [3e5, 1e5, 3e4, 1e4, 3e3, 1e3],
    },
}

PARAMETERS = [
    ("issf", "filter.issf.epsilon", "eps", "{}"),
    ("tissf", "filter.tissf.eps0", "eps", "{filter.tissf.beta: 0.1}"),
    ("rcbf", "filter.rcbf.k1", "k1", "{filter.rcbf.k2: 0.0}"),
    ("trcbf", "filter.trcbf.k1", "k1",
     "{filter.trcbf.k2: 0.0, filter.trcbf.eps0: 1.0, filter.trcbf.beta: 0.1}"),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("system", choices=sorted(SYSTEMS))
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--seed", type=int, default=777)
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "studies", "baselines", "tuning"))
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "hocbf-sim"))
    a = ap.parse_args()
    spec = SYSTEMS[a.system]
    os.makedirs(a.out, exist_ok=True)
    chosen = {}
    for ftype, key, grid_name, extra in PARAMETERS:
        name = f"{a.system}_{ftype}"
        sweep = os.path.join(a.out, name + ".yaml")
        values = spec[grid_name]
        extra_items = extra.strip("{}")
        with open(sweep, "w") as f:
            f.write(f"base: {os.path.join(ROOT, spec['base'])}\n")
            f.write("set:\n")
            f.write(f"  sensing.error: {spec['error']}\n")
            f.write(f"  filter.type: {ftype}\n")
            f.write("  filter.epsilon: 0.0\n")
            for item in filter(None, (s.strip() for s in extra_items.split(","))):
                f.write(f"  {item}\n")
            f.write("grid:\n")
            f.write(f"  {key}: [{', '.join(repr(v) for v in values)}]\n")
            f.write(f"seeds: {a.seeds}\nseed: {a.seed}\n")
        out = os.path.join(a.out, name)
        subprocess.run([a.bin, "sweep", sweep, "-o", out, "-j", str(a.j), "-q"], check=True)
        collisions = {}
        with open(os.path.join(out, "sweep.csv")) as f:
            for row in csv.DictReader(f):
                v = row[key]
                bad = row["collided"] == "1" or row["error"] != ""
                collisions[v] = collisions.get(v, 0) + (1 if bad else 0)
        keys = [str(v) for v in values]
        # candidates are listed most conservative first: keep the last safe one
        safe = [k for k in keys if collisions.get(k, 1) == 0]
        pick = safe[-1] if safe else keys[0]
        note = "" if safe else "  (no candidate safe: the most conservative kept)"
        print(f"{a.system} {key}: collisions/{a.seeds} per value "
              + ", ".join(f"{k}: {collisions.get(k)}" for k in keys) + f" -> {pick}{note}")
        chosen[key] = pick
    print(f"{a.system} chosen: " + ", ".join(f"{k}={v}" for k, v in chosen.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
