"""playful: self-organising robots (ODE physics, a homeokinetic brain), from Python.

    import playful
    s = playful.run("dog_barriers", simtime="10m", seed=1, out="out/py",
                    set={"controller.epsC": 0.05})      # the run's summary.json as a dict
    e = playful.Experiment("sphere", seed=2, set={"world.gravity": 9.81})
    e.step(500)                                          # control steps, without the GIL
    e.time, e.sensors, e.motors, e.brain.C, e.inspectables()
    image = e.render(640, 480)                           # numpy uint8 (480, 640, 3)
    r = playful.load_run("out/py")                       # r.summary, r.series, r.modes
    p = playful.load_replay("out/py")                    # with replay=True: p.poses, p.matrix("C")

Every bundled program (``programs()``) is an Experiment name, built by the same library code as
the program of that name: the same seed and settings give bit-identical runs. docs/python.md
has the whole guide.
"""

from __future__ import annotations

import base64
import csv
import gzip
import json
import math
import os
import re
import zlib
from functools import cached_property
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np

from . import _playful
from ._playful import Brain, Diverged

__version__ = _playful.__version__

__all__ = [
    "Brain",
    "Diverged",
    "Experiment",
    "Replay",
    "Run",
    "load_replay",
    "load_run",
    "params",
    "programs",
    "program_info",
    "run",
]

PathLike = Union[str, "os.PathLike[str]"]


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


def _table(rows: np.ndarray, columns: list[str], pandas: Optional[bool]):
    """A 2-D float array as a pandas DataFrame (when pandas is installed and not refused) or a
    numpy structured array with one float64 field per column."""
    pd = _pandas(pandas)
    if pd is not None:
        return pd.DataFrame(rows, columns=columns)
    out = np.empty(rows.shape[0], dtype=[(c, np.float64) for c in columns])
    for i, c in enumerate(columns):
        out[c] = rows[:, i]
    return out


def _pandas(wanted: Optional[bool]):
    """pandas, if wanted (None: if installed); None otherwise."""
    if wanted is False:
        return None
    try:
        import pandas
    except ImportError:
        if wanted:
            raise
        return None
    return pandas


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
        return _table(rows, list(self.columns), pandas)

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


def _read_csv(path: Path, pandas: Optional[bool]):
    """A CSV file (gzip-compressed or not) as a DataFrame or a numpy structured array: float64
    fields, text where a column is not numeric (modes.csv's label)."""
    pd = _pandas(pandas)
    if pd is not None:
        return pd.read_csv(path)
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [r for r in reader if r]
    columns = list(zip(*rows)) if rows else [() for _ in header]
    fields, values = [], []
    for name, column in zip(header, columns):
        try:
            v = np.array([float(x) if x != "" else math.nan for x in column], dtype=np.float64)
        except ValueError:
            v = np.array(column, dtype=str)
        fields.append((name, v.dtype))
        values.append(v)
    out = np.empty(len(rows), dtype=fields)
    for (name, _), v in zip(fields, values):
        out[name] = v
    return out


class Run:
    """The outputs of a run in a folder: ``summary`` (dict), ``series`` and ``modes`` (pandas
    DataFrames when pandas is installed, else numpy structured arrays; ``modes`` is None when
    the run wrote none), read when first asked for."""

    def __init__(self, path: PathLike, pandas: Optional[bool] = None):
        self.path = Path(path)
        self._pandas = pandas
        summary = self.path / "summary.json"
        if not summary.is_file():
            raise FileNotFoundError(f"{self.path}: no summary.json (not a run's folder?)")
        self.summary: dict = json.loads(summary.read_text())

    def __repr__(self) -> str:
        return (
            f"playful.Run({os.fspath(self.path)!r}, program={self.program!r}, "
            f"status={self.status!r}, simulated_s={self.summary.get('simulated_s')})"
        )

    @property
    def program(self) -> str:
        """the program that ran"""
        return self.summary.get("program", "")

    @property
    def status(self) -> str:
        """ok, diverged, interrupted or failed"""
        return self.summary.get("status", "")

    @property
    def metrics(self) -> dict:
        """summary.json's metrics"""
        return self.summary.get("metrics", {})

    @property
    def parameters(self) -> dict:
        """every parameter's value, typed, as summary.json has them"""
        return self.summary.get("parameters", {})

    @cached_property
    def series(self):
        """series.csv (or series.csv.gz): a row every --record-interval"""
        for name in ("series.csv", "series.csv.gz"):
            if (self.path / name).is_file():
                return _read_csv(self.path / name, self._pandas)
        raise FileNotFoundError(f"{self.path}: no series.csv nor series.csv.gz")

    @cached_property
    def modes(self):
        """modes.csv: the behaviour label of every window (None when the run wrote none)"""
        path = self.path / "modes.csv"
        return _read_csv(path, self._pandas) if path.is_file() else None


def load_run(path: PathLike, pandas: Optional[bool] = None) -> Run:
    """The run whose outputs are in folder ``path`` (see :class:`Run`); ``pandas=False`` gives
    numpy structured arrays even when pandas is installed."""
    return Run(path, pandas)


class Replay:
    """A run's replay (``--replay``, docs/viewer.md) read back: ``manifest`` (dict), ``frames``,
    ``fps``, ``columns``, ``values`` (frames x channels, float32, dequantised), ``poses``
    (frames x robot shapes x 7: position in m, then the quaternion w, x, y, z), ``series`` (the
    columns, a DataFrame with pandas, else a numpy structured array), ``matrix(name)`` (frames x
    rows x cols) and ``modes`` (the manifest's windows, ``{"start", "label"}``)."""

    def __init__(self, path: PathLike, pandas: Optional[bool] = None):
        folder = Path(path)
        if not (folder / "manifest.json").is_file() and (folder / "replay").is_dir():
            folder = folder / "replay"
        manifest_file = folder / "manifest.json"
        if not manifest_file.is_file():
            raise FileNotFoundError(f"{folder}: no manifest.json (not a replay?)")
        self.path = folder
        self._pandas = pandas
        self.manifest: dict = json.loads(manifest_file.read_text())
        m = self.manifest
        if m.get("format") != "playful-replay" or m.get("version") != 1:
            raise ValueError(f"{manifest_file}: not a playful replay of format version 1")
        self.frames: int = m["frames"]
        self.fps: float = m["fps"]
        self.columns: list[str] = m["columns"]
        self.modes: list[dict] = m["modes"]
        channels = m["channels"]
        self.values = np.zeros((self.frames, channels), dtype=np.float32)
        for k in range(m["chunks"]):
            first = k * m["chunk_frames"]
            n = min(m["chunk_frames"], self.frames - first)
            self.values[first:first + n] = self._chunk(k, n, channels)
        shapes = len(m["shapes"])
        self.poses = self.values[:, : 7 * shapes].reshape(self.frames, shapes, 7)

    def _chunk(self, index: int, frames: int, channels: int) -> np.ndarray:
        """chunk ``index`` decoded: frames x channels"""
        name = self.path / "chunks" / f"chunk_{index:06d}.js"
        text = name.read_text()
        head = f'playfulReplay.chunk({index},"'
        if not text.startswith(head):
            raise ValueError(f"{name}: not chunk {index} of a replay")
        raw = zlib.decompress(base64.b64decode(text[len(head): text.rindex('"')]))
        magic, n, c = np.frombuffer(raw, "<u4", 3)
        if magic != 0x43524C50 or n != frames or c != channels:
            raise ValueError(f"{name}: its header does not match the manifest")
        lo = np.frombuffer(raw, "<f4", c, 12).astype(np.float64)
        hi = np.frombuffer(raw, "<f4", c, 12 + 4 * c).astype(np.float64)
        levels = np.frombuffer(raw, "<u2", c, 12 + 8 * c).astype(np.float64)
        at = 12 + 10 * c
        low = np.frombuffer(raw, np.uint8, c * n, at).reshape(c, n).astype(np.int64)
        high = np.frombuffer(raw, np.uint8, c * n, at + c * n).reshape(c, n).astype(np.int64)
        # the zigzag-coded differences summed back modulo 2^16, then scaled into each range
        d = low | (high << 8)
        q = np.cumsum((d >> 1) ^ -(d & 1), axis=1) % 65536
        out = (lo[:, None] + (hi - lo)[:, None] * q / levels[:, None]).T
        # the robot shapes after the first were stored relative to it
        shapes = len(self.manifest["shapes"])
        for s in range(1, shapes):
            out[:, 7 * s: 7 * s + 3] += out[:, 0:3]
        return out

    def __repr__(self) -> str:
        return (
            f"playful.Replay({os.fspath(self.path)!r}, program={self.manifest['program']!r}, "
            f"frames={self.frames}, fps={self.fps})"
        )

    @cached_property
    def series(self):
        """the series columns of every frame"""
        at = self.manifest["layout"]["columns"]
        return _table(self.values[:, at: at + len(self.columns)].astype(np.float64),
                      self.columns, self._pandas)

    def matrix(self, name: str) -> np.ndarray:
        """the brain's matrix ``name`` ("C", "A" or "M") in every frame: frames x rows x cols"""
        for k, x in enumerate(self.manifest["matrices"]):
            if x["name"] == name:
                at = self.manifest["layout"]["matrices"][k]
                size = x["rows"] * x["cols"]
                return self.values[:, at: at + size].reshape(self.frames, x["rows"], x["cols"])
        raise KeyError(f"no matrix {name!r} in this replay")


def load_replay(path: PathLike, pandas: Optional[bool] = None) -> Replay:
    """The replay in folder ``path`` (a run's folder or its replay/ folder; see
    :class:`Replay`)."""
    return Replay(path, pandas)
