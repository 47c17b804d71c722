"""What the Python tests share: where the sources, the CLI and the module
are (ctest sets HOCBF_SOURCE_DIR, HOCBF_BIN and PYTHONPATH), running the
CLI, and the project's number format (io/number_format.hpp: %.12g, no -0)."""
import os
import subprocess
import tempfile

SOURCE_DIR = os.environ.get("HOCBF_SOURCE_DIR",
                            os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
BIN = os.environ.get("HOCBF_BIN", os.path.join(SOURCE_DIR, "build", "bin"))
CLI = os.path.join(BIN, "hocbf-sim")
CSV_COMPARE = os.path.join(BIN, "hocbf-csv-compare")
PAPER = os.path.join(SOURCE_DIR, "configs", "paper")
GOLDEN = os.path.join(SOURCE_DIR, "tests", "regression", "golden")
FIXTURES = os.path.join(SOURCE_DIR, "tests", "regression", "fixtures")


def cli(*args, check=True):
    """Runs hocbf-sim with ARGS; returns the CompletedProcess (text)."""
    done = subprocess.run([CLI, *args], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"hocbf-sim {' '.join(args)} exited {done.returncode}: {done.stderr}")
    return done


def number(v):
    """One number as every output file writes it (io::format_number)."""
    v = float(v)
    if v != v:
        return "nan"
    if v in (float("inf"), float("-inf")):
        return "inf" if v > 0 else "-inf"
    return "%.12g" % (0.0 if v == 0.0 else v)


def temporary_directory():
    return tempfile.TemporaryDirectory(prefix="hocbf-python-test-")


def read(path):
    with open(path, "rb") as f:
        return f.read()
