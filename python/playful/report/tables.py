"""The tables of one group of runs each (docs/results.md): a function per kind, given the
runs' data and the table's definition (scripts/results/tables/*.toml), returning the table's
markdown lines. A table whose runs have not run has a row "missing" per run, but for the modes,
which give None then (no table).

Kinds: barrier (the barrier programs, a row per seed), timeline (the dog's), motion (a row per
run), head (the hurling snake's head), rocking (the stamper), modes (a row per mode label),
brains (a row per body and brain), grid_modes (the modes over a grid of two settings).
"""

from __future__ import annotations

from .stats import fmt, median, spread

# the original's windows (docs/bodies.md): first barrier after 3-14 min, second after 10-80 min
WINDOWS = [(180, 840), (600, 4800)]


def _in_windows(crossed):
    """whether the first two crossings fall within the original's windows"""
    return all(crossed[i] is not None and lo <= crossed[i] <= hi
               for i, (lo, hi) in enumerate(WINDOWS))


def window_line(runs):
    """The sentences below a barrier table: the seeds within the original's windows, the third
    barrier, the mean activity."""
    summaries = [r.summary for r in runs if r.summary]
    # the paper's first three barriers (padded when an arena has fewer)
    crossed = [s["metrics"].get("barrier_crossed_s", []) + [None] * 3 for s in summaries]
    both = sum(_in_windows(c) for c in crossed)
    third = sum(c[2] is not None for c in crossed)
    third_hour = sum(c[2] is not None and c[2] <= 3600 for c in crossed)
    activity = [s["metrics"]["mean_activity"] for s in summaries
                if s["metrics"].get("mean_activity") is not None]
    line = (f"First two barriers within the original's windows (3-14 min, 10-80 min): {both} of "
            f"{len(crossed)} seeds. Third barrier crossed: {third} of {len(crossed)} ({third_hour} "
            "within the first hour).")
    if activity:
        line += (f" Mean activity {sum(activity) / len(activity):.3f} "
                 f"({min(activity):.3f}-{max(activity):.3f}).")
    return line


def barrier(data, d):
    """A row per seed: leaving rest, each barrier's crossing (as many as the arena has), the
    rings, the falls; the hippodog's (runs with median_recovery_s) three more columns. With
    ``windows = true`` the window line below."""
    runs = data.runs(d["runs"])
    summaries = [r.summary for r in runs]
    count = max([len(s["metrics"].get("barrier_crossed_s", [])) for s in summaries if s] or [3])
    recovery = any(s and "median_recovery_s" in s["metrics"] for s in summaries)
    lines = [f"### {d['title']}", "",
             "| seed | status | left rest | "
             + "".join(f"barrier {i + 1} crossed | " for i in range(count))
             + "final ring | max ring | falls / recoveries | longest fall | "
             + ("median recovery | activity | activity standing | " if recovery else "")
             + "fallen | TLE (last min) | model error (last min) |",
             "|---" * (count + 10 + 3 * recovery) + "|"]
    for r, s in zip(runs, summaries):
        if s is None:
            lines.append(f"| {r.name} | missing |" + " |" * (count + 8 + 3 * recovery))
            continue
        m = s["metrics"]
        c = m.get("barrier_crossed_s", [])
        c = c + [None] * (count - len(c))
        med = m.get("median_recovery_s")
        extra = (f"| {'none' if med is None else fmt(med) + ' s'} | {fmt(m.get('mean_activity'))} "
                 f"| {fmt(m.get('mean_activity_standing'))} " if recovery else "")
        lines.append(
            f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) "
            f"| {fmt(m.get('left_rest_s'))} s "
            + "".join(f"| {fmt(v, 'min')} " for v in c)
            + f"| {fmt(m.get('final_ring'))} | {fmt(m.get('max_ring'))} "
            f"| {fmt(m.get('falls'))} / {fmt(m.get('recoveries'))} "
            f"| {fmt(m.get('longest_fall_s'))} s "
            + extra + f"| {100 * (m.get('fallen_fraction') or 0):.1f} % "
            f"| {fmt(m.get('mean_tle_last_min'))} | {fmt(m.get('mean_model_error_last_min'))} |")
    if d.get("windows"):
        lines += ["", window_line(runs)]
    return lines


def timeline(data, d):
    """The dog's timeline, a row per seed: leaving rest, the crossings, the lingering in ring 1,
    a foot on a barrier, jumps, rears and hops; their spreads below."""
    runs = data.runs(d["runs"])
    summaries = [r.summary for r in runs if r.summary]
    lines = [f"### {d['title']}", "",
             "| seed | left rest (s) | barrier 1 (min) | barrier 2 (min) | barrier 3 (min) "
             "| lingered in ring 1 (min) | foot on a barrier in ring 1 | jumps (first, min) "
             "| rears (first, min) | rear time (s) | hop bouts |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for s in summaries:
        m = dict(s["metrics"], **s["metrics"].get("modes", {}))
        c = (m.get("barrier_crossed_s") or []) + [None] * 3
        linger = (m.get("linger_s") or [None])[0]
        touch = ((m.get("foot_on_barrier_fraction") or []) + [None, None])[1]
        rows.append((m.get("left_rest_s"), c[0], c[1], c[2], linger, touch))

        def cell(v, k=60, digits=1):
            return "never" if v is None else f"{v / k:.{digits}f}"

        def first(k):
            return "" if m.get(k) is None else f" ({m[k] / 60:.0f})"

        touched = "" if touch is None else f"{100 * touch:.0f} %"
        lines.append(f"| {s['seed']} | {cell(m.get('left_rest_s'), 1, 0)} | {cell(c[0])} "
                     f"| {cell(c[1])} "
                     f"| {cell(c[2])} | {cell(linger)} | {touched} "
                     f"| {fmt(m.get('jumps'))}{first('first_jump_s')} "
                     f"| {fmt(m.get('rears'))}{first('first_rear_s')} "
                     f"| {fmt(m.get('rear_s'))} | {fmt(m.get('hop_bouts'))} |")
    cols = list(zip(*rows)) if rows else [[]] * 6
    touches = [None if t is None else 100 * t for t in cols[5]]
    lines += ["", f"Left rest: {spread(cols[0], 's', 1, 0)}. "
              f"Barrier 1: {spread(cols[1], 'min', 60)}. Barrier 2: {spread(cols[2], 'min', 60)}. "
              f"Barrier 3: {spread(cols[3], 'min', 60)}. "
              f"Lingered in ring 1: {spread(cols[4], 'min', 60)}; "
              "the original software 6-70, median 42. "
              f"A foot on a barrier in ring 1: {spread(touches, '%', 1, 0)} of the time there."]
    return lines


def motion(data, d):
    """A row per run: leaving rest, distance, speed, displacement, activity, TLE, model error."""
    runs = data.runs(d["runs"])
    lines = [f"### {d['title']}", "",
             "| run | seed | status | left rest | distance | mean speed | net displacement "
             "| mean activity "
             "| TLE (last min) | model error (last min) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        s = r.summary
        if s is None:
            lines.append(f"| {r.name} | | missing | | | | | | | |")
            continue
        m = s["metrics"]
        lines.append(
            f"| {r.label} | {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) "
            f"| {fmt(m.get('left_rest_s'))} s | {fmt(m.get('path_length_m'))} m "
            f"| {fmt(m.get('mean_speed_mps'))} m/s "
            f"| {fmt(m.get('net_displacement_m'))} m | {fmt(m.get('mean_activity'))} "
            f"| {fmt(m.get('mean_tle_last_min'))} | {fmt(m.get('mean_model_error_last_min'))} |")
    return lines


def head(data, d):
    """The hurling snake's head (HeadMotionMetrics), a row per seed: its path per minute, the
    least minute against the median, still and jammed minutes, bursts; the goal of issue 17 (no
    minute under 5 % of the median and a burst in the last 10 minutes) met or not."""
    runs = data.runs(d["runs"])
    lines = [f"### {d['title']}", "",
             "| seed | left rest | head path | median per minute | least minute / median "
             "| still minutes "
             "| jammed minutes | bursts | bursts, last 10 min | goal |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    met = done = 0
    for r in runs:
        s = r.summary
        if s is None:
            lines.append(f"| {r.seed} | missing | | | | | | | | |")
            continue
        m = s["metrics"]
        ratio, last = m.get("head_window_min_ratio"), m.get("head_bursts_last")
        rest = m.get("left_rest_s")
        good = ratio is not None and ratio >= 0.05 and (last or 0) > 0
        done += 1
        met += good
        lines.append(
            f"| {s['seed']} | {fmt(rest)}{'' if rest is None else ' s'} "
            f"| {fmt(m.get('head_path_length_m'))} m "
            f"| {fmt(m.get('head_window_median_m'))} m | {fmt(ratio)} "
            f"| {fmt(m.get('head_still_windows'))} "
            f"| {fmt(m.get('head_jammed_windows'))} | {fmt(m.get('head_bursts'))} | {fmt(last)} "
            f"| {'met' if good else 'not met'} |")
    lines += ["", f"Goal met in {met} of {done} seeds."]
    return lines


def rocking(data, d):
    """The stamper, a row per seed: leaving rest, the first stamp and rock, roll, rates, falls."""
    runs = data.runs(d["runs"])
    lines = [f"### {d['title']}", "",
             "| seed | status | left rest (s) | first stamp (s) | first rock (s) | roll max (deg) "
             "| roll RMS (deg) | rocks per min | stamps per min | falls |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        s = r.summary
        if s is None:
            lines.append(f"| {r.name} | missing |" + " |" * 8)
            continue
        m = dict(s["metrics"], **s["metrics"].get("modes", {}))
        lines.append(f"| {s['seed']} | {s['status']} ({s['simulated_s'] / 60:.0f} min) "
                     f"| {fmt(m.get('left_rest_s'))} "
                     f"| {fmt(m.get('first_stamp_s'))} | {fmt(m.get('first_rock_s'))} "
                     f"| {fmt(m.get('roll_max_deg'))} "
                     f"| {fmt(m.get('roll_rms_deg'))} | {fmt(m.get('rocks_per_min'))} "
                     f"| {fmt(m.get('stamps_per_min'))} "
                     f"| {fmt(m.get('falls'))} |")
    return lines


def _time(v):
    """a first window's time: s under 10 minutes, else min"""
    return f"{v:.0f} s" if v < 600 else f"{v / 60:.1f} min"


def modes(data, d):
    """A row per mode label: the seeds that show it, its median fraction, its first window; with
    ``after`` (s) its median fraction of the windows from then on. Below, a row of the runs'
    other mode measures (medians over the seeds of each run's mean over its windows)."""
    runs = [r for r in data.runs(d["runs"]) if r.summary and "modes" in r.summary["metrics"]]
    if not runs:
        return None
    after = d.get("after")
    labels = list(runs[0].summary["metrics"]["modes"]["fractions"].keys())
    header = "| label | seeds with it | fraction (median, range) | first window (median, range) |"
    if after is not None:
        header += f" fraction after {after / 60:.0f} min (median) |"
    lines = [f"### {d['title']}", "", header, "|---" * (5 if after is not None else 4) + "|"]
    for label in labels:
        fr = [r.summary["metrics"]["modes"]["fractions"].get(label) or 0 for r in runs]
        first = [r.summary["metrics"]["modes"]["first_s"].get(label) for r in runs]
        seen = [f for f in first if f is not None]
        when = f"{_time(median(seen))} ({_time(min(seen))}-{_time(max(seen))})" if seen else "never"
        row = (f"| {label} | {len(seen)} of {len(runs)} | {100 * median(fr):.1f} % "
               f"({100 * min(fr):.1f}-{100 * max(fr):.1f} %) | {when} |")
        if after is not None:
            late = []
            for r in runs:
                w = [lab for start, lab in r.windows if start >= after]
                late.append(w.count(label) / len(w) if w else 0)
            row += f" {100 * median(late):.1f} % |"
        lines.append(row)
    mm = [r.summary["metrics"]["modes"] for r in runs]

    def g(k):
        return median([x[k] for x in mm if x.get(k) is not None])

    lines += ["", "| switches per min | dominant frequency (Hz) | participation ratio "
              "| predictive information (nats) | unstable eigenvalues of L |",
              "|---|---|---|---|---|",
              f"| {g('switches_per_min'):.2f} | {g('mean_dominant_hz'):.2f} "
              f"| {g('mean_participation'):.2f} "
              f"| {g('mean_pi_nats'):.1f} | {g('mean_unstable'):.2f} |"]
    return lines


def brains(data, d):
    """The brains side by side, a row per body and brain (``[[block.rows]]``: body, brain,
    runs): medians over the seeds of speed, activity, falls, crossings, modes, gait."""
    lines = [f"### {d['title']}", "",
             "| body | brain | seeds | left rest (s) | mean speed (m/s) | activity | fallen "
             "| barriers 1 / 2 / 3 "
             "crossed (median min) | modes (median fraction, 5 % or more) | steady gait "
             "| stride (s) "
             "| phase lock | dominant (Hz) |",
             "|---" * 13 + "|"]
    for row in d["rows"]:
        got = [r for r in data.runs(row["runs"]) if r.summary]
        if not got:
            lines.append(f"| {row['body']} | {row['brain']} | missing |" + " |" * 10)
            continue
        ms = [r.summary["metrics"] for r in got]

        def med(k, modes_part=False):
            values = ((m.get("modes") or {}).get(k) if modes_part else m.get(k) for m in ms)
            return median([v for v in values if v is not None])

        def num(v, digits):
            return "" if v is None else f"{v:.{digits}f}"

        def pct(v, digits):
            return "" if v is None else f"{100 * v:.{digits}f} %"

        crossed = ""
        if any("barrier_crossed_s" in m for m in ms):
            parts = []
            for i in range(3):
                c = [m["barrier_crossed_s"][i] for m in ms
                     if len(m.get("barrier_crossed_s") or []) > i
                     and m["barrier_crossed_s"][i] is not None]
                parts.append(f"{len(c)} ({median(c) / 60:.1f})" if c else "0")
            crossed = " / ".join(parts)
        labels = list(ms[0].get("modes", {}).get("fractions", {}).keys())
        fr = {lab: median([(m.get("modes") or {}).get("fractions", {}).get(lab) or 0 for m in ms])
              for lab in labels}
        top = ", ".join(f"{lab} {100 * v:.0f} %"
                        for lab, v in sorted(fr.items(), key=lambda x: -x[1])
                        if v >= 0.05)
        # stride and lock: medians over the windows of every run that stepped
        strides = [float(w["stride_s"]) for r in got for w in r.mode_rows if w.get("stride_s")]
        locks = [float(w["phase_lock"]) for r in got for w in r.mode_rows if w.get("phase_lock")]
        lines.append(f"| {row['body']} | {row['brain']} | {len(got)} "
                     f"| {num(med('left_rest_s'), 0)} "
                     f"| {num(med('mean_speed_mps'), 3)} | {num(med('mean_activity'), 2)} "
                     f"| {pct(med('fallen_fraction'), 1)} | {crossed} | {top} "
                     f"| {pct(med('steady_gait_fraction', True), 0)} | {num(median(strides), 2)} "
                     f"| {num(median(locks), 2)} | {num(med('mean_dominant_hz', True), 2)} |")
    lines += ["", "Medians over the seeds. Fallen: the share of the run's time. Steady gait: "
              "windows "
              "moving on phase-locked footfalls, named pattern or not (docs/modes.md). Stride and "
              "phase "
              "lock: medians over every window with a stride. Dominant: the sensors' dominant "
              "frequency, "
              "the median of the runs' window means."]
    return lines


def grid_modes(data, d):
    """The modes over a grid of two settings (``rows`` and ``columns``: a grid key and its
    values each, as runs.tsv has them), a row per pair: the labels that appear (the seeds with
    a window of each) and the median fractions of ``labels``."""
    ((rk, rvalues),), ((ck, cvalues),) = d["rows"].items(), d["columns"].items()
    shown = d["labels"]
    lines = [f"### {d['title']}", "",
             f"| {d['headers'][0]} | {d['headers'][1]} "
             "| modes that appear (seeds with a window of it) "
             f"| {' / '.join(shown)} fraction (median) |",
             "|---|---|---|---|"]
    for rv in rvalues:
        for cv in cvalues:
            sel = dict(d["runs"], grid={rk: rv, ck: cv})
            got = [r.summary for r in data.runs(sel)
                   if r.summary and "modes" in r.summary["metrics"]]
            if not got:
                lines.append(f"| {rv} | {cv} | missing | |")
                continue
            seen = {}
            for s in got:
                for label, v in s["metrics"]["modes"]["fractions"].items():
                    if v:
                        seen[label] = seen.get(label, 0) + 1
            medians = [median([s["metrics"]["modes"]["fractions"].get(lab) or 0 for s in got])
                       for lab in shown]
            fractions = " / ".join(f"{100 * v:.0f}" for v in medians)
            appear = ", ".join(f"{lab} ({c})"
                               for lab, c in sorted(seen.items(), key=lambda x: -x[1]))
            lines.append(f"| {rv} | {cv} | {appear} | {fractions} % |")
    return lines


KINDS = {"barrier": barrier, "timeline": timeline, "motion": motion, "head": head,
         "rocking": rocking, "modes": modes, "brains": brains, "grid_modes": grid_modes}
