"""Issue 22, A21: a thread that the system refuses (a memory limit, a full
process table) ended the interpreter with std::terminate in
SafetyFilter.batch, hocbf.sweep and hocbf.bound_map. Now the call raises
RuntimeError ("cannot start thread N of M: ...") and the objects stay usable.
The refusal is made deterministic by the LD_PRELOAD shim
tests/support/fail_thread_start.cpp (pthread_create fails from its N-th call
on, counted from the last change of HOCBF_TEST_FAIL_THREAD_FROM), in a child
interpreter, so that a regression shows as a failed test, not a dead runner."""
import os
import subprocess
import sys

import hocbf
import numpy as np
import pytest

from support import PAPER, SOURCE_DIR

SHIM = os.environ.get("HOCBF_FAIL_THREAD_START", "")
FIG2 = os.path.join(PAPER, "fig2_homrcbf.yaml")

CHILD = r"""
import os, sys
import numpy as np
import hocbf

def refused(from_call, call):
    os.environ["HOCBF_TEST_FAIL_THREAD_FROM"] = str(from_call)
    try:
        call()
    except RuntimeError as e:
        print(type(e).__name__ + ": " + str(e))
    else:
        print("no exception")
    finally:
        os.environ["HOCBF_TEST_FAIL_THREAD_FROM"] = "0"

scenario = hocbf.load_scenario(sys.argv[1], {"simulation.duration": 0.5})
f = hocbf.SafetyFilter(scenario)
x = np.tile([5.0, 6.0, 1.0, 0.7], (8, 1))
u = np.tile([0.5, 0.1], (8, 1))
refused(2, lambda: f.batch(x, u, threads=4))
print("after:", f.batch(x, u, threads=4)[0].shape)
refused(1, lambda: hocbf.run(scenario))
print("after:", len(hocbf.run(scenario)["trajectory"]["t"]))
refused(2, lambda: hocbf.bound_map(hocbf.load_scenario(sys.argv[1]), jobs=8))
"""


@pytest.mark.skipif(not SHIM, reason="HOCBF_FAIL_THREAD_START (the shim, set by ctest) is not set")
def test_a_refused_thread_raises_runtime_error_and_the_objects_stay_usable():
    # After any runtime already preloaded (the sanitized suite preloads ASan's).
    preload = " ".join(p for p in (os.environ.get("LD_PRELOAD", ""), SHIM) if p)
    env = dict(os.environ, LD_PRELOAD=preload, HOCBF_TEST_FAIL_THREAD_FROM="0")
    done = subprocess.run([sys.executable, "-c", CHILD, FIG2], capture_output=True, text=True,
                          env=env, cwd=SOURCE_DIR)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == [
        "RuntimeError: cannot start thread 3 of 4: Resource temporarily unavailable",
        "after: (8, 2)",
        "RuntimeError: cannot start thread 1 of 1: Resource temporarily unavailable",
        "after: 10",
        "RuntimeError: cannot start thread 2 of 8: Resource temporarily unavailable",
    ], done.stdout + done.stderr


def test_thread_counts_are_bounded_by_the_documented_limit():
    f = hocbf.SafetyFilter(hocbf.load_scenario(FIG2))
    x = np.tile([5.0, 6.0, 1.0, 0.7], (2, 1))
    u = np.tile([0.5, 0.1], (2, 1))
    for bad in (0, 4097, 10**9):
        with pytest.raises(ValueError, match=r"threads: .*, expected 1\.\.4096"):
            f.batch(x, u, threads=bad)
    for bad in (0, 4097):
        with pytest.raises(ValueError, match=r"jobs: .*, expected 1\.\.4096"):
            hocbf.sweep(os.path.join(PAPER, "fig3_penalty_sweep.yaml"), jobs=bad)
