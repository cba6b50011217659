"""The paper's claims as rows of one table (docs/results.md, "The paper's claims"): each claim is
shown by a window of a mode label in a number of seeds, held (in at least 80 % of them),
partly held (at least 30 %) or failed.

A claim's definition (``[[block.claims]]``) has ``text``, ``shown`` (what shows it), ``total``
(the seeds) and a ``test`` with its own keys:

- late_label: a window of ``label`` from ``after`` s on, in ``runs``; the numbers give its
  first window and its share of the windows from then on (``span`` names that time, with
  ``digits`` decimals), and the same share of each label of ``also``
- best_of: a window of ``label`` in the best of the named selections ``groups`` (a table
  name -> runs); the numbers give the seeds with one per name. ``shown`` may hold {best}
- rolling: ``min_windows`` windows in a row under one of ``labels`` (``window_s`` long); the
  numbers give the longest such run and the median fractions of those labels and of ``also``
- first_label: a window of ``label``; the numbers give its first window
"""

from __future__ import annotations

from .stats import longest_run, median


def _mins(v):
    """first times in s as "median 15 min (10-21)", or "never" """
    if not v:
        return "never"
    return f"median {median(v) / 60:.0f} min ({min(v) / 60:.0f}-{max(v) / 60:.0f})"


def _seeds_with(runs, labels, min_windows=1):
    """the runs (that ran) with `min_windows` windows in a row under one of `labels`"""
    return sum(longest_run(r.windows, labels) >= min_windows for r in runs if r.summary)


def _first_times(runs, label):
    """the first window of `label` in each run that ran (None: never)"""
    return [r.summary["metrics"]["modes"]["first_s"].get(label) for r in runs if r.summary]


def _late_share(runs, label, after):
    """the median over the runs of `label`'s share of the windows from `after` s on"""
    return median([sum(1 for t, x in r.windows if t >= after and x == label)
                   / max(1, sum(1 for t, _ in r.windows if t >= after))
                   for r in runs if r.summary])


def late_label(data, c):
    """(runs, count, numbers) of a late_label claim"""
    runs = data.runs(c["runs"])
    label, after, digits = c["label"], c["after"], c.get("digits", 1)
    count = sum(1 for r in runs
                if r.summary and any(t >= after and x == label for t, x in r.windows))

    def numbers():
        first = [v for v in _first_times(runs, label) if v is not None]
        text = (f"first `{label}` window {_mins(first)}; "
                f"{100 * _late_share(runs, label, after):.{digits}f} % of {c['span']}'s windows")
        for other in c.get("also", []):
            text += f", `{other}` {100 * _late_share(runs, other, after):.{digits}f} %"
        return text

    return runs, count, numbers, c["shown"]


def best_of(data, c):
    """(runs, count, numbers, shown) of a best_of claim"""
    groups = {name: data.runs(sel) for name, sel in c["groups"].items()}
    label = c["label"]
    best = max(groups, key=lambda k: _seeds_with(groups[k], [label]))
    counts = ", ".join(f"{k} {_seeds_with(groups[k], [label])}" for k in groups)
    runs = [r for k in groups for r in groups[k]]
    return (runs, _seeds_with(groups[best], [label]),
            lambda: f"seeds with one, per snake: {counts}",
            c["shown"].format(best=best))


def rolling(data, c):
    """(runs, count, numbers, shown) of a rolling claim"""
    runs = data.runs(c["runs"])
    labels, window = c["labels"], c["window_s"]
    longest = [longest_run(r.windows, labels) for r in runs if r.summary]

    def fraction(r, names):
        return sum((r.summary["metrics"]["modes"]["fractions"].get(x) or 0) for x in names)

    def numbers():
        got = [r for r in runs if r.summary]
        text = (f"longest rolling run {median(longest) * window:.0f} s median "
                f"({min(longest) * window:.0f}-{max(longest) * window:.0f}); "
                f"`{c['labels_name']}` {100 * median([fraction(r, labels) for r in got]):.0f} % "
                "of the windows")
        for other in c.get("also", []):
            text += f", `{other}` {100 * median([fraction(r, [other]) for r in got]):.0f} %"
        return text

    return runs, sum(n >= c["min_windows"] for n in longest), numbers, c["shown"]


def first_label(data, c):
    """(runs, count, numbers, shown) of a first_label claim"""
    runs = data.runs(c["runs"])
    label = c["label"]

    def numbers():
        first = [v for v in _first_times(runs, label) if v is not None]
        return f"first `{label}` window {_mins(first)}"

    return runs, _seeds_with(runs, [label]), numbers, c["shown"]


TESTS = {"late_label": late_label, "best_of": best_of, "rolling": rolling,
         "first_label": first_label}


def claims(data, d):
    """The claims table: a row per claim of ``claims`` (missing when none of its runs ran)."""
    lines = [f"### {d['title']}", "",
             "Held: shown in at least 80 % of the seeds. Partly held: in at least 30 %. "
             "Failed: fewer.", "",
             "| claim | shown by | seeds | numbers | verdict |", "|---|---|---|---|---|"]
    for c in d["claims"]:
        runs, count, numbers, shown = TESTS[c["test"]](data, c)
        if not any(r.summary for r in runs):
            lines.append(f"| {c['text']} | {shown} | missing | | |")
            continue
        total = c["total"]
        verdict = ("held" if count >= 0.8 * total else "partly held" if count >= 0.3 * total
                   else "failed")
        lines.append(f"| {c['text']} | {shown} | {count} of {total} | {numbers()} | {verdict} |")
    return lines


KINDS = {"claims": claims}
