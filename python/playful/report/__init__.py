"""The results pipeline's report (docs/results.md): the tables and pictures of the document,
made from the runs of scripts/results.sh's groups by the table definitions in
scripts/results/tables/*.toml.

    python3 -m playful.report check DOC --tables DIR
    python3 -m playful.report write OUT DOC --tables DIR --bin BIN [--only G,...] [--quick]

`check` matches the document's blocks with the definitions (and each group with its spec)
before anything runs; `write` makes the blocks anew from the sweep folders OUT/<group>/
(document.render says which, with --only). Bad input: one line `error: ...`, exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..runs import UsageError
from .data import Data, load_definitions
from .document import Context, check, render, write

__all__ = ["Context", "Data", "check", "load_definitions", "main", "render", "write"]


class _Parser(argparse.ArgumentParser):
    """argparse whose usage errors are one line `error: ...` and exit status 2."""

    def error(self, message):
        raise UsageError(message)


def main(argv=None) -> int:
    """The command line (see the module's text); returns the exit status."""
    p = _Parser(prog="python3 -m playful.report", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    c = sub.add_parser("check", help="match the document's blocks with the definitions")
    c.add_argument("doc", type=Path)
    c.add_argument("--tables", type=Path, required=True)
    w = sub.add_parser("write", help="make the document's blocks anew from the runs")
    w.add_argument("out", type=Path)
    w.add_argument("doc", type=Path)
    w.add_argument("--tables", type=Path, required=True)
    w.add_argument("--bin", type=Path, required=True)
    w.add_argument("--only", default="")
    w.add_argument("--quick", action="store_true")
    try:
        a = p.parse_args(argv)
        if not a.doc.is_file():
            raise UsageError(f"{a.doc}: no such document")
        if a.command == "check":
            check(load_definitions(a.tables), a.doc.read_text(encoding="utf-8"), a.tables.parent)
            return 0
        only = [g for g in a.only.split(",") if g]
        made = write(a.out, a.doc, a.tables, a.bin, only, a.quick)
        print(f"report: {len(made)} blocks made anew in {a.doc}")
        return 0
    except UsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
