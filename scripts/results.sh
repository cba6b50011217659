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
for p in dog_barriers hippodog snake sphere wheeled stamper; do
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
for s in $(seq 11 20); do runs+=("stamper_s$s stamper 600 $s"); done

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

# the tables and the pictures
mkdir -p "$root/docs/images/results"
python3 - "$out" "$root/docs/results.md" <<'PY'
import json, os, shutil, sys
out, doc = sys.argv[1], sys.argv[2]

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
        m = s["metrics"]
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
        m = s["metrics"]
        lines.append(f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) | {fmt(m.get('left_rest_s'))} "
                     f"| {fmt(m.get('first_stamp_s'))} | {fmt(m.get('first_rock_s'))} | {fmt(m.get('roll_max_deg'))} "
                     f"| {fmt(m.get('roll_rms_deg'))} | {fmt(m.get('rocks_per_min'))} | {fmt(m.get('stamps_per_min'))} "
                     f"| {fmt(m.get('falls'))} |")
    lines.append("")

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
