#!/usr/bin/env bash
# Runs the paper's experiments over several seeds and writes the tables and a few plots into
# docs/results.md (between its "results:begin" and "results:end" markers; the text around them is
# kept) and docs/images/results/, then the plots of docs/guided.md (scripts/guided-pictures.sh).
#   scripts/results.sh [--quick] [--jobs N] [--only NAME,...]
# Each group of runs is a sweep (docs/sweeps.md): scripts/results/NAME.toml runs into OUT/NAME/
# with `playful-sweep run`, N at a time, and `playful-sweep collect` writes its full statistics
# (OUT/NAME/sweep.md, sweep.csv, survival.png). BIN (default build/bin) holds the programs and
# playful-sweep, OUT (default out/results) gets the groups' folders. --quick runs each experiment
# for 1/30 of its time, to try the script; --only runs the named groups alone and makes anew
# only the tables that read no other group, and the mode pictures of the bodies those groups
# run: every other table and picture stays as the document has it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${BIN:-$root/build/bin}
out=${OUT:-$root/out/results}
specs=$root/scripts/results
jobs=2 scale=1 only=
usage() { echo "usage: $0 [--quick] [--jobs N] [--only NAME,...]" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case $1 in
    --quick) scale=30 ;;
    --jobs)
      [ $# -ge 2 ] || usage
      [[ $2 =~ ^[1-9][0-9]*$ ]] || { echo "error: --jobs '$2': not a positive whole number" >&2; exit 2; }
      jobs=$2; shift ;;
    --only)
      [[ $# -ge 2 && $2 =~ ^[A-Za-z0-9_]+(,[A-Za-z0-9_]+)*$ ]] || {
        echo "error: --only takes group names separated by commas (scripts/results/NAME.toml)" >&2
        exit 2
      }
      only=$2; shift ;;
    *) usage ;;
  esac
  shift
done
# the tables are made by a short python3 script: install it if it is missing
command -v python3 >/dev/null || {
  as_root=(); [ "$(id -u)" -ne 0 ] && as_root=(sudo)
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y -qq --no-install-recommends python3
}
sweep=$bin/playful-sweep
[ -f "$sweep" ] || { echo "error: $sweep not built (set BIN)" >&2; exit 2; }

# the groups: every spec in scripts/results/, or the ones --only names. Every figure of the
# tables comes from held-out seeds (11-30 for the dog, 11-20 for the others), on which no setting
# was chosen; the tuning seeds (1-10 for the dog, 1-5 for the hippodog), on which
# dog.damping_factor and the rest were chosen, are groups of their own, tabled apart
groups=()
if [ -n "$only" ]; then
  IFS=, read -r -a groups <<<"$only"
  for g in "${groups[@]}"; do
    [ -f "$specs/$g.toml" ] || { echo "error: --only: no group '$g' (scripts/results/$g.toml)" >&2; exit 2; }
  done
else
  for f in "$specs"/*.toml; do groups+=("$(basename "$f" .toml)"); done
fi
mkdir -p "$out"

# the spec each group runs: with --quick, a copy in OUT/quick-specs/ whose simtime is 1/30 of
# the spec's, in whole seconds
spec_of() {
  local g=$1 t n
  [ "$scale" -eq 1 ] && { echo "$specs/$g.toml"; return; }
  t=$(sed -n 's/^simtime = "\(.*\)"$/\1/p' "$specs/$g.toml")
  [[ $t =~ ^([0-9]+)([smh]?)$ ]] || {
    echo "error: scripts/results/$g.toml: --quick needs a line simtime = \"N\", \"Ns\", \"Nm\" or \"Nh\"" >&2
    exit 2
  }
  n=${BASH_REMATCH[1]}
  case ${BASH_REMATCH[2]} in m) n=$((n * 60)) ;; h) n=$((n * 3600)) ;; esac
  mkdir -p "$out/quick-specs"
  sed "s/^simtime = \".*\"$/simtime = \"$((n / scale))s\"/" "$specs/$g.toml" >"$out/quick-specs/$g.toml"
  echo "$out/quick-specs/$g.toml"
}
# every spec is checked (with its program) before any group runs: a bad one stops here
declare -A spec
for g in "${groups[@]}"; do
  spec[$g]=$(spec_of "$g")
  python3 "$sweep" plan "${spec[$g]}" --out "$out/$g" >/dev/null
done
# run them, group by group; a failed run (exit status 1) is reported in the tables, not fatal
failed=()
for g in "${groups[@]}"; do
  echo "results: $g"
  rc=0
  python3 "$sweep" run "${spec[$g]}" --out "$out/$g" --jobs "$jobs" || rc=$?
  case $rc in
    0) ;;
    1) failed+=("$g") ;;
    *) exit "$rc" ;;
  esac
  python3 "$sweep" collect "$out/$g"
done
for g in "${failed[@]}"; do
  echo "results: some runs of $g failed: python3 $sweep status $out/$g" >&2
done

# the tables and the pictures
mkdir -p "$root/docs/images/results"
python3 - "$out" "$root/docs/results.md" "$bin" "$only" <<'PY'
import csv, json, os, shlex, shutil, subprocess, sys
out, doc, bin_dir = sys.argv[1], sys.argv[2], sys.argv[3]
# with --only (the groups it names) the tables of the other groups stay as they were (the end)
only = set(g for g in (sys.argv[4] if len(sys.argv) > 4 else "").split(",") if g)
partial = bool(only)
# the groups each table reads. A table function (@table) reads the groups of the runs it is
# given; a table written inline reads those whose runs were read (load, windows_of, lags_of)
# from the end of the table before it to the start of the one after it
touched, groups_of = set(), {}
call_groups, pending = None, None

def groups_in(x):
    # the groups of the runs in x (nested lists, tuples and dicts)
    if isinstance(x, Run):
        return {x.group}
    if isinstance(x, dict):
        x = list(x.values())
    if isinstance(x, (list, tuple)):
        return set().union(*(groups_in(y) for y in x)) if x else set()
    return set()

def settle_inline():
    # what was read since the inline table began is its own
    global pending
    if pending is not None:
        groups_of[pending] |= touched
    pending = None
    touched.clear()

def table(fn):
    # a table function: its title reads the groups of the runs it was given
    def call(*args, **kwargs):
        global call_groups
        settle_inline()
        call_groups = groups_in(list(args) + list(kwargs.values()))
        try:
            return fn(*args, **kwargs)
        finally:
            call_groups = None
            touched.clear()
    return call

# the runs of a group (a sweep folder OUT/<group>/): found through its runs.tsv
plans = {}

def plan(group):
    # the rows of OUT/<group>/runs.tsv; none when the group has not run
    if group not in plans:
        try:
            with open(os.path.join(out, group, "runs.tsv"), newline="") as f:
                plans[group] = list(csv.DictReader(f, delimiter="\t", quoting=csv.QUOTE_NONE))
        except OSError:
            plans[group] = []
    return plans[group]

def run_row(group, seed, **grid):
    # the row of one run: its seed and grid values (a grid key by its name or its last part,
    # kind="planar" for snake.kind), or None
    def fits(row, key, value):
        col = next((c for c in row if c == key or c.endswith("." + key)), None)
        return col is not None and row[col] == str(value)
    return next((row for row in plan(group) if row["seed"] == str(seed)
                 and all(fits(row, k, v) for k, v in grid.items())), None)

def run_dir(group, seed, **grid):
    # the folder of one run (OUT/<group>/runs/<id>/), or None
    row = run_row(group, seed, **grid)
    return None if row is None else os.path.join(out, group, "runs", row["id"])

class Run:
    # one run of a group; its name as the tables give it: the group, the grid values, the seed
    # (dog_s11, snake_planar_s11)
    def __init__(self, group, seed, **grid):
        self.group, self.seed, self.grid = group, seed, grid
        self.label = group + "".join(f"_{v}" for v in grid.values())
        self.name = f"{self.label}_s{seed}"
        self.row = run_row(group, seed, **grid)
        self.dir = run_dir(group, seed, **grid)
        self._summary = self._windows = None

def runs(group, seeds, **grid):
    # the runs of a group on these seeds (and grid values)
    return [Run(group, s, **grid) for s in seeds]

def load(run):
    # a run's summary.json, or None when it has none
    touched.add(run.group)
    if run._summary is None and run.dir is not None:
        try:
            run._summary = json.load(open(os.path.join(run.dir, "summary.json")))
        except (OSError, ValueError):
            pass
    return run._summary

def fmt(v, unit=""):
    if v is None:
        return "never"
    if unit == "min":
        return f"{v:.0f} s ({v / 60:.1f} min)"
    if isinstance(v, float) and not v.is_integer():
        return f"{v:.3g}"
    return f"{v:.0f}" if isinstance(v, float) else str(v)

class Lines(list):
    # the document's lines; a table's title takes the groups it reads (above)
    def append(self, x):
        global pending
        if isinstance(x, str) and x.startswith("### "):
            title = x.splitlines()[0].strip()
            if call_groups is not None:
                groups_of[title] = set(call_groups)
            else:
                # an inline table: what was read before its title (the inline table before it
                # shares that) and what is read after it
                before = set(touched)
                settle_inline()
                groups_of[title] = before
                pending = title
        super().append(x)

lines = Lines()
# the original's windows (docs/bodies.md): first barrier after 3-14 min, second after 10-80 min
windows = [(180, 840), (600, 4800)]

def in_windows(c):
    return all(c[i] is not None and lo <= c[i] <= hi for i, (lo, hi) in enumerate(windows))

def window_line(group_runs):
    summaries = [s for s in map(load, group_runs) if s]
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

@table
def barrier_table(title, group_runs):
    # a column per barrier, as many as the runs' arena has (arena.barrier_positions; 3 by default)
    summaries = [load(r) for r in group_runs]
    count = max([len(s["metrics"].get("barrier_crossed_s", [])) for s in summaries if s] or [3])
    # the runs that report how long their falls last (the hippodog) get three more columns: the
    # median recovery, the mean activity and the activity while not fallen
    recovery = any(s and "median_recovery_s" in s["metrics"] for s in summaries)
    lines.append(f"### {title}\n")
    lines.append("| seed | status | left rest | "
                 + "".join(f"barrier {i + 1} crossed | " for i in range(count))
                 + "final ring | max ring | falls / recoveries | longest fall | "
                 + ("median recovery | activity | activity standing | " if recovery else "")
                 + "fallen | TLE (last min) | model error (last min) |")
    lines.append("|---" * (count + 10 + 3 * recovery) + "|")
    for r, s in zip(group_runs, summaries):
        if s is None:
            lines.append(f"| {r.name} | missing |" + " |" * (count + 8 + 3 * recovery))
            continue
        m = s["metrics"]
        c = m.get("barrier_crossed_s", [])
        c = c + [None] * (count - len(c))
        median = m.get("median_recovery_s")
        extra = (f"| {'none' if median is None else fmt(median) + ' s'} | {fmt(m.get('mean_activity'))} "
                 f"| {fmt(m.get('mean_activity_standing'))} " if recovery else "")
        lines.append(
            f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) | {fmt(m.get('left_rest_s'))} s "
            + "".join(f"| {fmt(v, 'min')} " for v in c)
            + f"| {fmt(m.get('final_ring'))} | {fmt(m.get('max_ring'))} | {fmt(m.get('falls'))} / {fmt(m.get('recoveries'))} "
            f"| {fmt(m.get('longest_fall_s'))} s " + extra
            + f"| {100 * (m.get('fallen_fraction') or 0):.1f} % "
            f"| {fmt(m.get('mean_tle_last_min'))} | {fmt(m.get('mean_model_error_last_min'))} |")
    lines.append("")

@table
def motion_table(title, group_runs):
    lines.append(f"### {title}\n")
    lines.append("| run | seed | status | left rest | distance | mean speed | net displacement | mean activity "
                 "| TLE (last min) | model error (last min) |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in group_runs:
        s = load(r)
        if s is None:
            lines.append(f"| {r.name} | | missing | | | | | | | |")
            continue
        m = s["metrics"]
        lines.append(
            f"| {r.label} | {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) "
            f"| {fmt(m.get('left_rest_s'))} s | {fmt(m.get('distance_m'))} m | {fmt(m.get('mean_speed_mps'))} m/s "
            f"| {fmt(m.get('net_displacement_m'))} m | {fmt(m.get('mean_activity'))} "
            f"| {fmt(m.get('mean_tle_last_min'))} | {fmt(m.get('mean_model_error_last_min'))} |")
    lines.append("")

@table
def head_table(title, group_runs):
    # the hurling snake's head (the HeadMotionMetrics of summary.json): its path per minute, the
    # least minute against the median, still and jammed minutes, head speed bursts; the goal of
    # issue 17: no minute under 5 % of the median and a burst in the last 10 minutes
    lines.append(f"### {title}\n")
    lines.append("| seed | left rest | head path | median per minute | least minute / median | still minutes "
                 "| jammed minutes | bursts | bursts, last 10 min | goal |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    met = done = 0
    for r in group_runs:
        s = load(r)
        if s is None:
            lines.append(f"| {r.seed} | missing | | | | | | | | |")
            continue
        m = s["metrics"]
        ratio, last, rest = m.get("head_window_min_ratio"), m.get("head_bursts_last"), m.get("left_rest_s")
        good = ratio is not None and ratio >= 0.05 and (last or 0) > 0
        done += 1
        met += good
        lines.append(
            f"| {s['seed']} | {fmt(rest)}{'' if rest is None else ' s'} | {fmt(m.get('head_distance_m'))} m "
            f"| {fmt(m.get('head_window_median_m'))} m | {fmt(ratio)} | {fmt(m.get('head_still_windows'))} "
            f"| {fmt(m.get('head_jammed_windows'))} | {fmt(m.get('head_bursts'))} | {fmt(last)} "
            f"| {'met' if good else 'not met'} |")
    lines.append("")
    lines.append(f"Goal met in {met} of {done} seeds. Still: a minute under 5 % of the run's median minute; jammed: "
                 "a minute under 0.35 m (a ball's diameter), whatever the median; bursts: the head's mean speed over "
                 "0.5 s rising past 0.3 m/s and 3 x the previous minute's median (docs/bodies.md).\n")

def median(values):
    v = sorted(values)
    return None if not v else (v[len(v) // 2] if len(v) % 2 else (v[len(v) // 2 - 1] + v[len(v) // 2]) / 2)

def spread(values, scale=1.0, digits=1):
    v = [x / scale for x in values if x is not None]
    if not v:
        return "none"
    return f"median {median(v):.{digits}f}, {min(v):.{digits}f}-{max(v):.{digits}f} ({len(v)} seeds)"

@table
def timeline_table(title, group_runs):
    # the dog's timeline: leaving rest, the crossings, the lingering in ring 1, a foot on a barrier
    summaries = [s for s in map(load, group_runs) if s]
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

@table
def rocking_table(title, group_runs):
    # the stamper: leaving rest, the first stamp and the first rock, how far and how often
    lines.append(f"### {title}\n")
    lines.append("| seed | status | left rest (s) | first stamp (s) | first rock (s) | roll max (deg) "
                 "| roll RMS (deg) | rocks per min | stamps per min | falls |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in group_runs:
        s = load(r)
        if s is None:
            lines.append(f"| {r.name} | missing |" + " |" * 8)
            continue
        m = dict(s["metrics"], **s["metrics"].get("modes", {}))
        lines.append(f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) | {fmt(m.get('left_rest_s'))} "
                     f"| {fmt(m.get('first_stamp_s'))} | {fmt(m.get('first_rock_s'))} | {fmt(m.get('roll_max_deg'))} "
                     f"| {fmt(m.get('roll_rms_deg'))} | {fmt(m.get('rocks_per_min'))} | {fmt(m.get('stamps_per_min'))} "
                     f"| {fmt(m.get('falls'))} |")
    lines.append("")

def windows_of(run):
    # the labelled windows of a run's modes.csv: (start s, label)
    touched.add(run.group)
    if run._windows is None:
        run._windows = []
        if run.dir is not None:
            try:
                with open(os.path.join(run.dir, "modes.csv"), newline="") as f:
                    rows = list(csv.reader(f))[1:]
                run._windows = [(float(w[0]), w[1]) for w in rows if w]
            except OSError:
                pass
    return run._windows

def longest_run(windows, labels):
    # the most consecutive windows under one of `labels`
    best = run = 0
    for _, l in windows:
        run = run + 1 if l in labels else 0
        best = max(best, run)
    return best

@table
def modes_table(title, group_runs, after=None):
    # per label: the seeds that show it, its median fraction of the run, its first window; with
    # `after` (s), also its median fraction of the windows from then on
    summaries = [(r, s) for r, s in ((r, load(r)) for r in group_runs) if s and "modes" in s["metrics"]]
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
            for r, _ in summaries:
                w = [lab for start, lab in windows_of(r) if start >= after]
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

def claim(text, shown, group_runs, count, total, numbers):
    # held: in at least 8 of 10 seeds (16 of 20); partly: in at least 3 of 10; failed otherwise.
    # numbers() makes the numbers' cell; a group that has not run is missing
    if not any(map(load, group_runs)):
        claims.append(f"| {text} | {shown} | missing | | |")
        return
    verdict = "held" if count >= 0.8 * total else "partly held" if count >= 0.3 * total else "failed"
    claims.append(f"| {text} | {shown} | {count} of {total} | {numbers()} | {verdict} |")

def seeds_with(group_runs, labels, min_windows=1):
    return sum(longest_run(windows_of(r), labels) >= min_windows for r in group_runs if load(r))

def first_times(group_runs, label):
    return [load(r)["metrics"]["modes"]["first_s"].get(label) for r in group_runs if load(r)]

# the groups (scripts/results/<group>.toml): a new group is its spec there plus a call here
kinds = ("planar", "servo3d", "flatfoot", "hurling")
held_out = runs("dog", range(11, 31))
tuning = runs("dog_tuning", range(1, 11))
hippodog = runs("hippodog", range(11, 21))
snakes = {k: runs("snake", range(11, 21), kind=k) for k in kinds if k != "hurling"}
# the hurling snake runs for 30 minutes in a group of its own (snake_hurling.toml; its head on
# seeds 11-30, beside the other snakes on 11-20)
snakes["hurling"] = runs("snake_hurling", range(11, 21))
sphere = runs("sphere", range(11, 21))
wheeled = runs("wheeled", range(11, 21))
stamper = runs("stamper", range(11, 21))

lines.append("Each group of runs is a sweep, `scripts/results/<group>.toml` (docs/sweeps.md); its full "
             "statistics, every metric's median, quartiles and range per setting, are in "
             "`OUT/<group>/sweep.md` and one row per run in `OUT/<group>/sweep.csv` (`OUT` is "
             "`out/results` by default).\n")
barrier_table("Dog in the barrier arena, held-out seeds 11-30 (2 simulated hours per seed)", held_out)
window_line(held_out)
timeline_table("The dog's timeline, held-out seeds 11-30", held_out)
barrier_table("Dog on the tuning seeds 1-10 (the settings were chosen on these), apart", tuning)
window_line(tuning)
timeline_table("The dog's timeline on the tuning seeds 1-10, apart", tuning)
barrier_table("Dog with the exact stepper (world.stepper=step), seeds 11-20, for comparison",
              runs("dog_exact", range(11, 21)))
window_line(runs("dog_exact", range(11, 21)))
barrier_table("Dog with 8 QuickStep sweeps without over-relaxation (world.quick_iterations=8, "
              "world.quick_relaxation=1), seeds 11-20, for comparison", runs("dog_q8", range(11, 21)))
window_line(runs("dog_q8", range(11, 21)))
barrier_table("Dog with velocity servos at QuickStep 30 (the earlier setting), seeds 11-13, for comparison",
              runs("dog_velocity", range(11, 14)))
window_line(runs("dog_velocity", range(11, 14)))
barrier_table("Dog with the support box's lower face at the trunk centre (dog.support_bottom=0), seeds 11-12, "
              "for comparison", runs("dog_box0", (11, 12)))
barrier_table("Hippodog in the barrier arena, held-out seeds 11-20 (1 simulated hour per seed)", hippodog)
barrier_table("Hippodog on the tuning seeds 1-5, apart", runs("hippodog_tuning", range(1, 6)))
barrier_table("Hippodog under full gravity (world.gravity=9.81), seeds 11-13, for comparison",
              runs("hippodog_g981", range(11, 14)))
barrier_table("Hippodog with shorter legs, its hips further apart (dog.front_leg_length=0.24, "
              "dog.hind_leg_length=0.22, dog.leg_distance=1.2), held-out seeds 11-20, for comparison",
              runs("hippodog_short_legs", range(11, 21)))
barrier_table("Hippodog with shorter legs and stronger servos (dog.front_leg_length=0.26, "
              "dog.hind_leg_length=0.21, dog.power_factor=1.1), held-out seeds 11-20, for comparison",
              runs("hippodog_short_legs_fine", range(11, 21)))
motion_table("Snakes on a flat floor, seeds 11-20 (5 simulated minutes; the hurling snake 30)",
             [r for k in kinds for r in snakes[k]])
head_table("The hurling snake's head, held-out seeds 11-30 (30 simulated minutes)", runs("snake_hurling", range(11, 31)))
head_table("The hurling snake's head for an hour, without the model's S (controller.factorS=0, as above), "
           "held-out seeds 11-20", runs("snake_hurling_hour", range(11, 21), factorS="0.0"))
head_table("The hurling snake's head for an hour with the model's S (controller.factorS=1, the setting before "
           "the second fix), held-out seeds 11-20, for comparison", runs("snake_hurling_hour", range(11, 21), factorS="1.0"))
head_table("The hurling snake's head on the tuning seeds 1-10 (the fix was chosen on these), apart",
           runs("snake_hurling_tuning", range(1, 11)))
head_table("The hurling snake's head before the fix (snake.neighbour_contacts=false, snake.ball_friction=0.8, "
           "the model's bias learned), held-out seeds 11-20, for comparison", runs("snake_hurling_before", range(11, 21)))
motion_table("Sphere and wheeled robot in a walled square, seeds 11-20 (5 simulated minutes)", sphere + wheeled)
rocking_table("Rocking stamper on a flat floor, seeds 11-20 (10 simulated minutes)", stamper)

# the brains side by side: the homeokinetic brain against the DEP brain (docs/controller.md,
# "The second brain: DEP") on the same bodies and held-out seeds, one row per body and brain
@table
def brains_table(title, rows):
    lines.append(f"### {title}\n")
    lines.append("| body | brain | seeds | left rest (s) | mean speed (m/s) | activity | fallen | barriers 1 / 2 / 3 "
                 "crossed (median min) | modes (median fraction, 5 % or more) | steady gait | stride (s) "
                 "| phase lock | dominant (Hz) |")
    lines.append("|---" * 13 + "|")
    for body, brain, group_runs in rows:
        got = [(r, load(r)) for r in group_runs]
        got = [(r, s) for r, s in got if s]
        if not got:
            lines.append(f"| {body} | {brain} | missing |" + " |" * 10)
            continue
        ms = [s["metrics"] for _, s in got]
        med = lambda k, f=lambda m, k: m.get(k): median([v for v in (f(m, k) for m in ms) if v is not None])
        mode = lambda m, k: (m.get("modes") or {}).get(k)
        num = lambda v, d: "" if v is None else f"{v:.{d}f}"
        crossed = ""
        if any("barrier_crossed_s" in m for m in ms):
            parts = []
            for i in range(3):
                c = [m["barrier_crossed_s"][i] for m in ms if len(m.get("barrier_crossed_s") or []) > i
                     and m["barrier_crossed_s"][i] is not None]
                parts.append(f"{len(c)} ({median(c) / 60:.1f})" if c else "0")
            crossed = " / ".join(parts)
        labels = list(ms[0].get("modes", {}).get("fractions", {}).keys())
        fr = {l: median([(m.get("modes") or {}).get("fractions", {}).get(l) or 0 for m in ms]) for l in labels}
        top = ", ".join(f"{l} {100 * v:.0f} %" for l, v in sorted(fr.items(), key=lambda x: -x[1]) if v >= 0.05)
        # stride and lock: medians over the windows of every run that stepped
        strides, locks = [], []
        for r, _ in got:
            try:
                with open(os.path.join(r.dir, "modes.csv"), newline="") as f:
                    for row in csv.DictReader(f):
                        if row.get("stride_s"):
                            strides.append(float(row["stride_s"]))
                        if row.get("phase_lock"):
                            locks.append(float(row["phase_lock"]))
            except OSError:
                pass
        pct = lambda v, d: "" if v is None else f"{100 * v:.{d}f} %"
        lines.append(f"| {body} | {brain} | {len(got)} | {num(med('left_rest_s'), 0)} | {num(med('mean_speed_mps'), 3)} "
                     f"| {num(med('mean_activity'), 2)} | {pct(med('fallen_fraction'), 1)} | {crossed} | {top} "
                     f"| {pct(med('steady_gait_fraction', mode), 0)} | {num(median(strides), 2)} "
                     f"| {num(median(locks), 2)} | {num(med('mean_dominant_hz', mode), 2)} |")
    lines.append("")
    lines.append("Medians over the seeds; fallen: of the run's time; steady gait: windows moving on phase-locked "
                 "footfalls (docs/modes.md), named pattern or not; stride and phase lock: medians over every window "
                 "with a stride; dominant: the sensors' dominant frequency, the median of the runs' window means.\n")

brains_table("The two brains side by side, held-out seeds 11-20", [
    ("dog (2 h)", "homeokinesis", runs("dog", range(11, 21))),
    ("dog (2 h)", "DEP, kappa 1.1", runs("dog_dep", range(11, 21))),
    ("hexapod (30 min)", "homeokinesis", runs("hexapod", range(11, 21))),
    ("hexapod (30 min)", "DEP, kappa 1.2, urate 0.05", runs("hexapod_dep", range(11, 21))),
    ("planar snake (5 min)", "homeokinesis", snakes["planar"]),
    ("planar snake (5 min)", "DEP, kappa 2, urate 0.05", runs("snake_planar_dep", range(11, 21)))])
def lags_of(run):
    # (label, lag rad or None) of each window of a run's modes.csv
    touched.add(run.group)
    try:
        with open(os.path.join(run.dir, "modes.csv"), newline="") as f:
            return [(w["label"], float(w["lag_rad"]) if w.get("lag_rad") not in (None, "", "nan") else None)
                    for w in csv.DictReader(f)]
    except (OSError, TypeError):
        return []

def wilcoxon_p(differences):
    # the exact two-sided p of Wilcoxon's signed-rank test: zero differences dropped, ties given
    # their mean rank; the distribution of the positive ranks' sum by counting (ranks doubled to
    # stay whole numbers); the differences rounded to 12 places first, so that shares of the same
    # window counts tie exactly whatever their rounding error
    d = [x for x in (round(v, 12) for v in differences) if x != 0]
    n = len(d)
    if n == 0:
        return 1.0
    order = sorted(range(n), key=lambda i: abs(d[i]))
    ranks = [0] * n
    i = 0
    while i < n:
        j = i
        while j + 1 < n and abs(d[order[j + 1]]) == abs(d[order[i]]):
            j += 1
        for k in range(i, j + 1):
            ranks[order[k]] = i + j + 2  # twice the mean rank (i + 1 + j + 1) / 2
        i = j + 1
    total = sum(ranks)
    counts = {0: 1}
    for r in ranks:
        nxt = dict(counts)
        for s, c in counts.items():
            nxt[s + r] = nxt.get(s + r, 0) + c
        counts = nxt
    w = sum(r for r, x in zip(ranks, d) if x > 0)
    extreme = min(w, total - w)
    tail = sum(c for s, c in counts.items() if s <= extreme)
    return min(1.0, 2 * tail / 2 ** n)

@table
def reward_table(title, base, rows, base_name="none"):
    # per barrier: the seeds that cross it and their median time, for the unrewarded runs
    # `base` and each rewarded group of `rows` (name, runs on the same seeds); a rewarded group
    # also has, per barrier, the seeds earlier / later than their unrewarded twin and the exact
    # Wilcoxon signed-rank p of the paired times (a barrier not crossed counts as the run's end)
    def times(runs_):
        out = []
        for r in runs_:
            s = load(r)
            if s is None:
                out.append(None)
                continue
            c = s["metrics"].get("barrier_crossed_s", [])
            out.append([c[i] if i < len(c) and c[i] is not None else None for i in range(3)] + [s["simulated_s"]])
        return out
    t0 = times(base)
    if not any(t0):
        return
    lines.append(f"### {title}\n")
    lines.append("| reward | seeds | " + " | ".join(f"barrier {i + 1}: crossed, median" for i in range(3))
                 + " | " + " | ".join(f"barrier {i + 1}: earlier / later, p" for i in range(3)) + " |")
    lines.append("|---" * 8 + "|")
    def cells(ts):
        out = []
        for i in range(3):
            got = [t[i] for t in ts if t and t[i] is not None]
            out.append(f"{len(got)} of {sum(1 for t in ts if t)}, " + (f"{median(got) / 60:.1f} min" if got else "never"))
        return out
    lines.append(f"| {base_name} | {sum(1 for t in t0 if t)} | " + " | ".join(cells(t0)) + " | | | |")
    for name, runs_ in rows:
        t1 = times(runs_)
        pairs = [(a, b) for a, b in zip(t0, t1) if a and b]
        if not pairs:
            continue
        tests = []
        for i in range(3):
            d = [(b[i] if b[i] is not None else b[3]) - (a[i] if a[i] is not None else a[3]) for a, b in pairs]
            p = wilcoxon_p(d)
            tests.append(f"{sum(1 for x in d if x < 0)} / {sum(1 for x in d if x > 0)}, "
                         + (f"p = {p:.3f}" if p >= 0.001 else "p < 0.001"))
        lines.append(f"| {name} | {len(pairs)} | " + " | ".join(cells(t1)) + " | " + " | ".join(tests) + " |")
    lines.append("")
    lines.append("Medians over the seeds that crossed; earlier / later: seeds whose run crossed before / after "
                 f"its twin of the first row ({base_name}, same seed); p: the exact two-sided Wilcoxon signed-rank test of "
                 "the paired times, a barrier not crossed counted at the run's end.\n")

@table
def speed_pair_table(title, base, rows):
    # the mean speed of the unrewarded runs `base` and of each rewarded group of `rows` (name,
    # runs on the same seeds): medians, the seeds faster than their unrewarded twin, the exact
    # Wilcoxon signed-rank p of the paired speeds
    v0 = {r.seed: load(r)["metrics"]["mean_speed_mps"] for r in base if load(r)}
    if not v0:
        return
    lines.append(f"### {title}\n")
    lines.append("| reward | seeds | mean speed (median, range) | ratio of medians | faster / slower than unrewarded | p |")
    lines.append("|---|---|---|---|---|---|")
    m0 = median(list(v0.values()))
    lines.append(f"| none | {len(v0)} | {m0:.2f} m/s ({min(v0.values()):.2f}-{max(v0.values()):.2f}) | 1 | | |")
    for name, runs_ in rows:
        v1 = {r.seed: load(r)["metrics"]["mean_speed_mps"] for r in runs_ if load(r)}
        seeds = [k for k in v1 if k in v0]
        if not seeds:
            continue
        d = [v1[k] - v0[k] for k in seeds]
        m1 = median([v1[k] for k in seeds])
        lines.append(f"| {name} | {len(seeds)} | {m1:.2f} m/s ({min(v1.values()):.2f}-{max(v1.values()):.2f}) | {m1 / m0:.2f} "
                     f"| {sum(1 for x in d if x > 0)} / {sum(1 for x in d if x < 0)} | {wilcoxon_p(d):.3f} |")
    lines.append("")
    lines.append("p: the exact two-sided Wilcoxon signed-rank test of the paired mean speeds (same seed).\n")

@table
def label_pair_table(title, base, rows, label, spans):
    # the share of a mode label's windows in the unrewarded runs `base` and in each rewarded group
    # of `rows` (name, runs on the same seeds), over each span (s) from the start: the mean over
    # the seeds, the seeds with a window of it, the ratio of the means, the seeds with more /
    # fewer than their unrewarded twin and the exact Wilcoxon signed-rank p of the paired shares
    def shares(runs_, span):
        out = {}
        for r in runs_:
            w = [l for start, l in windows_of(r) if start < span]
            if w:
                out[r.seed] = w.count(label) / len(w)
        return out
    if not any(shares(base, spans[0])):
        return
    lines.append(f"### {title}\n")
    head = "| reward | seeds |"
    for span in spans:
        head += (f" `{label}`, first {span / 60:.0f} min: mean (seeds with it) | ratio | more / fewer, p |")
    lines.append(head)
    lines.append("|---" * (2 + 3 * len(spans)) + "|")
    for name, runs_ in [("none", base)] + rows:
        row = f"| {name} |"
        for i, span in enumerate(spans):
            v0, v1 = shares(base, span), shares(runs_, span)
            seeds = [k for k in v1 if k in v0]
            if not seeds:
                row += " | | |" if i else " 0 | | | |"
                continue
            if i == 0:
                row += f" {len(seeds)} |"
            m0 = sum(v0[k] for k in seeds) / len(seeds)
            m1 = sum(v1[k] for k in seeds) / len(seeds)
            d = [v1[k] - v0[k] for k in seeds]
            ratio = f"{m1 / m0:.2f}" if m0 > 0 else ("1" if m1 == 0 else "inf")
            p = wilcoxon_p(d)
            test = "" if runs_ is base else (f"{sum(1 for x in d if x > 0)} / {sum(1 for x in d if x < 0)}, "
                                            + (f"p = {p:.3f}" if p >= 0.001 else "p < 0.001"))
            row += (f" {100 * m1:.2f} % ({sum(1 for k in seeds if v1[k] > 0)}) | {'1' if runs_ is base else ratio} "
                    f"| {test} |")
        lines.append(row)
    lines.append("")
    lines.append(f"Windows of 5 s. More / fewer: seeds with a larger / smaller share of `{label}` than their unrewarded "
                 "twin (same seed); p: the exact two-sided Wilcoxon signed-rank test of the paired shares. "
                 + " ".join(f"The first {span / 60:.0f} minutes of a run are the {span / 60:.0f}-minute run itself."
                            for span in spans[:-1])
                 + " (The simulation is deterministic.)\n")

@table
def coupling_table(title, rows, note):
    # per setting: the wave windows, the direction of the joints' phase lag (> 0: each joint
    # behind the next towards the tail, so the wave runs from the tail to the head), the share of
    # `wave` windows whose lag has the sign the coupling asks for (the row's third entry, None
    # for no coupling), the speed
    summaries = [(name, [r for r in group_runs if load(r)], sign) for name, group_runs, sign in rows]
    if not any(rs for _, rs, _ in summaries):
        return
    lines.append(f"### {title}\n")
    lines.append("| coupling | seeds | `wave` windows (median, range) | windows with a lag: > 0 / < 0 | "
                 "`wave` windows: lag > 0 / < 0 | `wave` in the asked direction (median, range; seeds at 70 % or more) "
                 "| mean speed (median, range) |")
    lines.append("|---|---|---|---|---|---|---|")
    for name, rs, sign in summaries:
        if not rs:
            continue
        waves, asked, pos, neg, wpos, wneg = [], [], 0, 0, 0, 0
        for r in rs:
            w = lags_of(r)
            waves.append(sum(1 for l, _ in w if l == "wave") / len(w) if w else 0)
            if sign is not None:
                asked.append(sum(1 for l, g in w if l == "wave" and g is not None and g * sign > 0) / len(w) if w else 0)
            pos += sum(1 for _, g in w if g is not None and g > 0)
            neg += sum(1 for _, g in w if g is not None and g < 0)
            wpos += sum(1 for l, g in w if l == "wave" and g is not None and g > 0)
            wneg += sum(1 for l, g in w if l == "wave" and g is not None and g < 0)
        sp = [load(r)["metrics"]["mean_speed_mps"] for r in rs]
        direction = (f"{'lag > 0' if sign > 0 else 'lag < 0'}: {100 * median(asked):.1f} % "
                     f"({100 * min(asked):.1f}-{100 * max(asked):.1f} %; {sum(1 for a in asked if a >= 0.7)} of {len(asked)})"
                     if sign is not None else "")
        lines.append(f"| {name} | {len(rs)} | {100 * median(waves):.1f} % ({100 * min(waves):.1f}-{100 * max(waves):.1f} %) "
                     f"| {pos} / {neg} | {wpos} / {wneg} | {direction} | {median(sp):.3f} m/s ({min(sp):.3f}-{max(sp):.3f}) |")
    lines.append("")
    lines.append("Windows of 5 s over every seed's run. The lag is the mean phase difference between neighbouring joints "
                 "in the window's dominant frequency (docs/modes.md); it is defined in a window only when most neighbours "
                 f"agree on its sign. {note}\n")

speed_pair_table("Sphere rewarded for speed (reward.kind=speed, scale 1 m/s, average 0.01), held-out seeds 11-20 (5 minutes)",
                 sphere, [("speed", runs("sphere_speed", range(11, 21)))])
speed_pair_table("Sphere rewarded for speed on the open floor (arena.walls=false, as the original's experiment; "
                 "reward.kind=speed, scale 1 m/s, average 1), held-out seeds 11-20 (30 minutes)",
                 runs("sphere_open", range(11, 21)), [("speed", runs("sphere_open_speed", range(11, 21)))])
speed_pair_table("Sphere rewarded for speed on the open floor with a rolling resistance (arena.ground.rolling=0.005 m; "
                 "reward.kind=speed, scale 1 m/s, average 1), held-out seeds 11-20 (30 minutes)",
                 runs("sphere_open_rolling", range(11, 21), kind="none"),
                 [("speed", runs("sphere_open_rolling", range(11, 21), kind="speed"))])
reward_table("Dog rewarded for moving outward (reward.kind=outward, scale 0.1 m/s), held-out seeds 11-30 (2 hours)",
             runs("dog", range(11, 31)), [("outward", runs("dog_outward", range(11, 31))),
                                          ("outward + memory", runs("dog_outward_memory", range(11, 31)))])
reward_table("Dog rewarded for moving outward with the behaviour memory (memory.gain 0.1) against the reward alone, "
             "held-out seeds 11-30 (2 hours)",
             runs("dog_outward", range(11, 31)), [("outward + memory", runs("dog_outward_memory", range(11, 31)))],
             base_name="outward alone")
coupling_table("Planar snake taught by a cross-motor coupling, held-out seeds 11-20 (15 minutes; delay 25 steps, gain 5)", [
    ("none", runs("guide_snake", range(11, 21), coupling="none", shift=1), None),
    ("shift +1", runs("guide_snake", range(11, 21), coupling="shift", shift=1), 1),
    ("shift -1", runs("guide_snake", range(11, 21), coupling="shift", shift=-1), -1)],
    "Settings chosen on tuning seeds (scripts/results/tuning/guide_snake.toml).")
coupling_table("Planar snake taught by the opposite coupling (guide.sign=-1; delay 3 steps, gain 0.25, threshold 0.1), "
               "held-out seeds 11-20 (15 minutes)", [
    ("opposite, shift +1", runs("guide_snake_opposite", range(11, 21), shift=1), -1),
    ("opposite, shift -1", runs("guide_snake_opposite", range(11, 21), shift=-1), 1)],
    "The asked direction: lag < 0 under shift +1, lag > 0 under shift -1 (the sign turns the lag round). "
    "Settings chosen on tuning seeds (scripts/results/tuning/guide_snake_opposite.toml, "
    "tuning/guide_snake_opposite_fine.toml).")
barrier_table("Dog with the DEP brain (brain.kind=dep, dep.kappa=1.1), held-out seeds 11-20", runs("dog_dep", range(11, 21)))
window_line(runs("dog_dep", range(11, 21)))
modes_table("Modes of the dog with the DEP brain, held-out seeds 11-20 (2 hours)", runs("dog_dep", range(11, 21)))
modes_table("Modes of the hexapod, homeokinesis, held-out seeds 11-20 (30 minutes)", runs("hexapod", range(11, 21)))
modes_table("Modes of the hexapod, DEP, held-out seeds 11-20 (30 minutes)", runs("hexapod_dep", range(11, 21)))
modes_table("Modes of the planar snake, DEP, held-out seeds 11-20 (5 minutes)", runs("snake_planar_dep", range(11, 21)))

# the modes, per body, and the paper's claims as rows
modes_table("Modes of the dog, held-out seeds 11-30 (2 hours; windows of 5 s)", held_out, after=3600)
modes_table("Modes of the hippodog, held-out seeds 11-20 (1 hour)", hippodog)
for k in kinds:
    modes_table(f"Modes of the {k} snake, seeds 11-20 ({30 if k == 'hurling' else 5} minutes)", snakes[k])
modes_table("Modes of the 25-servo long snake, seeds 11-20 (5 minutes)", runs("long_snake", range(11, 21)))
modes_table("Modes of the sphere, seeds 11-20 (5 minutes)", sphere)
modes_table("Modes of the sphere on the open floor (arena.walls=false), held-out seeds 11-20 (30 minutes)",
            runs("sphere_open", range(11, 21)))
modes_table("Modes of the sphere on the open floor rewarded for spinning (reward.kind=spin, scale 3 rad/s, "
            "average 0.01), held-out seeds 11-20 (30 minutes)", runs("sphere_open_spin", range(11, 21)))
modes_table("Modes of the sphere on the open floor without its spin friction (sphere.spin_friction=0), "
            "held-out seeds 11-20 (30 minutes)", runs("sphere_open_spin_free", range(11, 21), kind="none"))
modes_table("Modes of the sphere on the open floor without its spin friction, rewarded for spinning "
            "(reward.kind=spin, scale 3 rad/s, average 0.01), held-out seeds 11-20 (30 minutes)",
            runs("sphere_open_spin_free", range(11, 21), kind="spin"))
for first, last in ((11, 30), (31, 50), (11, 50)):
    seeds_ = range(first, last + 1)
    label_pair_table("Sphere on the open floor without its spin friction, rewarded with `pirouette` (reward.kind=pirouette, "
                     "scale 1 rad/s, average 1) and with the original's `spin` (reward.kind=spin, scale 3 rad/s, average 1), "
                     f"held-out seeds {first}-{last} (60 minutes)",
                     runs("sphere_open_pirouette", seeds_, kind="none"),
                     [("pirouette", runs("sphere_open_pirouette", seeds_, kind="pirouette")),
                      ("spin", runs("sphere_open_spin_hour", seeds_))],
                     "pirouette", (1800, 3600))
modes_table("Modes of the sphere on the open floor without its spin friction, rewarded with `pirouette` "
            "(reward.kind=pirouette, scale 1 rad/s, average 1), held-out seeds 11-50 (60 minutes)",
            runs("sphere_open_pirouette", range(11, 51), kind="pirouette"))
modes_table("Modes of the sphere on the open floor without its spin friction, rewarded with the original's `spin` "
            "(reward.kind=spin, scale 3 rad/s, average 1), held-out seeds 11-50 (60 minutes)",
            runs("sphere_open_spin_hour", range(11, 51)))
modes_table("Modes of the wheeled robot, seeds 11-20 (5 minutes)", wheeled)
modes_table("Modes of the rocking stamper, seeds 11-20 (10 minutes)", stamper)

# the stamper over its mass ratio and foot spacing: the modes that appear, per setting
lines.append("### The stamper's modes over its mass ratio and foot spacing, seeds 11-13 (10 minutes)\n")
lines.append("| mass ratio | foot spacing (m) | modes that appear (seeds with a window of it) | rock / stamp / rest fraction (median) |")
lines.append("|---|---|---|---|")
for r in ("0.2", "0.4", "0.8"):
    for f in ("0.12", "0.18", "0.24"):
        setting = runs("stamper_grid", (11, 12, 13), mass_ratio=r, foot_spacing=f)
        got = [s for s in map(load, setting) if s and "modes" in s["metrics"]]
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
late = lambda group_runs, l: median([sum(1 for t, x in windows_of(r) if t >= 3600 and x == l) /
                                      max(1, sum(1 for t, _ in windows_of(r) if t >= 3600))
                                      for r in group_runs if load(r)])
jf = [v for v in first_times(held_out, "jump") if v is not None]
hf = [v for v in first_times(held_out, "hop") if v is not None]
jumps_late = sum(1 for r in held_out if load(r) and any(t >= 3600 and l == "jump" for t, l in windows_of(r)))
hops_late = sum(1 for r in held_out if load(r) and any(t >= 3600 and l == "hop" for t, l in windows_of(r)))
claim("the dog jumps after about an hour", "a `jump` window in the second hour", held_out, jumps_late, 20,
      lambda: f"first `jump` window {mins(jf)}; {100 * late(held_out, 'jump'):.1f} % of the second hour's windows")
claim("... and hops on its hind legs for quite some time", "a `hop` window in the second hour", held_out,
      hops_late, 20,
      lambda: f"first `hop` window {mins(hf)}; {100 * late(held_out, 'hop'):.2f} % of the second hour's windows, "
              f"`rear` {100 * late(held_out, 'rear'):.2f} %")
for label, what in (("coiled", "snakes coil"), ("hurl", "snakes hurl"), ("jump", "snakes jump")):
    best = max(kinds, key=lambda k: seeds_with(snakes[k], [label]))
    counts = ", ".join(f"{k} {seeds_with(snakes[k], [label])}" for k in kinds)
    claim(what, f"a `{label}` window (best snake: {best})", [r for k in kinds for r in snakes[k]],
          seeds_with(snakes[best], [label]), 10, lambda: f"seeds with one, per snake: {counts}")
rolls = ["roll_x+", "roll_x-", "roll_y+", "roll_y-", "roll_z+", "roll_z-"]
roll_runs = [longest_run(windows_of(r), rolls) for r in sphere if load(r)]
claim("the sphere has stable rolling modes", "rolling about one body axis for 2 windows (10 s) in a row",
      sphere, sum(r >= 2 for r in roll_runs), 10,
      lambda: f"longest rolling run {median(roll_runs) * 5:.0f} s median ({min(roll_runs) * 5:.0f}-{max(roll_runs) * 5:.0f}); "
      f"`roll_*` {100 * median([sum((load(r)['metrics']['modes']['fractions'].get(x) or 0) for x in rolls) for r in sphere if load(r)]):.0f} % "
      f"of the windows, `curve` {100 * median([load(r)['metrics']['modes']['fractions'].get('curve') or 0 for r in sphere if load(r)]):.0f} %")
claim("the stamper rocks", "a `rock` window", stamper, seeds_with(stamper, ["rock"]), 10,
      lambda: f"first `rock` window {mins([v for v in first_times(stamper, 'rock') if v is not None])}")
claim("the stamper stamps", "a `stamp` window", stamper, seeds_with(stamper, ["stamp"]), 10,
      lambda: f"first `stamp` window {mins([v for v in first_times(stamper, 'stamp') if v is not None])}")
lines.append("### The paper's claims, on the held-out seeds\n")
lines.append("Held: shown in at least 80 % of the seeds; partly held: in at least 30 %; failed: fewer.\n")
lines.append("| claim | shown by | seeds | numbers | verdict |")
lines.append("|---|---|---|---|---|")
lines.extend(claims)
lines.append("")

# a picture of every mode from a real run: the first held-out seed with a window of it, in the
# middle of its longest stretch of that label, re-run to that moment with one frame drawn there
def picture_args(run):
    # the run's program and its own options, from the command line in its group's runs.tsv
    # without the options the sweep sets (and --quiet): the picture sets its own
    cmd = shlex.split(run.row["command"])
    extra, i = [], 1
    while i < len(cmd):
        if cmd[i] in ("--simtime", "--seed", "--out", "--checkpoint-every"):
            i += 2
            continue
        if cmd[i] != "--quiet":
            extra.append(cmd[i])
        i += 1
    return os.path.basename(cmd[0]), extra

modes_dir = os.path.join(os.path.dirname(doc), "images", "modes")
os.makedirs(modes_dir, exist_ok=True)
# the last generation's pictures go, unless only some groups were run: then they are replaced
for old in ([] if partial else os.listdir(modes_dir)):
    if old.endswith(".png"):
        os.remove(os.path.join(modes_dir, old))
# the camera of each family: as the programs have it, but close enough to fill the frame
camera = lambda d, h: ["--set", f"camera.distance={d}", "--set", f"camera.height={h}"]
families = [("legged", "dog or hippodog", held_out + hippodog, []),
            ("snake", "snake", [r for k in kinds for r in snakes[k]], camera(9, 6)),
            ("sphere", "sphere", sphere, []),
            ("wheeled", "wheeled robot", wheeled, camera(1.6, 1.0)),
            ("stamper", "stamper", stamper, camera(1.2, 0.6))]
# with --only, a family none of whose groups ran keeps its line of pictures as the document has it
pictures_title = "### Pictures of the modes"
kept_pictures = {}
if partial and os.path.exists(doc):
    was_text = open(doc).read()
    if pictures_title in was_text:
        section = was_text.split(pictures_title, 1)[1].split("\n### ", 1)[0]
        for family, _, _, _ in families:
            kept_pictures[family] = " ".join(l for l in section.splitlines() if f"(images/modes/{family}_" in l)
lines.append(pictures_title + "\n")
lines.append("Each from the first held-out seed that shows the mode, drawn in the middle of its longest "
             "stretch of windows under that label; a mode no seed shows has no picture.\n")
for family, body, family_runs, view in families:
    if partial and not any(r.group in only for r in family_runs):
        lines.append(kept_pictures.get(family, "") + "\n")
        continue
    # this family's pictures are drawn anew: its old ones go (a mode no seed shows now has none)
    for old in os.listdir(modes_dir) if partial else []:
        if old.startswith(family + "_") and old.endswith(".png"):
            os.remove(os.path.join(modes_dir, old))
    shown = []
    labels = []
    for r in family_runs:
        s = load(r)
        if s and "modes" in s["metrics"]:
            labels = [l for l in s["metrics"]["modes"]["fractions"] if l != "irregular"]
            break
    for label in labels:
        for r in family_runs:
            w = windows_of(r)
            best, best_at, run, at = 0, None, 0, None
            for i, (start, l) in enumerate(w):
                run, at = (run + 1, at) if l == label else (0, None)
                if run == 1:
                    at = i
                if run > best:
                    best, best_at = run, at
            if not best or r.row is None:
                continue
            mid = (w[best_at][0] + w[best_at + best - 1][0]) / 2 + 2.5
            prog, extra = picture_args(r)
            seed = r.row["seed"]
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
                shown.append(f"![{body} `{label}`: {r.label}, seed {seed}, {mid / 60:.1f} min]"
                             f"(images/modes/{family}_{safe}.png)")
            break
    lines.append(" ".join(shown) + "\n")

# the hexapod's steps under either brain: seed 11 run to 10 minutes with a checkpoint there (before
# the homeokinetic hexapod's falls, from 15 minutes on), then resumed for half a second with 16
# frames a second, the eight frames tiled 4 x 2 by ffmpeg
lines.append("### The hexapod's steps under either brain\n")
# it reads these groups alone (not what the pictures above read)
groups_of["### The hexapod's steps under either brain"] = {"hexapod", "hexapod_dep"}
lines.append("Seed 11 at 10 minutes, eight frames 1/16 s apart (left to right, then the second row).\n")
shown = []
for group, brain in (("hexapod", "homeokinesis"), ("hexapod_dep", "DEP")):
    r = Run(group, 11)
    if r.row is None or not shutil.which("ffmpeg"):
        continue
    prog, extra = picture_args(r)
    common = [os.path.join(bin_dir, prog), "--quiet", "--seed", "11", "--no-plots", "--size", "400x300"] + extra + camera(1.2, 0.7)
    pic = os.path.join(out, "pictures", f"{group}_steps")
    shutil.rmtree(pic, ignore_errors=True)
    ok = subprocess.run(common + ["--simtime", "600s", "--checkpoint-every", "600s", "--out", pic + "/a"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0
    ok = ok and subprocess.run(common + ["--simtime", "600.5s", "--resume", pic + "/a/checkpoint.json", "--frames",
                                         "--fps", "16", "--out", pic + "/b"],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode == 0
    dst = os.path.join(modes_dir, f"{group}_steps.png")
    ok = ok and subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-i", pic + "/b/frames/frame_%06d.png",
                                "-vf", "tile=4x2", "-frames:v", "1", dst]).returncode == 0
    if ok:
        shown.append(f"![hexapod, {brain}, seed 11, 10 min: eight frames 1/16 s apart](images/modes/{group}_steps.png)")
lines.append("\n\n".join(shown) + "\n")

# the pictures: copied as they are (gnuplot's PNGs are small) into docs/images/results; the
# dog's survival curves are collect's (OUT/dog/survival.png)
pictures = [(Run("dog", 11), "track.png", "dog, seed 11: track over the barrier rings"),
            (Run("dog", 11), "learning.png", "dog, seed 11: feedback strength, TLE and model error"),
            (Run("hippodog", 11), "track.png", "hippodog, seed 11: track"),
            (Run("snake", 11, kind="servo3d"), "sensors.png", "3D servo snake, seed 11: joint angles"),
            (Run("sphere", 11), "track.png", "sphere, seed 11: track in the walled square"),
            (Run("wheeled", 11), "track.png", "wheeled robot, seed 11: track in the walled square"),
            (Run("stamper", 12), "sensors.png", "rocking stamper, seed 12: the arm busy from about 3 minutes on; the rocks are the bursts of roll and roll rate")]
images = os.path.join(os.path.dirname(doc), "images", "results")
lines.append("### Plots\n")
# the pictures of the last generation go (these are the ones the text shows), unless only
# some groups were run: then they are replaced
for old in ([] if partial else os.listdir(images)):
    if old.endswith(".png"):
        os.remove(os.path.join(images, old))
survival = os.path.join(out, "dog", "survival.png")
if os.path.exists(survival):
    shutil.copyfile(survival, os.path.join(images, "dog_survival.png"))
    lines.append("![dog, held-out seeds 11-30: per barrier, the fraction of the runs that had not crossed it yet "
                 "over simulated time (Kaplan-Meier; playful-sweep collect)](images/results/dog_survival.png)\n")
for run, png, caption in pictures:
    src = None if run.dir is None else os.path.join(run.dir, png)
    if src is None or not os.path.exists(src):
        continue
    dst_name = f"{run.name}_{png}"
    dst = os.path.join(images, dst_name)
    shutil.copyfile(src, dst)
    lines.append(f"![{caption}](images/results/{dst_name})\n")

settle_inline()
begin, end = "<!-- results:begin -->", "<!-- results:end -->"
text = open(doc).read() if os.path.exists(doc) else f"# Results\n\n{begin}\n{end}\n"
if begin not in text or end not in text:
    text += f"\n{begin}\n{end}\n"
head, rest = text.split(begin, 1)
was, tail = rest.split(end, 1)
body = "\n".join(lines) + "\n"

def sections(block):
    # a block's "### " sections in order: (title, text), the text before the first under ""
    out, title, part = [], "", []
    for line in block.splitlines(keepends=True):
        if line.startswith("### "):
            out.append((title, "".join(part)))
            title, part = line.strip(), []
        part.append(line)
    out.append((title, "".join(part)))
    return [(t, x) for t, x in out if t or x.strip()]

if partial:
    # only some groups ran: each table of theirs replaces its namesake, the others stay; a new
    # table goes after the one it follows now; the plots keep the old pictures and add the new
    # a table counts as made now when every group it reads was run now
    made = sections(body)
    fresh = {t: x for t, x in made if groups_of.get(t) and groups_of[t] <= only or t in ("### Plots", pictures_title)}
    merged = [(t, fresh.get(t, x)) for t, x in sections(was)]
    known = {t for t, _ in merged}
    for i, (t, x) in enumerate(made):
        if t not in fresh or t in known:
            continue
        # after the nearest table before it (in the order made now) that the document has
        after = len(merged) - 1
        for k in range(i - 1, -1, -1):
            at = [j for j, (u, _) in enumerate(merged) if u == made[k][0]]
            if at:
                after = at[0]
                break
        merged.insert(after + 1, (t, x))
        known.add(t)
    plots = "### Plots"
    if plots in dict(sections(was)) and plots in fresh:
        kept = [l for l in dict(sections(was))[plots].splitlines(keepends=True)]
        kept += [l for l in fresh[plots].splitlines(keepends=True) if l.startswith("![") and l not in kept]
        merged = [(t, "".join(kept) if t == plots else x) for t, x in merged]
    ending = body[len(body.rstrip("\n")):]
    body = "".join(x.rstrip("\n") + "\n\n" for _, x in merged).strip("\n") + ending
open(doc, "w").write(head + begin + "\n\n" + body + "\n" + end + tail)
print("wrote", doc)
PY
# the plots of docs/guided.md, from the same runs
"$root/scripts/guided-pictures.sh" "$out"
