#!/usr/bin/env python3
"""Paired differences between batches run on the same terrains: a candidate against a reference.

Usage: scripts/paired_differences.py REF CAND [REF2 CAND2 ...]

Each REF CAND pair is two batch directories of the same terrains, feet and variants (a step study's
dtREF and dtX, or one seed's two builds). More than one pair pools them, e.g. three seeds: runs are
paired within each pair (by terrain, foot and variant) and the pairs of all of them are pooled. That
is how a lean too small for one nightly batch is seen.

Prints, for all runs:
- the falls of each side, the discordant pairs (reference only / candidate only) and the two-sided
  exact McNemar p;
- per (foot, variant), over the pairs that both completed, the mean candidate − reference difference
  with its 95 % interval of stride_mean_m, stride_cv, stance slips and touchdown skids per 100 hops;
  "*" marks an interval that excludes 0;
- each candidate's and reference's simulated seconds per CPU second (manifest.json).
Exit 2 when a directory has no runs.csv, or a pair's runs differ in their keys.
"""
import csv
import json
import math
import os
import sys



def mcnemar_exact(b, c):
    """Two-sided exact McNemar p = min(1, 2·P(X ≤ min(b, c))), X ~ Bin(b + c, 1/2), as comparisons.csv's
    p_exact (eval/stats.cpp), for discordant counts pooled over several batch pairs, which no hopbench
    command pools. Exact integers: no count overflows (a p below the smallest double is 0.0)."""
    n, k = b + c, min(b, c)
    term = tail = 1  # C(n, 0)
    for i in range(k):
        term = term * (n - i) // (i + 1)  # C(n, i + 1), exact
        tail += term
    return min(1.0, 2 * tail / 2 ** n)

MEASURES = ("stride_mean_m", "stride_cv", "slips/100 hops", "skids/100 hops")


def read_runs(d):
    """runs.csv of batch directory d, by (terrain, foot, variant)."""
    with open(os.path.join(d, "runs.csv"), newline="") as f:
        return {(r["terrain"], r["foot"], r["variant"]): r for r in csv.DictReader(f)}


def number(r, k):
    """A finite number from cell k of row r, else None (empty cells are undefined statistics)."""
    try:
        v = float(r[k])
    except (KeyError, ValueError):
        return None
    return v if math.isfinite(v) else None


def per_100_hops(r, k):
    """Events of column k per 100 hops, None for a run without hops."""
    h, n = number(r, "hops"), number(r, k)
    return 100 * n / h if h and n is not None else None


def measure(r, name):
    """The named measure (MEASURES) of one runs.csv row, or None."""
    if name == "slips/100 hops":
        return per_100_hops(r, "slip_events")
    if name == "skids/100 hops":
        return per_100_hops(r, "skid_events")
    return number(r, name)


def interval(d):
    """(mean, low, high) of the differences d: 95 % t interval (the normal quantile above 30); None
    for fewer than 2."""
    n = len(d)
    if n < 2:
        return None
    m = sum(d) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in d) / (n - 1))
    t = 1.96 if n > 30 else {2: 12.71, 3: 4.30, 4: 3.18, 5: 2.78}.get(n, 2.26)
    h = t * sd / math.sqrt(n)
    return m, m - h, m + h


def fmt_interval(iv):
    """ "+m [+lo, +hi]" with " *" when the interval excludes 0; "n/a" for None."""
    if iv is None:
        return "n/a"
    m, lo, hi = iv
    return "%+.4f [%+.4f, %+.4f]%s" % (m, lo, hi, "" if lo <= 0 <= hi else " *")


def paired(pairs):
    """[(reference row, candidate row)] of every run of the pairs of directories."""
    out = []
    for ref, cand in pairs:
        a, b = read_runs(ref), read_runs(cand)
        if set(a) != set(b):
            raise ValueError("%s and %s do not have the same runs (terrain, foot, variant)" % (ref, cand))
        out.extend((a[k], b[k]) for k in sorted(a))
    return out


def summary(rows):
    """(falls ref, falls cand, ref only, cand only, p, {(foot, variant): {measure: interval}}) of paired rows."""
    fell = [(r["outcome"] == "fell", c["outcome"] == "fell") for r, c in rows]
    ref_only = sum(x and not y for x, y in fell)
    cand_only = sum(y and not x for x, y in fell)
    groups = {}
    for r, c in rows:
        if r["outcome"] == "completed" and c["outcome"] == "completed":
            groups.setdefault((r["foot"], r["variant"]), []).append((r, c))
    diffs = {}
    for g, rc in sorted(groups.items()):
        diffs[g] = {"pairs": len(rc)}
        for name in MEASURES:
            d = [measure(c, name) - measure(r, name) for r, c in rc
                 if measure(c, name) is not None and measure(r, name) is not None]
            diffs[g][name] = interval(d)
    return (sum(x for x, _ in fell), sum(y for _, y in fell), ref_only, cand_only,
            mcnemar_exact(ref_only, cand_only), diffs)


def throughput(d):
    """Simulated seconds per CPU second of batch d (manifest.json), nan if unknown."""
    try:
        with open(os.path.join(d, "manifest.json")) as f:
            m = json.load(f)
        return m["simulated_seconds"] / m["cpu_seconds"]
    except (OSError, KeyError, ValueError, ZeroDivisionError):
        return float("nan")


def report(pairs):
    """The printed report (see the module's docstring) of the pairs of directories."""
    rows = paired(pairs)
    fr, fc, ro, co, p, diffs = summary(rows)
    lines = ["%d falls (reference %d) of %d runs; discordant: reference only %d, candidate only %d, "
             "McNemar exact p = %.3g" % (fc, fr, len(rows), ro, co, p)]
    for (foot, variant), cells in diffs.items():
        lines.append("  %s/%s (%d pairs): %s" % (foot, variant, cells["pairs"],
                                                "; ".join("%s %s" % (n, fmt_interval(cells[n])) for n in MEASURES)))
    lines.append("simulated s per CPU s: " + ", ".join("%.0f (reference %.0f)" % (throughput(c), throughput(r))
                                                      for r, c in pairs))
    return "\n".join(lines)


def main(argv):
    """The command line (see the module's docstring)."""
    dirs = argv[1:]
    if len(dirs) < 2 or len(dirs) % 2:
        print(__doc__, file=sys.stderr)
        return 2
    for d in dirs:
        if not d or not os.path.isfile(os.path.join(d, "runs.csv")):
            print("paired_differences: %r: no runs.csv (not a batch directory)" % d, file=sys.stderr)
            return 2
    try:
        print(report(list(zip(dirs[0::2], dirs[1::2]))))
    except ValueError as e:
        print("paired_differences: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
