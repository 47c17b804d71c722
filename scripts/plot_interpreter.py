"""Re-runs a plot script under an interpreter that can import matplotlib,
numpy and yaml (scripts/find_python.sh), shared by the plot scripts.
Standard library only: it runs before those imports."""
import os
import subprocess
import sys


def ensure_plotting_interpreter(script):
    """Re-runs this script under an interpreter that has matplotlib.

    The python3 first on PATH may not see Debian's python3-matplotlib, so
    running a plot script with it alone would fail there; find_python.sh knows where
    to look. An environment flag stops a second hop if that still fails."""
    try:
        import matplotlib  # noqa: F401
        import numpy  # noqa: F401
        import yaml  # noqa: F401
        return
    except ImportError:
        pass
    if os.environ.get("HOCBF_PLOT_REEXEC"):
        sys.exit("plot: the interpreter find_python.sh chose cannot import matplotlib, numpy, yaml")
    finder = os.path.join(os.path.dirname(os.path.abspath(script)), "find_python.sh")
    found = subprocess.run([finder], stdout=subprocess.PIPE, text=True)
    if found.returncode != 0:
        sys.exit(1)  # find_python.sh has said what to install
    python = found.stdout.strip()
    os.environ["HOCBF_PLOT_REEXEC"] = "1"
    os.execv(python, [python, os.path.abspath(script)] + sys.argv[1:])
