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


# What tests/python/tests.cmake appends to ASAN_OPTIONS for the interpreter.
INTERPRETER_ASAN_OPTIONS = ":detect_leaks=0"


def tool_environment():
    """The environment for the project's own programs (hocbf-sim,
    hocbf-csv-compare). In the sanitized build ctest runs the interpreter with
    the sanitizers' runtime preloaded and without leak checks
    (tests/python/tests.cmake); the programs link their own runtime (a second
    one would not load) and check their leaks, so both come off here."""
    env = dict(os.environ)
    preload = env.get("HOCBF_SANITIZER_PRELOAD")
    if preload and env.get("LD_PRELOAD") == preload:
        del env["LD_PRELOAD"]
        options = env.get("ASAN_OPTIONS", "")
        if options.endswith(INTERPRETER_ASAN_OPTIONS):
            env["ASAN_OPTIONS"] = options[:-len(INTERPRETER_ASAN_OPTIONS)]
    return env


def cli(*args, check=True):
    """Runs hocbf-sim with ARGS; returns the CompletedProcess (text)."""
    done = subprocess.run([CLI, *args], capture_output=True, text=True, env=tool_environment())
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
