"""Builds the extension playful._playful with the project's CMake (no download: CMake, the
compiler, pybind11 and the libraries come from Debian, scripts/install-deps.sh), for the Python
that runs pip; pyproject.toml has the rest. CMake builds in build-pip/ (setuptools' build_temp);
set CMAKE_BUILD_PARALLEL_LEVEL to choose the number of compile jobs (default: every core).
PLAYFUL_CMAKE_BUILD=DIR takes the module from an existing CMake build folder of this source
instead (configured with the module for this Python; only its target _playful is brought up to
date), which saves compiling the library again."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    """An extension that CMake builds (target _playful in python/CMakeLists.txt)."""

    def __init__(self, name: str):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures the library and the module only (no programs, tests or benchmarks), builds
    the module and copies it where setuptools packs it."""

    def build_extension(self, ext: Extension) -> None:
        target = Path(self.get_ext_fullpath(ext.name)).resolve()
        existing = os.environ.get("PLAYFUL_CMAKE_BUILD")
        build = Path(existing).resolve() if existing else Path(self.build_temp).resolve() / "cmake"
        if not existing:
            self.configure(build)
        command = ["cmake", "--build", str(build), "--target", "_playful"]
        if "CMAKE_BUILD_PARALLEL_LEVEL" not in os.environ:
            command += ["-j", str(os.cpu_count() or 1)]
        subprocess.check_call(command)
        built = sorted((build / "python" / "playful").glob("_playful*.so"))
        if not built:
            raise RuntimeError(f"CMake built no _playful module in {build}")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)

    def configure(self, build: Path) -> None:
        """A fresh CMake build folder: the library and the module for this Python."""
        build.mkdir(parents=True, exist_ok=True)
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DPLAYFUL_PYTHON=ON",
            f"-DPython3_EXECUTABLE={sys.executable}",
            "-DPLAYFUL_BUILD_TESTS=OFF",
            "-DPLAYFUL_BUILD_BENCHMARKS=OFF",
            "-DPLAYFUL_BUILD_SIMULATIONS=OFF",
        ]
        subprocess.check_call(configure)


# setuptools' folder, beside the CMake build/ rather than in it
setup(
    ext_modules=[CMakeExtension("playful._playful")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-pip"}},
)
