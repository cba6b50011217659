#!/usr/bin/env bash
# Runs the paper's experiments over several seeds, two at a time, and writes the tables and a
# few plots into docs/results.md (between its "results:begin" and "results:end" markers; the
# text around them is kept) and docs/images/results/.
#   scripts/results.sh [--quick] [--jobs N]
# BIN (default build/bin) holds the programs, OUT (default out/results) gets every run's
# outputs. --quick runs each experiment for 1/30 of its time, to try the script.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$root/build/bin}
out=${OUT:-$root/out/results}
jobs=2 scale=1
while [ $# -gt 0 ]; do
  case $1 in
    --quick) scale=30 ;;
    --jobs) jobs=$2; shift ;;
    *) echo "usage: $0 [--quick] [--jobs N]" >&2; exit 2 ;;
  esac
  shift
done
# the tables are made by a short python3 script: install it if it is missing
command -v python3 >/dev/null || {
  as_root=(); [ "$(id -u)" -ne 0 ] && as_root=(sudo)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends python3
}
for p in dog_barriers hippodog snake sphere wheeled stamper long_snake; do
  [ -x "$bin/$p" ] || { echo "error: $bin/$p not built (set BIN)" >&2; exit 2; }
done
mkdir -p "$out"

# the runs: name, program, simulated seconds, seed, extra arguments. Every figure of the tables
# comes from held-out seeds (11-30 for the dog, 11-20 for the others), on which no setting was
# chosen; the tuning seeds (1-10), on which dog.damping_factor and the rest were chosen, are run
# and tabled apart.
runs=()
# the long runs record a row every simulated second or half second, which keeps their series
# small (a 2-hour dog run at the default 0.05 s writes 175 MB); the plots do not depend on it
for s in $(seq 11 30); do runs+=("dog_s$s dog_barriers 7200 $s --record-interval 1"); done
for s in $(seq 1 10); do runs+=("dog_tuning_s$s dog_barriers 7200 $s --record-interval 1"); done
# the same dog with the exact stepper (the behaviour does not hang on QuickStep), and with 8
# plain QuickStep sweeps, 10 % cheaper, whose third barrier takes longer (docs/performance.md)
for s in $(seq 11 20); do runs+=("dog_exact_s$s dog_barriers 7200 $s --record-interval 1 --set world.stepper=step"); done
for s in $(seq 11 20); do
  runs+=("dog_q8_s$s dog_barriers 7200 $s --record-interval 1 --set world.quick_iterations=8 --set world.quick_relaxation=1")
done
# the dog with velocity servos (joint motors) at QuickStep 30, the earlier setting, for comparison
for s in 11 12 13; do
  runs+=("dog_velocity_s$s dog_barriers 7200 $s --record-interval 1 --set dog.servo_mode=velocity --set dog.damping_factor=1 --set world.quick_iterations=30")
done
for s in $(seq 11 20); do runs+=("hippodog_s$s hippodog 3600 $s --record-interval 0.5"); done
for s in $(seq 1 5); do runs+=("hippodog_tuning_s$s hippodog 3600 $s --record-interval 0.5"); done
# the hippodog under full gravity, for comparison
for s in 11 12 13; do runs+=("hippodog_g981_s$s hippodog 3600 $s --record-interval 0.5 --set world.gravity=9.81"); done
# the dog with its support box's lower face raised to the trunk centre, for comparison
for s in 11 12; do runs+=("dog_box0_s$s dog_barriers 7200 $s --record-interval 1 --set dog.support_bottom=0"); done
for k in planar servo3d flatfoot hurling; do
  for s in $(seq 11 20); do runs+=("snake_${k}_s$s snake 300 $s --set snake.kind=$k"); done
done
for s in $(seq 11 20); do runs+=("sphere_s$s sphere 300 $s" "wheeled_s$s wheeled 300 $s"); done
# the 25-servo snake (docs/bodies.md, "Long snake")
for s in $(seq 11 20); do runs+=("long_snake_s$s long_snake 300 $s"); done
for s in $(seq 11 20); do runs+=("stamper_s$s stamper 600 $s"); done
# the stamper's modes over its mass ratio (bob / trunk) and foot spacing, seeds 11-13
for r in 0.2 0.4 0.8; do
  for f in 0.12 0.18 0.24; do
    for s in 11 12 13; do
      runs+=("stamper_r${r}_f${f}_s$s stamper 600 $s --set stamper.mass_ratio=$r --set stamper.foot_spacing=$f")
    done
  done
done

# run them, $jobs at a time; a failed run is reported in the tables, not fatal
run_one() {
  local name=$1 prog=$2 secs=$3 seed=$4; shift 4
  local t=$((secs / scale))
  "$bin/$prog" --quiet --simtime "${t}s" --seed "$seed" --out "$out/$name" "$@" \
    >"$out/$name.log" 2>&1 || echo "$name: exit $?" >>"$out/$name.log"
  echo "done $name"
}
export -f run_one
export bin out scale
printf '%s\n' "${runs[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'
# the run list, for the pictures of the modes (each re-run up to the window it shows)
printf '%s\n' "${runs[@]}" >"$out/runs.txt"

# the tables and the pictures
mkdir -p "$root/docs/images/results"
python3 - "$out" "$root/docs/results.md" "$bin" <<'PY'
import json, os, shutil, subprocess, sys
out, doc, bin_dir = sys.argv[1], sys.argv[2], sys.argv[3]

def load(name):
    try:
        return json.load(open(os.path.join(out, name, "summary.json")))
    except (OSError, ValueError):
        return None

def fmt(v, unit=""):
    if v is None:
        return "never"
    if unit == "min":
        return f"{v:.0f} s ({v / 60:.1f} min)"
    if isinstance(v, float) and not v.is_integer():
        return f"{v:.3g}"
    return f"{v:.0f}" if isinstance(v, float) else str(v)

lines = []
# the original's windows (docs/bodies.md): first barrier after 3-14 min, second after 10-80 min
windows = [(180, 840), (600, 4800)]

def in_windows(c):
    return all(c[i] is not None and lo <= c[i] <= hi for i, (lo, hi) in enumerate(windows))

def window_line(names):
    summaries = [s for s in map(load, names) if s]
    # the paper's first three barriers (padded when an arena has fewer)
    crossed = [s["metrics"].get("barrier_crossed_s", []) + [None] * 3 for s in summaries]
    both = sum(in_windows(c) for c in crossed)
    third = sum(c[2] is not None for c in crossed)
    third_hour = sum(c[2] is not None and c[2] <= 3600 for c in crossed)
    activity = [s["metrics"]["mean_activity"] for s in summaries if s["metrics"].get("mean_activity") is not None]
    spread = (f" Mean activity {sum(activity) / len(activity):.3f} ({min(activity):.3f}-{max(activity):.3f})."
              if activity else "")
    lines.append(f"First two barriers within the original's windows (3-14 min, 10-80 min): {both} of "
                 f"{len(crossed)} seeds. Third barrier crossed: {third} of {len(crossed)} ({third_hour} within "
                 f"the first hour).{spread}\n")

def barrier_table(title, names):
    # a column per barrier, as many as the runs' arena has (arena.barrier_positions; 3 by default)
    summaries = {n: load(n) for n in names}
    count = max([len(s["metrics"].get("barrier_crossed_s", [])) for s in summaries.values() if s] or [3])
    lines.append(f"### {title}\n")
    lines.append("| seed | status | left rest | "
                 + "".join(f"barrier {i + 1} crossed | " for i in range(count))
                 + "final ring | max ring | falls / recoveries | longest fall | fallen | TLE (last min) | model error (last min) |")
    lines.append("|---" * (count + 10) + "|")
    for n in names:
        s = summaries[n]
        if s is None:
            lines.append(f"| {n} | missing |" + " |" * (count + 8))
            continue
        m = s["metrics"]
        c = m.get("barrier_crossed_s", [])
        c = c + [None] * (count - len(c))
        lines.append(
            f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) | {fmt(m.get('left_rest_s'))} s "
            + "".join(f"| {fmt(v, 'min')} " for v in c)
            + f"| {fmt(m.get('final_ring'))} | {fmt(m.get('max_ring'))} | {fmt(m.get('falls'))} / {fmt(m.get('recoveries'))} "
            f"| {fmt(m.get('longest_fall_s'))} s | {100 * (m.get('fallen_fraction') or 0):.1f} % "
            f"| {fmt(m.get('mean_tle_last_min'))} | {fmt(m.get('mean_model_error_last_min'))} |")
    lines.append("")

def motion_table(title, names):
    lines.append(f"### {title}\n")
    lines.append("| run | seed | status | left rest | distance | mean speed | net displacement | mean activity "
                 "| TLE (last min) | model error (last min) |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for n in names:
        s = load(n)
        if s is None:
            lines.append(f"| {n} | | missing | | | | | | | |")
            continue
        m = s["metrics"]
        lines.append(
            f"| {n.rsplit('_s', 1)[0]} | {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) "
            f"| {fmt(m.get('left_rest_s'))} s | {fmt(m.get('distance_m'))} m | {fmt(m.get('mean_speed_mps'))} m/s "
            f"| {fmt(m.get('net_displacement_m'))} m | {fmt(m.get('mean_activity'))} "
            f"| {fmt(m.get('mean_tle_last_min'))} | {fmt(m.get('mean_model_error_last_min'))} |")
    lines.append("")

def median(values):
    v = sorted(values)
    return None if not v else (v[len(v) // 2] if len(v) % 2 else (v[len(v) // 2 - 1] + v[len(v) // 2]) / 2)

def spread(values, scale=1.0, digits=1):
    v = [x / scale for x in values if x is not None]
    if not v:
        return "none"
    return f"median {median(v):.{digits}f}, {min(v):.{digits}f}-{max(v):.{digits}f} ({len(v)} seeds)"

def timeline_table(title, names):
    # the dog's timeline: leaving rest, the crossings, the lingering in ring 1, a foot on a barrier
    summaries = [s for s in map(load, names) if s]
    lines.append(f"### {title}\n")
    lines.append("| seed | left rest (s) | barrier 1 (min) | barrier 2 (min) | barrier 3 (min) "
                 "| lingered in ring 1 (min) | foot on a barrier in ring 1 | jumps (first, min) "
                 "| rears (first, min) | rear time (s) | hop bouts |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    for s in summaries:
        m = dict(s["metrics"], **s["metrics"].get("modes", {}))
        c = (m.get("barrier_crossed_s") or []) + [None] * 3
        linger = (m.get("linger_s") or [None])[0]
        touch = ((m.get("foot_on_barrier_fraction") or []) + [None, None])[1]
        rows.append((m.get("left_rest_s"), c[0], c[1], c[2], linger, touch))
        cell = lambda v, k=60, d=1: "never" if v is None else f"{v / k:.{d}f}"
        first = lambda k: "" if m.get(k) is None else f" ({m[k] / 60:.0f})"
        lines.append(f"| {s['seed']} | {cell(m.get('left_rest_s'), 1, 0)} | {cell(c[0])} | {cell(c[1])} "
                     f"| {cell(c[2])} | {cell(linger)} | {'' if touch is None else f'{100 * touch:.0f} %'} "
                     f"| {fmt(m.get('jumps'))}{first('first_jump_s')} | {fmt(m.get('rears'))}{first('first_rear_s')} "
                     f"| {fmt(m.get('rear_s'))} | {fmt(m.get('hop_bouts'))} |")
    cols = list(zip(*rows)) if rows else [[]] * 6
    lines.append("")
    lines.append(f"Left rest after {spread(cols[0], 1, 0)} s; barrier 1 after {spread(cols[1], 60)} min, "
                 f"barrier 2 after {spread(cols[2], 60)} min, barrier 3 after {spread(cols[3], 60)} min; "
                 f"lingered in ring 1 {spread(cols[4], 60)} min (the original software: 6-70, median 42); "
                 f"a foot on a barrier for {spread([None if t is None else 100 * t for t in cols[5]], 1, 0)} % "
                 f"of the time in ring 1.\n")

def rocking_table(title, names):
    # the stamper: leaving rest, the first stamp and the first rock, how far and how often
    lines.append(f"### {title}\n")
    lines.append("| seed | status | left rest (s) | first stamp (s) | first rock (s) | roll max (deg) "
                 "| roll RMS (deg) | rocks per min | stamps per min | falls |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for n in names:
        s = load(n)
        if s is None:
            lines.append(f"| {n} | missing |" + " |" * 8)
            continue
        m = dict(s["metrics"], **s["metrics"].get("modes", {}))
        lines.append(f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) | {fmt(m.get('left_rest_s'))} "
                     f"| {fmt(m.get('first_stamp_s'))} | {fmt(m.get('first_rock_s'))} | {fmt(m.get('roll_max_deg'))} "
                     f"| {fmt(m.get('roll_rms_deg'))} | {fmt(m.get('rocks_per_min'))} | {fmt(m.get('stamps_per_min'))} "
                     f"| {fmt(m.get('falls'))} |")
    lines.append("")

def windows_of(name):
    # the labelled windows of a run's modes.csv: (start s, label)
    try:
        rows = open(os.path.join(out, name, "modes.csv")).read().split("\n")[1:]
    except OSError:
        return []
    return [(float(r.split(",")[0]), r.split(",")[1]) for r in rows if r]

def longest_run(windows, labels):
    # the most consecutive windows under one of `labels`
    best = run = 0
    for _, l in windows:
        run = run + 1 if l in labels else 0
        best = max(best, run)
    return best

def modes_table(title, names, after=None):
    # per label: the seeds that show it, its median fraction of the run, its first window; with
    # `after` (s), also its median fraction of the windows from then on
    summaries = [(n, s) for n, s in ((n, load(n)) for n in names) if s and "modes" in s["metrics"]]
    if not summaries:
        return
    labels = list(summaries[0][1]["metrics"]["modes"]["fractions"].keys())
    lines.append(f"### {title}\n")
    head = "| label | seeds with it | fraction (median, range) | first window (median, range) |"
    if after is not None:
        head += f" fraction after {after / 60:.0f} min (median) |"
    lines.append(head)
    lines.append("|---" * (5 if after is not None else 4) + "|")
    for l in labels:
        fr = [s["metrics"]["modes"]["fractions"].get(l) or 0 for _, s in summaries]
        first = [s["metrics"]["modes"]["first_s"].get(l) for _, s in summaries]
        seen = [f for f in first if f is not None]
        t = lambda v: f"{v:.0f} s" if v < 600 else f"{v / 60:.1f} min"
        row = (f"| {l} | {len(seen)} of {len(summaries)} | {100 * median(fr):.1f} % ({100 * min(fr):.1f}-{100 * max(fr):.1f} %) "
               f"| {t(median(seen)) + ' (' + t(min(seen)) + '-' + t(max(seen)) + ')' if seen else 'never'} |")
        if after is not None:
            late = []
            for n, _ in summaries:
                w = [lab for start, lab in windows_of(n) if start >= after]
                late.append(w.count(l) / len(w) if w else 0)
            row += f" {100 * median(late):.1f} % |"
        lines.append(row)
    mm = [s["metrics"]["modes"] for _, s in summaries]
    g = lambda k: median([x[k] for x in mm if x.get(k) is not None])
    lines.append("")
    lines.append(f"Switches per minute {g('switches_per_min'):.2f}, dominant frequency {g('mean_dominant_hz'):.2f} Hz, "
                 f"participation ratio {g('mean_participation'):.2f}, predictive information {g('mean_pi_nats'):.1f} nats, "
                 f"unstable eigenvalues of L {g('mean_unstable'):.2f} (medians over the seeds of each run's mean "
                 f"over its windows).\n")

claims = []

def claim(text, shown, count, total, numbers):
    # held: in at least 8 of 10 seeds (16 of 20); partly: in at least 3 of 10; failed otherwise
    verdict = "held" if count >= 0.8 * total else "partly held" if count >= 0.3 * total else "failed"
    claims.append(f"| {text} | {shown} | {count} of {total} | {numbers} | {verdict} |")

def seeds_with(names, labels, min_windows=1):
    return sum(longest_run(windows_of(n), labels) >= min_windows for n in names if load(n))

def first_times(names, label):
    return [load(n)["metrics"]["modes"]["first_s"].get(label) for n in names if load(n)]

held_out = [f"dog_s{s}" for s in range(11, 31)]
tuning = [f"dog_tuning_s{s}" for s in range(1, 11)]
barrier_table("Dog in the barrier arena, held-out seeds 11-30 (2 simulated hours per seed)", held_out)
window_line(held_out)
timeline_table("The dog's timeline, held-out seeds 11-30", held_out)
barrier_table("Dog on the tuning seeds 1-10 (the settings were chosen on these), apart", tuning)
window_line(tuning)
timeline_table("The dog's timeline on the tuning seeds 1-10, apart", tuning)
barrier_table("Dog with the exact stepper (world.stepper=step), seeds 11-20, for comparison",
              [f"dog_exact_s{s}" for s in range(11, 21)])
window_line([f"dog_exact_s{s}" for s in range(11, 21)])
barrier_table("Dog with 8 QuickStep sweeps without over-relaxation (world.quick_iterations=8, "
              "world.quick_relaxation=1), seeds 11-20, for comparison", [f"dog_q8_s{s}" for s in range(11, 21)])
window_line([f"dog_q8_s{s}" for s in range(11, 21)])
barrier_table("Dog with velocity servos at QuickStep 30 (the earlier setting), seeds 11-13, for comparison",
              [f"dog_velocity_s{s}" for s in range(11, 14)])
window_line([f"dog_velocity_s{s}" for s in range(11, 14)])
barrier_table("Dog with the support box's lower face at the trunk centre (dog.support_bottom=0), seeds 11-12, "
              "for comparison", ["dog_box0_s11", "dog_box0_s12"])
barrier_table("Hippodog in the barrier arena, held-out seeds 11-20 (1 simulated hour per seed)",
              [f"hippodog_s{s}" for s in range(11, 21)])
barrier_table("Hippodog on the tuning seeds 1-5, apart", [f"hippodog_tuning_s{s}" for s in range(1, 6)])
barrier_table("Hippodog under full gravity (world.gravity=9.81), seeds 11-13, for comparison",
              [f"hippodog_g981_s{s}" for s in range(11, 14)])
motion_table("Snakes on a flat floor, seeds 11-20 (5 simulated minutes)",
             [f"snake_{k}_s{s}" for k in ("planar", "servo3d", "flatfoot", "hurling") for s in range(11, 21)])
motion_table("Sphere and wheeled robot in a walled square, seeds 11-20 (5 simulated minutes)",
             [f"{b}_s{s}" for b in ("sphere", "wheeled") for s in range(11, 21)])
rocking_table("Rocking stamper on a flat floor, seeds 11-20 (10 simulated minutes)",
              [f"stamper_s{s}" for s in range(11, 21)])

# the modes, per body, and the paper's claims as rows
modes_table("Modes of the dog, held-out seeds 11-30 (2 hours; windows of 5 s)", held_out, after=3600)
modes_table("Modes of the hippodog, held-out seeds 11-20 (1 hour)", [f"hippodog_s{s}" for s in range(11, 21)])
for k in ("planar", "servo3d", "flatfoot", "hurling"):
    modes_table(f"Modes of the {k} snake, seeds 11-20 (5 minutes)", [f"snake_{k}_s{s}" for s in range(11, 21)])
modes_table("Modes of the 25-servo long snake, seeds 11-20 (5 minutes)", [f"long_snake_s{s}" for s in range(11, 21)])
sphere = [f"sphere_s{s}" for s in range(11, 21)]
modes_table("Modes of the sphere, seeds 11-20 (5 minutes)", sphere)
modes_table("Modes of the wheeled robot, seeds 11-20 (5 minutes)", [f"wheeled_s{s}" for s in range(11, 21)])
stamper = [f"stamper_s{s}" for s in range(11, 21)]
modes_table("Modes of the rocking stamper, seeds 11-20 (10 minutes)", stamper)

# the stamper over its mass ratio and foot spacing: the modes that appear, per setting
lines.append("### The stamper's modes over its mass ratio and foot spacing, seeds 11-13 (10 minutes)\n")
lines.append("| mass ratio | foot spacing (m) | modes that appear (seeds with a window of it) | rock / stamp / rest fraction (median) |")
lines.append("|---|---|---|---|")
for r in ("0.2", "0.4", "0.8"):
    for f in ("0.12", "0.18", "0.24"):
        names = [f"stamper_r{r}_f{f}_s{s}" for s in (11, 12, 13)]
        got = [s for s in map(load, names) if s and "modes" in s["metrics"]]
        if not got:
            lines.append(f"| {r} | {f} | missing | |")
            continue
        fr = lambda l: median([s["metrics"]["modes"]["fractions"].get(l) or 0 for s in got])
        seen = {}
        for s in got:
            for l, v in s["metrics"]["modes"]["fractions"].items():
                if v:
                    seen[l] = seen.get(l, 0) + 1
        lines.append(f"| {r} | {f} | {', '.join(f'{l} ({c})' for l, c in sorted(seen.items(), key=lambda x: -x[1]))} "
                     f"| {100 * fr('rock'):.0f} / {100 * fr('stamp'):.0f} / {100 * fr('rest'):.0f} % |")
lines.append("")

# the claims: a behaviour is shown by a window of its label (a run of windows for "stable")
mins = lambda v: "never" if not v else f"median {median(v) / 60:.0f} min ({min(v) / 60:.0f}-{max(v) / 60:.0f})"
late = lambda names, l: median([sum(1 for t, x in windows_of(n) if t >= 3600 and x == l) /
                                 max(1, sum(1 for t, _ in windows_of(n) if t >= 3600)) for n in names if load(n)])
jf = [v for v in first_times(held_out, "jump") if v is not None]
hf = [v for v in first_times(held_out, "hop") if v is not None]
jumps_late = sum(1 for n in held_out if load(n) and any(t >= 3600 and l == "jump" for t, l in windows_of(n)))
hops_late = sum(1 for n in held_out if load(n) and any(t >= 3600 and l == "hop" for t, l in windows_of(n)))
claim("the dog jumps after about an hour", "a `jump` window in the second hour", jumps_late, 20,
      f"first `jump` window {mins(jf)}; {100 * late(held_out, 'jump'):.1f} % of the second hour's windows")
claim("... and hops on its hind legs for quite some time", "a `hop` window in the second hour", hops_late, 20,
      f"first `hop` window {mins(hf)}; {100 * late(held_out, 'hop'):.2f} % of the second hour's windows, "
      f"`rear` {100 * late(held_out, 'rear'):.2f} %")
for label, what in (("coiled", "snakes coil"), ("hurl", "snakes hurl"), ("jump", "snakes jump")):
    best = max(("planar", "servo3d", "flatfoot", "hurling"),
               key=lambda k: seeds_with([f"snake_{k}_s{s}" for s in range(11, 21)], [label]))
    names = [f"snake_{best}_s{s}" for s in range(11, 21)]
    counts = ", ".join(f"{k} {seeds_with([f'snake_{k}_s{s}' for s in range(11, 21)], [label])}"
                       for k in ("planar", "servo3d", "flatfoot", "hurling"))
    claim(what, f"a `{label}` window (best snake: {best})", seeds_with(names, [label]), 10,
          f"seeds with one, per snake: {counts}")
rolls = ["roll_x+", "roll_x-", "roll_y+", "roll_y-", "roll_z+", "roll_z-"]
roll_runs = [longest_run(windows_of(n), rolls) for n in sphere if load(n)]
claim("the sphere has stable rolling modes", "rolling about one body axis for 2 windows (10 s) in a row",
      sum(r >= 2 for r in roll_runs), 10,
      f"longest rolling run {median(roll_runs) * 5:.0f} s median ({min(roll_runs) * 5:.0f}-{max(roll_runs) * 5:.0f}); "
      f"`roll_*` {100 * median([sum((load(n)['metrics']['modes']['fractions'].get(r) or 0) for r in rolls) for n in sphere if load(n)]):.0f} % "
      f"of the windows, `curve` {100 * median([load(n)['metrics']['modes']['fractions'].get('curve') or 0 for n in sphere if load(n)]):.0f} %")
claim("the stamper rocks", "a `rock` window", seeds_with(stamper, ["rock"]), 10,
      f"first `rock` window {mins([v for v in first_times(stamper, 'rock') if v is not None])}")
claim("the stamper stamps", "a `stamp` window", seeds_with(stamper, ["stamp"]), 10,
      f"first `stamp` window {mins([v for v in first_times(stamper, 'stamp') if v is not None])}")
lines.append("### The paper's claims, on the held-out seeds\n")
lines.append("Held: shown in at least 80 % of the seeds; partly held: in at least 30 %; failed: fewer.\n")
lines.append("| claim | shown by | seeds | numbers | verdict |")
lines.append("|---|---|---|---|---|")
lines.extend(claims)
lines.append("")

# a picture of every mode from a real run: the first held-out seed with a window of it, in the
# middle of its longest stretch of that label, re-run to that moment with one frame drawn there
run_args = {}
for line in open(os.path.join(out, "runs.txt")):
    f = line.split()
    run_args[f[0]] = (f[1], f[3], f[4:])
modes_dir = os.path.join(os.path.dirname(doc), "images", "modes")
os.makedirs(modes_dir, exist_ok=True)
for old in os.listdir(modes_dir):
    if old.endswith(".png"):
        os.remove(os.path.join(modes_dir, old))
# the camera of each family: as the programs have it, but close enough to fill the frame
camera = lambda d, h: ["--set", f"camera.distance={d}", "--set", f"camera.height={h}"]
families = [("legged", "dog or hippodog", [f"dog_s{s}" for s in range(11, 31)] + [f"hippodog_s{s}" for s in range(11, 21)], []),
            ("snake", "snake", [f"snake_{k}_s{s}" for k in ("planar", "servo3d", "flatfoot", "hurling") for s in range(11, 21)],
             camera(9, 6)),
            ("sphere", "sphere", sphere, []),
            ("wheeled", "wheeled robot", [f"wheeled_s{s}" for s in range(11, 21)], camera(1.6, 1.0)),
            ("stamper", "stamper", stamper, camera(1.2, 0.6))]
lines.append("### Pictures of the modes\n")
lines.append("Each from the first held-out seed that shows the mode, drawn in the middle of its longest "
             "stretch of windows under that label; a mode no seed shows has no picture.\n")
for family, body, names, view in families:
    shown = []
    labels = []
    for n in names:
        s = load(n)
        if s and "modes" in s["metrics"]:
            labels = [l for l in s["metrics"]["modes"]["fractions"] if l != "irregular"]
            break
    for label in labels:
        for n in names:
            w = windows_of(n)
            best, best_at, run, at = 0, None, 0, None
            for i, (start, l) in enumerate(w):
                run, at = (run + 1, at) if l == label else (0, None)
                if run == 1:
                    at = i
                if run > best:
                    best, best_at = run, at
            if not best or n not in run_args:
                continue
            mid = (w[best_at][0] + w[best_at + best - 1][0]) / 2 + 2.5
            prog, seed, extra = run_args[n]
            pic = os.path.join(out, "pictures", f"{family}_{label}")
            shutil.rmtree(pic, ignore_errors=True)
            cmd = [os.path.join(bin_dir, prog), "--quiet", "--simtime", f"{mid + 0.5:.2f}s", "--seed", seed,
                   "--out", pic, "--frames", "--fps", f"{1 / mid:.9g}", "--size", "400x300", "--no-plots"] + extra + view
            if subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode != 0:
                break
            frame = os.path.join(pic, "frames", "frame_000001.png")
            if os.path.exists(frame):
                safe = label.replace("+", "p").replace("-", "m")
                shutil.copyfile(frame, os.path.join(modes_dir, f"{family}_{safe}.png"))
                shown.append(f"![{body} `{label}`: {n.rsplit('_s', 1)[0]}, seed {seed}, {mid / 60:.1f} min]"
                             f"(images/modes/{family}_{safe}.png)")
            break
    lines.append(" ".join(shown) + "\n")

# the pictures: copied as they are (gnuplot's PNGs are small) into docs/images/results
pictures = [("dog_s11", "track.png", "dog, seed 11: track over the barrier rings"),
            ("dog_s11", "learning.png", "dog, seed 11: feedback strength, TLE and model error"),
            ("hippodog_s11", "track.png", "hippodog, seed 11: track"),
            ("snake_servo3d_s11", "sensors.png", "3D servo snake, seed 11: joint angles"),
            ("sphere_s11", "track.png", "sphere, seed 11: track in the walled square"),
            ("wheeled_s11", "track.png", "wheeled robot, seed 11: track in the walled square"),
            ("stamper_s12", "sensors.png", "rocking stamper, seed 12: the arm busy from about 3 minutes on; the rocks are the bursts of roll and roll rate")]
images = os.path.join(os.path.dirname(doc), "images", "results")
lines.append("### Plots\n")
# the pictures of the last generation go: these are the ones the text shows
for old in os.listdir(images):
    if old.endswith(".png"):
        os.remove(os.path.join(images, old))
for run, png, caption in pictures:
    src = os.path.join(out, run, png)
    if not os.path.exists(src):
        continue
    dst_name = f"{run}_{png}"
    dst = os.path.join(images, dst_name)
    shutil.copyfile(src, dst)
    lines.append(f"![{caption}](images/results/{dst_name})\n")

begin, end = "<!-- results:begin -->", "<!-- results:end -->"
text = open(doc).read() if os.path.exists(doc) else f"# Results\n\n{begin}\n{end}\n"
if begin not in text or end not in text:
    text += f"\n{begin}\n{end}\n"
head, rest = text.split(begin, 1)
tail = rest.split(end, 1)[1]
open(doc, "w").write(head + begin + "\n\n" + "\n".join(lines) + "\n" + end + tail)
print("wrote", doc)
PY
