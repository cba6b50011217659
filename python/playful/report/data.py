"""The report's inputs: the table definitions (scripts/results/tables/*.toml) and the runs they
name, found in the groups' sweep folders (OUT/<group>/, read with playful.runs).

A selection of runs, in a definition, is a table ``{group = "snake", seeds = "11-20", grid =
{kind = "planar"}}`` (a grid key by its whole name or its last part) or a list of them.
"""

from __future__ import annotations

import os
import tomllib
from functools import cached_property
from pathlib import Path

from ..runs import Sweep, UsageError, current_metrics, read_json, read_rows
from ..spec import format_value, parse_seeds


class Entry:
    """One run of a group as the tables name it: ``label`` (the group and its grid values,
    snake_planar), ``name`` (with the seed, snake_planar_s11), its runs.tsv ``row`` and
    folder ``dir`` (None when the group has not planned it), ``summary`` (None when it has
    none), ``mode_rows`` and ``windows`` (modes.csv)."""

    def __init__(self, group: str, seed: int, grid: dict, sweep):
        self.group, self.seed, self.grid = group, seed, grid
        self.label = group + "".join(f"_{v}" for v in grid.values())
        self.name = f"{self.label}_s{seed}"
        self.row = sweep.find(seed, **grid) if sweep is not None else None
        self.dir = sweep.folder(self.row) if self.row is not None else None

    @cached_property
    def summary(self):
        """the run's summary.json (its metrics under today's names), or None"""
        s = None if self.dir is None else read_json(self.dir / "summary.json")
        if s is not None:
            s["metrics"] = current_metrics(s.get("metrics", {}))
        return s

    @cached_property
    def mode_rows(self) -> list[dict]:
        """the rows of the run's modes.csv (none when it has none)"""
        return [] if self.dir is None else read_rows(self.dir / "modes.csv")

    @cached_property
    def windows(self) -> list[tuple[float, str]]:
        """(start s, label) of every window of the run's modes.csv"""
        return [(float(r["start_s"]), r["label"]) for r in self.mode_rows]


class Data:
    """The runs of the groups under OUT: each group's sweep read once, each run's files once."""

    def __init__(self, out: os.PathLike):
        self.out = Path(out)
        self._sweeps: dict = {}
        self._entries: dict = {}

    def sweep(self, group: str):
        """the group's Sweep, or None when it has not run"""
        if group not in self._sweeps:
            try:
                self._sweeps[group] = Sweep(self.out / group)
            except UsageError:
                self._sweeps[group] = None
        return self._sweeps[group]

    def entry(self, group: str, seed: int, grid: dict) -> Entry:
        """one run of a group (shared by every table that names it)"""
        key = (group, seed, tuple(grid.items()))
        if key not in self._entries:
            self._entries[key] = Entry(group, seed, grid, self.sweep(group))
        return self._entries[key]

    def runs(self, selection) -> list[Entry]:
        """the runs of a selection (a table or a list of them), in its order"""
        out = []
        for s in selection if isinstance(selection, list) else [selection]:
            grid = {k: format_value(v) for k, v in s.get("grid", {}).items()}
            out += [self.entry(s["group"], seed, grid) for seed in parse_seeds(s["seeds"])]
        return out


def groups_of(value) -> set[str]:
    """Every group a definition names (its selections' ``group``, however deep)."""
    if isinstance(value, dict):
        found = {value["group"]} if isinstance(value.get("group"), str) else set()
        return found.union(*(groups_of(v) for v in value.values()))
    if isinstance(value, list):
        return set().union(*(groups_of(v) for v in value)) if value else set()
    return set()


def load_definitions(folder: os.PathLike) -> dict[str, dict]:
    """The blocks defined in a folder's *.toml files (each an array ``[[block]]`` of tables
    with ``name`` and ``kind``), by name, in the files' order; UsageError for a bad file."""
    blocks: dict[str, dict] = {}
    paths = sorted(Path(folder).glob("*.toml"))
    if not paths:
        raise UsageError(f"{folder}: no table definitions (*.toml)")
    for path in paths:
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
            raise UsageError(f"{path}: {e}") from e
        for k in data:
            if k != "block":
                raise UsageError(f"{path}: unknown key '{k}' (the file holds [[block]] tables)")
        for b in data.get("block", []):
            name = b.get("name")
            if not isinstance(name, str) or not isinstance(b.get("kind"), str):
                raise UsageError(f"{path}: a block without a name or a kind")
            if name in blocks:
                raise UsageError(f"{path}: block '{name}' is defined twice")
            blocks[name] = dict(b, file=path.name)
    return blocks


def check_selections(value, where: str, specs: os.PathLike) -> None:
    """UsageError unless every selection in a definition names a group with a spec in `specs`
    (scripts/results/<group>.toml), seeds and a grid table."""
    if isinstance(value, list):
        for v in value:
            check_selections(v, where, specs)
        return
    if not isinstance(value, dict):
        return
    if "group" in value:
        group = value["group"]
        if not (Path(specs) / f"{group}.toml").is_file():
            raise UsageError(f"{where}: no group '{group}' (scripts/results/{group}.toml)")
        try:
            parse_seeds(value.get("seeds"))
        except ValueError as e:
            raise UsageError(f"{where}: group '{group}': seeds {e}") from e
        if not isinstance(value.get("grid", {}), dict):
            raise UsageError(f"{where}: group '{group}': grid must be a table")
    for k, v in value.items():
        if k != "grid":
            check_selections(v, where, specs)
