#!/usr/bin/env python3
"""The cost of driving playful from Python (docs/python.md, "Speed").

1. e.step(n) in bulk against the same steps in the C++ program. The program's loop: the CPU
   time of the program run for n control steps less that of the same run for one step (its
   start, set-up and outputs, which are cut down to almost nothing: one series row, no modes,
   no plots). Python's: the CPU time of Experiment.step(n) of the same program, seed and steps
   in a fresh interpreter. CPU time rather than wall time, so that other jobs on the machine
   weigh less; each measured in a fresh process, interleaved, the median of the repeats; the
   ratio Python / C++.
2. The Python controller: the same steps driven by a Python function (a trivial one that
   returns a fixed array, and a one-layer rule tanh(C x + h) in numpy) against the C++
   constant brain (brain.kind=constant, which does no work); the difference per step is
   the cost of calling Python each step.
3. The Python reward: the same rewarded steps with the reward written in Python (a trivial one
   that returns 0, and the speed reward read from e.velocity) against the built-in
   reward.kind=speed; the difference per step is the cost of calling Python each step.

    PYTHONPATH=build/python python3 benchmarks/python_step.py build/bin [--repeats 7]
"""

import argparse
import json
import resource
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
import playful
name, steps = sys.argv[1], int(sys.argv[2])
e = playful.Experiment(name, seed=1)
start = time.process_time()
e.step(steps)
print(json.dumps({"seconds": time.process_time() - start, "simulated_s": e.time}))
"""


def time_blocks(runs: dict, blocks: int, block: int) -> dict:
    """CPU microseconds per control step of each experiment, stepped `block` steps at a time in
    turn, the median over `blocks` blocks each."""
    times = {mode: [] for mode in runs}
    for _ in range(blocks):
        for mode, e in runs.items():
            start = time.process_time()
            e.step(block)
            times[mode].append(time.process_time() - start)
    return {mode: statistics.median(t) / block * 1e6 for mode, t in times.items()}


def controller_costs(name: str, kind_key: str, blocks: int, block: int) -> dict:
    """CPU microseconds per control step: the C++ constant brain, and a trivial and a numpy
    Python controller over the same brain, timed in blocks of `block` steps taken in turn
    (medians over `blocks` blocks each), in this process."""
    import numpy as np

    import playful

    runs = {mode: playful.Experiment(name, seed=1, set={kind_key: "constant"})
            for mode in ("constant", "trivial", "numpy")}
    n, m = len(runs["constant"].sensor_names), len(runs["constant"].motor_names)
    y = np.zeros(m)
    runs["trivial"].set_controller(lambda x: y)
    C, h = np.full((m, n), 0.1), np.zeros(m)
    runs["numpy"].set_controller(lambda x: np.tanh(C @ x + h))
    return time_blocks(runs, blocks, block)


def reward_costs(name: str, blocks: int, block: int) -> dict:
    """CPU microseconds per control step with the built-in speed reward, a trivial Python
    reward and the speed reward in Python, timed as controller_costs times them."""
    import math

    import playful

    runs = {"built-in": playful.Experiment(name, seed=1, set={"reward.kind": "speed"}),
            "trivial": playful.Experiment(name, seed=1),
            "speed": playful.Experiment(name, seed=1)}
    runs["trivial"].set_reward(lambda e: 0.0)

    def speed(e):
        v = e.velocity
        return math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) / 0.5 - 1

    runs["speed"].set_reward(speed)
    return time_blocks(runs, blocks, block)


def program_cpu(bin_dir: Path, name: str, steps: int) -> float:
    """The CPU time of the program run for `steps` control steps, s."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with tempfile.TemporaryDirectory() as out:
        subprocess.run(
            [str(bin_dir / name), "--simtime", f"{steps}steps", "--seed", "1", "--quiet",
             "--no-plots", "--record-interval", "1000000", "--set", "modes.enabled=false",
             "--out", out],
            check=True,
        )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def program_loop(bin_dir: Path, name: str, steps: int) -> float:
    """The CPU time of the program's loop for `steps` control steps, s."""
    return program_cpu(bin_dir, name, steps) - program_cpu(bin_dir, name, 1)


def python_steps(name: str, steps: int) -> float:
    """The CPU time of Experiment.step(steps) in a fresh interpreter, s."""
    p = subprocess.run([sys.executable, "-c", CHILD, name, str(steps)],
                       check=True, capture_output=True, text=True)
    return json.loads(p.stdout)["seconds"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bin_dir", type=Path, help="the build's bin folder")
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()

    import playful

    kind_key = next(p["name"] for p in playful.params("sphere")
                    if p["name"].endswith(".kind") and "constant" in p["range"].split("|"))
    print(f"playful {playful.__version__}, median of {args.repeats} runs each\n")
    print("1. e.step(n) against the program's loop")
    print(f"{'program':14} {'steps':>6} {'C++ loop cpu s':>15} {'Python cpu s':>13} {'ratio':>6}")
    for name, steps in CASES:
        cpp, py = [], []
        for _ in range(args.repeats):
            cpp.append(program_loop(args.bin_dir, name, steps))
            py.append(python_steps(name, steps))
        c, p = statistics.median(cpp), statistics.median(py)
        print(f"{name:14} {steps:6d} {c:15.3f} {p:13.3f} {p / c:6.3f}")

    print("\n2. a Python controller: CPU us per control step, blocks of 1000 steps in turn")
    print(f"{'program':14} {'constant brain':>15} {'trivial fn':>18} {'numpy tanh(Cx+h)':>18}")
    for name, _ in CASES:
        us = controller_costs(name, kind_key, blocks=10 * args.repeats, block=1000)
        c = us["constant"]
        print(f"{name:14} {c:15.2f} {us['trivial']:9.2f} (+{us['trivial'] - c:5.2f}) "
              f"{us['numpy']:9.2f} (+{us['numpy'] - c:5.2f})")

    print("\n3. a Python reward: CPU us per control step, blocks of 1000 steps in turn")
    print(f"{'program':14} {'built-in speed':>15} {'trivial fn':>18} {'speed in Python':>18}")
    for name, _ in CASES:
        us = reward_costs(name, blocks=10 * args.repeats, block=1000)
        c = us["built-in"]
        print(f"{name:14} {c:15.2f} {us['trivial']:9.2f} (+{us['trivial'] - c:5.2f}) "
              f"{us['speed']:9.2f} (+{us['speed'] - c:5.2f})")


if __name__ == "__main__":
    main()
