#!/usr/bin/env python3
"""The parameter tables of the docs, made from the programs' own --params listing.

A table sits between two markers in a Markdown file:

    <!-- params: PROGRAM PREFIX [also=OTHER_PROGRAM] -->
    | parameter | default | unit | range | meaning |
    ...
    <!-- /params -->

and lists every parameter of PROGRAM whose name starts with PREFIX (PREFIX itself left out of
the name when it ends with a dot), with the default, unit, range and description its bind() line
declares. With also=OTHER_PROGRAM a column gives that program's default where it differs.

    param-tables.py BIN_DIR --check FILE...   fail (exit 1) when a table is not as made
    param-tables.py BIN_DIR --write FILE...   make the tables anew in place
"""

import re
import subprocess
import sys
from pathlib import Path

MARKER = re.compile(r"^<!-- params: (\S+) (\S+)((?: \S+=\S+)*) -->$")
END = "<!-- /params -->"
LINE = re.compile(r"^(\S+) = (.*?)  \((\w+), default (.*?), range (.*?), unit (.*?)\)  (.*)$")

listings = {}


def listing(bin_dir: Path, program: str) -> dict:
    """The parameters of `program` by name: default, unit, range, description, in their order."""
    if program not in listings:
        exe = bin_dir / program
        if not exe.exists():
            sys.exit(f"error: {exe}: no such program (build it first)")
        text = subprocess.run([str(exe), "--params"], capture_output=True, text=True,
                              check=True).stdout
        params = {}
        for line in text.splitlines():
            m = LINE.match(line)
            if m:
                name, _, _, default, rng, unit, what = m.groups()
                params[name] = (default, unit, rng.replace("|", ", "), what)
        listings[program] = params
    return listings[program]


def table(bin_dir: Path, program: str, prefix: str, options: dict) -> list[str]:
    """The table's lines for the parameters of `program` under `prefix`."""
    params = listing(bin_dir, program)
    other = options.get("also")
    others = listing(bin_dir, other) if other else {}
    head = "| parameter | default | unit | range | meaning |"
    rule = "|---|---|---|---|---|"
    if other:
        head = f"| parameter | default | {other} | unit | range | meaning |"
        rule = "|---|---|---|---|---|---|"
    rows = [head, rule]
    for name, (default, unit, rng, what) in params.items():
        if not name.startswith(prefix):
            continue
        shown = name[len(prefix):] if prefix.endswith(".") else name
        cells = [f"`{shown}`", default]
        if other:
            theirs = others.get(name, ("",))[0]
            cells.append(theirs if theirs != default else "")
        cells += [unit, rng, what.replace("|", "\\|")]
        rows.append("| " + " | ".join(cells) + " |")
    if len(rows) == 2:
        sys.exit(f"error: {program} has no parameter under '{prefix}'")
    return rows


def remade(bin_dir: Path, path: Path) -> tuple[str, int]:
    """The file's text with every table made anew, and the number of tables."""
    lines = path.read_text().split("\n")
    out, count, i = [], 0, 0
    while i < len(lines):
        m = MARKER.match(lines[i])
        out.append(lines[i])
        i += 1
        if not m:
            continue
        program, prefix, rest = m.groups()
        options = dict(o.split("=", 1) for o in rest.split())
        end = next((j for j in range(i, len(lines)) if lines[j] == END), None)
        if end is None:
            sys.exit(f"error: {path}:{i}: '<!-- params: ... -->' without '{END}'")
        out += table(bin_dir, program, prefix, options)
        out.append(END)
        i = end + 1
        count += 1
    return "\n".join(out), count


def main(argv: list[str]) -> int:
    if len(argv) < 4 or argv[2] not in ("--check", "--write"):
        print(__doc__.strip().split("\n\n")[-1], file=sys.stderr)
        return 2
    bin_dir, mode, files = Path(argv[1]), argv[2], [Path(f) for f in argv[3:]]
    stale, total = [], 0
    for path in files:
        text, count = remade(bin_dir, path)
        total += count
        if text != path.read_text():
            if mode == "--write":
                path.write_text(text)
            else:
                stale.append(str(path))
    if stale:
        print(f"FAIL: the parameter tables of {', '.join(stale)} differ from --params "
              f"(scripts/param-tables.py BIN_DIR --write FILE... makes them anew)")
        return 1
    print(f"param-tables: {total} tables in {len(files)} files "
          f"{'made anew' if mode == '--write' else 'as --params lists them'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
