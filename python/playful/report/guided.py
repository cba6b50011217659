"""The plots of docs/guided.md, drawn with gnuplot from the held-out runs of scripts/results.sh's
groups (OUT/<group>/): a plot whose groups have not run is left as it was.

    python3 -m playful.report.guided OUT IMAGES     (scripts/guided-pictures.sh)
"""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from ..runs import read_rows
from .data import Data

SEEDS = range(11, 21)


def _dir(data, group, seed, **grid):
    """the folder of one run (None when its group has not planned it)"""
    return data.entry(group, seed, {k: str(v) for k, v in grid.items()}).dir


def _summary(data, group, seed, **grid):
    """the summary.json of one run, or None"""
    return data.entry(group, seed, {k: str(v) for k, v in grid.items()}).summary


def _series(folder, columns):
    """the named columns (and t) of a run's series.csv, as lists of floats"""
    rows = read_rows(Path(folder) / "series.csv")
    return {c: [float(r[c]) for r in rows] for c in ["t"] + columns}


def _gnuplot(images, name, title, script):
    """runs a gnuplot script whose output is images/<name>, under a title"""
    script = (f"set terminal pngcairo size 900,420 noenhanced font ',10'\n"
              f"set output '{os.path.join(images, name)}'\nset title '{title}'\n" + script)
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    print("wrote", os.path.join("docs/images/guided", name))


def sphere_speed(data, images, tmp):
    """The sphere's mean speed per held-out seed, unrewarded and rewarded for speed, in the
    walled square (5 minutes) and on the open floor (30 minutes)."""
    pairs = [("sphere", "sphere_speed"), ("sphere_open", "sphere_open_speed")]
    table = []
    for seed in SEEDS:
        line = [seed]
        for base, rewarded in pairs:
            for g in (base, rewarded):
                s = _summary(data, g, seed)
                line.append(s["metrics"]["mean_speed_mps"] if s else math.nan)
        table.append(line)
    if not all(not math.isnan(v) for line in table for v in line[1:]):
        return
    path = os.path.join(tmp, "speed.dat")
    with open(path, "w") as f:
        for line in table:
            f.write(" ".join(str(v) for v in line) + "\n")
    _gnuplot(images, "sphere_speed.png",
             "sphere rewarded for speed (reward.kind=speed), held-out seeds 11-20", f"""\
set xlabel 'seed'; set ylabel 'mean speed (m/s)'; set xrange [10.5:20.5]; set yrange [0:*]
set key outside bottom center horizontal; set grid ytics
plot '{path}' using 1:2 with linespoints pt 6 lc rgb '#888888' title 'walled square, unrewarded', \\
     '{path}' using 1:3 with linespoints pt 7 lc rgb '#444444' title 'walled square, rewarded', \\
     '{path}' using 1:4 with linespoints pt 6 lc rgb '#6699cc' title 'open floor, unrewarded', \\
     '{path}' using 1:5 with linespoints pt 7 lc rgb '#1f4e9c' title 'open floor, rewarded'
""")


def _speeds(d, every=200):
    """ground speed over windows of `every` rows (10 s at 0.05 s a row): (t min, m/s) lists"""
    t, v = [], []
    for i in range(0, len(d["t"]) - every, every):
        dist = sum(math.hypot(d["body_x"][j + 1] - d["body_x"][j],
                              d["body_y"][j + 1] - d["body_y"][j]) for j in range(i, i + every))
        t.append(d["t"][i + every // 2] / 60)
        v.append(dist / (d["t"][i + every] - d["t"][i]))
    return t, v


def sphere_speed_time(data, images, tmp):
    """One seed's ground speed and learning factor over the 30 minutes on the open floor."""
    if not (_summary(data, "sphere_open", 11) and _summary(data, "sphere_open_speed", 11)):
        return
    path = os.path.join(tmp, "speed_time.dat")
    a = _series(_dir(data, "sphere_open", 11), ["body_x", "body_y"])
    b = _series(_dir(data, "sphere_open_speed", 11), ["body_x", "body_y", "learning_factor"])
    ta, va = _speeds(a)
    tb, vb = _speeds(b)
    fb = [sum(b["learning_factor"][i:i + 200]) / 200 for i in range(0, len(b["t"]) - 200, 200)]
    with open(path, "w") as f:
        for i in range(min(len(ta), len(tb), len(fb))):
            f.write(f"{ta[i]} {va[i]} {vb[i]} {fb[i]}\n")
    _gnuplot(images, "sphere_speed_time.png",
             "sphere on the open floor, seed 11: speed (10 s means) and the learning factor f",
             f"""\
set xlabel 'simulated time (min)'; set ylabel 'ground speed (m/s)'; set y2label 'f'
set y2range [0:2]; set y2tics; set ytics nomirror; set key top left; set grid ytics
plot '{path}' using 1:2 with lines lw 1.5 lc rgb '#6699cc' title 'unrewarded', \\
     '{path}' using 1:3 with lines lw 1.5 lc rgb '#1f4e9c' title 'rewarded for speed', \\
     '{path}' using 1:4 axes x1y2 with lines lc rgb '#cc6633' title 'f of the rewarded run (right)'
""")


def _share(entry, label):
    """a run's share of `label` windows (nan for none)"""
    w = [lab for _, lab in entry.windows]
    return w.count(label) / len(w) if w else math.nan


def sphere_pirouette(data, images, tmp):
    """The sphere without its spin friction on the open floor: each held-out seed's share of
    `pirouette` windows over the hour, unrewarded, rewarded with `pirouette` and (when its
    group has run) with the original's `spin`; then the `pirouette`-rewarded seed with the most
    of them over time (its ground speed, its spin about the vertical less its roll, which is
    r + 1 at scale 1, and the learning factor f)."""
    held = range(11, 51)
    found = [(seed, data.entry("sphere_open_pirouette", seed, {"kind": "none"}),
              data.entry("sphere_open_pirouette", seed, {"kind": "pirouette"})) for seed in held]
    spun = [data.entry("sphere_open_spin_hour", seed, {}) for seed in held]
    spun = spun if all(e.summary for e in spun) else None
    if not all(a.summary and b.summary for _, a, b in found):
        return
    path = os.path.join(tmp, "pirouette.dat")
    shares = [(seed, _share(a, "pirouette"), _share(b, "pirouette")) for seed, a, b in found]
    with open(path, "w") as f:
        for i, (seed, a, b) in enumerate(shares):
            c = 100 * _share(spun[i], "pirouette") if spun else math.nan
            f.write(f"{seed} {100 * a} {100 * b} {c}\n")
    spin_bars = (f", \\\n     '{path}' using ($1+0.25):4 with impulses lw 3 lc rgb '#cc6633' "
                 "title 'rewarded with the original spin (reward.kind=spin)'") if spun else ""
    _gnuplot(images, "sphere_pirouette.png",
             "sphere without spin friction on the open floor, held-out seeds 11-50, 60 min: "
             "pirouette windows", f"""\
set xlabel 'seed'; set ylabel 'pirouette windows (%)'; set xrange [10.5:50.5]
set yrange [0:*]; set xtics 11,3,50
set key top right; set grid ytics
plot '{path}' using ($1-0.25):2 with impulses lw 3 lc rgb '#999999' title 'unrewarded', \\
     '{path}' using 1:3 with impulses lw 3 lc rgb '#1f4e9c' \\
       title 'rewarded with pirouette (reward.kind=pirouette)'{spin_bars}
""")
    # the rewarded seed with the most pirouette windows, from the shares just read
    best = max(range(len(found)), key=lambda i: shares[i][2])
    seed, d = found[best][0], found[best][2].dir
    b = _series(d, ["body_x", "body_y", "reward", "learning_factor"])
    every = 200
    path = os.path.join(tmp, "pirouette_time.dat")
    with open(path, "w") as f:
        for i in range(0, len(b["t"]) - every, every):
            dist = math.hypot(b["body_x"][i + every] - b["body_x"][i],
                              b["body_y"][i + every] - b["body_y"][i])
            v = dist / (b["t"][i + every] - b["t"][i])
            spin = sum(b["reward"][i:i + every]) / every + 1
            fm = sum(b["learning_factor"][i:i + every]) / every
            f.write(f"{b['t'][i + every // 2] / 60} {v} {spin} {fm}\n")
    _gnuplot(images, "sphere_pirouette_time.png",
             f"seed {seed}, rewarded with pirouette: net speed, spin about the vertical less the "
             "roll, and f (10 s means)", f"""\
set xlabel 'simulated time (min)'; set ylabel 'm/s, rad/s'; set y2label 'f'
set y2range [0:2]; set y2tics; set ytics nomirror; set key outside bottom center horizontal
set grid ytics
plot '{path}' using 1:2 with lines lw 1.5 lc rgb '#6699cc' title 'net speed over 10 s (m/s)', \\
     '{path}' using 1:3 with lines lw 1.5 lc rgb '#1f4e9c' title '|w_z| - |w_xy| (rad/s)', \\
     '{path}' using 1:4 axes x1y2 with lines lc rgb '#cc6633' title 'f (right)'
""")


def snake_lag(data, images, tmp):
    """The planar snake's phase lag between neighbouring joints, window by window (modes.csv),
    under the opposite coupling's two shifts and untaught, all ten held-out seeds."""
    sets = [(("guide_snake_opposite", {"shift": "1"}), "opposite coupling, shift +1", "#b2182b", 7),
            (("guide_snake_opposite", {"shift": "-1"}), "opposite coupling, shift -1", "#1f4e9c",
             7),
            (("guide_snake", {"coupling": "none", "shift": "1"}), "untaught", "#999999", 6)]
    found = [[data.entry(g, seed, grid) for seed in SEEDS] for (g, grid), _, _, _ in sets]
    if not all(e.summary for es in found for e in es):
        return
    parts = []
    for k, ((_, name, colour, pt), es) in enumerate(zip(sets, found)):
        path = os.path.join(tmp, f"lag{k}.dat")
        with open(path, "w") as f:
            for e in es:
                for w in e.mode_rows:
                    if w.get("lag_rad") not in (None, "", "nan"):
                        f.write(f"{float(w['start_s']) / 60} {float(w['lag_rad'])}\n")
        parts.append(f"'{path}' using 1:2 with points pt {pt} ps 0.4 lc rgb '{colour}' "
                     f"title '{name}'")
    _gnuplot(images, "snake_lag.png",
             "planar snake, held-out seeds 11-20: the lag between neighbouring joints in each 5 s "
             "window", f"""\
set xlabel 'simulated time (min)'
set ylabel 'lag (rad; > 0: the wave runs from the tail to the head)'
set yrange [-3.3:3.3]; set xrange [0:15]; set key outside bottom center horizontal; set grid ytics
plot {", ".join(parts)}
""")


def dog_outward(data, images, tmp):
    """The dog's barrier crossings per held-out seed: no reward, rewarded for moving outward,
    and with the behaviour memory."""
    groups = [("dog", "no reward", "#888888", 6), ("dog_outward", "outward", "#cc6633", 7),
              ("dog_outward_memory", "outward + memory", "#1f4e9c", 5)]
    points = []
    for k, (g, _, _, _) in enumerate(groups):
        for seed in range(11, 31):
            s = _summary(data, g, seed)
            if not s:
                continue
            for b, t in enumerate(s["metrics"].get("barrier_crossed_s", [])):
                if t is not None:
                    points.append((k, b, seed, t / 60))
    if {k for k, _, _, _ in points} != {0, 1, 2}:
        return
    path = os.path.join(tmp, "dog.dat")
    with open(path, "w") as f:
        for k, b, seed, t in points:
            # barrier b's three groups side by side, the seeds spread a little
            f.write(f"{b + (k - 1) * 0.25 + (seed - 20.5) * 0.006} {t} {k}\n")
    plots = ", ".join(f"'{path}' using 1:($3=={k} ? $2 : 1/0) with points pt {pt} lc rgb '{c}' "
                      f"title '{name}'" for k, (_, name, c, pt) in enumerate(groups))
    _gnuplot(images, "dog_outward.png",
             "dog in the barrier arena, held-out seeds 11-30: when each barrier was crossed", f"""\
set xlabel 'barrier'; set ylabel 'crossed after (min)'; set xtics ('1' 0, '2' 1, '3' 2)
set xrange [-0.5:2.5]; set logscale y; set yrange [2:130]; set key top left; set grid ytics
plot {plots}
""")


PLOTS = (sphere_speed, sphere_speed_time, sphere_pirouette, snake_lag, dog_outward)


def draw(out, images):
    """Draws every plot whose groups have run under `out` into the folder `images`."""
    data = Data(out)
    os.makedirs(images, exist_ok=True)
    tmp = tempfile.mkdtemp()
    try:
        for plot in PLOTS:
            plot(data, str(images), tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main(argv=None) -> int:
    """``OUT IMAGES``: draws the plots; exit status 2 for bad input or without gnuplot."""
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print("error: usage: python3 -m playful.report.guided OUT IMAGES", file=sys.stderr)
        return 2
    if shutil.which("gnuplot") is None:
        print("error: gnuplot is not installed (scripts/install-deps.sh installs it)",
              file=sys.stderr)
        return 2
    draw(argv[0], argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
