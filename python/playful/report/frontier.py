"""The hippodog's falls against its activity over the bodies tried on the tuning seeds (issue 17;
docs/results.md, "The hippodog's tuning"): each setting's median fallen fraction against its
median activity while standing, drawn by gnuplot, and the settings that meet the fall goal.

    python3 -m playful.report.frontier TUNING PNG NAME...    (scripts/hippodog-frontier.sh)

TUNING holds the tuning sweeps TUNING/<NAME>/; hippodog_dog, the dog, is marked, not plotted.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile

from ..runs import Sweep, UsageError, read_json

# the legs of the chosen body (front, hind; m)
CHOSEN_LEGS = (0.3, 0.27)


def settings(folder, name):
    """{setting id: (label, class of its legs, [metrics of its runs])} of one sweep; the label
    names its grid values, the class comes from the legs of the run's own --set."""
    sweep = Sweep(os.path.join(folder, name))
    found = {}
    for r in sweep.rows:
        grid = ", ".join(f"{k.split('.')[-1]}={float(r[k]):.3g}" for k in sweep.grid_keys)
        summary = read_json(sweep.folder(r) / "summary.json")
        if summary is None:
            raise UsageError(f"{sweep.folder(r)}: no summary.json (run the sweep first)")
        sets = dict(a.split("=", 1) for a in r["command"].split() if "=" in a)
        legs = (float(sets.get("dog.front_leg_length", CHOSEN_LEGS[0])),
                float(sets.get("dog.hind_leg_length", CHOSEN_LEGS[1])))
        cls = ("legs of the chosen body (0.3, 0.27 m)" if legs == CHOSEN_LEGS
               else "shorter legs" if legs[0] <= CHOSEN_LEGS[0] and legs[1] <= CHOSEN_LEGS[1]
               else "longer legs")
        _, _, runs = found.setdefault(r["setting"], (f"{name} {grid}".strip(), cls, []))
        runs.append(summary["metrics"])
    return found


def points(folder, names):
    """([(class, activity standing, fallen %, label, meets the goal)], the dog's activity
    standing or None) over the sweeps `names`. The fall goal: fallen under 30 % and the longest
    fall under 5 minutes in 8 of the 10 seeds, the median recovery under a minute."""
    out, dog = [], None
    for name in names:
        for label, cls, runs in settings(folder, name).values():
            fallen = [100 * m["fallen_fraction"] for m in runs]
            standing = statistics.median(m["mean_activity_standing"] for m in runs)
            if name == "hippodog_dog":
                dog = standing
                continue
            longest = [m["longest_fall_s"] for m in runs]
            recovery = [m["median_recovery_s"] for m in runs
                        if m.get("median_recovery_s") is not None]
            goal = (sum(f < 30 for f in fallen) >= 8 and sum(t < 300 for t in longest) >= 8
                    and statistics.median(recovery or [0]) < 60)
            out.append((cls, standing, statistics.median(fallen), label, goal))
    return out, dog


def draw(found, dog, png):
    """Draws the points into `png` with gnuplot, the dog's activity marked."""
    tmp = tempfile.mkdtemp()
    classes = sorted({p[0] for p in found})
    for i, cls in enumerate(classes):
        with open(os.path.join(tmp, f"c{i}.dat"), "w") as f:
            for p in found:
                if p[0] == cls:
                    f.write(f"{p[1]:.4f} {p[2]:.2f}\n")
    plots = [f"'{tmp}/c{i}.dat' using 1:2 with points pt {5 + 2 * i} ps 1.3 title '{cls}'"
             for i, cls in enumerate(classes)]
    script = f"""set terminal pngcairo size 900,520 noenhanced font ',10'
set output '{png}'
set title 'hippodog, tuning seeds 1-10, 1 h: each point a setting (median of its 10 runs)'
set xlabel 'mean activity while standing (not fallen)'
set ylabel 'fallen (% of the hour)'
set grid
set key top left
set yrange [0:100]
"""
    if dog is not None:
        script += (f"set arrow from first {dog}, graph 0 to first {dog}, graph 1 nohead dt 3 "
                   "lc rgb '#0000aa'\n"
                   f"set label 'the dog ({dog:.2f})' at first {dog}, graph 0.95 offset 0.5,0 "
                   "tc rgb '#0000aa'\n")
    plots.append("30 with lines dt 2 lc rgb '#aa0000' title 'goal: fallen under 30 %'")
    script += "plot " + ", ".join(plots) + "\n"
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def main(argv=None) -> int:
    """``TUNING PNG NAME...``: prints the settings that meet the fall goal and draws the
    picture; exit status 2 for bad input."""
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 3:
        print("error: usage: python3 -m playful.report.frontier TUNING PNG NAME...",
              file=sys.stderr)
        return 2
    folder, png, names = argv[0], argv[1], argv[2:]
    try:
        found, dog = points(folder, names)
    except UsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    # the fall goal on the tuning seeds, whatever the activity
    for cls, standing, fallen, label, goal in sorted(found, key=lambda p: p[2]):
        if goal:
            print(f"meets the fall goal: {label}: fallen {fallen:.0f} %, "
                  f"activity standing {standing:.2f}")
    draw(found, dog, png)
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
