"""The reading half of scripts/reproduce_table.py: a scenario's output directory as the tool wrote
it (runs, strides, summary, comparisons, terrains, the resolved config), the statistics over subsets
that no CSV has, and how figures are written in the table."""
import csv
import json
import math
import os
import sys
import tomllib
from dataclasses import dataclass, field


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
# runs.csv outcomes that count as a fall: a fall ends the run (fell), and so does a stall (no liftoff
# for eval.stall_s); completed and sim_error runs did not fall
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


def alpha(run):
    """The batch's significance level, eval.alpha of its config.toml: the level at which the tool's
    comparisons.csv verdicts were decided, and so the level of every test a claim reads or makes."""
    try:
        return float(config_value(run, "eval", "alpha"))
    except KeyError:
        raise KeyError("%s: config.toml has no eval.alpha (not a config that hopbench run wrote)" % run.path)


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
    return Claim(key, paper, measured, pf.x_better and pf.p_holm < alpha(run))
