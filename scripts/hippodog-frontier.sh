#!/usr/bin/env bash
# The hippodog's falls against its activity over the bodies tried on the tuning seeds (issue 17):
# runs the tuning specs scripts/results/tuning/hippodog_*.toml and hippodog_dog.toml into
# out/tuning/<spec>/ (a run already done is not run again; all of them take about an hour on 2
# cores), then plots each setting's median fallen fraction against its median activity while
# standing into docs/images/hippodog_frontier.png and prints the settings that meet the fall goal.
#   scripts/hippodog-frontier.sh [--jobs N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs)
      jobs=${2:?--jobs needs a number}
      shift 2
      ;;
    *)
      echo "error: unknown argument '$1' (known: --jobs N)" >&2
      exit 2
      ;;
  esac
done
command -v gnuplot >/dev/null || {
  echo "error: gnuplot is not installed (scripts/install-deps.sh installs it)" >&2
  exit 2
}
sweep=$root/build/bin/playful-sweep
[ -x "$sweep" ] || {
  echo "error: $sweep is missing (scripts/build.sh builds it)" >&2
  exit 2
}

# the sweeps, one folder per spec
specs=()
for spec in "$root"/scripts/results/tuning/hippodog_*.toml; do
  specs+=("$(basename "$spec" .toml)")
done
for name in "${specs[@]}"; do
  "$sweep" run "$root/scripts/results/tuning/$name.toml" --out "$root/out/tuning/$name" \
    --jobs "$jobs" | tail -n 1
done

mkdir -p "$root/docs/images"
python3 - "$root" "${specs[@]}" <<'PY'
import csv, json, os, statistics, subprocess, sys, tempfile

root, names = sys.argv[1], sys.argv[2:]

def settings(name):
    # {setting id: (label, class of its legs, [metrics of its runs])} of one sweep; the label
    # names its grid values
    path = os.path.join(root, "out", "tuning", name)
    with open(os.path.join(path, "runs.tsv"), newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
    fixed = {"id", "setting", "seed", "command", "out"}
    found = {}
    for r in rows:
        grid = ", ".join(f"{k.split('.')[-1]}={float(v):.3g}"
                         for k, v in r.items() if k not in fixed)
        with open(os.path.join(path, "runs", r["id"], "summary.json")) as f:
            metrics = json.load(f)["metrics"]
        # the legs' lengths, from the run's own command (a grid's or a spec's fixed --set)
        sets = dict(a.split("=", 1) for a in r["command"].split() if "=" in a)
        front = float(sets.get("dog.front_leg_length", 0.3))
        hind = float(sets.get("dog.hind_leg_length", 0.27))
        cls = ("legs of the chosen body (0.3, 0.27 m)" if (front, hind) == (0.3, 0.27)
               else "shorter legs" if front <= 0.3 and hind <= 0.27 else "longer legs")
        label, _, runs = found.setdefault(r["setting"], (f"{name} {grid}".strip(), cls, []))
        runs.append(metrics)
    return found

points, dog = [], None
for name in names:
    for label, cls, runs in settings(name).values():
        fallen = [100 * m["fallen_fraction"] for m in runs]
        standing = statistics.median(m["mean_activity_standing"] for m in runs)
        if name == "hippodog_dog":
            dog = standing
            continue
        longest = [m["longest_fall_s"] for m in runs]
        recovery = [m["median_recovery_s"] for m in runs if m.get("median_recovery_s") is not None]
        goal = (sum(f < 30 for f in fallen) >= 8 and sum(t < 300 for t in longest) >= 8
                and statistics.median(recovery or [0]) < 60)
        points.append((cls, standing, statistics.median(fallen), label, goal))

# the fall goal on the tuning seeds, whatever the activity
for cls, standing, fallen, label, goal in sorted(points, key=lambda p: p[2]):
    if goal:
        print(f"meets the fall goal: {label}: fallen {fallen:.0f} %, "
              f"activity standing {standing:.2f}")

tmp = tempfile.mkdtemp()
classes = sorted({p[0] for p in points})
for i, cls in enumerate(classes):
    with open(os.path.join(tmp, f"c{i}.dat"), "w") as f:
        for p in points:
            if p[0] == cls:
                f.write(f"{p[1]:.4f} {p[2]:.2f}\n")
plots = [f"'{tmp}/c{i}.dat' using 1:2 with points pt {5 + 2 * i} ps 1.3 title '{cls}'"
         for i, cls in enumerate(classes)]
script = f"""set terminal pngcairo size 900,520 noenhanced font ',10'
set output '{root}/docs/images/hippodog_frontier.png'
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
print("wrote docs/images/hippodog_frontier.png")
PY
