"""The numbers of the report's tables: medians, spreads, the exact Wilcoxon signed-rank test and
the cells' formats, in plain Python."""

from __future__ import annotations


def median(values):
    """The median of a list of numbers (the mean of the middle two for an even count), or None
    for none."""
    v = sorted(values)
    if not v:
        return None
    return v[len(v) // 2] if len(v) % 2 else (v[len(v) // 2 - 1] + v[len(v) // 2]) / 2


def spread(values, unit, scale=1.0, digits=1):
    """The median and range of the values that are not None, divided by `scale`:
    "a median 8.2 min (5.1-17.8, 20 seeds)", or "none"."""
    v = [x / scale for x in values if x is not None]
    if not v:
        return "none"
    return (f"a median {median(v):.{digits}f} {unit} ({min(v):.{digits}f}-{max(v):.{digits}f}, "
            f"{len(v)} seeds)")


def fmt(v, unit=""):
    """A metric as a cell: "never" for None, a time in s and min with unit "min", three
    significant digits for a fraction, whole numbers as such."""
    if v is None:
        return "never"
    if unit == "min":
        return f"{v:.0f} s ({v / 60:.1f} min)"
    if isinstance(v, float) and not v.is_integer():
        return f"{v:.3g}"
    return f"{v:.0f}" if isinstance(v, float) else str(v)


def p_text(p):
    """A p value as the tables give it: "p = 0.030", or "p < 0.001"."""
    return f"p = {p:.3f}" if p >= 0.001 else "p < 0.001"


def wilcoxon_p(differences):
    """The exact two-sided p of Wilcoxon's signed-rank test of paired differences.

    Zero differences are dropped and ties get their mean rank. The distribution of the positive
    ranks' sum is counted exactly, with the ranks doubled to stay whole numbers. The differences
    are rounded to 12 places first, so that shares of the same window counts tie exactly
    whatever their rounding error."""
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


def longest_run(windows, labels):
    """The most consecutive windows ((start, label) pairs) under one of `labels`."""
    best = run = 0
    for _, label in windows:
        run = run + 1 if label in labels else 0
        best = max(best, run)
    return best
