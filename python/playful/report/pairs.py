"""The tables of guided runs against their unguided twins on the same seeds (docs/guided.md): a
function per kind, given the runs' data and the table's definition, returning its markdown
lines, or None when the unguided runs have not run.

Kinds: speed_pair (mean speeds), reward (barrier crossings), label_pair (the share of one mode
label over spans of time), coupling (the planar snake's waves and their direction). Each
paired test is the exact two-sided Wilcoxon signed-rank test (stats.wilcoxon_p).
"""

from __future__ import annotations

from .stats import median, p_text, wilcoxon_p


def _range(values, digits=2):
    """the range of some numbers: "0.13-0.85" """
    return f"{min(values):.{digits}f}-{max(values):.{digits}f}"


def _signs(diff):
    """the counts of the positive and the negative differences: "8 / 2" """
    return f"{sum(1 for x in diff if x > 0)} / {sum(1 for x in diff if x < 0)}"


def speed_pair(data, d):
    """The mean speed of the unrewarded runs ``base`` and of each rewarded group of ``rows``
    (name, runs on the same seeds): medians, the seeds faster than their twin, p."""
    def speeds(runs):
        return {r.seed: r.summary["metrics"]["mean_speed_mps"] for r in runs if r.summary}

    v0 = speeds(data.runs(d["base"]))
    if not v0:
        return None
    m0 = median(list(v0.values()))
    lines = [f"### {d['title']}", "",
             "| reward | seeds | mean speed (median, range) | ratio of medians "
             "| faster / slower than unrewarded | p |",
             "|---|---|---|---|---|---|",
             f"| none | {len(v0)} | {m0:.2f} m/s ({_range(v0.values())}) | 1 | | |"]
    for row in d["rows"]:
        v1 = speeds(data.runs(row["runs"]))
        seeds = [k for k in v1 if k in v0]
        if not seeds:
            continue
        diff = [v1[k] - v0[k] for k in seeds]
        m1 = median([v1[k] for k in seeds])
        lines.append(f"| {row['name']} | {len(seeds)} | {m1:.2f} m/s ({_range(v1.values())}) "
                     f"| {m1 / m0:.2f} | {_signs(diff)} | {wilcoxon_p(diff):.3f} |")
    lines += ["", "Column p: the exact two-sided Wilcoxon signed-rank test of the paired mean "
              "speeds (same seed)."]
    return lines


def _crossings(runs):
    """per run: its first three crossing times (None: not crossed) and its end, or None"""
    out = []
    for r in runs:
        s = r.summary
        if s is None:
            out.append(None)
            continue
        c = s["metrics"].get("barrier_crossed_s", [])
        out.append([c[i] if i < len(c) and c[i] is not None else None for i in range(3)]
                   + [s["simulated_s"]])
    return out


def reward(data, d):
    """Per barrier, the seeds that cross it and their median time, for the unrewarded runs
    ``base`` (named ``base_name``) and each rewarded group of ``rows``; a rewarded group also
    has, per barrier, the seeds earlier / later than their twin and p (a barrier not crossed
    counts as the run's end)."""
    t0 = _crossings(data.runs(d["base"]))
    if not any(t0):
        return None
    base_name = d.get("base_name", "none")

    def cells(ts):
        out = []
        for i in range(3):
            got = [t[i] for t in ts if t and t[i] is not None]
            out.append(f"{len(got)} of {sum(1 for t in ts if t)}, "
                       + (f"{median(got) / 60:.1f} min" if got else "never"))
        return out

    lines = [f"### {d['title']}", "",
             "| reward | seeds | "
             + " | ".join(f"barrier {i + 1}: crossed, median" for i in range(3)) + " | "
             + " | ".join(f"barrier {i + 1}: earlier / later, p" for i in range(3)) + " |",
             "|---" * 8 + "|",
             f"| {base_name} | {sum(1 for t in t0 if t)} | " + " | ".join(cells(t0)) + " | | | |"]
    for row in d["rows"]:
        t1 = _crossings(data.runs(row["runs"]))
        pairs = [(a, b) for a, b in zip(t0, t1) if a and b]
        if not pairs:
            continue
        tests = []
        for i in range(3):
            # a barrier not crossed counts at the run's end
            diff = [(b[i] if b[i] is not None else b[3]) - (a[i] if a[i] is not None else a[3])
                    for a, b in pairs]
            tests.append(f"{sum(1 for x in diff if x < 0)} / {sum(1 for x in diff if x > 0)}, "
                         + p_text(wilcoxon_p(diff)))
        lines.append(f"| {row['name']} | {len(pairs)} | " + " | ".join(cells(t1)) + " | "
                     + " | ".join(tests) + " |")
    lines += ["", "Medians over the seeds that crossed. Earlier / later: the seeds whose run "
              f"crossed before / after its twin of the first row ({base_name}, same seed). Column "
              "p: the exact two-sided Wilcoxon signed-rank test of the paired times. A barrier "
              "not crossed counts at the run's end."]
    return lines


def label_pair(data, d):
    """The share of the mode ``label``'s windows in the unrewarded runs ``base`` and in each
    rewarded group of ``rows``, over each of ``spans`` (s) from the start: the mean over the
    seeds (the seeds with a window of it), the ratio of the means, the seeds with more / fewer
    than their twin and p."""
    label, spans = d["label"], d["spans"]

    def shares(runs, span):
        out = {}
        for r in runs:
            w = [lab for start, lab in r.windows if start < span]
            if w:
                out[r.seed] = w.count(label) / len(w)
        return out

    base = data.runs(d["base"])
    if not any(shares(base, spans[0])):
        return None
    header = "| reward | seeds |"
    for span in spans:
        header += (f" `{label}`, first {span / 60:.0f} min: mean (seeds with it) | ratio "
                   "| more / fewer, p |")
    lines = [f"### {d['title']}", "", header, "|---" * (2 + 3 * len(spans)) + "|"]
    groups = [("none", base)] + [(row["name"], data.runs(row["runs"])) for row in d["rows"]]
    for name, runs in groups:
        is_base = runs is base
        row = f"| {name} |"
        for i, span in enumerate(spans):
            v0, v1 = shares(base, span), shares(runs, span)
            seeds = [k for k in v1 if k in v0]
            if not seeds:
                row += " | | |" if i else " 0 | | | |"
                continue
            if i == 0:
                row += f" {len(seeds)} |"
            m0 = sum(v0[k] for k in seeds) / len(seeds)
            m1 = sum(v1[k] for k in seeds) / len(seeds)
            diff = [v1[k] - v0[k] for k in seeds]
            ratio = f"{m1 / m0:.2f}" if m0 > 0 else ("1" if m1 == 0 else "inf")
            test = "" if is_base else f"{_signs(diff)}, " + p_text(wilcoxon_p(diff))
            with_it = sum(1 for k in seeds if v1[k] > 0)
            row += f" {100 * m1:.2f} % ({with_it}) | {'1' if is_base else ratio} | {test} |"
        lines.append(row)
    spans_text = " ".join(f"The first {span / 60:.0f} minutes of a run are the "
                          f"{span / 60:.0f}-minute run itself." for span in spans[:-1])
    lines += ["", f"Windows of 5 s. More / fewer: the seeds with a larger / smaller share of "
              f"`{label}` than their unrewarded twin (same seed). Column p: the exact two-sided "
              f"Wilcoxon signed-rank test of the paired shares. {spans_text} (The simulation is "
              "deterministic.)"]
    return lines


def _lags(run):
    """(label, lag rad or None) of each window of a run's modes.csv"""
    return [(w["label"], float(w["lag_rad"]) if w.get("lag_rad") not in (None, "", "nan") else None)
            for w in run.mode_rows]


def coupling(data, d):
    """Per setting of ``rows`` (name, runs, sign: the lag's sign the coupling asks for, absent
    for no coupling): the wave windows, the direction of the joints' phase lag (> 0: the wave
    runs from the tail to the head), the share of `wave` windows in the asked direction, the
    speed; ``note`` closes the text below."""
    rows = [(row["name"], [r for r in data.runs(row["runs"]) if r.summary], row.get("sign"))
            for row in d["rows"]]
    if not any(rs for _, rs, _ in rows):
        return None
    lines = [f"### {d['title']}", "",
             "| coupling | seeds | `wave` windows (median, range) | windows with a lag: > 0 / < 0 "
             "| `wave` windows: lag > 0 / < 0 | `wave` in the asked direction (median, range; "
             "seeds at 70 % or more) | mean speed (median, range) |",
             "|---|---|---|---|---|---|---|"]
    for name, rs, sign in rows:
        if not rs:
            continue
        waves, asked, pos, neg, wpos, wneg = [], [], 0, 0, 0, 0
        for r in rs:
            w = _lags(r)
            waves.append(sum(1 for lab, _ in w if lab == "wave") / len(w) if w else 0)
            if sign is not None:
                with_sign = sum(1 for lab, g in w
                                if lab == "wave" and g is not None and g * sign > 0)
                asked.append(with_sign / len(w) if w else 0)
            pos += sum(1 for _, g in w if g is not None and g > 0)
            neg += sum(1 for _, g in w if g is not None and g < 0)
            wpos += sum(1 for lab, g in w if lab == "wave" and g is not None and g > 0)
            wneg += sum(1 for lab, g in w if lab == "wave" and g is not None and g < 0)
        sp = [r.summary["metrics"]["mean_speed_mps"] for r in rs]
        direction = ""
        if sign is not None:
            direction = (f"{'lag > 0' if sign > 0 else 'lag < 0'}: {100 * median(asked):.1f} % "
                         f"({100 * min(asked):.1f}-{100 * max(asked):.1f} %; "
                         f"{sum(1 for a in asked if a >= 0.7)} of {len(asked)})")
        lines.append(f"| {name} | {len(rs)} | {100 * median(waves):.1f} % "
                     f"({100 * min(waves):.1f}-{100 * max(waves):.1f} %) | {pos} / {neg} "
                     f"| {wpos} / {wneg} | {direction} | {median(sp):.3f} m/s ({_range(sp, 3)}) |")
    lines += ["", "Windows of 5 s over every seed's run. The lag is the mean phase difference "
              "between neighbouring joints in the window's dominant frequency (docs/modes.md). It "
              f"is defined in a window only when most neighbours agree on its sign. {d['note']}"]
    return lines


KINDS = {"speed_pair": speed_pair, "reward": reward, "label_pair": label_pair, "coupling": coupling}
