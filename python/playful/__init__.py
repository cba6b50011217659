"""playful: self-organising robots (ODE physics, a homeokinetic brain), from Python.

    import playful
    s = playful.run("dog_barriers", simtime="10m", seed=1, out="out/py",
                    set={"brain.homeokinesis.epsC": 0.05})  # the run's summary.json
    e = playful.Experiment("sphere", seed=2, set={"world.gravity": 9.81})
    e.step(500)                                          # control steps, without the GIL
    e.time, e.sensors, e.motors, e.brain.C, e.inspectables()
    image = e.render(640, 480)                           # numpy uint8 (480, 640, 3)
    r = playful.load_run("out/py")                       # r.summary, r.series, r.modes
    s = playful.load_sweep("out/results/dog")            # runs.tsv: s.rows, s.find(seed=11)
    p = playful.load_replay("out/py")                    # with replay=True: p.poses, p.matrix("C")

Every bundled program (``programs()``) is an Experiment name, built by the same library code as
the program of that name: the same seed and settings give bit-identical runs. docs/python.md
has the whole guide. The readers of run and sweep folders (playful.runs) are pure Python and
import without the compiled module; the rest needs it and numpy.
"""

from __future__ import annotations

from .runs import Run, Sweep, load_run, load_sweep

__all__ = [
    "Brain",
    "Diverged",
    "Experiment",
    "Replay",
    "Run",
    "Sweep",
    "load_replay",
    "load_run",
    "load_sweep",
    "params",
    "programs",
    "program_info",
    "run",
    "save_png",
]

# the parts that need numpy, and the compiled module: without them the names stay undefined
# and asking for one raises the ImportError that kept it out
_missing: dict[str, ImportError] = {}
try:
    from .replay import Replay, load_replay
except ImportError as e:
    _missing.update(dict.fromkeys(("Replay", "load_replay"), e))
try:
    from ._playful import Brain, Diverged, __version__, save_png
except ImportError as e:
    _missing.update(dict.fromkeys(("Brain", "Diverged", "__version__", "save_png"), e))
try:
    from .experiment import Experiment, _text, params, program_info, programs, run
except ImportError as e:
    _missing.update(dict.fromkeys(("Experiment", "_text", "params", "program_info", "programs",
                                   "run"), e))


def __getattr__(name: str):
    """The ImportError of a name whose module did not import (numpy or playful._playful)."""
    if name in _missing:
        error = _missing[name]
        raise ImportError(f"playful.{name} is not available: {error}") from error
    raise AttributeError(f"module 'playful' has no attribute {name!r}")
