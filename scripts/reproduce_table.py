#!/usr/bin/env python3
"""Measure the paper's findings from hopbench scenario outputs and write docs/reproduction.md.

Usage: reproduce_table.py OUTROOT [--md FILE]
       reproduce_table.py --list        (the scenario names, one per line, in table order)
       reproduce_table.py --check-md FILE   (exit 2 with a message unless --md FILE may be written)
--md FILE is written only where it creates a file or replaces a table this script wrote (a regular
file whose first line is the table's title): never an empty path, a directory, a symlink, a fifo or
device, or another file. It is written whole, through a temporary file in the same directory renamed
over it, so a second writer or a crash never leaves half a table.
OUTROOT holds one run directory per scenario: hill-climb/, slippery/, feet/ (each written by
`hopbench run data/scenarios/NAME.toml --out OUTROOT/NAME`). Every figure in the table comes from
runs.csv, strides.csv, summary.csv, comparisons.csv and terrains/T*.csv; nothing is typed in.

A statistic the tool writes is read, not recomputed: fall rates with their Wilson intervals, slips,
torque-limited share, mean distance, median stride CV and chaotic share from summary.csv, and the paired
fall comparisons (McNemar exact, Holm) from comparisons.csv. Only statistics over subsets that no CSV
has (falls on a climb, strides on ascents, touchdowns near a crest, ...) are computed here, each by one
helper under "statistics over subsets".

The functions hill_climb(), slippery() and feet() return a list of Claim records;
tests/paper/paper_check.py uses the same functions to assert the findings (or the measured deviation
from them).
"""
import csv
import json
import math
import os
import sys
import tomllib
from dataclasses import dataclass, field

# the table's first line; a file that begins with it is a table this script wrote (write_table)
TABLE_TITLE = "# Reproduction of Nagle (1995), anti-slip control"

# crest detection: a vertex where the profile's slope drops by at least this much (deg)
CREST_DROP_DEG = 5.0
# touchdowns this far (m, horizontally) before or after a crest count as "at the crest"
CREST_WINDOW_M = 0.3
# slope bins for stride length (deg): |slope| below FLAT is flat, above SLOPE is on the hill
FLAT_DEG = 2.0
SLOPE_DEG = 8.0
# the two-sided 95 % normal quantile (the tool's Wilson intervals use the same)
Z95 = 1.959964
NAN = float("nan")
# runs.csv outcomes that count as a fall (spec section 7)
FALL_OUTCOMES = ("fell", "stalled")


@dataclass
class Claim:
    """One checked statement of a finding: the paper's words, what was measured, whether it holds."""
    key: str           # stable id used by the tests, e.g. "hill.no_anti_slip_falls_on_climb"
    paper: str         # the paper's words (or the brief's reading of them)
    measured: str      # figures with intervals
    holds: bool        # the paper's statement holds in the measured data


@dataclass
class Run:
    """A scenario output directory, read once."""
    path: str
    runs: list = field(default_factory=list)
    strides: list = field(default_factory=list)
    summary: list = field(default_factory=list)
    comparisons: list = field(default_factory=list)
    terrains: dict = field(default_factory=dict)
    crests: dict = field(default_factory=dict)  # terrain -> x of its crests (see crests())


# reading a run directory ----------------------------------------------------------------------

def _read(path):
    """The rows of a CSV file as dicts by column name."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(path):
    """Read the CSV files of one run directory; terrains as lists of (x0, y0, x1, y1)."""
    r = Run(path)
    r.runs = _read(os.path.join(path, "runs.csv"))
    r.strides = _read(os.path.join(path, "strides.csv"))
    r.summary = _read(os.path.join(path, "summary.csv"))
    r.comparisons = _read(os.path.join(path, "comparisons.csv"))
    r.events = _read(os.path.join(path, "events.csv")) if os.path.exists(os.path.join(path, "events.csv")) else []
    for t in _read(os.path.join(path, "terrains.csv")):
        i = int(t["terrain"])
        segs = _read(os.path.join(path, "terrains", "T%04d.csv" % i))
        r.terrains[i] = [(float(s["x0"]), float(s["y0"]), float(s["x1"]), float(s["y1"])) for s in segs]
        r.crests[i] = crests(r.terrains[i])
    return r


def config_value(run, section, key):
    """[section] key of the run's config.toml (the batch writes the resolved config)."""
    with open(os.path.join(run.path, "config.toml"), "rb") as f:
        return tomllib.load(f)[section][key]


def desired_speed(run):
    """The commanded speed (m/s) of the run's controller."""
    return float(config_value(run, "controller", "desired_speed"))


def number(cell):
    """A CSV number; nan for an empty cell (the tool leaves undefined statistics empty)."""
    return float(cell) if cell != "" else NAN


def label(foot, variant):
    """The label of a (foot, variant) in comparisons.csv, e.g. "C/base"."""
    return foot + "/" + variant


# what the tool wrote: summary.csv and comparisons.csv -----------------------------------------

def summary_row(run, foot, variant, cls="all"):
    """The summary.csv row of (foot, variant, terrain_class)."""
    for s in run.summary:
        if s["foot"] == foot and s["variant"] == variant and s["terrain_class"] == cls:
            return s
    raise KeyError("no summary row %s/%s/%s in %s" % (foot, variant, cls, run.path))


def fall_counts(row):
    """(falls, runs without sim_error) of a summary.csv row: the k and n of its fall_rate."""
    return int(row["falls"]), int(row["runs"]) - int(row["sim_errors"])


@dataclass
class Paired:
    """A comparisons.csv row seen from labels x and y (the tool writes each pair once, a < b)."""
    x_only: int      # terrains where x fell and y did not
    y_only: int      # terrains where y fell and x did not
    p_exact: float   # McNemar exact p on the discordant terrains
    p_holm: float    # the same, Holm-adjusted across the pairs of its terrain class
    x_better: bool   # the tool's verdict: x falls significantly less often than y
    row: dict        # the row as written


def paired_falls(run, x, y, cls="all"):
    """The comparisons.csv row of labels x and y (either order), as a Paired from x's side."""
    for s in run.comparisons:
        if s["terrain_class"] != cls or {s["a"], s["b"]} != {x, y}:
            continue
        mine, other = ("a", "b") if s["a"] == x else ("b", "a")
        return Paired(int(s[mine + "_only_falls"]), int(s[other + "_only_falls"]), float(s["p_exact"]),
                      float(s["p_holm"]), s["verdict"] == mine + "_better", s)
    raise KeyError("no comparison %s vs %s in %s" % (x, y, run.path))


# statistics over subsets that no CSV has ------------------------------------------------------

def wilson(k, n, z=Z95):
    """Wilson 95 % score interval of k successes in n (as summary.csv's fall_ci_*); nan for n = 0."""
    if n == 0:
        return (NAN, NAN)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (0.0 if k == 0 else c - h, 1.0 if k == n else c + h)


def _mean_var(xs):
    """Mean and sample variance (n − 1 in the denominator) of two or more values."""
    m = sum(xs) / len(xs)
    return m, sum((x - m) ** 2 for x in xs) / (len(xs) - 1)


def mean_ci(xs, z=Z95):
    """Mean and normal 95 % interval (z · SE) of independent values; (nan, nan, nan) when < 2."""
    if len(xs) < 2:
        return (NAN,) * 3
    m, v = _mean_var(xs)
    h = z * math.sqrt(v) / math.sqrt(len(xs))
    return (m, m - h, m + h)


def diff_ci(xs, ys, z=Z95):
    """Difference of means of two independent samples with a normal (Welch) 95 % interval."""
    if len(xs) < 2 or len(ys) < 2:
        return (NAN,) * 3
    (mx, vx), (my, vy) = _mean_var(xs), _mean_var(ys)
    h = z * math.sqrt(vx / len(xs) + vy / len(ys))
    return (mx - my, mx - my - h, mx - my + h)


def mcnemar_exact(b, c):
    """Two-sided exact McNemar p = min(1, 2·P(X ≤ min(b, c))), X ~ Bin(b + c, 1/2), as comparisons.csv's
    p_exact. The tail sum and 2^n are exact integers and int / int is correctly rounded in Python, so
    no count overflows (a p below the smallest double is 0.0)."""
    n, k = b + c, min(b, c)
    term = tail = 1  # C(n, 0)
    for i in range(k):
        term = term * (n - i) // (i + 1)  # C(n, i + 1), exact
        tail += term
    return min(1.0, 2 * tail / 2 ** n)


def discordant(pairs):
    """(b, c) of paired booleans (x, y): b = pairs where only x is true, c = pairs where only y is."""
    pairs = list(pairs)
    return sum(x and not y for x, y in pairs), sum(y and not x for x, y in pairs)


def upper_median(xs):
    """The middle value of xs (the upper of the two middle ones when len(xs) is even)."""
    return sorted(xs)[len(xs) // 2]


# formatting -----------------------------------------------------------------------------------

def _fmt_rate(k, n, rate, lo, hi):
    """k of n as "k/n = rate [lo, hi]"."""
    return "%d/%d = %.2f [%.2f, %.2f]" % (k, n, rate, lo, hi)


def fmt_share(k, n):
    """k of n with its Wilson interval, for a share over a subset that no CSV has."""
    return _fmt_rate(k, n, k / n if n else NAN, *wilson(k, n))


def fmt_falls(row):
    """A summary.csv row's falls, fall_rate and fall_ci_low/high (runs with sim_error left out)."""
    return _fmt_rate(*fall_counts(row), number(row["fall_rate"]), number(row["fall_ci_low"]),
                     number(row["fall_ci_high"]))


def fmt_mean(m):
    """A (mean, low, high) triple as "mean [low, high]"."""
    return "%.3f [%.3f, %.3f]" % m


# terrain geometry -----------------------------------------------------------------------------

def segment_slope_deg(seg):
    """True slope (deg) of one segment (x0, y0, x1, y1); > 0 ascending."""
    x0, y0, x1, y1 = seg
    return math.degrees(math.atan2(y1 - y0, x1 - x0))


def slope_deg_at(segs, x):
    """True slope (deg) of the segment under x."""
    for s in segs:
        if s[0] <= x < s[2]:
            return segment_slope_deg(s)
    return 0.0


def max_ascent_deg(segs):
    """The steepest ascending slope (deg) of a profile (terrains.csv's max_slope_deg counts descents too)."""
    return max(segment_slope_deg(s) for s in segs)


def crests(segs):
    """x of every vertex where the slope drops by CREST_DROP_DEG or more (ascent → less ascent/descent)."""
    out = []
    for a, b in zip(segs, segs[1:]):
        ga, gb = segment_slope_deg(a), segment_slope_deg(b)
        if ga > 1.0 and ga - gb >= CREST_DROP_DEG:
            out.append(a[2])
    return out


def crest_offset(run, stride):
    """Signed horizontal distance (m) of a stride's touchdown from the nearest crest of its terrain
    (< 0 before the crest, on the ascent); inf when the terrain has no crest."""
    x = float(stride["x_touchdown_m"])
    return min((x - c for c in run.crests[int(stride["terrain"])]), key=abs, default=float("inf"))


# runs and strides -----------------------------------------------------------------------------

def fell(r):
    """Whether a runs.csv row ended in a fall."""
    return r["outcome"] in FALL_OUTCOMES


def runs_of(run, foot, variant):
    """The runs of (foot, variant) without sim_error, by terrain."""
    return {int(r["terrain"]): r for r in run.runs
            if r["foot"] == foot and r["variant"] == variant and r["outcome"] != "sim_error"}


def fall_on_climb(run, r):
    """A fall whose site (fall_x_m) or the 1 m before it lies on an ascending segment (> SLOPE_DEG)."""
    if not fell(r) or r["fall_x_m"] == "":
        return False
    segs = run.terrains[int(r["terrain"])]
    x = float(r["fall_x_m"])
    return any(slope_deg_at(segs, x - dx) > SLOPE_DEG for dx in (0.0, 0.5, 1.0))


def fall_on_descent(run, r):
    """A fall whose site lies on a descending segment (< −SLOPE_DEG)."""
    return (fell(r) and r["fall_x_m"] != ""
            and slope_deg_at(run.terrains[int(r["terrain"])], float(r["fall_x_m"])) < -SLOPE_DEG)


def slip_per_metre(r):
    """A run's slip distance per metre travelled (runs end at different places); nan under 1 m."""
    d = float(r["distance_m"] or 0)
    return float(r["slip_distance_m"] or 0) / d if d > 1.0 else NAN


def column_values(rows, column):
    """The non-empty cells of a numeric column."""
    return [float(r[column]) for r in rows if r[column] != ""]


def flag_counts(rows, column, value):
    """(rows whose integer cell equals value, rows where the cell is not empty)."""
    cells = [int(r[column]) for r in rows if r[column] != ""]
    return sum(c == value for c in cells), len(cells)


def strides_of(run, foot, variant):
    """The strides of (foot, variant) that have a length."""
    return [s for s in run.strides if s["foot"] == foot and s["variant"] == variant and s["length_m"] != ""]


def by_terrain(strides):
    """Strides grouped by terrain, each group in file order."""
    out = {}
    for s in strides:
        out.setdefault(int(s["terrain"]), []).append(s)
    return out


def on_ascent(s):
    """A stride whose touchdown is on an ascent steeper than SLOPE_DEG."""
    return float(s["slope_deg"]) > SLOPE_DEG


def on_flat(s):
    """A stride whose touchdown is on the flat (|slope| < FLAT_DEG)."""
    return abs(float(s["slope_deg"])) < FLAT_DEG


def lengths(strides, where):
    """Stride lengths (m) of the strides for which where(stride) holds."""
    return [float(s["length_m"]) for s in strides if where(s)]


def ascent_mean(strides):
    """Mean length (m) of the ascent strides among these; nan when fewer than 3."""
    xs = lengths(strides, on_ascent)
    return sum(xs) / len(xs) if len(xs) >= 3 else NAN


def abs_angle_errors(strides):
    """|ground-angle error| (deg) of the strides that have one."""
    return [abs(float(s["ground_angle_error_deg"])) for s in strides if s["ground_angle_error_deg"] != ""]


def crest_errors(run, strides):
    """Ground-angle errors of one foot's strides (deg): |error| within CREST_WINDOW_M of a crest,
    |error| elsewhere, and the signed error of those within the window before (uphill of) a crest."""
    near, away, near_up = [], [], []
    for s in strides:
        if s["ground_angle_error_deg"] == "":
            continue
        e = float(s["ground_angle_error_deg"])
        d = crest_offset(run, s)
        if abs(d) <= CREST_WINDOW_M:
            near.append(abs(e))
            if d < 0:
                near_up.append(e)
        else:
            away.append(abs(e))
    return near, away, near_up


def crest_slips(run, strides):
    """[[touchdowns, slipped] within CREST_WINDOW_M of a crest, [touchdowns, slipped] elsewhere]."""
    n = [[0, 0], [0, 0]]
    for s in strides:
        k = 0 if abs(crest_offset(run, s)) <= CREST_WINDOW_M else 1
        n[k][0] += 1
        n[k][1] += s["slipped"] == "1"
    return n


def comparison_claim(run, key, paper, better, worse, cls="all"):
    """Claim 'better falls significantly less than worse' from comparisons.csv (paired McNemar, Holm)."""
    pf = paired_falls(run, better, worse, cls)
    row = pf.row
    measured = ("%s only falls %d, %s only falls %d, both %s, neither %s of %s pairs; "
                "p_exact %s, p_holm %s, verdict %s") % (
        better, pf.x_only, worse, pf.y_only, row["both_fall"], row["neither"], row["pairs"],
        row["p_exact"], row["p_holm"], row["verdict"])
    return Claim(key, paper, measured, pf.x_better and pf.p_holm < 0.05)


# finding 1: hill climb ------------------------------------------------------------------------

ON, OFF, P3 = "anti_slip", "no_anti_slip", "anti_slip_3d"


@dataclass
class Hill:
    """One foot's runs of the hill-climb scenario, per variant, by terrain."""
    run: Run
    foot: str
    on: dict
    off: dict
    p3: dict
    common: list  # terrains where anti_slip and no_anti_slip both ran without sim_error

    def summary(self, variant):
        """The summary.csv row (all terrains) of this foot and variant."""
        return summary_row(self.run, self.foot, variant)


def hill_climb(run, foot="C"):
    """Claims of finding 1 from the hill-climb scenario (variants anti_slip, no_anti_slip, anti_slip_3d)."""
    on, off = runs_of(run, foot, ON), runs_of(run, foot, OFF)
    h = Hill(run, foot, on, off, runs_of(run, foot, P3), sorted(set(on) & set(off)))
    return [_falls_on_climb(h), _slips_and_falls(h), _shorter_strides_on_slope(h),
            _constraint_shortens_slope_strides(h), _penalty_3d_costs_slope(h)]


def _falls_on_climb(h):
    """Falls on a climb, paired by terrain (the site of a fall is in no summary)."""
    climb = [(fall_on_climb(h.run, h.off[t]), fall_on_climb(h.run, h.on[t])) for t in h.common]
    c_off, c_on = sum(x for x, _ in climb), sum(y for _, y in climb)
    b, c = discordant(climb)
    p = mcnemar_exact(b, c)
    s_on, s_off = h.summary(ON), h.summary(OFF)
    return Claim(
        "hill.no_anti_slip_falls_on_climb",
        "Without the anti-slip constraint the hopper slips and falls on the climb; with it, it climbs.",
        "falls on a climb (> %g deg): %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f. "
        "All falls: %s %s, %s %s. Slips per 100 hops: %s %s, %s %s" % (
            SLOPE_DEG, OFF, fmt_share(c_off, len(h.common)), ON, fmt_share(c_on, len(h.common)), b, c, p,
            OFF, fmt_falls(s_off), ON, fmt_falls(s_on), OFF, s_off["slips_per_100_hops"],
            ON, s_on["slips_per_100_hops"]),
        c_off > c_on and p < 0.05)


def _slips_and_falls(h):
    """All falls paired by terrain (comparisons.csv) and the slip distance per metre, wherever on the hills."""
    pf = paired_falls(h.run, label(h.foot, OFF), label(h.foot, ON))
    sd = [slip_per_metre(h.off[t]) - slip_per_metre(h.on[t]) for t in h.common]
    sd = [x for x in sd if not math.isnan(x)]
    ms = mean_ci(sd)
    descent = sum(fall_on_descent(h.run, h.off[t]) for t in h.common)
    return Claim(
        "hill.no_anti_slip_slips_and_falls",
        "Without the anti-slip constraint the hopper slips and falls (anywhere on the hills).",
        "all falls: %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f; %s falls on a descent "
        "(< −%g deg): %d; slip distance per metre travelled, %s − %s: %s m/m over %d runs" % (
            OFF, fmt_falls(h.summary(OFF)), ON, fmt_falls(h.summary(ON)), pf.x_only, pf.y_only, pf.p_exact,
            OFF, SLOPE_DEG, descent, OFF, ON, "%.4f [%.4f, %.4f]" % ms, len(sd)),
        pf.x_only > pf.y_only and pf.p_exact < 0.05 and not math.isnan(ms[1]) and ms[1] > 0.0)


def ascent_minus_flat(h, strides):
    """Per run with the constraint: mean ascent stride − mean flat stride (runs with 3 of each), m."""
    per_terrain = by_terrain(strides)
    diffs = []
    for t in sorted(h.on):
        ss = per_terrain.get(t, [])
        flat, hill = lengths(ss, on_flat), lengths(ss, on_ascent)
        if len(flat) >= 3 and len(hill) >= 3:
            diffs.append(sum(hill) / len(hill) - sum(flat) / len(flat))
    return diffs


def _shorter_strides_on_slope(h):
    """Stride length on the ascents against the flat, per run, with the anti-slip constraint."""
    strides = strides_of(h.run, h.foot, ON)
    diffs = ascent_minus_flat(h, strides)
    up, fl = lengths(strides, on_ascent), lengths(strides, on_flat)
    m = mean_ci(diffs)
    return Claim(
        "hill.shorter_strides_on_slope",
        "The shortened stride length on the hill is a consequence of the anti-slip constraint.",
        "%s: mean stride on ascents (> %g deg) %.3f m (%d strides), on the flat (< %g deg) %.3f m (%d strides); "
        "per-run difference ascent − flat %s m over %d runs" % (
            ON, SLOPE_DEG, sum(up) / max(1, len(up)), len(up), FLAT_DEG, sum(fl) / max(1, len(fl)), len(fl),
            fmt_mean(m), len(diffs)),
        not math.isnan(m[2]) and m[2] < 0.0)


def ascents(segs):
    """The ascents of a profile: (x start, x end) of each maximal run of segments steeper than SLOPE_DEG."""
    out = []
    for x0, y0, x1, y1 in segs:
        if segment_slope_deg((x0, y0, x1, y1)) > SLOPE_DEG:
            if out and abs(out[-1][1] - x0) < 1e-9:
                out[-1] = (out[-1][0], x1)
            else:
                out.append((x0, x1))
    return out


def paired_ascent_strides(h, on_strides, off_strides):
    """Per terrain, the mean over its ascents that both runs crossed (each has a touchdown beyond the
    ascent's end: neither fell on it) of (mean ascent stride with the constraint − without it), m."""
    s_on, s_off = by_terrain(on_strides), by_terrain(off_strides)
    per_terrain, n_ascents = [], 0
    for t in h.common:
        a, b = s_on.get(t, []), s_off.get(t, [])
        reach = min(max((float(s["x_touchdown_m"]) for s in ss), default=-math.inf) for ss in (a, b))
        diffs = []
        for xa, xb in ascents(h.run.terrains[t]):
            if reach < xb:
                break
            up = [[float(s["length_m"]) for s in ss if xa <= float(s["x_touchdown_m"]) < xb and on_ascent(s)]
                  for ss in (a, b)]
            if up[0] and up[1]:
                diffs.append(sum(up[0]) / len(up[0]) - sum(up[1]) / len(up[1]))
        if diffs:
            per_terrain.append(sum(diffs) / len(diffs))
            n_ascents += len(diffs)
    return per_terrain, n_ascents


# The constraint "causes" the shortening only if it accounts for a material part of it: at least this
# share of the ascent-against-flat shortening (hill.shorter_strides_on_slope) in the same scenario. A
# significant 1 mm on a 150 mm shortening is not the shortening's cause.
CONSEQUENCE_SHARE = 0.1


def _constraint_shortens_slope_strides(h):
    """The constraint's own effect on ascent strides, targeted: the same ascents with and without it,
    only those that neither run falls on (both cross them), paired per ascent and averaged per terrain.
    Holds if the strides are significantly shorter with it, by at least CONSEQUENCE_SHARE of the
    ascent's shortening against the flat."""
    on_strides = strides_of(h.run, h.foot, ON)
    pd, n_ascents = paired_ascent_strides(h, on_strides, strides_of(h.run, h.foot, OFF))
    mp = mean_ci(pd)
    diffs = ascent_minus_flat(h, on_strides)
    shortening = sum(diffs) / len(diffs) if diffs else float("nan")
    share = mp[0] / shortening if shortening < 0 and not math.isnan(mp[0]) else float("nan")
    share_txt = ("%.0f %% of the ascent's shortening against the flat (%.3f m)" % (100 * share, shortening)
                 if not math.isnan(share) else "the ascent strides are not shorter than the flat's")
    tl_up = [int(s["torque_limited"]) for s in on_strides if on_ascent(s)]
    # how long each clip lasts (events.csv torque_limit, value = its duration in s), on the ascents
    clips = sorted(1000 * float(e["value"]) for e in h.run.events
                   if e["type"] == "torque_limit" and e["foot"] == h.foot and e["variant"] == ON
                   and slope_deg_at(h.run.terrains[int(e["terrain"])], float(e["x_m"])) > SLOPE_DEG)
    clip_txt = ("median %.0f ms, 90th percentile %.0f ms (%d clips)" % (
        clips[len(clips) // 2], clips[int(0.9 * (len(clips) - 1))], len(clips))) if clips else "none"
    return Claim(
        "hill.constraint_shortens_slope_strides",
        "The shortened stride length on the hill is a consequence of the anti-slip constraint "
        "(read as: on the same ascents, crossed by both runs, the strides are significantly shorter with "
        "the constraint than without it, by at least %.0f %% of the ascent's shortening against the flat)."
        % (100 * CONSEQUENCE_SHARE),
        "mean ascent stride, %s − %s, paired per ascent that neither run falls on (%d ascents), averaged "
        "per terrain: %s m over %d terrains, %s; the constraint clipped Tb in %s of the ascent stances, "
        "each clip lasting %s" % (
            ON, OFF, n_ascents, fmt_mean(mp), len(pd), share_txt, fmt_share(sum(tl_up), len(tl_up)),
            clip_txt),
        not math.isnan(mp[2]) and mp[2] < 0.0 and not math.isnan(share) and share >= CONSEQUENCE_SHARE)


def _penalty_3d_costs_slope(h):
    """The 3D penalty (friction_share 0.707) on the half of the terrains with the steepest ascents."""
    steep = {t: max_ascent_deg(h.run.terrains[t]) for t in sorted(set(h.on) & set(h.p3))}
    lim = sorted(steep.values())[len(steep) // 2] if steep else 0.0
    hard = [t for t in steep if steep[t] >= lim]
    h_on = sum(fell(h.on[t]) for t in hard)
    h_3d = sum(fell(h.p3[t]) for t in hard)
    # b3 = only the 3D variant fell, c3 = only anti_slip fell
    b3, c3 = discordant((fell(h.p3[t]), fell(h.on[t])) for t in hard)
    p = mcnemar_exact(b3, c3)
    dd = mean_ci([float(h.p3[t]["distance_m"]) - float(h.on[t]["distance_m"]) for t in hard])
    return Claim(
        "hill.penalty_3d_costs_slope",
        "The 3D penalty (K × 0.707): some hills that should be climbable will not be.",
        "terrains with the steepest ascents (max grade ≥ %.1f deg, %d terrains): falls %s %s, %s %s; "
        "discordant %d vs %d, McNemar exact p = %.4f; distance %s − %s %s m. All terrains: %s %s, %s %s" % (
            lim, len(hard), P3, fmt_share(h_3d, len(hard)), ON, fmt_share(h_on, len(hard)), b3, c3,
            p, P3, ON, fmt_mean(dd), P3, fmt_falls(h.summary(P3)), ON, fmt_falls(h.summary(ON))),
        p < 0.05 and b3 > c3 or (not math.isnan(dd[2]) and dd[2] < 0.0))


# finding 2: slippery --------------------------------------------------------------------------

def slippery(run, foot):
    """Claims of finding 2 from the slippery scenario (variants k008, k010)."""
    s8, s10 = summary_row(run, foot, "k008"), summary_row(run, foot, "k010")
    rows8 = list(runs_of(run, foot, "k008").values())
    return [_k008_no_fall(foot, s8), _k008_torque_limited(s8), _k008_irregular_strides(s8, rows8),
            _k008_chaotic(s8, rows8), _k010_falls_after_strides(run, foot, s10)]


# stance slips per 100 hops read as "near zero" (slip avoided); the touchdown skids are counted apart
STANCE_SLIPS_NEAR_ZERO = 1.0


def _k008_no_fall(foot, s8):
    """k008 does not fall (the upper end of its fall rate's interval below 0.25) and its stance slips
    are near zero (summary.csv)."""
    return Claim(
        "slippery.k008_no_fall",
        "With K = 0.08 slip was avoided ... but the hopper didn't fall down.",
        "foot %s, k008: falls %s; stance slips per 100 hops %s (touchdown skids apart: %s)" % (
            foot, fmt_falls(s8), s8["slips_per_100_hops"], s8.get("skids_per_100_hops", "?")),
        number(s8["fall_ci_high"]) < 0.25 and number(s8["slips_per_100_hops"]) < STANCE_SLIPS_NEAR_ZERO)


def _k008_torque_limited(s8):
    """k008's balance servo torque-limited on almost every hop (summary.csv)."""
    tl = number(s8["torque_limited_share"])
    return Claim(
        "slippery.k008_torque_limited",
        "The balance servo was torque-limited on almost every hop; the arm even touched the ground twice.",
        "k008: torque-limited share %.4f of %s hops; arm touches per 100 hops %s (why the arm does not "
        "touch: docs/controller.md, 'Finding 2 on the sized hopper')" % (
            tl, s8["hops"], s8["arm_touches_per_100_hops"]),
        tl >= 0.9)


def _chaotic_flags(rows):
    """The runs flagged chaotic among those where the flag is defined, or "undefined"."""
    n_ch, n = flag_counts(rows, "chaotic", 1)
    return fmt_share(n_ch, n) if n else "undefined"


def _periods(rows):
    """"P/N periodic (periods a–b)" of the runs.csv stride_period cells: the runs whose stride series
    repeats in its second half."""
    per = sorted(int(r["stride_period"]) for r in rows if r["stride_period"] not in ("", "0"))
    n = sum(1 for r in rows if r["stride_period"] != "")
    return "%s%s" % (fmt_share(len(per), n), " (periods %d–%d)" % (per[0], per[-1]) if per else "")


def _k008_irregular_strides(s8, rows):
    """Every k008 run aperiodic (runs.csv stride_period 0: no period up to a quarter of the strides in the
    second half) and the median stride CV (summary.csv) above 0.1."""
    n_aper, n = flag_counts(rows, "stride_period", 0)
    nstr = sorted(int(r["hops"]) for r in rows)
    return Claim(
        "slippery.k008_irregular_strides",
        "The stride length appears to have become chaotic (read as: irregular — aperiodic, high CV).",
        "k008: median stride CV %s (runs' CV mean %s); aperiodic (period 0) %s; periodic in the second half %s; "
        "chaotic flag %s; strides per run %d–%d" % (
            s8["median_stride_cv"], fmt_mean(mean_ci(column_values(rows, "stride_cv"))), fmt_share(n_aper, n),
            _periods(rows), _chaotic_flags(rows), nstr[0] if nstr else 0, nstr[-1] if nstr else 0),
        n > 0 and n_aper == n and float(s8["median_stride_cv"] or 0) > 0.1)


# measured: `hopbench_chaos_null 0 OUT/slippery k008` (4 Gaussian-copula surrogates of each k008 series,
# tested again) and `hopbench_chaos_null 100 --strides 100,130`, `hopbench_chaos_null 40 --strides 400,800`
# (linear Gaussian nulls; docs/evaluation.md, "The chaos test"), Dec 23
CHAOS_FALSE_ALARMS = ("0 % (0 of 192) on Gaussian-copula surrogates of these k008 series themselves (their values and "
                      "linear correlation, no nonlinear structure); 0–2.5 % on linear Gaussian nulls of 100–800 "
                      "strides (hopbench_chaos_null)")


def _k008_chaotic(s8, rows):
    """Most k008 runs flagged chaotic (summary.csv's chaotic_share) by the chaos test."""
    return Claim(
        "slippery.k008_chaotic",
        "The stride length appears to have become chaotic (read as: most runs flagged chaotic by the chaos "
        "test: no period, and the Lyapunov exponent and the prediction error beyond all but one of 39 "
        "Gaussian-copula surrogates).",
        "k008: chaotic flag %s; periodic in the second half %s; Lyapunov exponent %s per stride; sample "
        "entropy %s. The test's false-alarm rate: %s" % (
            _chaotic_flags(rows), _periods(rows), fmt_mean(mean_ci(column_values(rows, "stride_lyapunov"))),
            fmt_mean(mean_ci(column_values(rows, "stride_sampen"))), CHAOS_FALSE_ALARMS),
        number(s8["chaotic_share"]) >= 0.5)


def _k010_falls_after_strides(run, foot, s10):
    """k010's stances slip (stance slips not near zero), and it falls (summary.csv), after a median of 3
    or more hops (runs.csv, the runs that fell)."""
    nb = [int(r["hops"]) for _, r in sorted(runs_of(run, foot, "k010").items()) if fell(r)]
    return Claim(
        "slippery.k010_falls_after_strides",
        "If the friction estimate is set to 0.10, the hopper does slip and fall. It takes a few strides.",
        "foot %s, k010: falls %s; hops before the fall %s; stance slips per 100 hops %s (touchdown skids "
        "apart: %s)" % (
            foot, fmt_falls(s10),
            ("median %d, range %d–%d" % (upper_median(nb), min(nb), max(nb))) if nb else "none",
            s10["slips_per_100_hops"], s10.get("skids_per_100_hops", "?")),
        number(s10["slips_per_100_hops"]) >= STANCE_SLIPS_NEAR_ZERO and number(s10["fall_ci_low"]) > 0.5
        and bool(nb) and upper_median(nb) >= 3)


# finding 2, the K sweep: slippery-k-sweep -----------------------------------------------------

def slippery_sweep(run, foot):
    """The K at which the hopper on the slippery surface begins to fall (variants kNNN: K = 0.NNN)."""
    ks = sorted({r["variant"] for r in run.runs if r["foot"] == foot}, key=_sweep_k)
    cells, rows = [], {}
    for v in ks:
        row = summary_row(run, foot, v)
        rows[v] = row
        nb = [int(r["hops"]) for r in runs_of(run, foot, v).values() if fell(r)]
        use = sorted(float(r["max_friction_use"]) for r in runs_of(run, foot, v).values())
        cells.append("K %.3g: falls %s, hops before the fall %s, stance slips %s and touchdown skids %s per "
                     "100 hops, median peak |Ft|/Fn %.3f" % (
                         _sweep_k(v), fmt_falls(row), ("median %d" % upper_median(nb)) if nb else "none",
                         row["slips_per_100_hops"], row.get("skids_per_100_hops", "?"),
                         upper_median(use) if use else float("nan")))
    at, above = [v for v in ks if _sweep_k(v) <= 0.10], [v for v in ks if _sweep_k(v) >= 0.11]
    holds = (bool(at) and bool(above) and all(number(rows[v]["fall_ci_high"]) < 0.5 for v in at)
             and all(number(rows[v]["fall_ci_low"]) > 0.5 for v in above))
    return [Claim(
        "slippery.falls_above_sliding_friction",
        "If the friction estimate is set to 0.10, the hopper does slip and fall. It takes a few strides "
        "(read as a boundary: the surface slides at 0.10; with K at or below 0.10 the hopper stays up, "
        "with K from 0.11 up most runs fall).",
        "; ".join(cells), holds)]


def _sweep_k(variant):
    """K of a sweep variant named kNNN (k010 = 0.10, k0105 = 0.105)."""
    digits = variant[1:]
    return int(digits) / 10 ** (len(digits) - 1)


# finding 3: feet ------------------------------------------------------------------------------

def feet(run, variant="base"):
    """Claims of finding 3 from the feet scenario (feet A, B, C)."""
    st = {f: strides_of(run, f, variant) for f in "ABC"}  # each foot's strides, read once
    ce = {f: crest_errors(run, st[f]) for f in "BC"}
    return [
        _order_c_b_a(run, variant, st),
        comparison_claim(
            run, "feet.c_below_a",
            "C significantly below A (paired McNemar exact, Holm).", label("C", variant), label("A", variant)),
        comparison_claim(
            run, "feet.b_better_than_a",
            "B, with a round, load-bearing heel and a passive, sprung ground angle probe, was an improvement [over A].",
            label("B", variant), label("A", variant)),
        _b_progress_like_a(run, variant),
        _a_wrong_angle_early(run, st),
        _a_slips_most(run, variant, st),
        _b_error_at_crests(ce),
        _c_fixes_crest_error(ce),
    ]


def _order_c_b_a(run, variant, st):
    """Fall rates (summary.csv) in the order C < B < A."""
    rows = {f: summary_row(run, f, variant) for f in "ABC"}
    ra, rb, rc = (number(rows[f]["fall_rate"]) for f in "ABC")
    # share of touchdowns that slipped, within CREST_WINDOW_M of a crest and elsewhere
    cs = {f: crest_slips(run, st[f]) for f in "ABC"}
    return Claim(
        "feet.order_c_b_a",
        "Foot A slips (premature stance activation); B does better; C does best: fall rates C < B < A.",
        "falls: A %s, B %s, C %s; mean distance (m): A %s, B %s, C %s; touchdowns that slipped within "
        "%.1f m of a crest / elsewhere: %s" % (
            tuple(fmt_falls(rows[f]) for f in "ABC")
            + tuple(rows[f]["mean_distance_m"] for f in "ABC")
            + (CREST_WINDOW_M, ", ".join("%s %d/%d / %d/%d" % (f, cs[f][0][1], cs[f][0][0], cs[f][1][1], cs[f][1][0])
                                         for f in "ABC"))),
        rc < rb < ra)


def _b_progress_like_a(run, variant):
    """Progress: a foot that does not fall may still fail to climb. Mean speed over the run against the
    commanded speed (not against A's distance: foot A overshoots the commanded speed on ascents)."""
    want = desired_speed(run)
    speed = {f: [float(r["distance_m"]) / float(r["sim_time_s"]) for r in runs_of(run, f, variant).values()
                 if r["distance_m"] != "" and float(r["sim_time_s"]) > 0] for f in "ABC"}
    ms = {f: mean_ci(speed[f]) for f in "ABC"}
    return Claim(
        "feet.b_progress_like_a",
        "(implied) B's improvement is in locomotion: B does not buy its low fall rate by stalling, it "
        "crosses the hills (read as: B's mean speed at least 90 % of the commanded speed).",
        "mean speed per run (m/s; commanded %.2f): A %s, B %s, C %s" % (
            (want,) + tuple(fmt_mean(ms[f]) for f in "ABC")),
        not math.isnan(ms["B"][1]) and ms["B"][1] >= 0.9 * want)


def _a_wrong_angle_early(run, st):
    """A's mechanism: a wrong ground angle early in stance."""
    err = {f: abs_angle_errors(st[f]) for f in "ABC"}
    me = {f: mean_ci(err[f]) for f in "ABC"}
    return Claim(
        "feet.a_wrong_angle_early",
        "Foot A produced reaction forces before the foot had fully aligned with the ground, causing the "
        "stance servo to be activated ... with an incorrect ground angle estimate (read as: while A's "
        "block is still turning flat — the first eval.ground_angle_window_s of stance — A's "
        "|ground-angle error| is the largest of the three feet; the wrong angle is short-lived, so a "
        "window much longer than the block's alignment averages it away).",
        "mean |ground-angle error| over the first %.0f ms of stance (deg): A %s (%d), B %s (%d), C %s (%d)" % (
            (1000 * float(config_value(run, "eval", "ground_angle_window_s")),)
            + tuple(v for f in "ABC" for v in (fmt_mean(me[f]), len(err[f])))),
        not math.isnan(me["A"][1]) and me["A"][1] > me["B"][2] and me["A"][1] > me["C"][2])


def _a_slips_most(run, variant, st):
    """Slips per 100 hops (A's failure mode), and the link to the wrong angle: A's touchdowns that
    slipped against those that did not, by early-stance |ground-angle error|."""
    sl = {f: summary_row(run, f, variant)["slips_per_100_hops"] for f in "ABC"}
    by_slip = {k: abs_angle_errors([s for s in st["A"] if s["slipped"] == k]) for k in "01"}
    d_slip = diff_ci(by_slip["1"], by_slip["0"])
    return Claim(
        "feet.a_slips_most",
        "Foot A ... causing the stance servo to be activated prematurely with an incorrect ground angle, "
        "resulting in slip (read as: A slips most, and A's touchdowns that slip are those with the "
        "larger early-stance |ground-angle error|).",
        "slips per 100 hops: A %s, B %s, C %s; A's early |ground-angle error| (deg) on touchdowns that "
        "slipped %s (%d), that did not %s (%d), difference %s (Welch)" % (
            sl["A"], sl["B"], sl["C"], fmt_mean(mean_ci(by_slip["1"])), len(by_slip["1"]),
            fmt_mean(mean_ci(by_slip["0"])), len(by_slip["0"]), fmt_mean(d_slip)),
        float(sl["A"]) > float(sl["B"]) and float(sl["A"]) > float(sl["C"])
        and not math.isnan(d_slip[1]) and d_slip[1] > 0.0)


def _b_error_at_crests(ce):
    """Foot B's ground-angle error at crests against elsewhere."""
    near, away, near_up = ce["B"]
    dm = diff_ci(near, away)
    return Claim(
        "feet.b_error_at_crests",
        "B was subject to error at the top of hills, when the angle sensor reached over the crest and "
        "underestimated the ascending slope.",
        "foot B |ground-angle error| within %.1f m of a crest %s deg (%d touchdowns), elsewhere %s deg (%d); "
        "difference %s deg (Welch); signed error on the ascent just before a crest %s deg (%d)" % (
            CREST_WINDOW_M, fmt_mean(mean_ci(near)), len(near), fmt_mean(mean_ci(away)), len(away), fmt_mean(dm),
            fmt_mean(mean_ci(near_up)), len(near_up)),
        not math.isnan(dm[1]) and dm[1] > 0.0)


def _c_fixes_crest_error(ce):
    """Foot C's sole, the fix for B's crest error: on the ascent just before a crest B underestimates
    the slope (signed error < 0); C's underestimate must be significantly smaller."""
    up_b, up_c = mean_ci(ce["B"][2]), mean_ci(ce["C"][2])
    d_cb = diff_ci(ce["C"][2], ce["B"][2])
    return Claim(
        "feet.c_fixes_crest_error",
        "Addressing that problem [B underestimating the ascending slope at crests] yielded foot C ... "
        "a 'sole' to sense tops of hills (read as: on the ascent just before a crest, C's signed "
        "ground-angle error is significantly closer to zero than B's).",
        "signed ground-angle error within %.1f m before a crest (deg): B %s (%d), C %s (%d), "
        "C − B %s (Welch); |error| within %.1f m of a crest: B %s, C %s, elsewhere: B %s, C %s" % (
            CREST_WINDOW_M, fmt_mean(up_b), len(ce["B"][2]), fmt_mean(up_c), len(ce["C"][2]),
            fmt_mean(d_cb), CREST_WINDOW_M, fmt_mean(mean_ci(ce["B"][0])), fmt_mean(mean_ci(ce["C"][0])),
            fmt_mean(mean_ci(ce["B"][1])), fmt_mean(mean_ci(ce["C"][1]))),
        not math.isnan(d_cb[1]) and up_b[0] < 0.0 and d_cb[1] > 0.0)


# the table ------------------------------------------------------------------------------------

SCENARIOS = [
    ("1. Hill climb", "hill-climb", lambda r: hill_climb(r)),
    ("1a. Hill climb, default gains (control)", "hill-climb-default-gains", lambda r: hill_climb(r)),
    ("1b. Hill climb, wet clay", "hill-climb-wet", lambda r: hill_climb(r, "A")),
    ("1c. Hill climb, 26–32° on dry clay (foot A)", "hill-climb-steep", lambda r: hill_climb(r, "A")),
    ("2. Slippery", "slippery", lambda r: slippery(r, SLIPPERY_FOOT)),
    ("2a. Slippery, K from 0.10 to 0.20", "slippery-k-sweep", lambda r: slippery_sweep(r, SLIPPERY_FOOT)),
    ("3. Feet", "feet", lambda r: feet(r)),
    ("3a. Feet, 20–28° hills", "feet-steep", lambda r: feet(r)),
]
# the foot of the slippery scenario (the one the scenario runs)
SLIPPERY_FOOT = "A"


def all_claims(root):
    """(title, scenario name, claims) of every scenario under root, in table order."""
    return [(title, name, fn(load(os.path.join(root, name)))) for title, name, fn in SCENARIOS]


def _cell(s):
    """Text for one cell of a markdown table."""
    return s.replace("|", "\\|").replace("\n", " ")


def _commits(root):
    """The hopbench commits the scenario outputs were built from (manifest.json), each once, "?" if unknown."""
    commits = []
    for _, name, _ in SCENARIOS:
        try:
            with open(os.path.join(root, name, "manifest.json")) as f:
                c = json.load(f).get("git_commit", "?")
        except OSError:
            c = "?"
        if c not in commits:
            commits.append(c)
    return commits


def markdown(root, notes=None, caveats=None):
    """docs/reproduction.md from the scenario outputs under root; notes by "scenario:key" or "key"
    (shown when the claim does not hold), caveats by "scenario:key" (shown when it does)."""
    notes = notes or {}
    caveats = caveats or {}
    lines = [
        TABLE_TITLE,
        "",
        "Generated by `scripts/reproduce` (`scripts/reproduce_table.py`) from the scenario outputs; do not edit by hand.",
        "Intervals are 95 %: Wilson for rates, mean ± 1.96·SE for means; paired comparisons are McNemar exact",
        "(Holm-adjusted in comparisons.csv). Built from hopbench commit(s) %s (manifest.json). Reproduce one scenario with"
        % ", ".join("`%s`" % c for c in _commits(root)),
        "`build/hopbench run data/scenarios/NAME.toml --out OUT/NAME`, all of them and this page with `scripts/reproduce`.",
        "",
        "| finding | the paper | measured | reproduced | command |",
        "|---|---|---|---|---|",
    ]
    for title, name, claims in all_claims(root):
        for c in claims:
            verdict = "yes" if c.holds else "**no**"
            if c.holds:
                note = caveats.get(name + ":" + c.key, "")
            else:
                note = notes.get(name + ":" + c.key, notes.get(c.key, ""))
            meas = c.measured + ((" — " + note) if note else "")
            lines.append("| %s `%s` | %s | %s | %s | `hopbench run data/scenarios/%s.toml --out OUT/%s` |" % (
                title, c.key, _cell(c.paper), _cell(meas), verdict, name, name))
    lines.append("")
    return "\n".join(lines)


# what we think the difference is, for claims that do not hold (shown only when they do not)
NOTES = {
    # The notes of the sized hopper (Dec 2026: leg sized for its hops, hop-height law, load-cell Fh,
    # touchdown skids apart from stance slips). Each says what was measured instead; why is the work
    # of issue 15 (the findings read strictly on this model), not a guess written here.
    # hill-climb (stiff stance servo, dry clay)
    "hill-climb:hill.no_anti_slip_falls_on_climb":
        "not reproduced on dry clay: almost no run falls on a climb, with or without the constraint. Since "
        "the hop lands at the flat hop's speed on a slope (controller.hop_slope_gain, Dec 18) the climb needs "
        "little of clay's 42° friction cone; with hop_slope_gain 0 this held (no_anti_slip fell more)",
    "hill-climb:hill.no_anti_slip_slips_and_falls":
        "over the whole run no_anti_slip falls more often than anti_slip, but not significantly (see the "
        "discordant pairs and p), and its extra slip distance per metre has an interval that includes 0",
    "hill-climb:hill.shorter_strides_on_slope":
        "not reproduced: the ascent strides are as long as those on the flat. The hop-height law raises the "
        "hop on an ascent so that it lands at the flat hop's speed, and the higher hop flies further "
        "(docs/controller.md, 'Hop height on slopes'); with hop_slope_gain 0 the ascent strides were shorter",
    "hill-climb:hill.constraint_shortens_slope_strides":
        "not reproduced: on the same ascents the strides are as long with the constraint as without it "
        "(the interval includes 0). The constraint clips Tb in almost every ascent stance, but only for "
        "a few milliseconds (see the clips), often as the leg unloads: 1 ms traces of terrains 0–29 "
        "(anti_slip) have Tb clipped in 0.7 % of the loaded stance time (fn > 20 N), 42 % of that in the "
        "last tenth of the stance. Too short to change the stride",
    "hill-climb:hill.penalty_3d_costs_slope":
        "on the terrains with the steepest ascents the 3D variant (K × 0.707) does not fall more often than "
        "anti_slip (see the pairs): these climbs need less than its 0.64. Over a whole stance the ground "
        "force's ratio |∫Ft| / ∫Fn follows the slope's tangent: on 14–21° ascents median 0.25, at most 0.53 "
        "(768 stances), on 21–28° half the stances near 0.2 and half near 0.4, at most 0.62 (220 stances; "
        "1 ms traces of terrains 0–29, anti_slip, scripts/stance_stats.py --slope-bin 7). On 26–32° dry "
        "clay (row 1c) the penalty does cost climbable hills",
    # hill-climb-default-gains (the control)
    "hill-climb-default-gains:hill.no_anti_slip_falls_on_climb":
        "with the default (soft) stance servo the constraint changes few runs (few discordant pairs, not "
        "significant)",
    "hill-climb-default-gains:hill.no_anti_slip_slips_and_falls":
        "over the whole run no_anti_slip falls more often than anti_slip, but not significantly (see the "
        "discordant pairs and p), and it does not slip more per metre travelled",
    "hill-climb-default-gains:hill.shorter_strides_on_slope":
        "not reproduced: the ascent strides are longer than those on the flat. The slope-compensated hop is "
        "higher on an ascent: with controller.hop_slope_gain 0 (the same terrains) the ascent strides are "
        "0.053 m [0.044, 0.063] shorter than the flat's",
    "hill-climb-default-gains:hill.constraint_shortens_slope_strides":
        "not reproduced: on the same ascents the strides are as long with the constraint as without it "
        "(the interval includes 0); its clips last a few milliseconds (see hill-climb)",
    "hill-climb-default-gains:hill.penalty_3d_costs_slope":
        "the 3D variant falls about as often as anti_slip on the steepest terrains (not significantly "
        "different): these climbs need less than its 0.64 over a stance (see hill-climb); on 26–32° (row 1c) "
        "it costs them",
    # hill-climb-wet
    "hill-climb-wet:hill.no_anti_slip_falls_on_climb":
        "on these 6–16° wet climbs no run falls, with or without the constraint, and both slip about once "
        "in 1 000 hops: there is no slip for the constraint to prevent. A stance needs a little more than "
        "the slope's tangent (0.11–0.29 on 6–16°; 0.23 on dry 7–14° ascents, see hill-climb) of wet clay's "
        "0.5. Nor is it the slope-compensated hop: with "
        "controller.hop_slope_gain 0 no_anti_slip still falls on no climb (0 of 60; 14 falls on descents)",
    "hill-climb-wet:hill.no_anti_slip_slips_and_falls":
        "no run falls, with or without the constraint, and both slip about once in 1 000 hops (see "
        "no_anti_slip_falls_on_climb)",
    "hill-climb-wet:hill.constraint_shortens_slope_strides":
        "on the same ascents the strides are as long with the constraint as without it (the interval "
        "includes 0); its clips last a few milliseconds (see hill-climb)",
    "hill-climb-wet:hill.penalty_3d_costs_slope":
        "the 3D variant does not fall significantly more often than anti_slip on the steepest terrains "
        "(see the discordant pairs)",
    "hill-climb-wet:hill.shorter_strides_on_slope":
        "not reproduced: the ascent strides are longer than those on the flat (the slope-compensated hop is "
        "higher on an ascent, see hill-climb)",
    # hill-climb-steep (26–32°, foot A)
    "hill-climb-steep:hill.no_anti_slip_slips_and_falls":
        "no_anti_slip falls significantly more often than anti_slip (see the pairs and p), but its extra "
        "slip distance per metre has an interval that includes 0",
    "hill-climb-steep:hill.constraint_shortens_slope_strides":
        "not reproduced: on the same ascents the strides are at most millimetres shorter with the constraint, "
        "a small part of the ascent's shortening against the flat (see the share): the shortening comes from "
        "the climb itself, not from the constraint, whose clips mostly last a few milliseconds (see the clips)",
    # slippery
    "slippery:slippery.k008_irregular_strides":
        "not reproduced on the period detector up to a quarter of the strides: nearly half of the k008 series "
        "repeat in their second half with a long period (RMS/SD < 0.05; see the periods), so the stride is "
        "irregular in the other runs only (high CV in all of them)",
    "slippery:slippery.k008_chaotic":
        "not reproduced: a minority of the k008 runs is chaotic by the test (aperiodic, and both the exponent "
        "and the prediction error beyond every one of the 39 surrogates), nearly half are periodic; on "
        "surrogates of the same series the test fires about as rarely as on linear noise (the false-alarm "
        "rate above), so those runs are evidence of chaos in some runs, not in most",
    "slippery:slippery.k010_falls_after_strides":
        "not reproduced at K = 0.10 itself: no stance slips and no fall. Every touchdown skids, and while "
        "the foot slides the ground gives only its sliding friction, 0.10; the K sweep (row 2a) finds the "
        "falls just above it, by tilt after a few strides, with almost no stance slips",
    "slippery-k-sweep:slippery.falls_above_sliding_friction":
        "the boundary is not where this reading puts it (see each K's falls)",
    # feet
    "feet:feet.order_c_b_a":
        "not reproduced: A and B do not fall on the 14–23° hills, C falls most. Its slippery toe lands "
        "first on an ascent: with the ground's friction on the toe C falls on 29 of these 300 terrains "
        "instead of 54 (p_holm 0.039); without the toe spring on 16 (p_holm 2·10⁻⁵); without the toe's "
        "preload on 30, with a ground angle three times worse; with an ideal ground-angle sensor on 24 "
        "(docs/controller.md, 'Foot C's features one at a time')",
    "feet:feet.c_below_a":
        "reversed: C falls significantly more often than A (see the verdict)",
    "feet:feet.b_better_than_a":
        "A and B hardly fall on the 14–23° hills (see the pairs): not significantly different. B's crest "
        "error (row b_error_at_crests) fits inside clay's 42° cone; on wet clay's 27° cone too, none of B's "
        "444 crest touchdowns slips (data/scenarios/feet-crest-wet.toml, docs/controller.md 'B's crest "
        "error on wet clay')",
    "feet:feet.a_wrong_angle_early":
        "not reproduced: over the first 10 ms of stance B's |error| is as large as A's",
    "feet:feet.a_slips_most":
        "not reproduced: C slips most per 100 hops (stance slips; the touchdown skids are counted apart); "
        "A and B do not slip at all on the 14–23° hills, inside clay's 42° cone. On wet clay (27° cone) A's "
        "early error does make slips: its 66 slipping touchdowns had a 4.4° early error against 0.75° for "
        "the rest (feet-crest-wet, docs/controller.md 'B's crest error on wet clay')",
    # feet-steep (20–28° hills)
    "feet-steep:feet.order_c_b_a":
        "not reproduced: B < A < C. B falls least, as the paper has it (row b_better_than_a), but C falls on "
        "most of the 20–28° hills, and not for its sensing: with an ideal ground-angle sensor "
        "(controller.ground_angle_oracle) it still falls on 221 of the 300. Its sprung toe touches the "
        "ascents through 42 % of the flight time (A's block 5 %), 1.09 N·s per flight against A's 0.56; "
        "without the toe spring 8 % and 0.57 N·s, and C falls on 117 (1 ms traces of terrains 0–39, "
        "scripts/stance_stats.py --flights; docs/controller.md, 'The feet on 20–28° hills')",
    "feet-steep:feet.c_below_a":
        "reversed: C falls significantly more often than A (see the verdict)",
    "feet-steep:feet.a_slips_most":
        "not reproduced: C slips most per 100 hops. Most of C's are its sprung toe dragging up an ascent "
        "with more than the 20 N touchdown load, which makes it a stance: with controller.touchdown_load "
        "60 N (above the toe spring's push) C slips 1.8 times per 100 hops instead of 11.1 and falls as "
        "often (243 against 244). A's slips do come with its early error (see the difference), "
        "but A slips less than 1 per 100 hops (docs/controller.md, 'The feet on 20–28° hills')",
    "feet-steep:feet.c_fixes_crest_error":
        "C's signed error just before a crest is smaller than B's, but the interval of the difference "
        "includes 0 (few of C's touchdowns reach a crest before it falls)",
}


# what limits a claim that holds (shown only when it holds)
CAVEATS = {
    "feet-steep:feet.b_better_than_a":
        "holds at every contact step tried (16 substeps in all contact: B 14 against A 81; the default "
        "step: B 2 against A 46), but it rests on A's ankle range: with feet.A.ankle_limit 0.9 rad instead "
        "of 0.6 A no longer stands on its ankle stop on the 28° faces and falls on 15 of 300, B on 8 "
        "(15 / 8 discordant, no difference; docs/controller.md, 'A's ankle stop')",
    "hill-climb-steep:hill.no_anti_slip_slips_and_falls":
        "holds at this scenario's step (8 substeps in all contact) and at the default step, but at 16 "
        "substeps the extra slip distance per metre has an interval that includes 0 (no_anti_slip still "
        "falls significantly more often: 127 against 107 of 144, p = 0.0008; docs/performance.md, 'Four "
        "paper scenarios run at the converged contact step')",
}


def md_target_problem(path):
    """Why the table may not be written to path (a message naming it), or None if it may."""
    if path == "":
        return "--md: an empty path"
    if os.path.islink(path):
        return "--md %s: a symlink (not followed; name the file itself)" % path
    if os.path.isdir(path):
        return "--md %s: a directory" % path
    parent = os.path.dirname(path) or "."
    if not os.path.isdir(parent):
        return "--md %s: its directory %s does not exist" % (path, parent)
    if os.path.exists(path):
        if not os.path.isfile(path):
            return "--md %s: not a regular file (a fifo, socket or device)" % path
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                first = f.readline().rstrip("\n")
        except OSError as e:
            return "--md %s: cannot be read (%s)" % (path, e.strerror)
        if first != TABLE_TITLE:
            return "--md %s: a file that is not a table this script wrote; it is not replaced" % path
    return None


def write_table(path, md):
    """Writes md to path whole (a temporary file in its directory, renamed over it); the caller has
    checked path with md_target_problem."""
    import tempfile
    fd, tmp = tempfile.mkstemp(prefix=".reproduction-", suffix=".md.tmp", dir=os.path.dirname(path) or ".")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(md)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main(argv):
    """The command line (see the module's docstring)."""
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    if argv[1] == "--list":
        print("\n".join(name for _, name, _ in SCENARIOS))
        return 0
    if argv[1] == "--check-md":
        problem = md_target_problem(argv[2]) if len(argv) >= 3 else "--check-md needs a path"
        if problem:
            print("reproduce_table: " + problem, file=sys.stderr)
            return 2
        return 0
    root = argv[1]
    target = argv[3] if len(argv) >= 4 and argv[2] == "--md" else None
    if target is not None:
        problem = md_target_problem(target)
        if problem:
            print("reproduce_table: " + problem, file=sys.stderr)
            return 2
    md = markdown(root, NOTES, CAVEATS)
    if target is None:
        sys.stdout.write(md)
        return 0
    # checked again just before writing: the path may have changed while the table was computed
    problem = md_target_problem(target)
    if problem:
        print("reproduce_table: " + problem, file=sys.stderr)
        return 2
    write_table(target, md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
