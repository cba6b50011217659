"""docs/results.md's generated blocks: each between a line ``<!-- report: NAME -->`` and a line
``<!-- /report -->``, NAME a block of the definitions (scripts/results/tables/*.toml). The
report rewrites the blocks and keeps the text around them (the claims, the set-ups, the
readings), so the layout is the document's and the numbers are the runs'.
"""

from __future__ import annotations

import datetime
import re
from dataclasses import dataclass, field
from pathlib import Path

from ..runs import UsageError
from . import claims, pairs, pictures, tables
from .data import Data, check_selections, groups_of, load_definitions

BLOCK = re.compile(r"^<!-- report: ([A-Za-z0-9_-]+) -->\n(.*?)^<!-- /report -->$", re.S | re.M)
TABLE_KINDS = {**tables.KINDS, **pairs.KINDS, **claims.KINDS}
PICTURE_KINDS = pictures.KINDS
# blocks that are made anew on every run, with --only too (they keep what was not run)
ALWAYS = ("mode_pictures", "plots", "footer")


@dataclass
class Context:
    """What the picture blocks need: the programs' folder, the document, a scratch folder for
    the re-runs, and the groups run now (``only``; empty: all of them)."""

    bin: Path
    doc: Path
    scratch: Path
    only: set = field(default_factory=set)

    @property
    def partial(self) -> bool:
        """whether only some groups were run now (--only)"""
        return bool(self.only)

    @property
    def modes_dir(self) -> Path:
        """where the mode pictures go"""
        return self.doc.parent / "images" / "modes"

    @property
    def results_dir(self) -> Path:
        """where the plots go"""
        return self.doc.parent / "images" / "results"


def blocks_of(text: str) -> dict[str, str]:
    """The document's blocks by name: their text between the markers."""
    found: dict[str, str] = {}
    for m in BLOCK.finditer(text):
        if m.group(1) in found:
            raise UsageError(f"the document has block '{m.group(1)}' twice")
        found[m.group(1)] = m.group(2)
    return found


def check(definitions: dict, text: str, specs: Path) -> None:
    """UsageError unless the document's blocks and the definitions match one to one, each
    block's kind is known and each selection names a group with a spec in `specs`."""
    names = list(blocks_of(text))
    for name in names:
        if name not in definitions:
            raise UsageError(f"docs: block '{name}' has no definition "
                             "(scripts/results/tables/*.toml)")
    for name, d in definitions.items():
        where = f"scripts/results/tables/{d['file']}: block '{name}'"
        if name not in names:
            raise UsageError(f"{where} is not in the document (<!-- report: {name} -->)")
        if d["kind"] not in {**TABLE_KINDS, **PICTURE_KINDS, "footer": None}:
            raise UsageError(f"{where}: unknown kind '{d['kind']}'")
        check_selections(d, where, specs)


def footer(definitions: dict, made: list[str], ctx: Context, quick: bool,
           date: datetime.date) -> list[str]:
    """The generated footer: when the tables were made, by which command, which of them."""
    command = "scripts/results.sh" + (" --quick" if quick else "")
    if ctx.partial:
        command += " --only " + ",".join(sorted(ctx.only))
    counted = [n for n, d in definitions.items() if d["kind"] in TABLE_KINDS]
    new = [n for n in made if n in counted]
    lines = [f"Generated on {date.isoformat()} by `{command}`."]
    if ctx.partial:
        lines[0] += (f" New: {len(new)} of the {len(counted)} tables "
                     "(those that read only these groups) "
                     "and the mode pictures of their bodies. The others are from earlier runs "
                     "(`git log -p docs/results.md`).")
    if quick:
        lines[0] += (" Every run was 30 times shorter than its spec: the numbers try the script, "
                     "they are not results.")
    return lines


def render(definitions: dict, text: str, data: Data, ctx: Context, quick: bool = False,
           date: datetime.date | None = None) -> tuple[str, list[str]]:
    """The document with its blocks made anew from the runs: every block, or with ``ctx.only``
    the blocks that read only those groups (and the picture blocks, which keep the families
    not run). Returns the text and the names of the blocks made."""
    old = blocks_of(text)
    made, new = [], {}
    if any(definitions[n]["kind"] in PICTURE_KINDS for n in old):
        pictures.prepare(ctx)
    for name in old:
        d = definitions[name]
        if d["kind"] == "footer":
            continue
        if ctx.partial and d["kind"] not in ALWAYS and not groups_of(d) <= ctx.only:
            continue
        if d["kind"] in PICTURE_KINDS:
            lines = PICTURE_KINDS[d["kind"]](data, d, ctx, old[name])
        else:
            lines = TABLE_KINDS[d["kind"]](data, d)
        if lines is None:
            # nothing has run: in a full run the block is emptied, with --only it stays
            if ctx.partial:
                continue
            lines = []
        new[name] = "\n".join(lines).strip("\n")
        made.append(name)
    for name in old:
        if definitions[name]["kind"] == "footer":
            lines = footer(definitions, made, ctx, quick, date or datetime.date.today())
            new[name] = "\n".join(lines)

    def replace(m):
        name = m.group(1)
        body = new[name] if name in new else m.group(2).rstrip("\n")
        return f"<!-- report: {name} -->\n" + (body + "\n" if body else "") + "<!-- /report -->"

    return BLOCK.sub(replace, text), made


def write(out: Path, doc: Path, tables_dir: Path, bin_dir: Path, only=(), quick=False,
          date=None) -> list[str]:
    """Makes the document's blocks anew from the runs under `out` (see render) and writes it;
    returns the names of the blocks made."""
    definitions = load_definitions(tables_dir)
    text = doc.read_text(encoding="utf-8")
    check(definitions, text, tables_dir.parent)
    for g in only:
        if not (tables_dir.parent / f"{g}.toml").is_file():
            raise UsageError(f"--only: no group '{g}' (scripts/results/{g}.toml)")
    ctx = Context(bin=bin_dir, doc=doc, scratch=out / "pictures", only=set(only))
    text, made = render(definitions, text, Data(out), ctx, quick, date)
    doc.write_text(text, encoding="utf-8")
    return made
