"""Shared helpers of the playful pytest suite: the programs' binaries (PLAYFUL_BIN, set by
ctest) to compare the Python runs with, and checkpoints read as JSON."""

import json
import os
import subprocess
from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def bin_dir() -> Path:
    """The build's bin folder; the tests that compare with a program skip without it."""
    folder = os.environ.get("PLAYFUL_BIN")
    if not folder or not Path(folder, "sphere").is_file():
        pytest.skip("PLAYFUL_BIN does not name the programs' folder")
    return Path(folder)


def run_program(bin_dir: Path, program: str, *args: str) -> subprocess.CompletedProcess:
    """Runs a program binary; returns the finished process (its output captured as text)."""
    return subprocess.run(
        [str(bin_dir / program), *args], capture_output=True, text=True, check=False
    )


def cli_error(bin_dir: Path, program: str, *args: str) -> str:
    """The one line a program prints for bad input, without its "error: " (exit 2)."""
    p = run_program(bin_dir, program, *args, "--quiet", "--no-plots", "--simtime", "1steps")
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("error: ")
    return line[len("error: ") :]


def state(path: Path) -> dict:
    """The parts of a checkpoint that are the run's state: the world, the loop, the brain."""
    c = json.loads(Path(path).read_text())
    return {"world": c["world"], "experiment": c["experiment"], "controller": c["controller"]}


def brain_kind_key(name: str) -> str:
    """The parameter that chooses the brain (brain.kind), looked up in the program's parameters."""
    import playful

    for p in playful.params(name):
        if p["name"].endswith(".kind") and "sine" in p["range"].split("|"):
            return p["name"]
    pytest.skip("no parameter chooses the brain")
