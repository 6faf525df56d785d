"""The rows of docs/reproduction.md for "the feet, each at its own tuning": the paper's foot findings
read strictly against feet A, B and C each at its own tuned controller (feet-tuned), and each at its
own tuned controller and mechanism (feet-design-tuned: its springs, damping, rest angles and stops
tuned too).

The rows of each come from a finished tune of its scenario (TUNES: OUTROOT/NAME), made by

    hopbench tune data/scenarios/NAME.toml --out OUTROOT/NAME
    scripts/feet_tuned.py OUTROOT/NAME

(`scripts/reproduce --tuned` runs both; `--reuse` keeps a finished one). They read: each foot's held-out
batch (FOOT/validation/comparisons.csv: its default against its tuned config) and the ranking batches
of scripts/feet_tuned.py (ranking/f025, f050, f100: each foot at its best of the first quarter, half and
all of its budget, paired by terrain with the others at theirs; the pairs' exact McNemar p Holm-adjusted
over the three pairs of feet, as feet_tuned.ranking computes it). A claim is decided at the full budget
(f100), at the tune's eval.alpha; the quarter and the half are shown beside it. Nothing is typed in.
"""
import collections
import csv
import os
import tomllib

import feet_tuned
from repro_data import Claim

# a tune scenario of the table: its name (data/scenarios/NAME.toml, OUTROOT/NAME), its rows' title, the
# prefix of its claims' keys, and the words that say what "its own tuning" tunes (after "each foot")
Tune = collections.namedtuple("Tune", "name title prefix tuning")
TUNES = (
    Tune("feet-tuned", "3b. Feet, each at its own tuning", "feet_tuned", "at its own tuning"),
    Tune("feet-design-tuned", "3b. Feet, each at its own tuning of controller and mechanism", "feet_design_tuned",
         "at its own tuning of controller and mechanism"),
)
FEET = ("A", "B", "C")
FRACTIONS = (("f025", "1/4"), ("f050", "1/2"), ("f100", "full"))


def command(tune):
    """The commands that make a tune's folder, as the table's command column shows them."""
    return "hopbench tune data/scenarios/%s.toml --out OUT/%s; scripts/feet_tuned.py OUT/%s" % (
        tune.name, tune.name, tune.name)


def finished(d):
    """Whether d holds a finished tune with its ranking at the full budget."""
    return all(os.path.isfile(os.path.join(d, p)) for p in
               ("tune-config.toml", "tune.csv", "report.html", "ranking/f100/comparisons.csv"))


def _all_row(path, a, b):
    """The "all" row of a comparisons.csv for labels a and b (either order)."""
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r["terrain_class"] == "all" and {r["a"], r["b"]} == {a, b}:
                return r
    raise ValueError("%s: no comparison of %s and %s" % (path, a, b))


def load(d):
    """The tune folder read: its config, per foot its held-out comparison (default against tuned), and
    per budget fraction the ranking (feet_tuned.ranking: own summary rows, ranks, pairs)."""
    with open(os.path.join(d, "tune-config.toml"), "rb") as f:
        cfg = tomllib.load(f)
    held = {foot: _all_row(os.path.join(d, foot, "validation", "comparisons.csv"), foot + "/default",
                           foot + "/tuned") for foot in FEET}
    rank = {tag: feet_tuned.ranking(os.path.join(d, "ranking", tag), list(FEET)) for tag, _ in FRACTIONS}
    return {"cfg": cfg, "alpha": float(cfg["eval"]["alpha"]), "held": held, "rank": rank}


def _p(p):
    """A p value as the CSVs give it (6 decimals): 0 there is below 10⁻⁶."""
    return "< 1e-06" if float(p) == 0 else "%.2g" % float(p)


def _falls(row):
    return "%s/%s" % (row["falls"], row["runs"])


def _pair(pairs, x, y):
    """The pair of feet x and y: (x's only falls, y's only falls, Holm-adjusted p over the three pairs)."""
    for c in pairs:
        if {c["a"], c["b"]} == {"%s/tuned%s" % (x, x), "%s/tuned%s" % (y, y)}:
            xa = c["a"].startswith(x + "/")
            return (int(c["a_only_falls"] if xa else c["b_only_falls"]),
                    int(c["b_only_falls"] if xa else c["a_only_falls"]), c["p_holm3"])
    raise ValueError("no pair of %s and %s" % (x, y))


def _by_fraction(t, fmt):
    return "; ".join("%s: %s" % (name, fmt(t["rank"][tag])) for tag, name in FRACTIONS)


def _held_out(t):
    """Each foot's held-out falls, default → tuned, with the paired exact p."""
    h = t["held"]
    return ", ".join("%s %d → %d (p %s)" % (f, int(h[f]["a_only_falls"]) + int(h[f]["both_fall"]),
                                              int(h[f]["b_only_falls"]) + int(h[f]["both_fall"]),
                                              _p(h[f]["p_exact"])) for f in FEET)


def _order(t, tune):
    own = t["rank"]["f100"][0]
    ra, rb, rc = (int(own[f]["falls"]) for f in FEET)
    return Claim(
        tune.prefix + ".order_c_b_a",
        "B does better than A; C does best: fall rates C < B < A (read against each foot %s, "
        "on held-out terrains)." % tune.tuning,
        "held-out falls at each foot's own tuning, A, B, C: %s. Each foot's tuning against its default on "
        "its held-out batch: %s" % (
            _by_fraction(t, lambda r: ", ".join(_falls(r[0][f]) for f in FEET)), _held_out(t)),
        rc < rb < ra)


def _significant(t, key, paper, better, worse):
    """better falls significantly less than worse at the full budget (Holm over the three pairs)."""
    def fmt(r):
        b_only, w_only, p = _pair(r[2], better, worse)
        return "%s only %d, %s only %d, p_holm %s" % (better, b_only, worse, w_only, _p(p))
    b_only, w_only, p = _pair(t["rank"]["f100"][2], better, worse)
    return Claim(key, paper, "discordant pairs, each foot at its own tuning: " + _by_fraction(t, fmt),
                 b_only < w_only and p < t["alpha"])


def claims(d, tune=TUNES[0]):
    """The Claims of the tune folder d (a finished tune of tune's scenario with its ranking)."""
    t = load(d)
    return [
        _order(t, tune),
        _significant(t, tune.prefix + ".c_below_a", "C significantly below A (paired McNemar exact, Holm over the "
                     "three pairs of feet), each %s." % tune.tuning, "C", "A"),
        _significant(t, tune.prefix + ".c_below_b", "C does best (read as: C significantly below B too), each "
                     "%s." % tune.tuning, "C", "B"),
        _significant(t, tune.prefix + ".b_better_than_a", "B ... was an improvement [over A] (read as: B "
                     "significantly below A), each %s." % tune.tuning, "B", "A"),
    ]


def table_rows(root, cell, notes=None, caveats=None):
    """The markdown rows of the tuned feet for reproduce_table.markdown, for each of TUNES: from
    root/NAME when it holds a finished tune, else one row saying how to make it."""
    notes, caveats = notes or {}, caveats or {}
    lines = []
    for tune in TUNES:
        d = os.path.join(root, tune.name)
        if not finished(d):
            lines.append("| %s | the paper's foot findings, each foot %s | not measured: no finished tune in %s "
                         "(`scripts/reproduce --tuned`) | – | `%s` |" % (tune.title, tune.tuning, cell(d), command(tune)))
            continue
        for c in claims(d, tune):
            note = (caveats if c.holds else notes).get(tune.name + ":" + c.key, "")
            meas = c.measured + ((" — " + note) if note else "")
            lines.append("| %s `%s` | %s | %s | %s | `%s` |" % (
                tune.title, c.key, cell(c.paper), cell(meas), "yes" if c.holds else "**no**", command(tune)))
    return lines
