"""pip's build of the package: CMake builds the extension serene._core (python/CMakeLists.txt),
which lays out the whole package, its Python files and assets, in <cmake build>/python/serene;
that folder is what the wheel holds. pyproject.toml holds the package's metadata.

SERENE_CMAKE_BUILD_DIR: an existing CMake build folder to build in (the build tree of
scripts/build.sh: only what changed is rebuilt); default a folder of setuptools' own.
CMAKE_ARGS: more arguments for CMake's configure step (e.g. -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON);
CMAKE_BUILD_PARALLEL_LEVEL: build jobs.
"""
import os
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    def build_extension(self, extension):
        build = os.environ.get("SERENE_CMAKE_BUILD_DIR") or os.path.join(os.path.abspath(self.build_temp), "cmake")
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DSERENE_BUILD_PYTHON=ON",
                         "-DSERENE_BUILD_TESTS=OFF", "-DSERENE_BUILD_BENCH=OFF", "-DPython_EXECUTABLE=" + sys.executable]
            subprocess.run(configure + shlex.split(os.environ.get("CMAKE_ARGS", "")), check=True)
        subprocess.run(["cmake", "--build", build, "--target", "serene_python_core"], check=True)
        package = os.path.join(os.path.abspath(self.build_lib), "serene")
        shutil.rmtree(package, ignore_errors=True)
        shutil.copytree(os.path.join(build, "python", "serene"), package, ignore=shutil.ignore_patterns("__pycache__"))


setup(packages=["serene"], package_dir={"": "python"}, ext_modules=[Extension("serene._core", sources=[])],
      cmdclass={"build_ext": CMakeBuild}, options={"build": {"build_base": "build/pip"}})
