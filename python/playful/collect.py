"""playful-sweep collect (docs/sweeps.md, "What collect writes"): a sweep folder's runs as one
table (sweep.csv: every metric flattened), their statistics per setting (sweep.md) and the
barrier crossings as survival curves (survival.png, drawn by gnuplot).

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

from .runs import FINAL, read_json, read_runs, run_folder, run_state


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


def survival_plot(out_dir, curves, barriers, labels):
    """Writes DIR/survival.gp and draws DIR/survival.png with gnuplot: per barrier, the
    fraction of runs of each setting that had not crossed it yet over time. Returns an error
    text, or None."""
    gp = ["# playful-sweep collect: the crossing times as survival curves",
          "set terminal pngcairo size " + str(max(480, 380 * len(barriers))) +
          ",360 noenhanced font ',9'", "set output 'survival.png'"]
    for (sid, b), curve in curves.items():
        gp.append(f"$s_{sid}_{b} << EOD")
        gp += [f"{t / 60:.6g} {s:.6g}" for t, s in curve]
        gp.append("EOD")
    gp += [f"set multiplot layout 1,{len(barriers)}", "set yrange [0:1.05]", "set grid",
           "set key bottom left", "set xlabel 'simulated time (min)'"]
    for i, b in enumerate(barriers):
        gp.append(f"set title 'barrier {int(b) + 1}: not crossed yet'")
        gp.append("set ylabel 'fraction of runs'" if i == 0 else "unset ylabel")
        plots = [f"$s_{sid}_{b} using 1:2 with steps lw 2 title '{labels[sid]}'"
                 for sid in labels if (sid, b) in curves]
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
    (per setting: count, median, quartiles and range of each metric; crossing times as
    survival curves, drawn into survival.png); returns the number of runs. UsageError when
    the folder is not a sweep's."""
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
            flatten(summary.get("metrics", {}), "metrics", flat)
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

    # the settings, in plan order, labelled by their grid values
    settings = []
    for r in rows:
        if r["setting"] not in settings:
            settings.append(r["setting"])
    first = {r["setting"]: r for r in reversed(rows)}
    labels = {s: (", ".join(f"{k}={first[s][k]}" for k in grid_keys) or "all runs")
              for s in settings}

    md = ["# Sweep", ""]
    total = {}
    for rec in records:
        total[rec["status"]] = total.get(rec["status"], 0) + 1
    md.append(f"{len(records)} runs in {len(settings)} setting{'s' * (len(settings) != 1)}: "
              + ", ".join(f"{n} {s}" for s, n in sorted(total.items())) + ". "
              "Statistics over the runs whose status is ok; quartiles interpolated linearly "
              "between order statistics; `sweep.csv` has every run.")
    resumed = [rec["id"] for rec in records if rec.get("resumed_from_s") is not None]
    if resumed:
        md.append("")
        md.append(f"Resumed from a checkpoint: {', '.join(resumed)}; the metrics of a resumed run "
                  "cover the part after its checkpoint only.")

    # crossing times as survival curves (runs that finished, censored at their end)
    barriers = sorted({int(c.split(".")[-1]) for c in metric_cols
                       if re.fullmatch(r"metrics\.barrier_crossed_s\.\d+", c)})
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
        err = survival_plot(folder, curves, barriers, labels)
        if err:
            md.append(f"({err})")
            print(f"collect: {err}", file=sys.stderr)
        else:
            md.append("![survival curves of the barrier crossings](survival.png)")
        md += ["", "| setting | grid | barrier | crossed | median crossing (min) |",
               "|---|---|---|---|---|"] + km_rows

    for sid in settings:
        recs = [rec for rec in records if rec["setting"] == sid]
        ok = [rec for rec in recs if rec["status"] == "ok"]
        md += ["", f"## Setting {sid}: {labels[sid]}", "",
               f"{len(recs)} runs, {len(ok)} ok (seeds "
               f"{', '.join(rec['seed'] for rec in recs)}).", ""]
        table = []
        for c in ["simulated_s", "wall_s"] + metric_cols:
            vals = [number(rec.get(c)) for rec in ok]
            vals = [v for v in vals if v is not None]
            if not vals:
                continue
            d = describe(vals)
            name = c[len("metrics."):] if c.startswith("metrics.") else c
            table.append(f"| {name} | {d['n']} | {fmt(d['median'])} | {fmt(d['q1'])} | "
                         f"{fmt(d['q3'])} | {fmt(d['min'])} | {fmt(d['max'])} |")
        if table:
            md += ["| metric | n | median | q1 | q3 | min | max |",
                   "|---|---|---|---|---|---|---|"] + table
        else:
            md.append("No run of this setting is ok yet.")
    write_atomically(os.path.join(folder, "sweep.md"), "\n".join(md) + "\n")
    return len(records)
