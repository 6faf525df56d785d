"""The reading half of scripts/reproduce_table.py: a scenario's output directory as the tool wrote
it (runs, summary, comparisons, subsets, the resolved config) and how figures are written in the
table. Nothing here decides a statistic: rates, intervals, tests and the subsets they are over
(slope bins, crests, falls on a climb) are the tool's (summary.csv, comparisons.csv, and
subsets.csv of `hopbench subsets`, docs/evaluation.md)."""
import csv
import math
import os
import tomllib
from dataclasses import dataclass, field

NAN = float("nan")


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
    summary: list = field(default_factory=list)
    comparisons: list = field(default_factory=list)
    subsets: list = field(default_factory=list)


# reading a run directory ----------------------------------------------------------------------

def _read(path):
    """The rows of a CSV file as dicts by column name."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(path):
    """Read the CSV files of one run directory (subsets.csv: `hopbench subsets DIR` writes it)."""
    r = Run(path)
    r.runs = _read(os.path.join(path, "runs.csv"))
    r.summary = _read(os.path.join(path, "summary.csv"))
    r.comparisons = _read(os.path.join(path, "comparisons.csv"))
    sub = os.path.join(path, "subsets.csv")
    if not os.path.exists(sub):
        raise FileNotFoundError("%s: missing (run `hopbench subsets %s` first)" % (sub, path))
    r.subsets = _read(sub)
    return r


def rule(run, name):
    """A rule of the tool's subsets (subsets.csv, subset "rules"), e.g. slope_deg."""
    for row in run.subsets:
        if row["statistic"] == "rule" and row["measure"] == name:
            return float(row["value"])
    raise KeyError("%s: subsets.csv has no rule %s" % (run.path, name))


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


# the subset statistics the tool wrote: subsets.csv (hopbench subsets) ---------------------------

@dataclass
class Stat:
    """A subsets.csv row, its numbers read (empty cells nan, or None for counts), seen from label x."""
    n: int
    k: object         # share: successes; mcnemar: x's; paired_mean over ascents: the ascents; None
    b_k: object       # mcnemar: y's successes; None
    value: float      # the statistic: a share, a mean, x − y (mcnemar: x's share)
    low: float        # its 95 % interval
    high: float
    b_value: float    # mcnemar: y's share, with its interval
    b_low: float
    b_high: float
    x_only: object    # mcnemar: pairs where only x counts
    y_only: object
    p_exact: float    # mcnemar: exact two-sided p (one test on the subset)
    p_holm: float     # the same, Holm-adjusted over the pairs of its measure and subset

    def triple(self):
        """(value, low, high)."""
        return (self.value, self.low, self.high)


def _count(cell):
    """A count cell; None when empty."""
    return int(cell) if cell != "" else None


def _stat(row, flip):
    """A Stat of a subsets.csv row; flip: seen from its label b (a difference a − b negated, a McNemar
    row's sides swapped; a figure of the pair's terrains, such as the steep half's threshold, kept)."""
    v, lo, hi = number(row["value"]), number(row["ci_low"]), number(row["ci_high"])
    bv, blo, bhi = number(row["b_value"]), number(row["b_ci_low"]), number(row["b_ci_high"])
    k, b_k, a_only, b_only = (_count(row[c]) for c in ("k", "b_k", "a_only", "b_only"))
    if flip and row["statistic"] == "mcnemar":
        v, lo, hi, bv, blo, bhi, k, b_k, a_only, b_only = bv, blo, bhi, v, lo, hi, b_k, k, b_only, a_only
    elif flip and row["statistic"] in ("welch", "paired_mean"):
        v, lo, hi = -v, -hi, -lo
    return Stat(int(row["n"]), k, b_k, v, lo, hi, bv, blo, bhi, a_only, b_only,
                number(row["p_exact"]), number(row["p_holm"]))


def stat(run, x, measure, subset, statistic, y=None):
    """The subsets.csv figure of label x (e.g. "C/anti_slip"), or of the pair x, y seen from x."""
    fx, vx = x.split("/", 1)
    fy, vy = y.split("/", 1) if y else ("", "")
    for row in run.subsets:
        if (row["measure"], row["subset"], row["statistic"]) != (measure, subset, statistic):
            continue
        a, b = (row["foot"], row["variant"]), (row["b_foot"], row["b_variant"])
        if (a, b) == ((fx, vx), (fy, vy)):
            return _stat(row, False)
        if y and (a, b) == ((fy, vy), (fx, vx)):
            return _stat(row, True)
    raise KeyError("no subsets.csv row %s%s %s/%s/%s in %s (run `hopbench subsets %s`)" % (
        x, " vs " + y if y else "", measure, subset, statistic, run.path, run.path))


# formatting -----------------------------------------------------------------------------------

def _fmt_rate(k, n, rate, lo, hi):
    """k of n as "k/n = rate [lo, hi]"."""
    return "%d/%d = %.2f [%.2f, %.2f]" % (k, n, rate, lo, hi)


def fmt_share(st):
    """A share of subsets.csv (a Stat) as "k/n = rate [lo, hi]" (Wilson, as the tool wrote it)."""
    return _fmt_rate(st.k, st.n, st.value, st.low, st.high)


def fmt_b_share(st):
    """The other side's share of a paired Stat (mcnemar), likewise."""
    return _fmt_rate(st.b_k, st.n, st.b_value, st.b_low, st.b_high)


def fmt_falls(row):
    """A summary.csv row's falls, fall_rate and fall_ci_low/high (runs with sim_error left out)."""
    return _fmt_rate(*fall_counts(row), number(row["fall_rate"]), number(row["fall_ci_low"]),
                     number(row["fall_ci_high"]))


def fmt_mean(m):
    """A Stat (or a (mean, low, high) triple) as "mean [low, high]"; "undefined" over no values, and
    "mean (no interval)" for one value (a cell the tool left empty is nan, not a figure to print)."""
    value, low, high = m.triple() if isinstance(m, Stat) else m
    if math.isnan(value):
        return "undefined"
    if math.isnan(low) or math.isnan(high):
        return "%.3f (no interval)" % value
    return "%.3f [%.3f, %.3f]" % (value, low, high)


def value_or(st, default):
    """A Stat's value, or default when it is over no values."""
    return st.value if st.n else default


def comparison_claim(run, key, paper, better, worse, cls="all"):
    """Claim 'better falls significantly less than worse' from comparisons.csv (paired McNemar, Holm)."""
    pf = paired_falls(run, better, worse, cls)
    row = pf.row
    measured = ("%s only falls %d, %s only falls %d, both %s, neither %s of %s pairs; "
                "p_exact %s, p_holm %s, verdict %s") % (
        better, pf.x_only, worse, pf.y_only, row["both_fall"], row["neither"], row["pairs"],
        row["p_exact"], row["p_holm"], row["verdict"])
    return Claim(key, paper, measured, pf.x_better and pf.p_holm < alpha(run))
