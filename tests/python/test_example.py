"""examples/python/filter_in_my_loop.py runs, writes its figure, and its
filtered loop stays out of the obstacle that the unfiltered one enters."""
import os
import re
import subprocess
import sys

from support import SOURCE_DIR, temporary_directory


def test_the_example_runs_and_the_filter_keeps_the_robot_out():
    script = os.path.join(SOURCE_DIR, "examples", "python", "filter_in_my_loop.py")
    with temporary_directory() as tmp:
        figure = os.path.join(tmp, "loop.png")
        done = subprocess.run([sys.executable, script, "-o", figure], capture_output=True,
                              text=True, env=dict(os.environ, MPLBACKEND="Agg"))
        assert done.returncode == 0, done.stderr
        assert os.path.getsize(figure) > 10000
    approach = [float(v) for v in re.findall(r"closest approach (-?[0-9.]+) m", done.stdout)]
    assert len(approach) == 2 and approach[0] > 0.0 > approach[1], done.stdout
