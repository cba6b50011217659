#!/usr/bin/env bash
# The plots of docs/guided.md, drawn with gnuplot from the held-out runs that scripts/results.sh
# made (OUT/<group>/runs.tsv and the runs' series.csv and summary.json) into
# docs/images/guided/. A plot whose groups have not run is left as it was.
#   scripts/guided-pictures.sh [OUT]   (OUT: out/results by default)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/out/results}
command -v gnuplot >/dev/null || {
  echo "error: gnuplot is not installed (scripts/install-deps.sh installs it)" >&2
  exit 2
}
mkdir -p "$root/docs/images/guided"
python3 - "$out" "$root/docs/images/guided" <<'PY'
import csv, json, math, os, subprocess, sys, tempfile

out, images = sys.argv[1], sys.argv[2]

def rows(group):
    # the rows of OUT/<group>/runs.tsv (none when the group has not run)
    try:
        with open(os.path.join(out, group, "runs.tsv"), newline="") as f:
            return list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
    except OSError:
        return []

def run_dir(group, seed, **grid):
    # the folder of one run, found by its seed and grid values (a key by its last part)
    for r in rows(group):
        if r["seed"] != str(seed):
            continue
        if all(any(k == c or c.endswith("." + k) for c in r if r[c] == str(v)) for k, v in grid.items()):
            return os.path.join(out, group, "runs", r["id"])
    return None

def summary(d):
    try:
        return json.load(open(os.path.join(d, "summary.json")))
    except (OSError, TypeError, ValueError):
        return None

def series(d, columns, start=0.0, end=math.inf):
    # the named columns of a run's series.csv between two times, as lists
    with open(os.path.join(d, "series.csv"), newline="") as f:
        reader = csv.DictReader(f)
        data = {c: [] for c in ["t"] + columns}
        for row in reader:
            t = float(row["t"])
            if start <= t <= end:
                for c in data:
                    data[c].append(float(row[c]))
    return data

def gnuplot(script, name):
    # runs a gnuplot script whose output is images/<name>
    script = f"set terminal pngcairo size 900,420 noenhanced font ',10'\nset output '{os.path.join(images, name)}'\n" + script
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    print("wrote", os.path.join("docs/images/guided", name))

tmp = tempfile.mkdtemp()
seeds = range(11, 21)

# the sphere's mean speed per held-out seed, unrewarded and rewarded for speed, in the walled
# square (5 minutes) and on the open floor (30 minutes)
pairs = [("sphere", "sphere_speed", "walled square, 5 min"), ("sphere_open", "sphere_open_speed", "open floor, 30 min")]
table = []
for seed in seeds:
    line = [seed]
    for base, rewarded, _ in pairs:
        for g in (base, rewarded):
            s = summary(run_dir(g, seed))
            line.append(s["metrics"]["mean_speed_mps"] if s else math.nan)
    table.append(line)
if all(not math.isnan(v) for line in table for v in line[1:]):
    path = os.path.join(tmp, "speed.dat")
    with open(path, "w") as f:
        for line in table:
            f.write(" ".join(str(v) for v in line) + "\n")
    gnuplot(f"""set title 'sphere rewarded for speed (reward.kind=speed), held-out seeds 11-20'
set xlabel 'seed'; set ylabel 'mean speed (m/s)'; set xrange [10.5:20.5]; set yrange [0:*]
set key outside bottom center horizontal; set grid ytics
plot '{path}' using 1:2 with linespoints pt 6 lc rgb '#888888' title 'walled square, unrewarded', \\
     '{path}' using 1:3 with linespoints pt 7 lc rgb '#444444' title 'walled square, rewarded', \\
     '{path}' using 1:4 with linespoints pt 6 lc rgb '#6699cc' title 'open floor, unrewarded', \\
     '{path}' using 1:5 with linespoints pt 7 lc rgb '#1f4e9c' title 'open floor, rewarded'
""", "sphere_speed.png")

# one seed's ground speed and learning factor over the 30 minutes on the open floor
plain, rewarded = run_dir("sphere_open", 11), run_dir("sphere_open_speed", 11)
if summary(plain) and summary(rewarded):
    path = os.path.join(tmp, "speed_time.dat")
    a = series(plain, ["body_x", "body_y"])
    b = series(rewarded, ["body_x", "body_y", "learning_factor"])
    def speeds(d, every=200):
        # ground speed over windows of `every` rows (10 s at 0.05 s a row)
        t, v = [], []
        for i in range(0, len(d["t"]) - every, every):
            dist = sum(math.hypot(d["body_x"][j + 1] - d["body_x"][j], d["body_y"][j + 1] - d["body_y"][j])
                       for j in range(i, i + every))
            t.append(d["t"][i + every // 2] / 60)
            v.append(dist / (d["t"][i + every] - d["t"][i]))
        return t, v
    ta, va = speeds(a)
    tb, vb = speeds(b)
    fb = [sum(b["learning_factor"][i:i + 200]) / 200 for i in range(0, len(b["t"]) - 200, 200)]
    with open(path, "w") as f:
        for i in range(min(len(ta), len(tb), len(fb))):
            f.write(f"{ta[i]} {va[i]} {vb[i]} {fb[i]}\n")
    gnuplot(f"""set title 'sphere on the open floor, seed 11: speed (10 s means) and the learning factor f'
set xlabel 'simulated time (min)'; set ylabel 'ground speed (m/s)'; set y2label 'f'
set y2range [0:2]; set y2tics; set ytics nomirror; set key top left; set grid ytics
plot '{path}' using 1:2 with lines lw 1.5 lc rgb '#6699cc' title 'unrewarded', \\
     '{path}' using 1:3 with lines lw 1.5 lc rgb '#1f4e9c' title 'rewarded for speed', \\
     '{path}' using 1:4 axes x1y2 with lines lc rgb '#cc6633' title 'f of the rewarded run (right)'
""", "sphere_speed_time.png")

# the sphere without its spin friction rewarded with `pirouette` on the open floor: each held-out
# seed's share of `pirouette` windows over the hour, unrewarded, rewarded with `pirouette` and (when
# its group has run) with the original's `spin`; then the `pirouette`-rewarded seed with the most
# of them over time (its ground speed, its spin about the vertical less its
# roll, which is r + 1 at scale 1, and the learning factor f)
def label_share(d, label):
    with open(os.path.join(d, "modes.csv"), newline="") as f:
        w = [row["label"] for row in csv.DictReader(f)]
    return w.count(label) / len(w) if w else math.nan
held = range(11, 51)
found = [(seed, run_dir("sphere_open_pirouette", seed, kind="none"), run_dir("sphere_open_pirouette", seed, kind="pirouette"))
         for seed in held]
spun = [run_dir("sphere_open_spin_hour", seed) for seed in held]
spun = spun if all(summary(d) for d in spun) else None
if all(summary(a) and summary(b) for _, a, b in found):
    path = os.path.join(tmp, "pirouette.dat")
    shares = [(seed, label_share(a, "pirouette"), label_share(b, "pirouette")) for seed, a, b in found]
    with open(path, "w") as f:
        for i, (seed, a, b) in enumerate(shares):
            c = 100 * label_share(spun[i], "pirouette") if spun else math.nan
            f.write(f"{seed} {100 * a} {100 * b} {c}\n")
    spin_bars = (f", \\\n     '{path}' using ($1+0.25):4 with impulses lw 3 lc rgb '#cc6633' "
                 "title 'rewarded with the original spin (reward.kind=spin)'") if spun else ""
    gnuplot(f"""set title 'sphere without spin friction on the open floor, held-out seeds 11-50, 60 min: pirouette windows'
set xlabel 'seed'; set ylabel 'pirouette windows (%)'; set xrange [10.5:50.5]; set yrange [0:*]; set xtics 11,3,50
set key top right; set grid ytics
plot '{path}' using ($1-0.25):2 with impulses lw 3 lc rgb '#999999' title 'unrewarded', \\
     '{path}' using 1:3 with impulses lw 3 lc rgb '#1f4e9c' title 'rewarded with pirouette (reward.kind=pirouette)'{spin_bars}
""", "sphere_pirouette.png")
    # the rewarded seed with the most pirouette windows, from the shares just read
    best = max(range(len(found)), key=lambda i: shares[i][2])
    seed, d = found[best][0], found[best][2]
    b = series(d, ["body_x", "body_y", "reward", "learning_factor"])
    every = 200
    path = os.path.join(tmp, "pirouette_time.dat")
    with open(path, "w") as f:
        for i in range(0, len(b["t"]) - every, every):
            dist = math.hypot(b["body_x"][i + every] - b["body_x"][i], b["body_y"][i + every] - b["body_y"][i])
            v = dist / (b["t"][i + every] - b["t"][i])
            spin = sum(b["reward"][i:i + every]) / every + 1
            fm = sum(b["learning_factor"][i:i + every]) / every
            f.write(f"{b['t'][i + every // 2] / 60} {v} {spin} {fm}\n")
    gnuplot(f"""set title 'seed {seed}, rewarded with pirouette: net speed, spin about the vertical less the roll, and f (10 s means)'
set xlabel 'simulated time (min)'; set ylabel 'm/s, rad/s'; set y2label 'f'
set y2range [0:2]; set y2tics; set ytics nomirror; set key outside bottom center horizontal; set grid ytics
plot '{path}' using 1:2 with lines lw 1.5 lc rgb '#6699cc' title 'net speed over 10 s (m/s)', \\
     '{path}' using 1:3 with lines lw 1.5 lc rgb '#1f4e9c' title '|w_z| - |w_xy| (rad/s)', \\
     '{path}' using 1:4 axes x1y2 with lines lc rgb '#cc6633' title 'f (right)'
""", "sphere_pirouette_time.png")

# the planar snake's phase lag between neighbouring joints, window by window (modes.csv), under
# the opposite coupling's two shifts and untaught, all ten held-out seeds
def lags(d):
    with open(os.path.join(d, "modes.csv"), newline="") as f:
        return [(float(w["start_s"]) / 60, float(w["lag_rad"])) for w in csv.DictReader(f)
                if w.get("lag_rad") not in (None, "", "nan")]
sets = [(("guide_snake_opposite", {"shift": 1}), "opposite coupling, shift +1", "#b2182b", 7),
        (("guide_snake_opposite", {"shift": -1}), "opposite coupling, shift -1", "#1f4e9c", 7),
        (("guide_snake", {"coupling": "none", "shift": 1}), "untaught", "#999999", 6)]
found = [[run_dir(g, seed, **grid) for seed in seeds] for (g, grid), _, _, _ in sets]
if all(summary(d) for ds in found for d in ds):
    parts = []
    for k, ((_, name, colour, pt), ds) in enumerate(zip(sets, found)):
        path = os.path.join(tmp, f"lag{k}.dat")
        with open(path, "w") as f:
            for d in ds:
                for t, lag in lags(d):
                    f.write(f"{t} {lag}\n")
        parts.append(f"'{path}' using 1:2 with points pt {pt} ps 0.4 lc rgb '{colour}' title '{name}'")
    gnuplot(f"""set title 'planar snake, held-out seeds 11-20: the lag between neighbouring joints in each 5 s window'
set xlabel 'simulated time (min)'; set ylabel 'lag (rad; > 0: the wave runs from the tail to the head)'
set yrange [-3.3:3.3]; set xrange [0:15]; set key outside bottom center horizontal; set grid ytics
plot {", ".join(parts)}
""", "snake_lag.png")

# the dog's barrier crossings per held-out seed: no reward, rewarded for moving outward, and
# with the behaviour memory
groups = [("dog", "no reward", "#888888", 6), ("dog_outward", "outward", "#cc6633", 7),
          ("dog_outward_memory", "outward + memory", "#1f4e9c", 5)]
lines_ = []
for k, (g, _, _, _) in enumerate(groups):
    for seed in range(11, 31):
        s = summary(run_dir(g, seed))
        if not s:
            continue
        for b, t in enumerate(s["metrics"].get("barrier_crossed_s", [])):
            if t is not None:
                lines_.append((k, b, seed, t / 60))
if {k for k, _, _, _ in lines_} == {0, 1, 2}:
    path = os.path.join(tmp, "dog.dat")
    with open(path, "w") as f:
        for k, b, seed, t in lines_:
            # barrier b's three groups side by side, the seeds spread a little
            f.write(f"{b + (k - 1) * 0.25 + (seed - 20.5) * 0.006} {t} {k}\n")
    plots = ", ".join(f"'{path}' using 1:($3=={k} ? $2 : 1/0) with points pt {pt} lc rgb '{c}' title '{name}'"
                      for k, (_, name, c, pt) in enumerate(groups))
    gnuplot(f"""set title 'dog in the barrier arena, held-out seeds 11-30: when each barrier was crossed'
set xlabel 'barrier'; set ylabel 'crossed after (min)'; set xtics ('1' 0, '2' 1, '3' 2)
set xrange [-0.5:2.5]; set logscale y; set yrange [2:130]; set key top left; set grid ytics
plot {plots}
""", "dog_outward.png")
PY
