#!/usr/bin/env python3
"""The house's layers as built: every include of the library's sources (include/, src/, robots/)
names a layer at or below its own, control and render include no ODE, physics includes no GL,
and no source of the library has a dynamic_cast (capabilities are looked up through
control::capability). Prints the arrows between layers with their counts, and checks them
against the list in docs/architecture.md (the block after "Its list of arrows").

    layers.py SOURCE_DIR [--print]
"""

import re
import sys
from collections import Counter
from pathlib import Path

# the layers from the bottom up; a layer may include itself and the layers it lists
ALLOWED = {
    "shared": set(),
    "base": {"shared"},
    "control": {"shared", "base"},
    "physics": {"shared", "base"},
    "render": {"shared", "base"},
    "bodies": {"shared", "physics"},
    "core": {"shared", "base", "control", "physics"},
    "analysis": {"shared", "base", "control", "physics", "core"},
    "output": {"shared", "base", "control", "physics", "render", "core", "analysis"},
    "app": {"shared", "base", "control", "physics", "render", "core", "analysis", "output"},
    "programs": {"shared", "base", "control", "physics", "render", "bodies", "core", "analysis",
                 "output", "app"},
}
SHARED = {"math.hpp", "scene.hpp", "params.hpp", "errors.hpp"}
SIM = ("core", "analysis", "output", "app")


def layer_of(rel: str) -> str:
    """The layer of a file, by its path below the source root."""
    parts = rel.split("/")
    if parts[0] == "include" and parts[1] == "playful":
        if len(parts) == 3:
            return "shared" if parts[2] in SHARED else "umbrella"
        if parts[2] == "sim":
            return parts[3]
        return parts[2]
    if parts[0] == "src":
        return parts[2] if parts[1] == "sim" else parts[1]
    if parts[0] == "robots":
        if len(parts) == 3 and parts[2] in (parts[1] + ".hpp", parts[1] + ".cpp"):
            return "bodies"
        return "programs"
    raise ValueError(rel)


def target_layer(include: str, here: str) -> str:
    """The layer an include names: a public header playful/..., an internal one base/... or
    sim/..., or one beside the including file."""
    parts = include.split("/")
    if parts[0] == "playful":
        if parts[1] == "robots":
            return "robots:" + "/".join(parts[2:])
        return layer_of("include/" + include)
    if parts[0] == "base":
        return "base"
    if parts[0] == "sim" and parts[1] in SIM:
        return parts[1]
    return here


def main(argv):
    root = Path(argv[1])
    show = "--print" in argv
    files = [p for d in ("include", "src", "robots") for p in (root / d).rglob("*")
             if p.suffix in (".hpp", ".cpp")]
    arrows, errors = Counter(), []
    include = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', re.M)
    for path in sorted(files):
        rel = path.relative_to(root).as_posix()
        here = layer_of(rel)
        text = path.read_text()
        if here == "umbrella":
            continue
        if "dynamic_cast" in re.sub(r"//.*", "", text) and rel != "include/playful/control/capabilities.hpp":
            errors.append(f"{rel}: dynamic_cast (look a capability up with control::capability)")
        for name in include.findall(text):
            if name.startswith("ode/") and here in ("control", "render", "shared", "core",
                                                    "analysis", "output", "app"):
                errors.append(f"{rel}: includes ODE ({name}) in layer {here}")
            if (name.startswith("GL/") or "osmesa" in name.lower() or name.startswith("EGL/")) \
                    and here != "render":
                errors.append(f"{rel}: includes GL ({name}) in layer {here}")
            if not (name.startswith(("playful/", "base/", "sim/")) or name.endswith(".hpp")):
                continue
            there = target_layer(name, here)
            if there.startswith("robots:"):
                robot_rel = "robots/" + there.split(":", 1)[1]
                there = layer_of(robot_rel)
            if there == here:
                continue
            arrows[(here, there)] += 1
            if there not in ALLOWED.get(here, set()):
                errors.append(f"{rel}: layer {here} includes {name} of layer {there}")
    if show or errors:
        for (a, b), n in sorted(arrows.items()):
            print(f"{a} -> {b}: {n}")
    # the arrows as docs/architecture.md lists them: "layer -> a, b, c" lines in a code block
    doc = (root / "docs" / "architecture.md").read_text()
    block = doc.split("Its list of arrows", 1)[1].split("```", 2)[1]
    listed = {(a.strip(), b.strip()) for line in block.strip().splitlines()
              for a, rest in [line.split("->")] for b in rest.split(",")}
    built = set(arrows)
    for a, b in sorted(built - listed):
        errors.append(f"docs/architecture.md lacks the arrow {a} -> {b}")
    for a, b in sorted(listed - built):
        errors.append(f"docs/architecture.md lists {a} -> {b}, which no include makes")
    for e in errors:
        print("FAIL:", e)
    if errors:
        return 1
    print(f"layers: {len(files)} sources, {sum(arrows.values())} includes across "
          f"{len(arrows)} arrows, none upward")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
