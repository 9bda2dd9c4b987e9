"""pip install ./python: the stripview package, its C++ module built by the repository's CMake.

Offline, with Debian's pip in a virtual environment that sees Debian's numpy:

    python3 -m venv --system-site-packages ~/sv && ~/sv/bin/pip install ./python

The module is built in STRIPVIEW_BUILD_DIR (default: the repository's build/, configured with
-DSTRIPVIEW_PYTHON=ON for this Python), so a tree already built is only linked again.
No pyproject.toml on purpose: Debian's pip then builds with Debian's setuptools instead of
downloading a build environment from PyPI.
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


class BuildWithCMake(build_py):
    """The pure Python files as usual, then _stripview from CMake beside them."""

    def run(self):
        super().run()
        build = os.path.abspath(os.environ.get("STRIPVIEW_BUILD_DIR", os.path.join(ROOT, "build")))
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DSTRIPVIEW_PYTHON=ON",
                               # the interpreter itself, not a virtual environment's link to it
                               f"-DPYTHON_EXECUTABLE={os.path.realpath(sys.executable)}"])
        subprocess.check_call(["cmake", "--build", build, "-j", str(os.cpu_count() or 1), "--target", "_stripview"])
        modules = glob.glob(os.path.join(build, "python", "stripview", "_stripview*.so"))
        if not modules:
            sys.exit(f"stripview: no _stripview module in {build}/python/stripview after the build")
        for m in modules:
            shutil.copy(m, os.path.join(self.build_lib, "stripview"))


class BinaryDistribution(Distribution):
    def has_ext_modules(self):  # a platform wheel: the module is compiled
        return True


setup(name="stripview", version="0.1.0", description="CVT chain results in and out of Python, with numpy",
      packages=["stripview"], package_dir={"": HERE}, python_requires=">=3.9", install_requires=["numpy"],
      cmdclass={"build_py": BuildWithCMake}, distclass=BinaryDistribution)
