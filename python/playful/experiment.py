"""The parts of playful that need its compiled module playful._playful (and numpy): the
bundled programs as experiments stepped from Python, their parameters and whole runs."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np

from . import _playful
from ._playful import Diverged
from .runs import PathLike, table


def _text(value: Any) -> str:
    """A parameter value as the text --set takes: booleans as true/false, reals in shortest
    round-trip form, lists comma-separated."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple, np.ndarray)):
        return ",".join(_text(v) for v in value)
    raise TypeError(f"parameter value {value!r}: expected a number, bool, str or list")


def _sets(settings: Optional[Mapping[str, Any]]) -> list[tuple[str, str]]:
    """The settings of set= as (key, text) pairs, in order."""
    if settings is None:
        return []
    if not isinstance(settings, Mapping):
        raise TypeError("set: expected a dict of parameter name -> value")
    return [(str(k), _text(v)) for k, v in settings.items()]


def _duration(value: Union[str, float, int]) -> str:
    """A duration as --simtime takes it: a text such as "10m" or "5000steps", or seconds."""
    if isinstance(value, str):
        return value
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value)) + "s"
    raise TypeError(f"duration {value!r}: expected a text such as '10m' or a number of seconds")


def programs() -> list[str]:
    """The names of the bundled programs, each an Experiment name (one_dim runs whole only)."""
    return [p["name"] for p in _playful.programs()]


def program_info(name: Optional[str] = None) -> Union[dict, list[dict]]:
    """A program's name, description, default_simtime and has_world; every program's without a
    name."""
    infos = _playful.programs()
    if name is None:
        return infos
    for p in infos:
        if p["name"] == name:
            return p
    raise ValueError(f"unknown program '{name}' (one of {', '.join(programs())})")


def params(name: str, set: Optional[Mapping[str, Any]] = None) -> list[dict]:
    """What ``<name> --params`` prints, as a list of dicts (name, value, type, default, range,
    unit, description; value and default as text), after the settings of ``set``."""
    return _playful.params(name, _sets(set))


class Experiment(_playful.Experiment):
    """A bundled program's experiment, built exactly as the program of that name builds it.

    ``Experiment("sphere", seed=2, set={"world.gravity": 9.81})``: the same parameters as
    ``--set`` (bad ones raise ValueError with the command line's message). ``step(n)`` takes n
    control steps without the GIL (Ctrl-C stops it); numerical trouble raises
    :class:`Diverged`, after which the experiment refuses to step until ``restore``.

    Attributes: ``time`` (simulated s), ``steps``, ``physics_steps``, ``control_period`` (s),
    ``sensors`` (n,), ``noisy_sensors`` (n,) (what the controller saw), ``motors`` (m,), all
    float64 copies; ``sensor_names``, ``motor_names``, ``robot``, ``program``, ``seed``,
    ``position`` (the main body's, m), ``brain`` (its matrices as copies: ``C`` (m, n), ``h``,
    ``A`` (n, m), ``S``, ``b``; DEP's ``C``, ``h``, ``M``), ``columns`` (the series.csv names).
    """

    def __init__(self, name: str, seed: int = 1, set: Optional[Mapping[str, Any]] = None):
        super().__init__(name, int(seed), _sets(set))

    def __repr__(self) -> str:
        return (
            f"playful.Experiment({self.program!r}, seed={self.seed}, t={self.time:g} s, "
            f"{len(self.sensor_names)} sensors, {len(self.motor_names)} motors)"
        )

    def step(self, n: int = 1) -> "Experiment":
        """Takes n control steps (sense, noise, brain, act, physics); returns self."""
        super().step(int(n))
        return self

    def record(self, n: int, every: int = 1, pandas: Optional[bool] = None):
        """Takes n control steps and returns the series.csv row after every ``every`` of them
        (n // every rows; all digits, not the file's nine), as a DataFrame or a structured
        array (``pandas=False``, or without pandas)."""
        rows = self._record(int(n), int(every))
        return table(rows, list(self.columns), pandas)

    def set_controller(self, fn: Optional[Callable[[np.ndarray], Any]]) -> None:
        """Drives the robot with ``fn(x) -> y`` from the next step on: x is a fresh float64
        array of the n noisy sensor values, y anything numpy makes m numbers of (clipped to
        [-1, 1]; not finite raises Diverged). None gives the robot back to its brain, which does
        not learn meanwhile. Each call costs a few microseconds (the GIL, two arrays, the call;
        docs/python.md)."""
        super().set_controller(fn)

    def set_reward(self, fn: Optional[Callable[["Experiment"], float]]) -> None:
        """Scales the brain's learning by a reward written in Python, as ``reward.kind`` does
        with a built-in one: ``fn(experiment) -> r`` is called after every control step (read
        ``position``, ``velocity``, ``angular_velocity``, ``sensors``, ``motors``, ``time``;
        do not step it from there), its running mean (``reward.average``) gives the learning
        factor 1 - ``reward.gain`` tanh(mean), and ``reward`` and ``learning_factor`` join the
        columns. A reward that is not a finite number raises Diverged. None goes back to the
        configured ``reward.kind``. Each call costs a few microseconds (docs/python.md)."""
        super().set_reward(fn)

    def set_teacher(self, fn: Optional[Callable[["Experiment"], Any]], gain: float = 1.0) -> None:
        """Teaches the brain a motor target written in Python (docs/guided.md, teaching
        signals): ``fn(experiment)`` is called before every control step but the first and
        returns m numbers, the target the homeokinetic brain's learning is pulled towards with
        ``gain`` (clipped to [-0.95, 0.95]), or None for no teaching that step. It replaces
        ``guide.coupling``; None gives the teaching back to it. ``teaching_target`` and
        ``teaching_gain`` show what was given before the last step."""
        super().set_teacher(fn, float(gain))

    def render(self, width: int = 640, height: int = 480) -> np.ndarray:
        """The frame the program's ``--frames`` would draw now, (height, width, 3) uint8,
        headless (OSMesa); the follow camera moves on in simulated time as in a video."""
        return super().render(int(width), int(height))

    def save(self, path: PathLike) -> None:
        """Writes the whole state as a checkpoint.json that ``restore`` and the program's
        ``--resume`` continue bit for bit (with the same seed and settings)."""
        super().save(os.fspath(path))

    def restore(self, path: PathLike) -> None:
        """Continues from a checkpoint of the same program, seed and settings (written by
        ``save`` or by ``--checkpoint-every``); ValueError names the first difference."""
        super().restore(os.fspath(path))


def run(
    program: str,
    simtime: Union[str, float, None] = None,
    seed: int = 1,
    out: Optional[PathLike] = None,
    set: Optional[Mapping[str, Any]] = None,
    *,
    frames: bool = False,
    video: bool = False,
    fps: Optional[float] = None,
    size: Optional[tuple[int, int]] = None,
    record_interval: Optional[float] = None,
    series_format: Optional[str] = None,
    plots: bool = True,
    checkpoint_every: Union[str, float, None] = None,
    resume: Optional[PathLike] = None,
    replay: bool = False,
    replay_fps: Optional[float] = None,
    quiet: bool = True,
) -> dict:
    """Runs the bundled program as its command line does, in this process (the same code, the
    same outputs: summary.json, series.csv, modes.csv, plot.gp and the plots, frames, video,
    checkpoint.json, replay/) and returns its summary.json as a dict.

    The arguments are the command line's options (simtime "10m" or seconds, out defaults to
    out/<program>). Bad input raises ValueError with the command line's message; a run whose
    numbers went bad raises :class:`Diverged` (``.time``, ``.body``, ``.summary``); a run that
    failed otherwise RuntimeError; Ctrl-C stops the run (outputs written) and raises
    KeyboardInterrupt. ``quiet=False`` prints the closing line.
    """
    args: list[str] = []
    if simtime is not None:
        args += ["--simtime", _duration(simtime)]
    args += ["--seed", str(int(seed))]
    folder = Path(out) if out is not None else Path("out") / program
    args += ["--out", os.fspath(folder)]
    for key, value in _sets(set):
        args += ["--set", f"{key}={value}"]
    if frames:
        args.append("--frames")
    if video:
        args.append("--video")
    if fps is not None:
        args += ["--fps", repr(float(fps))]
    if size is not None:
        width, height = size
        args += ["--size", f"{int(width)}x{int(height)}"]
    if record_interval is not None:
        args += ["--record-interval", repr(float(record_interval))]
    if series_format is not None:
        args += ["--series-format", str(series_format)]
    if not plots:
        args.append("--no-plots")
    if checkpoint_every is not None:
        args += ["--checkpoint-every", _duration(checkpoint_every)]
    if resume is not None:
        args += ["--resume", os.fspath(resume)]
    if replay:
        args.append("--replay")
    if replay_fps is not None:
        args += ["--replay-fps", repr(float(replay_fps))]
    if quiet:
        args.append("--quiet")

    code = _playful.run_program(program, args)
    summary_file = folder / "summary.json"
    summary = json.loads(summary_file.read_text()) if summary_file.exists() else {}
    if code == 0:
        return summary
    if code == 130:
        raise KeyboardInterrupt(summary.get("message", "interrupted"))
    message = summary.get("message", f"{program} exited with status {code}")
    if code == 3:
        raise _diverged(message, summary)
    raise RuntimeError(message)


def _diverged(message: str, summary: dict) -> Diverged:
    """Diverged from a summary's message: "body 'B' diverged at t = T s: ..." or "t = T s: ..."."""
    exc = Diverged(message)
    exc.body = None
    exc.time = summary.get("simulated_s")
    m = re.match(r"body '(.+?)' diverged at t = (\S+) s", message)
    if m:
        exc.body, exc.time = m.group(1), float(m.group(2))
    else:
        m = re.match(r"t = (\S+) s:", message)
        if m:
            exc.time = float(m.group(1))
    exc.summary = summary
    return exc
