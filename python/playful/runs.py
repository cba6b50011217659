"""Run folders and sweep folders read back: the one reader of what the programs and
playful-sweep write (docs/python.md, docs/sweeps.md).

    r = playful.load_run("out/dog")     # summary.json, series.csv[.gz], modes.csv, memory.csv
    s = playful.load_sweep("out/results/dog")   # runs.tsv: the plan, each run's folder, state
    s.find(seed=11, kind="planar")      # the row of one run; s.run(row) its Run or None

Pure Python: numpy (and pandas, when installed) is imported only for the tables of
``series``, ``modes`` and ``memory``, so that playful-sweep can use this module with a bare
python3 and without the compiled module.
"""

from __future__ import annotations

import csv
import gzip
import json
import math
import os
from functools import cached_property
from pathlib import Path
from typing import Any, Optional, Union

PathLike = Union[str, "os.PathLike[str]"]

# a run in one of these states is final and never run again
FINAL = ("ok", "diverged")
# runs.tsv: these columns first, the grid's keys between, these last
RUN_COLUMNS_HEAD = ("id", "setting", "seed")
RUN_COLUMNS_TAIL = ("command", "out")

# the brain parameters' names before and after the rename (brain.homeokinesis.X was
# controller.X, and so on): old run folders carry the old names
RENAMED_PREFIXES = (
    ("brain.homeokinesis.", "controller."),
    ("brain.dep.", "dep."),
    ("brain.sine.", "sine."),
    ("brain.constant.", "constant."),
)


class UsageError(Exception):
    """Bad user input: printed as one line `error: ...`, exit status 2."""


def parameter_names(name: str) -> list[str]:
    """A parameter's name and its other name across the brain rename, the given one first
    (``controller.epsC`` and ``brain.homeokinesis.epsC``)."""
    names = [name]
    for new, old in RENAMED_PREFIXES:
        if name.startswith(new):
            names.append(old + name[len(new):])
        elif name.startswith(old):
            names.append(new + name[len(old):])
    return names


# metrics that summary.json calls by another name now: old name -> new name
RENAMED_METRICS = {"distance_m": "path_length_m", "head_distance_m": "head_path_length_m"}


class Metrics(dict):
    """summary.json's metrics, under today's names: a metric's old name raises a KeyError that
    names the new one (``distance_m: renamed to path_length_m``)."""

    def _check(self, name):
        if name in RENAMED_METRICS and not dict.__contains__(self, name):
            raise KeyError(f"{name}: renamed to {RENAMED_METRICS[name]}")

    def __getitem__(self, name):
        self._check(name)
        return dict.__getitem__(self, name)

    def get(self, name, default=None):
        self._check(name)
        return dict.get(self, name, default)


def current_metrics(metrics: dict) -> Metrics:
    """A run's metrics with the names of older runs (``distance_m``) read as today's."""
    return Metrics((RENAMED_METRICS.get(k, k), v) for k, v in metrics.items())


def read_json(path: PathLike) -> Optional[dict]:
    """A JSON file's object, or None when it is missing, unreadable or not an object."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def read_rows(path: PathLike) -> list[dict]:
    """The rows of a CSV file (gzip-compressed when its name ends in .gz) as dicts of text;
    none when the file is missing."""
    path = Path(path)
    opener = gzip.open if path.suffix == ".gz" else open
    try:
        with opener(path, "rt", newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


def pandas_module(wanted: Optional[bool]):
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


def table(rows, columns: list[str], pandas: Optional[bool]):
    """A 2-D float array as a pandas DataFrame (when pandas is installed and not refused) or a
    numpy structured array with one float64 field per column."""
    import numpy as np

    pd = pandas_module(pandas)
    if pd is not None:
        return pd.DataFrame(rows, columns=columns)
    out = np.empty(rows.shape[0], dtype=[(c, np.float64) for c in columns])
    for i, c in enumerate(columns):
        out[c] = rows[:, i]
    return out


def read_table(path: Path, pandas: Optional[bool]):
    """A CSV file (gzip-compressed or not) as a DataFrame or a numpy structured array: float64
    fields, text where a column is not numeric (modes.csv's label)."""
    pd = pandas_module(pandas)
    if pd is not None:
        return pd.read_csv(path)
    import numpy as np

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
    """The outputs of a run in a folder: ``summary`` (dict); ``series``, ``modes`` and
    ``memory`` as tables (pandas DataFrames when pandas is installed, else numpy structured
    arrays; ``modes`` and ``memory`` are None when the run wrote none), read when first asked
    for; ``windows`` and ``mode_rows``, modes.csv in plain Python."""

    def __init__(self, path: PathLike, pandas: Optional[bool] = None):
        self.path = Path(path)
        self._pandas = pandas
        summary = self.path / "summary.json"
        if not summary.is_file():
            raise FileNotFoundError(f"{self.path}: no summary.json (not a run's folder?)")
        self.summary: dict = json.loads(summary.read_text())
        self.summary["metrics"] = current_metrics(self.summary.get("metrics", {}))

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
    def metrics(self) -> Metrics:
        """summary.json's metrics, older runs' under today's names (``path_length_m``)"""
        return self.summary["metrics"]

    @property
    def parameters(self) -> dict:
        """every parameter's value, typed, as summary.json has them"""
        return self.summary.get("parameters", {})

    def parameter(self, name: str, default: Any = None) -> Any:
        """One parameter's value by its name, the old or the new one of a renamed brain
        parameter (``controller.epsC`` or ``brain.homeokinesis.epsC``), else ``default``."""
        for n in parameter_names(name):
            if n in self.parameters:
                return self.parameters[n]
        return default

    @cached_property
    def series(self):
        """series.csv (or series.csv.gz): a row every --record-interval"""
        for name in ("series.csv", "series.csv.gz"):
            if (self.path / name).is_file():
                return read_table(self.path / name, self._pandas)
        raise FileNotFoundError(f"{self.path}: no series.csv nor series.csv.gz")

    @cached_property
    def modes(self):
        """modes.csv: the behaviour label of every window (None when the run wrote none)"""
        path = self.path / "modes.csv"
        return read_table(path, self._pandas) if path.is_file() else None

    @cached_property
    def memory(self):
        """memory.csv: the behaviour memory's snapshots (None when the run wrote none)"""
        path = self.path / "memory.csv"
        return read_table(path, self._pandas) if path.is_file() else None

    @cached_property
    def mode_rows(self) -> list[dict]:
        """modes.csv's rows as dicts of text, without numpy (none when the run wrote none)"""
        return read_rows(self.path / "modes.csv")

    @cached_property
    def windows(self) -> list[tuple[float, str]]:
        """(start s, label) of every window of modes.csv, without numpy"""
        return [(float(r["start_s"]), r["label"]) for r in self.mode_rows]


def load_run(path: PathLike, pandas: Optional[bool] = None) -> Run:
    """The run whose outputs are in folder ``path`` (see :class:`Run`); ``pandas=False`` gives
    numpy structured arrays even when pandas is installed."""
    return Run(path, pandas)


def read_runs(folder: PathLike) -> tuple[list[str], list[dict]]:
    """The grid keys and the rows (dicts of text) of a sweep folder's runs.tsv; UsageError
    when the folder has none or it is not playful-sweep's."""
    path = os.path.join(folder, "runs.tsv")
    try:
        with open(path, encoding="utf-8", newline="") as f:
            r = csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE)
            rows = list(r)
            fields = r.fieldnames or []
    except FileNotFoundError as e:
        raise UsageError(f"{folder}: no runs.tsv (not a sweep folder; `playful-sweep plan`)") from e
    if fields[:3] != list(RUN_COLUMNS_HEAD) or fields[-2:] != list(RUN_COLUMNS_TAIL):
        raise UsageError(f"{path}: not a runs.tsv of playful-sweep")
    return fields[3:-2], rows


def run_folder(sweep: PathLike, out: str) -> str:
    """A run's folder from the ``out`` of its runs.tsv row: relative to the sweep folder, as
    playful-sweep writes it. An absolute ``out`` (an older runs.tsv) outside the sweep folder
    is read as the same ``runs/<name>`` inside it: the folder was moved or copied since."""
    sweep = os.fspath(sweep)
    if not os.path.isabs(out):
        return os.path.join(sweep, out)
    real = os.path.realpath(sweep)
    if os.path.commonpath([real, os.path.realpath(out)]) == real:
        return out
    return os.path.join(sweep, "runs", os.path.basename(os.path.normpath(out)))


def run_locked(out: PathLike) -> bool:
    """Whether the run in folder `out` is running now (its run.lock is held)."""
    import fcntl

    try:
        fd = os.open(os.path.join(out, "run.lock"), os.O_RDONLY)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        return False
    except BlockingIOError:
        return True
    finally:
        os.close(fd)


def run_state(out: PathLike) -> str:
    """A run's state: ok, diverged (final), running, failed (also interrupted), missing."""
    if run_locked(out):
        return "running"
    summary = read_json(os.path.join(out, "summary.json"))
    if summary is not None:
        status = summary.get("status")
        return status if status in FINAL else "failed"
    if os.path.exists(os.path.join(out, "sweep-run.json")):
        return "failed"
    return "missing"


def grid_matches(row: dict, key: str, text: str) -> bool:
    """Whether a runs.tsv row has grid value `text` for `key`, a grid column by its whole name
    (the old or the new one of a renamed brain parameter) or its last part (``kind`` for
    ``snake.kind``)."""
    keys = parameter_names(key)
    column = next((c for c in row if any(c == k or c.endswith("." + k) for k in keys)), None)
    return column is not None and row[column] == text


class Sweep:
    """A sweep folder: ``grid_keys`` and ``rows`` of its runs.tsv (``id``, ``setting``,
    ``seed``, the grid's values, ``command``, ``out``, all text), each run's folder
    (``folder(row)``, inside the sweep folder, so that a moved sweep is still read), its state
    and its :class:`Run`."""

    def __init__(self, path: PathLike, pandas: Optional[bool] = None):
        self.path = Path(path)
        self._pandas = pandas
        self.grid_keys, self.rows = read_runs(self.path)

    def __repr__(self) -> str:
        return f"playful.Sweep({os.fspath(self.path)!r}, {len(self.rows)} runs)"

    def folder(self, row: dict) -> Path:
        """the folder of a row's run inside this sweep folder (run_folder)"""
        return Path(run_folder(self.path, row["out"]))

    def find(self, seed: int, **grid: str) -> Optional[dict]:
        """The row of the run of this seed and grid values (text as runs.tsv has them; a key
        by its whole name or its last part), or None."""
        return next((row for row in self.rows if row["seed"] == str(seed)
                     and all(grid_matches(row, k, str(v)) for k, v in grid.items())), None)

    def state(self, row: dict) -> str:
        """a row's run state (ok, diverged, running, failed, missing)"""
        return run_state(self.folder(row))

    def run(self, row: Optional[dict]) -> Optional[Run]:
        """A row's Run, or None when there is no row or its run wrote no summary.json yet."""
        if row is None:
            return None
        try:
            return Run(self.folder(row), self._pandas)
        except (OSError, ValueError):
            return None


def load_sweep(path: PathLike, pandas: Optional[bool] = None) -> Sweep:
    """The sweep in folder ``path`` (see :class:`Sweep`); UsageError when it has no
    playful-sweep runs.tsv."""
    return Sweep(path, pandas)
