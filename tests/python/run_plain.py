"""Runs the test_* functions of the given test files without pytest (for a
machine without Debian's python3-pytest): each is called in file order, a
failure is printed with its traceback, and the exit status is 1 if any failed."""
import importlib.util
import os
import sys
import traceback

failed = 0
ran = 0
for path in sys.argv[1:]:
    sys.path.insert(0, os.path.dirname(os.path.abspath(path)))
    spec = importlib.util.spec_from_file_location(os.path.basename(path)[:-3], path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name in [n for n in vars(module) if n.startswith("test_")]:
        ran += 1
        try:
            getattr(module, name)()
            print(f"PASSED {path}::{name}")
        except Exception:
            failed += 1
            print(f"FAILED {path}::{name}")
            traceback.print_exc()
print(f"{ran - failed} passed, {failed} failed")
sys.exit(1 if failed or not ran else 0)
