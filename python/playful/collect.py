"""playful-sweep collect (docs/sweeps.md, "What collect writes"): a sweep folder's runs as one
table (sweep.csv: every metric flattened), the settings side by side and their statistics
(sweep.md) and the barrier crossings as survival curves (survival.png, drawn by gnuplot).

    rows = collect("out/results/dog")   # writes the three files; the number of runs
"""

from __future__ import annotations

import csv
import io
import itertools
import math
import os
import re
import shutil
import statistics
import subprocess
import sys

from .runs import FINAL, current_metrics, read_json, read_runs, run_folder, run_state


def write_atomically(path, text):
    """Writes `path` through a part file renamed into place."""
    part = path + ".part"
    with open(part, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(part, path)



def flatten(value, prefix, out):
    """Flattens nested objects and arrays into out[prefix.key] and out[prefix.i]."""
    if isinstance(value, dict):
        for k, v in value.items():
            flatten(v, f"{prefix}.{k}", out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            flatten(v, f"{prefix}.{i}", out)
    else:
        out[prefix] = value


def cell(value):
    """A value as a CSV cell: empty for null, true/false, numbers in full."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def number(value):
    """The value as a finite float, or None (null, booleans, strings)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) else None


def describe(values):
    """n, median, first and third quartile, min and max of a list of numbers (the quartiles
    interpolated linearly between order statistics, statistics.quantiles' inclusive method)."""
    v = sorted(values)
    if len(v) == 1:
        q1 = med = q3 = v[0]
    else:
        q1, med, q3 = statistics.quantiles(v, n=4, method="inclusive")
    return {"n": len(v), "median": med, "q1": q1, "q3": q3, "min": v[0], "max": v[-1]}


def kaplan_meier(events):
    """The survival curve of (time, happened) pairs: [(t, S(t))] from (0, 1), one step per
    event time; a run whose event did not happen is censored at its time."""
    at_risk = len(events)
    curve = [(0.0, 1.0)]
    s = 1.0
    for t, group in itertools.groupby(sorted(events, key=lambda e: (e[0], not e[1])),
                                      key=lambda e: e[0]):
        group = list(group)
        d = sum(1 for _, happened in group if happened)
        if d:
            s *= 1 - d / at_risk
            curve.append((t, s))
        at_risk -= len(group)
    # the curve goes on to the last run's end
    end = max(t for t, _ in events)
    if end > curve[-1][0]:
        curve.append((end, s))
    return curve


def km_median(curve):
    """The first time the survival falls to 0.5 or below, or None."""
    for t, s in curve[1:]:
        if s <= 0.5:
            return t
    return None


def fmt(x):
    """A number for the tables: 4 significant digits."""
    if x is None:
        return "-"
    return f"{x:.4g}"


def fmt3(x):
    """A number for the overview: 3 significant digits, whole numbers from 1000 on."""
    return f"{x:.0f}" if abs(x) >= 1000 else f"{x:.3g}"


def short(column):
    """A column's name in the tables: without its `metrics.`."""
    return column[len("metrics."):] if column.startswith("metrics.") else column


# the overview's first metrics, when they differ between runs
HEADLINE = ("metrics.fallen_fraction", "metrics.barriers_crossed", "metrics.path_length_m",
            "metrics.net_displacement_m", "metrics.mean_speed_mps", "metrics.mean_tle_last_min")
OVERVIEW_METRICS = 8
NOT_IN_OVERVIEW = ("simulated_s", "wall_s")


def constants(values, columns, min_runs=2, zero_only=False):
    """The columns whose value is the same number in every one of `values` (dicts of floats;
    at least min_runs of them), and only zeros when zero_only: {column: value}."""
    if len(values) < max(1, min_runs):
        return {}
    out = {}
    for c in columns:
        vs = {v.get(c) for v in values}
        if len(vs) == 1 and None not in vs:
            (x,) = vs
            if not zero_only or x == 0:
                out[c] = x
    return out


def constants_text(const):
    """{column: value} as one sentence's list: `0 for a, b; 5 for c`."""
    by_value = {}
    for c, x in const.items():
        by_value.setdefault(x, []).append(f"`{short(c)}`")
    return "; ".join(f"{fmt(x)} for {', '.join(cs)}" for x, cs in by_value.items())


def overview_columns(ok_values, by_setting, columns):
    """The overview's metrics: those with a number in every ok run and not the same in all,
    at most OVERVIEW_METRICS. HEADLINE first, then the rest by how far apart the settings'
    medians are for the spread within the settings. A metric equal to an earlier one in every
    run is left out."""
    candidates = []
    for c in sorted(columns, key=lambda c: HEADLINE.index(c) if c in HEADLINE else len(HEADLINE)):
        if c in NOT_IN_OVERVIEW:
            continue
        vs = [v.get(c) for v in ok_values]
        if not vs or None in vs or len(set(vs)) == 1:
            continue
        if any(all(v.get(c) == v.get(d) for v in ok_values) for d in candidates):
            continue
        candidates.append(c)

    def score(c):
        # how far apart the settings' medians are for the spread within the settings (the
        # mean interquartile range of those with 2 runs or more), then the range for the size
        vs = [v[c] for v in ok_values]
        stats = [describe([x[c] for x in vals]) for vals in by_setting if vals]
        between = max(d["median"] for d in stats) - min(d["median"] for d in stats)
        within = [d["q3"] - d["q1"] for d in stats if d["n"] > 1]
        within = sum(within) / len(within) if within else 0.0
        return (between / (between + within) if between else 0.0,
                (max(vs) - min(vs)) / (abs(max(vs)) + abs(min(vs))))

    head = [c for c in HEADLINE if c in candidates]
    rest = sorted((c for c in candidates if c not in head), key=score, reverse=True)
    return (head + rest)[:OVERVIEW_METRICS]


def overview_cell(vals):
    """A setting's metric in the overview: the median, and `(q1..q3)` when they differ."""
    if not vals:
        return "-"
    d = describe(vals)
    if d["q1"] == d["q3"]:
        return fmt3(d["median"])
    return f"{fmt3(d['median'])} ({fmt3(d['q1'])}..{fmt3(d['q3'])})"


# the survival curves' colours (Okabe and Ito's, told apart also by the colour-blind) and
# dash types; setting i gets colour i mod 8 and dash type i mod 5, so no two of 40 settings
# share both
COLOURS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
           "#999999")
DASHES = 5


def gp_string(text):
    """A text as a gnuplot single-quoted string."""
    return "'" + text.replace("'", "''") + "'"


def survival_plot(out_dir, curves, barriers, labels):
    """Writes DIR/survival.gp and draws DIR/survival.png with gnuplot: per barrier, the
    fraction of runs of each setting that had not crossed it yet over time. Each setting has
    its colour and dash type in every panel; a curve identical to an earlier setting's is drawn
    over it and its legend says "(same as ...)". Returns an error text, or None."""
    order = list(labels)
    height = 330 + 16 * len(order)
    gp = ["# playful-sweep collect: the crossing times as survival curves",
          "set terminal pngcairo size " + str(max(480, 380 * len(barriers))) +
          f",{height} noenhanced font ',9'", "set output 'survival.png'"]
    for (sid, b), curve in curves.items():
        gp.append(f"$s_{sid}_{b} << EOD")
        gp += [f"{t / 60:.6g} {s:.6g}" for t, s in curve]
        gp.append("EOD")
    gp += [f"set multiplot layout 1,{len(barriers)}", "set yrange [0:1.05]", "set grid",
           # the legend below each panel, a line per setting; the same room under every panel
           f"set key below left Left reverse maxcols 1 maxrows {len(order)}",
           f"set bmargin {4 + len(order)}", "set xlabel 'simulated time (min)'"]
    for i, b in enumerate(barriers):
        gp.append(f"set title 'barrier {int(b) + 1}: not crossed yet'")
        gp.append("set ylabel 'fraction of runs'" if i == 0 else "unset ylabel")
        plots = []
        drawn = []
        for k, sid in enumerate(order):
            if (sid, b) not in curves:
                continue
            title = labels[sid]
            same = [o for o in drawn if curves[(o, b)] == curves[(sid, b)]]
            if same:
                title += f" (same as {labels[same[0]]})"
            drawn.append(sid)
            plots.append(f"$s_{sid}_{b} using 1:2 with steps lw 2 lc rgb '{COLOURS[k % 8]}' "
                         f"dt {k % DASHES + 1} title {gp_string(title)}")
        gp.append("plot " + ", ".join(plots))
    gp.append("unset multiplot")
    write_atomically(os.path.join(out_dir, "survival.gp"), "\n".join(gp) + "\n")
    if shutil.which("gnuplot") is None:
        return "gnuplot not found: survival.png not drawn (survival.gp holds the plot)"
    p = subprocess.run(["gnuplot", "survival.gp"], cwd=out_dir, capture_output=True, text=True)
    if p.returncode != 0:
        return "gnuplot failed: " + (p.stderr.strip().splitlines() or ["?"])[-1]
    return None


def collect(folder):
    """Writes a sweep folder's sweep.csv (one row per run, every metric flattened) and sweep.md
    (an overview of the settings side by side; the metrics the same in every run in one line;
    per setting: count, median, quartiles and range of each metric that differs between its
    runs; crossing times as survival curves, drawn into survival.png); returns the number of
    runs. UsageError when the folder is not a sweep's."""
    grid_keys, rows = read_runs(folder)
    records = []
    metric_cols = []
    seen = set()
    for r in rows:
        out = run_folder(folder, r["out"])
        summary = read_json(os.path.join(out, "summary.json"))
        state = run_state(out)
        info = read_json(os.path.join(out, "sweep-run.json")) or {}
        rec = {"id": r["id"], "setting": r["setting"], "seed": r["seed"],
               "status": summary.get("status", "failed") if summary and state != "running"
               else state}
        for k in grid_keys:
            rec[k] = r[k]
        flat = {}
        if summary:
            rec["simulated_s"] = summary.get("simulated_s")
            rec["wall_s"] = summary.get("wall_s")
            flatten(current_metrics(summary.get("metrics", {})), "metrics", flat)
        rec["resumed_from_s"] = info.get("resumed_from_s")
        for k in flat:
            if k not in seen:
                seen.add(k)
                metric_cols.append(k)
        rec.update(flat)
        records.append(rec)

    # sweep.csv
    columns = ["id", "setting", "seed", "status", *grid_keys, "simulated_s", "wall_s",
               "resumed_from_s", *metric_cols]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for rec in records:
        w.writerow([cell(rec.get(c)) for c in columns])
    write_atomically(os.path.join(folder, "sweep.csv"), buf.getvalue())

    # the settings, in plan order, labelled by their grid values; the keys whose values differ
    # between settings name them in the overview and the plot
    settings = []
    for r in rows:
        if r["setting"] not in settings:
            settings.append(r["setting"])
    first = {r["setting"]: r for r in reversed(rows)}
    labels = {s: (", ".join(f"{k}={first[s][k]}" for k in grid_keys) or "all runs")
              for s in settings}
    varied = [k for k in grid_keys if len({first[s][k] for s in settings}) > 1]
    tails = [k.rsplit(".", 1)[-1] for k in varied]
    names = {k: (t if tails.count(t) == 1 else k) for k, t in zip(varied, tails)}
    legend = {s: (", ".join(f"{names[k]}={first[s][k]}" for k in varied) or labels[s])
              for s in settings}
    if len(set(legend.values())) < len(settings):
        legend = {s: f"{legend[s]} ({s})" for s in settings}

    # each run's numbers: the columns of the statistics, and the barriers crossed
    barriers = sorted({int(c.split(".")[-1]) for c in metric_cols
                       if re.fullmatch(r"metrics\.barrier_crossed_s\.\d+", c)})
    derived = bool(barriers) and "metrics.barriers_crossed" not in metric_cols
    stat_cols = ["simulated_s", "wall_s"]
    for c in metric_cols:
        if derived and c == f"metrics.barrier_crossed_s.{barriers[0]}":
            stat_cols.append("metrics.barriers_crossed")
        stat_cols.append(c)
    values = {}
    for rec in records:
        v = {c: number(rec.get(c)) for c in stat_cols}
        if derived:
            v["metrics.barriers_crossed"] = float(sum(
                1 for b in barriers if number(rec.get(f"metrics.barrier_crossed_s.{b}"))
                is not None))
        values[rec["id"]] = v
    ok_of = {s: [values[rec["id"]] for rec in records
                 if rec["setting"] == s and rec["status"] == "ok"] for s in settings}
    ok_values = [v for s in settings for v in ok_of[s]]
    everywhere = constants(ok_values, stat_cols)

    md = ["# Sweep", ""]
    total = {}
    for rec in records:
        total[rec["status"]] = total.get(rec["status"], 0) + 1
    md.append(f"{len(records)} runs in {len(settings)} setting{'s' * (len(settings) != 1)}: "
              + ", ".join(f"{n} {s}" for s, n in sorted(total.items())) + ". "
              "Statistics over the runs whose status is ok; quartiles interpolated linearly "
              "between order statistics; `sweep.csv` has every run.")

    # the overview: a row per setting
    shown = overview_columns(ok_values, [ok_of[s] for s in settings], stat_cols)
    counted = {"ok": ("ok",), "diverged": ("diverged",), "failed": ("failed", "interrupted"),
               "running": ("running",), "missing": ("missing",)}
    kinds = [k for k in counted if k in ("ok", "diverged", "failed")
             or any(rec["status"] in counted[k] for rec in records)]
    head = [*(names[k] for k in varied), "setting", "runs", *kinds, *(short(c) for c in shown)]
    md += ["", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in settings:
        recs = [rec for rec in records if rec["setting"] == s]
        cells = [first[s][k] for k in varied] + [s, str(len(recs))]
        cells += [str(sum(1 for rec in recs if rec["status"] in counted[k])) for k in kinds]
        cells += [overview_cell([v[c] for v in ok_of[s] if v.get(c) is not None])
                  for c in shown]
        md.append("| " + " | ".join(cells) + " |")
    if varied and any(names[k] != k for k in varied):
        md += ["", "Columns: " + ", ".join(f"{names[k]} is `{k}`" for k in varied
                                            if names[k] != k) + "."]
    if shown:
        md += ["", f"Cells: median (first..third quartile) over the ok runs. The columns are "
               f"{len(shown)} of the {len(stat_cols)} metrics: the headline ones, then those "
               "whose settings differ most for their spread."]
    if everywhere:
        md += ["", f"The same in all {len(ok_values)} ok runs, and not in the tables below: "
               + constants_text(everywhere) + "."]

    resumed = [rec["id"] for rec in records if rec.get("resumed_from_s") is not None]
    if resumed:
        md.append("")
        md.append(f"Resumed from a checkpoint: {', '.join(resumed)}; the metrics of a resumed run "
                  "cover the part after its checkpoint only.")

    # crossing times as survival curves (runs that finished, censored at their end)
    curves = {}
    km_rows = []
    for sid in settings:
        finished = [rec for rec in records if rec["setting"] == sid and rec["status"] in FINAL]
        for b in barriers:
            events = []
            for rec in finished:
                t = number(rec.get(f"metrics.barrier_crossed_s.{b}"))
                end = number(rec.get("simulated_s")) or 0.0
                events.append((t, True) if t is not None else (end, False))
            if events:
                curve = kaplan_meier(events)
                curves[(sid, b)] = curve
                med = km_median(curve)
                km_rows.append(f"| {sid} | {labels[sid]} | {b + 1} | "
                               f"{sum(1 for _, h in events if h)}/{len(events)} | "
                               f"{fmt(med / 60) if med is not None else 'not reached'} |")
    if curves:
        md += ["", "## Barrier crossings", "",
               "The fraction of runs that have not crossed each barrier yet, over simulated time "
               "(Kaplan-Meier: a run that never crossed counts until its end).", ""]
        err = survival_plot(folder, curves, barriers, legend)
        if err:
            md.append(f"({err})")
            print(f"collect: {err}", file=sys.stderr)
        else:
            md.append("![survival curves of the barrier crossings](survival.png)")
        md += ["", "| setting | grid | barrier | crossed | median crossing (min) |",
               "|---|---|---|---|---|"] + km_rows

    for sid in settings:
        recs = [rec for rec in records if rec["setting"] == sid]
        ok = ok_of[sid]
        md += ["", f"## Setting {sid}: {labels[sid]}", "",
               f"{len(recs)} run{'s' * (len(recs) != 1)}, {len(ok)} ok (seeds "
               f"{', '.join(rec['seed'] for rec in recs)})."]
        rest = [c for c in stat_cols if c not in everywhere]
        here = constants(ok, rest, zero_only=len(ok) == 1, min_runs=1)
        if here:
            md[-1] += (" Zero in its ok run: " if len(ok) == 1 else
                       f" The same in its {len(ok)} ok runs: ") + constants_text(here) + "."
        md.append("")
        table = []
        for c in rest:
            if c in here:
                continue
            vals = [v[c] for v in ok if v.get(c) is not None]
            if not vals:
                continue
            d = describe(vals)
            table.append(f"| {short(c)} | {d['n']} | {fmt(d['median'])} | {fmt(d['q1'])} | "
                         f"{fmt(d['q3'])} | {fmt(d['min'])} | {fmt(d['max'])} |")
        if table:
            md += ["| metric | n | median | q1 | q3 | min | max |",
                   "|---|---|---|---|---|---|---|"] + table
        elif ok:
            md.append("Every metric of this setting is given above.")
        else:
            md.append("No run of this setting is ok yet.")
    write_atomically(os.path.join(folder, "sweep.md"), "\n".join(md) + "\n")
    return len(records)
