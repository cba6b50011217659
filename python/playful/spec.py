"""A playful-sweep spec (docs/sweeps.md, "The spec") read and checked: the program, its
settings (the grid's combinations) and seeds, and each run's command line.

    spec = Spec("scripts/results/dog.toml", program_dirs=["build/bin"])
    spec.settings(), spec.seeds, spec.command(spec.settings()[0], 11, "out/x")

A bad spec raises SpecError, a UsageError whose text is `SPEC:LINE: what is wrong`.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
import re
import subprocess
import tomllib

from .runs import UsageError

TOP_KEYS = ("program", "simtime", "seeds", "args", "checkpoint_every", "max_runs", "set", "grid")
# options the sweep sets itself on every run's command line
OWN_OPTIONS = ("--seed", "--out", "--simtime", "--resume", "--checkpoint-every", "--params",
               "--help")
# a run in one of these states is final and never run again
SEED_MAX = 2**64 - 1
DEFAULT_CHECKPOINT = "10m"
# the most runs a spec may expand to, unless it sets max_runs
DEFAULT_MAX_RUNS = 100000


class SpecError(UsageError):
    """A bad sweep spec, at a line of its file."""

    def __init__(self, path, line, message):
        super().__init__(f"{path}:{line}: {message}")



def _unquote(key):
    """A TOML key as written (bare, "basic" or 'literal', dotted) as its dotted name."""
    parts = re.findall(r'"((?:[^"\\]|\\.)*)"|\'([^\']*)\'|([A-Za-z0-9_-]+)', key)
    return ".".join(a or b or c for a, b, c in parts)


def key_line(text, table, key):
    """The 1-based line where `key` (dotted, as flattened) is set in `[table]` (None: the top
    level), or of the table's header when the key is not found there, else 1."""
    current = None
    header = 1
    key_re = re.compile(r'^\s*((?:"(?:[^"\\]|\\.)*"|\'[^\']*\'|[A-Za-z0-9_-]+)'
                        r'(?:\s*\.\s*(?:"(?:[^"\\]|\\.)*"|\'[^\']*\'|[A-Za-z0-9_-]+))*)\s*=')
    for number, line in enumerate(text.splitlines(), 1):
        head = re.match(r"^\s*\[([^\[\]]+)\]", line)
        if head:
            current = _unquote(head.group(1))
            if current == table:
                header = number
            continue
        m = key_re.match(line)
        if not m:
            continue
        name = _unquote(m.group(1))
        if table is None and current is None and name == key:
            return number
        if table is not None and current is not None:
            if current == table and name == key:
                return number
            if current.startswith(table + ".") and current[len(table) + 1:] + "." + name == key:
                return number
    return header


def _flatten_table(table, prefix=""):
    """A nested TOML table as one level of dotted keys, in file order."""
    out = {}
    for k, v in table.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(_flatten_table(v, name + "."))
        else:
            out[name] = v
    return out


def format_value(value):
    """A TOML value as the program's --set takes it: true/false, numbers as written, lists
    comma-separated."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError("is not a finite number")
        return repr(value)
    if isinstance(value, str):
        if not value or any(c in value for c in "\t\n\r"):
            raise ValueError("is empty or holds a tab or a line break")
        return value
    if isinstance(value, list):
        if not value or any(isinstance(v, (list, dict)) for v in value):
            raise ValueError("must be a non-empty list of numbers, booleans or strings")
        return ",".join(format_value(v) for v in value)
    raise ValueError(f"has a type ({type(value).__name__}) that --set does not take")


def parse_seeds(value):
    """The seeds of a spec's `seeds`: "A-B" (a range, not expanded), "N", or a list of
    integers; in order, unique."""
    if isinstance(value, str):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", value)
        if not m:
            raise ValueError(f"'{value}' is not a range A-B, a number or a list of numbers")
        # more digits than 2^64-1 has: past the largest seed (and past int()'s digit limit)
        if any(g is not None and len(g.lstrip("0")) > 20 for g in m.groups()):
            raise ValueError(f"'{value}' goes past the largest seed 2^64-1")
        first = int(m.group(1))
        last = int(m.group(2)) if m.group(2) is not None else first
        if last < first:
            raise ValueError(f"'{value}' is an empty range: {last} < {first}")
        if last > SEED_MAX:
            raise ValueError(f"'{value}' goes past the largest seed 2^64-1")
        return range(first, last + 1)
    if isinstance(value, int) and not isinstance(value, bool):
        value = [value]
    if isinstance(value, list):
        if not value:
            raise ValueError("is an empty list")
        for s in value:
            if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= SEED_MAX:
                raise ValueError(f"has {s!r}, not a seed (an integer 0 .. 2^64-1)")
        if len(set(value)) != len(value):
            raise ValueError("names a seed twice")
        return list(value)
    raise ValueError("must be a range \"A-B\", a number or a list of numbers")


def seed_count(seeds):
    """The number of seeds parse_seeds gave, counted without expanding a range (len() of a
    range longer than sys.maxsize fails)."""
    return seeds.stop - seeds.start if isinstance(seeds, range) else len(seeds)


def search_path(first=()):
    """Where programs are looked up: the folders `first` (playful-sweep's own, where it is
    installed or built with them), then PATH."""
    return list(first) + [d for d in os.environ.get("PATH", "").split(os.pathsep) if d]


def find_program(name, dirs):
    """The absolute path of an experiment program by its name (looked up in `dirs` unless it
    holds a slash), or None."""
    if "/" in name:
        return os.path.abspath(name) if os.access(name, os.X_OK) else None
    for d in dirs:
        path = os.path.join(d, name)
        if os.path.isfile(path) and os.access(path, os.X_OK):
            return os.path.abspath(path)
    return None


class Spec:
    """A checked sweep spec: the program, its settings (the grid's combinations) and seeds.
    The program is looked up in `program_dirs` (a list of folders; None: PATH)."""

    def __init__(self, path, program_dirs=None):
        self.path = path
        self.program_dirs = search_path() if program_dirs is None else list(program_dirs)
        try:
            with open(path, "rb") as f:
                raw = f.read()
        except OSError as e:
            raise UsageError(f"{path}: cannot read the spec ({e.strerror})") from e
        try:
            self.text = raw.decode("utf-8")
            data = tomllib.loads(self.text)
        except UnicodeDecodeError as e:
            raise SpecError(path, 1, "not UTF-8 text") from e
        except tomllib.TOMLDecodeError as e:
            msg = str(e)
            m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
            if m:
                line = int(m.group(1))
                msg = msg[: m.start()].rstrip() + f" (column {m.group(2)})"
            else:
                line = max(1, self.text.count("\n") + (0 if self.text.endswith("\n") else 1))
                msg = re.sub(r"\s*\(at end of document\)", " at the end of the file", msg)
            raise SpecError(path, line, msg) from e
        self._check(data)

    def _error(self, table, key, message):
        """A SpecError at the line of `key` in `table`."""
        return SpecError(self.path, key_line(self.text, table, key), message)

    def _check(self, data):
        """Fills the members from the parsed TOML, or raises SpecError."""
        for k in data:
            if k not in TOP_KEYS:
                raise self._error(None, k, f"unknown key '{k}' (known: {', '.join(TOP_KEYS)})")
        for k in ("program", "simtime", "seeds"):
            if k not in data:
                raise SpecError(self.path, 1, f"missing '{k}'")

        program = data["program"]
        if not isinstance(program, str) or not program:
            raise self._error(None, "program", "'program' must be a program's name")
        self.program = program
        self.program_path = find_program(program, self.program_dirs)
        if self.program_path is None:
            raise self._error(None, "program", f"unknown program '{program}' (not beside "
                              "playful-sweep nor on PATH)")

        simtime = data["simtime"]
        if isinstance(simtime, bool) or not isinstance(simtime, (str, int, float)):
            raise self._error(None, "simtime", "'simtime' must be a duration such as \"2h\"")
        self.simtime = str(simtime)

        try:
            seeds = parse_seeds(data["seeds"])
        except ValueError as e:
            raise self._error(None, "seeds", f"seeds {e}") from e

        max_runs = data.get("max_runs", DEFAULT_MAX_RUNS)
        if isinstance(max_runs, bool) or not isinstance(max_runs, int) or max_runs < 1:
            raise self._error(None, "max_runs", f"max_runs {max_runs!r} is not a positive integer")
        self.max_runs = max_runs

        args = data.get("args", [])
        if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
            raise self._error(None, "args", "'args' must be a list of strings")
        for a in args:
            name = a.split("=", 1)[0]
            if name in OWN_OPTIONS:
                raise self._error(None, "args", f"args: {name} is set by the sweep itself")
            if "\t" in a or "\n" in a:
                raise self._error(None, "args", "args: an argument holds a tab or a line break")
        self.args = list(args)

        every = data.get("checkpoint_every", DEFAULT_CHECKPOINT)
        if every is False:
            self.checkpoint_every = None
        elif isinstance(every, bool) or not isinstance(every, (str, int, float)) or every == "":
            raise self._error(None, "checkpoint_every",
                              "'checkpoint_every' must be a duration such as \"10m\", or false")
        else:
            self.checkpoint_every = str(every)

        for table in ("set", "grid"):
            if table in data and not isinstance(data[table], dict):
                raise self._error(None, table, f"'{table}' must be a table ([{table}])")
        self.set = _flatten_table(data.get("set", {}))
        self.grid = _flatten_table(data.get("grid", {}))
        self.set_text = {}
        for k, v in self.set.items():
            try:
                self.set_text[k] = format_value(v)
            except ValueError as e:
                raise self._error("set", k, f"set: '{k}' {e}") from e
        self.grid_text = {}
        for k, values in self.grid.items():
            if k in self.set:
                raise self._error("grid", k, f"grid: '{k}' is in [set] too")
            if not isinstance(values, list) or not values:
                raise self._error("grid", k, f"grid: '{k}' must be a non-empty list of values")
            try:
                texts = [format_value(v) for v in values]
            except ValueError as e:
                raise self._error("grid", k, f"grid: a value of '{k}' {e}") from e
            if len(set(texts)) != len(texts):
                raise self._error("grid", k, f"grid: '{k}' lists a value twice")
            self.grid_text[k] = texts
        for k in list(self.set) + list(self.grid):
            if not re.fullmatch(r"[A-Za-z0-9_.]+", k):
                raise self._error("set" if k in self.set else "grid", k,
                                  f"'{k}' is not a parameter name")

        # the number of runs, counted before any list of them is made
        n_seeds = seed_count(seeds)
        n_settings = math.prod(len(v) for v in self.grid_text.values())
        if n_seeds * n_settings > max_runs:
            limit = f"more than max_runs = {max_runs} (a spec key: set it higher to run them)"
            if n_seeds > max_runs:
                text = (f"'{data['seeds']}'" if isinstance(data["seeds"], str)
                        else f"(a list of {n_seeds})")
                raise self._error(None, "seeds", f"seeds {text} are {n_seeds} runs, {limit}")
            raise self._error("grid", "", f"grid: {n_settings} settings x {n_seeds} seeds are "
                              f"{n_settings * n_seeds} runs, {limit}")
        self.seeds = list(seeds)

    def settings(self):
        """Every combination of the grid's values, as {key: text}, in the file's order."""
        keys = list(self.grid_text)
        return [dict(zip(keys, combo)) for combo in itertools.product(*self.grid_text.values())]

    def setting_id(self, setting):
        """A short stable id of a setting: a hash of everything its runs' results depend on
        (program, simtime, args, [set] and the setting's grid values; not the seeds nor the
        checkpoint interval)."""
        key = json.dumps({"program": self.program, "simtime": self.simtime, "args": self.args,
                          "set": self.set_text, "grid": setting}, sort_keys=True)
        return hashlib.sha1(key.encode()).hexdigest()[:8]

    def command(self, setting, seed, out):
        """The argument vector of one run."""
        cmd = [self.program_path, "--quiet", "--simtime", self.simtime, "--seed", str(seed),
               "--out", out]
        if self.checkpoint_every is not None:
            cmd += ["--checkpoint-every", self.checkpoint_every]
        for k, v in list(self.set_text.items()) + list(setting.items()):
            cmd += ["--set", f"{k}={v}"]
        return cmd + self.args

    def validate_with_program(self):
        """Asks the program (`--params`) to check every setting's parameters and args, so that
        a bad key or value is reported at its line before anything starts."""
        for setting in self.settings():
            cmd = self.command(setting, self.seeds[0], os.devnull)
            # drop --out (--params writes nothing) and ask for the listing
            i = cmd.index("--out")
            del cmd[i:i + 2]
            try:
                p = subprocess.run(cmd + ["--params"], stdout=subprocess.DEVNULL,
                                   stderr=subprocess.PIPE, text=True, timeout=60)
            except OSError as e:
                raise self._error(None, "program", f"cannot start '{self.program}': {e}") from e
            if p.returncode == 0:
                continue
            lines = [ln for ln in p.stderr.strip().splitlines() if ln.strip()]
            msg = lines[-1] if lines else f"exit status {p.returncode}"
            msg = msg[len("error: "):] if msg.startswith("error: ") else msg
            table, key = None, "args"
            for k in sorted(list(setting) + list(self.set), key=len, reverse=True):
                if re.search(r"(?<![\w.])" + re.escape(k) + r"(?![\w.])", msg):
                    table, key = ("grid" if k in setting else "set"), k
                    break
            else:
                if "--simtime" in msg:
                    key = "simtime"
                elif "--checkpoint-every" in msg:
                    key = "checkpoint_every"
            where = "" if not setting else " (setting " + ", ".join(
                f"{k}={v}" for k, v in setting.items()) + ")"
            raise self._error(table, key, f"{self.program}: {msg}{where}")
