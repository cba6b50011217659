"""The pictures of docs/results.md: a frame of every mode from a real run (re-run to that
moment), the hexapod's steps under either brain (frames tiled by ffmpeg), and the plots the
runs drew themselves (copied). A function per kind, given the runs' data, the block's
definition and the Context (the programs' folder, the document's images, what was run now);
each returns the block's markdown lines. prepare() makes (and, when every group runs,
empties) the picture folders before any of them.
"""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
from pathlib import Path

# options the sweep sets on every run, which a picture sets itself
SWEEP_OPTIONS = ("--simtime", "--seed", "--out", "--checkpoint-every")


def picture_args(run):
    """A run's program and its own options, from its command line in runs.tsv, without the
    options the sweep sets (and --quiet)."""
    cmd = shlex.split(run.row["command"])
    extra, i = [], 1
    while i < len(cmd):
        if cmd[i] in SWEEP_OPTIONS:
            i += 2
            continue
        if cmd[i] != "--quiet":
            extra.append(cmd[i])
        i += 1
    return os.path.basename(cmd[0]), extra


def camera(view):
    """the --set options of a family's camera ([distance, height]; none: the program's)"""
    if not view:
        return []
    return ["--set", f"camera.distance={view[0]}", "--set", f"camera.height={view[1]}"]


def _quiet(cmd):
    """runs a command without its output; whether it succeeded"""
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0


def _longest(windows, label):
    """(length, first index) of the longest stretch of windows under `label`"""
    best, best_at, run, at = 0, None, 0, None
    for i, (_, lab) in enumerate(windows):
        run, at = (run + 1, at) if lab == label else (0, None)
        if run == 1:
            at = i
        if run > best:
            best, best_at = run, at
    return best, best_at


def _family_line(ctx, family, runs):
    """The pictures of one family: for each of its labels, the first run that shows it, drawn
    in the middle of its longest stretch of that label; their markdown on one line."""
    name, body, view = family["family"], family["body"], camera(family.get("camera"))
    shown, labels = [], []
    for r in runs:
        if r.summary and "modes" in r.summary["metrics"]:
            labels = [lab for lab in r.summary["metrics"]["modes"]["fractions"]
                      if lab != "irregular"]
            break
    for label in labels:
        for r in runs:
            w = r.windows
            best, at = _longest(w, label)
            if not best or r.row is None:
                continue
            mid = (w[at][0] + w[at + best - 1][0]) / 2 + 2.5
            prog, extra = picture_args(r)
            seed = r.row["seed"]
            pic = ctx.scratch / f"{name}_{label}"
            shutil.rmtree(pic, ignore_errors=True)
            cmd = [str(ctx.bin / prog), "--quiet", "--simtime", f"{mid + 0.5:.2f}s", "--seed", seed,
                   "--out", str(pic), "--frames", "--fps", f"{1 / mid:.9g}", "--size", "400x300",
                   "--no-plots"] + extra + view
            if not _quiet(cmd):
                break
            frame = pic / "frames" / "frame_000001.png"
            if frame.exists():
                safe = label.replace("+", "p").replace("-", "m")
                shutil.copyfile(frame, ctx.modes_dir / f"{name}_{safe}.png")
                shown.append(f"![{body} `{label}`: {r.label}, seed {seed}, {mid / 60:.1f} min]"
                             f"(images/modes/{name}_{safe}.png)")
            break
    return " ".join(shown)


def prepare(ctx):
    """Makes the picture folders; unless only some groups run now, empties them: the pictures
    of the last generation go."""
    for folder in (ctx.modes_dir, ctx.results_dir):
        folder.mkdir(parents=True, exist_ok=True)
        if not ctx.partial:
            for p in folder.glob("*.png"):
                p.unlink()


def mode_pictures(data, d, ctx, old):
    """The mode pictures, a line per family (``[[block.families]]``: family, body, runs,
    camera). With --only, a family none of whose groups ran keeps its line from `old` (the
    block as the document has it); otherwise its old pictures go and it is drawn anew."""
    lines = [f"### {d['title']}", "",
             "Each picture is from the first held-out seed that shows the mode. It is drawn in "
             "the middle of the seed's longest stretch of windows under that label. A mode no "
             "seed shows has no picture."]
    for family in d["families"]:
        runs = data.runs(family["runs"])
        name = family["family"]
        if ctx.partial and not any(r.group in ctx.only for r in runs):
            kept = " ".join(x for x in old.splitlines() if f"(images/modes/{name}_" in x)
            lines += ["", kept]
            continue
        for p in ctx.modes_dir.glob(f"{name}_*.png") if ctx.partial else []:
            p.unlink()
        lines += ["", _family_line(ctx, family, runs)]
    return lines


def steps(data, d, ctx, old):
    """The hexapod's steps (``[[block.rows]]``: brain, runs of one run): the run's seed run to
    ``at`` s with a checkpoint there, resumed for half a second at 16 frames a second, eight
    frames tiled 4 x 2 by ffmpeg."""
    lines = [f"### {d['title']}", "", d["caption"]]
    shown = []
    at = d["at"]
    for row in d["rows"]:
        (r,) = data.runs(row["runs"])
        if r.row is None or not shutil.which("ffmpeg"):
            continue
        prog, extra = picture_args(r)
        common = ([str(ctx.bin / prog), "--quiet", "--seed", str(r.seed), "--no-plots",
                   "--size", "400x300"] + extra + camera(d.get("camera")))
        pic = ctx.scratch / f"{r.group}_steps"
        shutil.rmtree(pic, ignore_errors=True)
        dst = ctx.modes_dir / f"{r.group}_steps.png"
        # run to `at` with a checkpoint there, resume for half a second with frames, tile them
        ok = (_quiet(common + ["--simtime", f"{at}s", "--checkpoint-every", f"{at}s",
                               "--out", f"{pic}/a"])
              and _quiet(common + ["--simtime", f"{at + 0.5}s", "--resume",
                                   f"{pic}/a/checkpoint.json", "--frames", "--fps", "16",
                                   "--out", f"{pic}/b"])
              and subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-i",
                                  f"{pic}/b/frames/frame_%06d.png", "-vf", "tile=4x2",
                                  "-frames:v", "1", str(dst)]).returncode == 0)
        if ok:
            shown.append(f"![hexapod, {row['brain']}, seed {r.seed}, {at / 60:.0f} min: eight "
                         f"frames 1/16 s apart](images/modes/{r.group}_steps.png)")
    lines += ["", "\n\n".join(shown)]
    return lines


def plots(data, d, ctx, old):
    """The plots (``[[block.plots]]``: runs of one run, png, caption) copied into
    images/results/, and the survival curves of ``survival`` (``sweep``: a group's, drawn by
    collect). With
    --only the old pictures stay and the new join them."""
    images = ctx.results_dir
    lines = [f"### {d['title']}"]
    survival = d.get("survival")
    if survival and (data.out / survival["sweep"] / "survival.png").exists():
        name = f"{survival['sweep']}_survival.png"
        shutil.copyfile(data.out / survival["sweep"] / "survival.png", images / name)
        lines += ["", f"![{survival['caption']}](images/results/{name})"]
    for p in d["plots"]:
        (r,) = data.runs(p["runs"])
        src = None if r.dir is None else Path(r.dir) / p["png"]
        if src is None or not src.exists():
            continue
        name = f"{r.name}_{p['png']}"
        shutil.copyfile(src, images / name)
        lines += ["", f"![{p['caption']}](images/results/{name})"]
    if ctx.partial:
        new = [x for x in lines if x.startswith("![")]
        kept = [x for x in old.splitlines() if x.startswith("![")]
        lines = [lines[0]] + [y for x in kept + [x for x in new if x not in kept] for y in ("", x)]
    return lines


KINDS = {"mode_pictures": mode_pictures, "steps": steps, "plots": plots}
