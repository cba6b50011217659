#!/usr/bin/env python3
"""The cost of driving playful from Python (docs/python.md, "Speed").

1. e.step(n) in bulk against the same steps in the C++ program: the program's own loop time
   (summary.json's loop_wall_s, with its outputs cut down to almost nothing: one series row,
   no modes, no plots) and Experiment.step(n) of the same program, seed and steps, each timed
   in a fresh process, interleaved, the median of the repeats; the ratio Python / C++.
2. The Python controller: the same steps driven by a Python function (a trivial one that
   returns a fixed array, and a one-layer rule tanh(C x + h) in numpy) against the C++
   constant brain (controller.kind=constant, which does no work); the difference per step is
   the cost of calling Python each step.

    PYTHONPATH=build/python python3 benchmarks/python_step.py build/bin [--repeats 5]
"""

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

CASES = [("sphere", 20000), ("dog_barriers", 20000)]

# one child process per timing: a fresh interpreter builds the experiment and times step(n)
CHILD = r"""
import json, sys, time
import numpy as np
import playful
name, steps, mode, kind_key = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
settings = {kind_key: "constant"} if mode == "constant" else {}
e = playful.Experiment(name, seed=1, set=settings)
n, m = len(e.sensor_names), len(e.motor_names)
if mode == "python_trivial":
    y = np.zeros(m)
    e.set_controller(lambda x: y)
elif mode == "python_numpy":
    C = np.full((m, n), 0.1)
    h = np.zeros(m)
    e.set_controller(lambda x: np.tanh(C @ x + h))
start = time.perf_counter()
e.step(steps)
print(json.dumps({"seconds": time.perf_counter() - start, "simulated_s": e.time}))
"""


def program_loop(bin_dir: Path, name: str, steps: int) -> float:
    """The program's loop time for `steps` control steps, s."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run(
            [str(bin_dir / name), "--simtime", f"{steps}steps", "--seed", "1", "--quiet",
             "--no-plots", "--record-interval", "1000000", "--set", "modes.enabled=false",
             "--out", out],
            check=True,
        )
        return json.loads(Path(out, "summary.json").read_text())["loop_wall_s"]


def python_steps(name: str, steps: int, mode: str, kind_key: str) -> float:
    """Experiment.step(steps) in a fresh interpreter, s."""
    p = subprocess.run([sys.executable, "-c", CHILD, name, str(steps), mode, kind_key],
                       check=True, capture_output=True, text=True)
    return json.loads(p.stdout)["seconds"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bin_dir", type=Path, help="the build's bin folder")
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()

    import playful

    kind_key = next(p["name"] for p in playful.params("sphere")
                    if p["name"].endswith(".kind") and "constant" in p["range"].split("|"))
    print(f"playful {playful.__version__}, median of {args.repeats} runs each\n")
    print("1. e.step(n) against the program's loop")
    print(f"{'program':14} {'steps':>6} {'C++ loop s':>11} {'Python s':>9} {'ratio':>6}")
    for name, steps in CASES:
        cpp, py = [], []
        for _ in range(args.repeats):
            cpp.append(program_loop(args.bin_dir, name, steps))
            py.append(python_steps(name, steps, "brain", kind_key))
        c, p = statistics.median(cpp), statistics.median(py)
        print(f"{name:14} {steps:6d} {c:11.3f} {p:9.3f} {p / c:6.3f}")

    print("\n2. a Python controller, per control step (against the C++ constant brain)")
    print(f"{'program':14} {'steps':>6} {'constant us':>12} {'trivial fn us':>14} "
          f"{'numpy tanh(Cx+h) us':>20}")
    for name, steps in CASES:
        times = {mode: [] for mode in ("constant", "python_trivial", "python_numpy")}
        for _ in range(args.repeats):
            for mode in times:
                times[mode].append(python_steps(name, steps, mode, kind_key))
        us = {mode: statistics.median(t) / steps * 1e6 for mode, t in times.items()}
        print(f"{name:14} {steps:6d} {us['constant']:12.2f} "
              f"{us['python_trivial']:8.2f} (+{us['python_trivial'] - us['constant']:.2f}) "
              f"{us['python_numpy']:12.2f} (+{us['python_numpy'] - us['constant']:.2f})")


if __name__ == "__main__":
    main()
