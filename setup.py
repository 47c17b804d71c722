"""Builds the Python module `hocbf` with the project's CMake (docs/python.md):

    python3 -m venv --system-site-packages VENV
    VENV/bin/pip install --no-build-isolation .

The extension is the CMake target hocbf_python, configured for the
interpreter running this script, without tests or benchmarks; its build
folder is setuptools' build_temp (HOCBF_CMAKE_ARGS adds configure arguments,
e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache; HOCBF_BUILD_JOBS the parallel jobs).
"""
import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.join(os.path.abspath(self.build_temp), "cmake")
        os.makedirs(build, exist_ok=True)
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                     "-DHOCBF_BUILD_TESTS=OFF", "-DHOCBF_BUILD_BENCH=OFF",
                     "-DHOCBF_BUILD_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}"]
        configure += shlex.split(os.environ.get("HOCBF_CMAKE_ARGS", ""))
        subprocess.run(configure, check=True)
        jobs = os.environ.get("HOCBF_BUILD_JOBS", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", build, "--target", "hocbf_python", "-j", jobs],
                       check=True)
        built = [f for f in os.listdir(os.path.join(build, "python"))
                 if f.startswith("hocbf.") and f.endswith(".so")]
        if len(built) != 1:
            sys.exit(f"setup.py: expected one hocbf.*.so in {build}/python, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(build, "python", built[0]), target)


setup(ext_modules=[CMakeExtension("hocbf")], cmdclass={"build_ext": CMakeBuild}, zip_safe=False)
