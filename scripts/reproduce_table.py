#!/usr/bin/env python3
"""Measure the paper's findings from hopbench scenario outputs and write docs/reproduction.md.

Usage: reproduce_table.py OUTROOT [--md FILE]
       reproduce_table.py --list        (the scenario names, one per line, in table order)
OUTROOT holds one run directory per scenario: hill-climb/, slippery/, feet/ (each written by
`hopbench run data/scenarios/NAME.toml --out OUTROOT/NAME`). Every figure in the table is computed
here from runs.csv, strides.csv, summary.csv, comparisons.csv and terrains/T*.csv; nothing is typed in.

The functions hill_climb(), slippery() and feet() return a list of Claim records; tests/paper_check.py
uses the same functions to assert the findings (or the measured deviation from them).
"""
import csv
import json
import math
import os
import sys
from dataclasses import dataclass, field

# crest detection: a vertex where the profile's slope drops by at least this much (deg)
CREST_DROP_DEG = 5.0
# touchdowns this far (m, horizontally) before or after a crest count as "at the crest"
CREST_WINDOW_M = 0.3
# slope bins for stride length (deg): |slope| below FLAT is flat, above SLOPE is on the hill
FLAT_DEG = 2.0
SLOPE_DEG = 8.0


@dataclass
class Claim:
    """One checked statement of a finding: the paper's words, what was measured, whether it holds."""
    key: str           # stable id used by the tests, e.g. "hill.no_anti_slip_falls_more"
    paper: str         # the paper's words (or the brief's reading of them)
    measured: str      # figures with intervals
    holds: bool        # the paper's statement holds in the measured data
    note: str = ""     # what we think the difference is, when it does not hold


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


def _read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(path):
    """Read the CSV files of one run directory; terrains as lists of (x0, y0, x1, y1)."""
    r = Run(path)
    r.runs = _read(os.path.join(path, "runs.csv"))
    r.strides = _read(os.path.join(path, "strides.csv"))
    r.summary = _read(os.path.join(path, "summary.csv"))
    r.comparisons = _read(os.path.join(path, "comparisons.csv"))
    for t in _read(os.path.join(path, "terrains.csv")):
        i = int(t["terrain"])
        segs = _read(os.path.join(path, "terrains", "T%04d.csv" % i))
        r.terrains[i] = [(float(s["x0"]), float(s["y0"]), float(s["x1"]), float(s["y1"])) for s in segs]
        r.crests[i] = crests(r.terrains[i])
    return r


def config_value(run, section, key):
    """[section] key of the run's config.toml (the batch writes the resolved config)."""
    import tomllib
    with open(os.path.join(run.path, "config.toml"), "rb") as f:
        return tomllib.load(f)[section][key]


def desired_speed(run):
    return float(config_value(run, "controller", "desired_speed"))


# statistics helpers ---------------------------------------------------------------------------

def wilson(k, n, z=1.959964):
    """Wilson 95 % score interval of k successes in n."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (0.0 if k == 0 else c - h, 1.0 if k == n else c + h)


def mean_ci(xs, z=1.959964):
    """Mean and normal 95 % interval (z · SE) of independent values; (nan, nan, nan) when < 2."""
    n = len(xs)
    if n < 2:
        return (float("nan"),) * 3
    m = sum(xs) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    h = z * sd / math.sqrt(n)
    return (m, m - h, m + h)


def diff_ci(xs, ys, z=1.959964):
    """Difference of means of two independent samples with a normal (Welch) 95 % interval."""
    if len(xs) < 2 or len(ys) < 2:
        return (float("nan"),) * 3
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    vx = sum((x - mx) ** 2 for x in xs) / (len(xs) - 1)
    vy = sum((y - my) ** 2 for y in ys) / (len(ys) - 1)
    h = z * math.sqrt(vx / len(xs) + vy / len(ys))
    return (mx - my, mx - my - h, mx - my + h)


def mcnemar_exact(b, c):
    """Two-sided exact McNemar p = min(1, 2·P(X ≤ min(b, c))), X ~ Bin(b + c, 1/2)."""
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    s = sum(math.comb(n, i) for i in range(k + 1))
    return min(1.0, 2.0 * s / 2.0 ** n)


def fmt_rate(k, n):
    lo, hi = wilson(k, n)
    return "%d/%d = %.2f [%.2f, %.2f]" % (k, n, k / n if n else float("nan"), lo, hi)


def fmt_mean(m):
    return "%.3f [%.3f, %.3f]" % m


# terrain geometry -----------------------------------------------------------------------------

def slope_deg_at(segs, x):
    """True slope (deg) of the segment under x."""
    for x0, y0, x1, y1 in segs:
        if x0 <= x < x1:
            return math.degrees(math.atan2(y1 - y0, x1 - x0))
    return 0.0


def crests(segs):
    """x of every vertex where the slope drops by CREST_DROP_DEG or more (ascent → less ascent/descent)."""
    out = []
    for a, b in zip(segs, segs[1:]):
        ga = math.degrees(math.atan2(a[3] - a[1], a[2] - a[0]))
        gb = math.degrees(math.atan2(b[3] - b[1], b[2] - b[0]))
        if ga > 1.0 and ga - gb >= CREST_DROP_DEG:
            out.append(a[2])
    return out


def crest_offset(run, stride):
    """Signed horizontal distance (m) of a stride's touchdown from the nearest crest of its terrain
    (< 0 before the crest, on the ascent); inf when the terrain has no crest."""
    x = float(stride["x_touchdown_m"])
    return min((x - c for c in run.crests[int(stride["terrain"])]), key=abs, default=float("inf"))


# summary rows ---------------------------------------------------------------------------------

def summary_row(run, foot, variant, cls="all"):
    for s in run.summary:
        if s["foot"] == foot and s["variant"] == variant and s["terrain_class"] == cls:
            return s
    raise KeyError("no summary row %s/%s/%s in %s" % (foot, variant, cls, run.path))


def comparison_row(run, a, b, cls="all"):
    """The comparisons.csv row of labels a and b (either order); returns (row, swapped)."""
    for s in run.comparisons:
        if s["terrain_class"] != cls:
            continue
        if s["a"] == a and s["b"] == b:
            return s, False
        if s["a"] == b and s["b"] == a:
            return s, True
    raise KeyError("no comparison %s vs %s in %s" % (a, b, run.path))


def falls_of(run, foot, variant):
    rows = [r for r in run.runs if r["foot"] == foot and r["variant"] == variant and r["outcome"] != "sim_error"]
    return sum(r["outcome"] in ("fell", "stalled") for r in rows), len(rows)


def fall_on_climb(run, r):
    """A fall whose site (fall_x_m) or the 1 m before it lies on an ascending segment (> SLOPE_DEG)."""
    if r["outcome"] not in ("fell", "stalled") or r["fall_x_m"] == "":
        return False
    segs = run.terrains[int(r["terrain"])]
    x = float(r["fall_x_m"])
    return any(slope_deg_at(segs, x - dx) > SLOPE_DEG for dx in (0.0, 0.5, 1.0))


def runs_of(run, foot, variant):
    return {int(r["terrain"]): r for r in run.runs
            if r["foot"] == foot and r["variant"] == variant and r["outcome"] != "sim_error"}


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


def strides_of(run, foot, variant):
    return [s for s in run.strides if s["foot"] == foot and s["variant"] == variant and s["length_m"] != ""]


def comparison_claim(run, key, paper, better, worse, cls="all"):
    """Claim 'better falls significantly less than worse' from comparisons.csv (paired McNemar, Holm)."""
    row, swapped = comparison_row(run, better, worse, cls)
    only_better = int(row["b_only_falls"] if swapped else row["a_only_falls"])
    only_worse = int(row["a_only_falls"] if swapped else row["b_only_falls"])
    holm = float(row["p_holm"])
    verdict_ok = row["verdict"] == ("b_better" if swapped else "a_better")
    measured = "%s only falls %d, %s only falls %d, both %s, neither %s of %s pairs; p_exact %s, p_holm %s, verdict %s" % (
        better, only_better, worse, only_worse, row["both_fall"], row["neither"], row["pairs"],
        row["p_exact"], row["p_holm"], row["verdict"])
    return Claim(key, paper, measured, verdict_ok and holm < 0.05)


# finding 1: hill climb ------------------------------------------------------------------------

def hill_climb(run, foot="C"):
    """Claims of finding 1 from the hill-climb scenario (variants anti_slip, no_anti_slip, anti_slip_3d)."""
    claims = []
    on, off, p3 = "anti_slip", "no_anti_slip", "anti_slip_3d"
    k_on, n_on = falls_of(run, foot, on)
    k_off, n_off = falls_of(run, foot, off)
    k_3d, n_3d = falls_of(run, foot, p3)

    # falls on the climb, paired by terrain
    r_on, r_off, r_3d = runs_of(run, foot, on), runs_of(run, foot, off), runs_of(run, foot, p3)
    common = sorted(set(r_on) & set(r_off))
    c_on = sum(fall_on_climb(run, r_on[t]) for t in common)
    c_off = sum(fall_on_climb(run, r_off[t]) for t in common)
    b = sum(fall_on_climb(run, r_off[t]) and not fall_on_climb(run, r_on[t]) for t in common)
    c = sum(fall_on_climb(run, r_on[t]) and not fall_on_climb(run, r_off[t]) for t in common)
    p = mcnemar_exact(b, c)
    slips_on = summary_row(run, foot, on)["slips_per_100_hops"]
    slips_off = summary_row(run, foot, off)["slips_per_100_hops"]
    claims.append(Claim(
        "hill.no_anti_slip_falls_on_climb",
        "Without the anti-slip constraint the hopper slips and falls on the climb; with it, it climbs.",
        "falls on a climb (> %g deg): %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f. "
        "All falls: %s %s, %s %s. Slips per 100 hops: %s %s, %s %s" % (
            SLOPE_DEG, off, fmt_rate(c_off, len(common)), on, fmt_rate(c_on, len(common)), b, c, p,
            off, fmt_rate(k_off, n_off), on, fmt_rate(k_on, n_on), off, slips_off, on, slips_on),
        c_off > c_on and p < 0.05))

    # all falls and slip distance, paired by terrain, wherever on the hills they happen
    fb = sum(r_off[t]["outcome"] in ("fell", "stalled") and r_on[t]["outcome"] not in ("fell", "stalled") for t in common)
    fc = sum(r_on[t]["outcome"] in ("fell", "stalled") and r_off[t]["outcome"] not in ("fell", "stalled") for t in common)
    pf = mcnemar_exact(fb, fc)
    # slip distance per metre travelled, per run (runs end at different places)
    def slip_per_m(r):
        d = float(r["distance_m"] or 0)
        return float(r["slip_distance_m"] or 0) / d if d > 1.0 else float("nan")
    sd = [slip_per_m(r_off[t]) - slip_per_m(r_on[t]) for t in common]
    sd = [x for x in sd if not math.isnan(x)]
    ms = mean_ci(sd)
    descent = sum(r_off[t]["outcome"] in ("fell", "stalled") and r_off[t]["fall_x_m"] != ""
                  and slope_deg_at(run.terrains[t], float(r_off[t]["fall_x_m"])) < -SLOPE_DEG for t in common)
    claims.append(Claim(
        "hill.no_anti_slip_slips_and_falls",
        "Without the anti-slip constraint the hopper slips and falls (anywhere on the hills).",
        "all falls: %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f; %s falls on a descent "
        "(< −%g deg): %d; slip distance per metre travelled, %s − %s: %s m/m over %d runs" % (
            off, fmt_rate(k_off, n_off), on, fmt_rate(k_on, n_on), fb, fc, pf, off, SLOPE_DEG, descent,
            off, on, "%.4f [%.4f, %.4f]" % ms, len(sd)),
        fb > fc and pf < 0.05 and not math.isnan(ms[1]) and ms[1] > 0.0))

    # stride length on the slope vs the flat, per run, with the anti-slip constraint
    diffs = []
    for t, r in sorted(r_on.items()):
        ss = [s for s in strides_of(run, foot, on) if int(s["terrain"]) == t]
        flat = [float(s["length_m"]) for s in ss if abs(float(s["slope_deg"])) < FLAT_DEG]
        hill = [float(s["length_m"]) for s in ss if float(s["slope_deg"]) > SLOPE_DEG]
        if len(flat) >= 3 and len(hill) >= 3:
            diffs.append(sum(hill) / len(hill) - sum(flat) / len(flat))
    up = [float(s["length_m"]) for s in strides_of(run, foot, on) if float(s["slope_deg"]) > SLOPE_DEG]
    fl = [float(s["length_m"]) for s in strides_of(run, foot, on) if abs(float(s["slope_deg"])) < FLAT_DEG]
    m = mean_ci(diffs)
    claims.append(Claim(
        "hill.shorter_strides_on_slope",
        "The shortened stride length on the hill is a consequence of the anti-slip constraint.",
        "%s: mean stride on ascents (> %g deg) %.3f m (%d strides), on the flat (< %g deg) %.3f m (%d strides); "
        "per-run difference ascent − flat %s m over %d runs" % (
            on, SLOPE_DEG, sum(up) / max(1, len(up)), len(up), FLAT_DEG, sum(fl) / max(1, len(fl)), len(fl),
            fmt_mean(m), len(diffs)),
        not math.isnan(m[2]) and m[2] < 0.0))

    # the constraint's own effect on ascent strides: per terrain, anti_slip minus no_anti_slip
    def ascent_mean(variant, t):
        xs = [float(s["length_m"]) for s in strides_of(run, foot, variant)
              if int(s["terrain"]) == t and float(s["slope_deg"]) > SLOPE_DEG]
        return sum(xs) / len(xs) if len(xs) >= 3 else float("nan")
    pd = [ascent_mean(on, t) - ascent_mean(off, t) for t in common]
    pd = [x for x in pd if not math.isnan(x)]
    mp = mean_ci(pd)
    tl_up = [int(s["torque_limited"]) for s in strides_of(run, foot, on) if float(s["slope_deg"]) > SLOPE_DEG]
    claims.append(Claim(
        "hill.constraint_shortens_slope_strides",
        "The shortened stride length on the hill is a consequence of the anti-slip constraint "
        "(read as: with the constraint, ascent strides are shorter than without it).",
        "mean ascent stride per terrain, %s − %s: %s m over %d terrains; the constraint clipped Tb in %s "
        "of the ascent stances" % (on, off, fmt_mean(mp), len(pd), fmt_rate(sum(tl_up), len(tl_up))),
        not math.isnan(mp[2]) and mp[2] < 0.0))

    # the 3D penalty: friction_share 0.707 costs climbable slope
    steep = {}
    for t in sorted(set(r_on) & set(r_3d)):
        steep[t] = max(slope_deg_at(run.terrains[t], (x0 + x1) / 2) for x0, _, x1, _ in run.terrains[t])
    lim = sorted(steep.values())[len(steep) // 2] if steep else 0.0
    hard = [t for t in steep if steep[t] >= lim]
    h_on = sum(r_on[t]["outcome"] in ("fell", "stalled") for t in hard)
    h_3d = sum(r_3d[t]["outcome"] in ("fell", "stalled") for t in hard)
    # paired on the hard terrains: b3 = only the 3D variant fell, c3 = only anti_slip fell
    b3 = sum(r_3d[t]["outcome"] in ("fell", "stalled") and r_on[t]["outcome"] not in ("fell", "stalled") for t in hard)
    c3 = sum(r_on[t]["outcome"] in ("fell", "stalled") and r_3d[t]["outcome"] not in ("fell", "stalled") for t in hard)
    d_on = [float(r_on[t]["distance_m"]) for t in hard]
    d_3d = [float(r_3d[t]["distance_m"]) for t in hard]
    dd = mean_ci([a - b for a, b in zip(d_3d, d_on)])
    claims.append(Claim(
        "hill.penalty_3d_costs_slope",
        "The 3D penalty (K × 0.707): some hills that should be climbable will not be.",
        "terrains with the steepest ascents (max grade ≥ %.1f deg, %d terrains): falls %s %s, %s %s; "
        "discordant %d vs %d, McNemar exact p = %.4f; distance %s − %s %s m. All terrains: %s %s, %s %s" % (
            lim, len(hard), p3, fmt_rate(h_3d, len(hard)), on, fmt_rate(h_on, len(hard)), b3, c3,
            mcnemar_exact(b3, c3), p3, on, fmt_mean(dd),
            p3, fmt_rate(k_3d, n_3d), on, fmt_rate(k_on, n_on)),
        mcnemar_exact(b3, c3) < 0.05 and b3 > c3 or (not math.isnan(dd[2]) and dd[2] < 0.0)))
    return claims


# finding 2: slippery --------------------------------------------------------------------------

def _strides_before_fall(run, foot, variant):
    n = []
    for t, r in sorted(runs_of(run, foot, variant).items()):
        if r["outcome"] in ("fell", "stalled"):
            n.append(int(r["hops"]))
    return n


def slippery(run, foot):
    """Claims of finding 2 from the slippery scenario (variants k008, k010)."""
    claims = []
    s8 = summary_row(run, foot, "k008")
    s10 = summary_row(run, foot, "k010")
    k8, n8 = falls_of(run, foot, "k008")
    k10, n10 = falls_of(run, foot, "k010")
    tl = float(s8["torque_limited_share"] or "nan")
    claims.append(Claim(
        "slippery.k008_no_fall",
        "With K = 0.08 slip was avoided ... but the hopper didn't fall down.",
        "foot %s, k008: falls %s; slips per 100 hops %s (touchdown skids included)" % (
            foot, fmt_rate(k8, n8), s8["slips_per_100_hops"]),
        wilson(k8, n8)[1] < 0.25))
    claims.append(Claim(
        "slippery.k008_torque_limited",
        "The balance servo was torque-limited on almost every hop; the arm even touched the ground twice.",
        "k008: torque-limited share %.4f of %s hops; arm touches per 100 hops %s" % (
            tl, s8["hops"], s8["arm_touches_per_100_hops"]),
        tl >= 0.9))
    rows = list(runs_of(run, foot, "k008").values())
    cvs = [float(r["stride_cv"]) for r in rows if r["stride_cv"] != ""]
    aper = [r for r in rows if r["stride_period"] != ""]
    n_aper = sum(int(r["stride_period"]) == 0 for r in aper)
    chaotic = [r for r in rows if r["chaotic"] != ""]
    n_ch = sum(int(r["chaotic"]) == 1 for r in chaotic)
    nstr = sorted(int(r["hops"]) for r in rows)
    claims.append(Claim(
        "slippery.k008_irregular_strides",
        "The stride length appears to have become chaotic (read as: irregular — aperiodic, high CV).",
        "k008: median stride CV %s (runs' CV mean %s); aperiodic (period 0) %s; chaotic flag %s; "
        "strides per run %d–%d%s" % (
            s8["median_stride_cv"], fmt_mean(mean_ci(cvs)), fmt_rate(n_aper, len(aper)),
            fmt_rate(n_ch, len(chaotic)) if chaotic else "undefined", nstr[0] if nstr else 0,
            nstr[-1] if nstr else 0, ""),
        len(aper) > 0 and n_aper == len(aper) and float(s8["median_stride_cv"] or 0) > 0.1))
    claims.append(Claim(
        "slippery.k008_chaotic",
        "The stride length appears to have become chaotic (read as: most runs flagged chaotic by the "
        "Lyapunov exponent against shuffled and linear surrogates).",
        "k008: chaotic flag %s; Lyapunov exponent %s per stride; sample entropy %s" % (
            fmt_rate(n_ch, len(chaotic)) if chaotic else "undefined",
            fmt_mean(mean_ci([float(r["stride_lyapunov"]) for r in rows if r["stride_lyapunov"] != ""])),
            fmt_mean(mean_ci([float(r["stride_sampen"]) for r in rows if r["stride_sampen"] != ""]))),
        bool(chaotic) and n_ch / len(chaotic) >= 0.5))
    nb = _strides_before_fall(run, foot, "k010")
    claims.append(Claim(
        "slippery.k010_falls_after_strides",
        "If the friction estimate is set to 0.10, the hopper does slip and fall. It takes a few strides.",
        "foot %s, k010: falls %s; hops before the fall %s; slips per 100 hops %s" % (
            foot, fmt_rate(k10, n10), ("median %d, range %d–%d" % (sorted(nb)[len(nb) // 2], min(nb), max(nb))) if nb else "none",
            s10["slips_per_100_hops"]),
        wilson(k10, n10)[0] > 0.5 and bool(nb) and sorted(nb)[len(nb) // 2] >= 3))
    return claims


# finding 3: feet ------------------------------------------------------------------------------

def feet(run, variant="base"):
    """Claims of finding 3 from the feet scenario (feet A, B, C)."""
    claims = []
    rates = {}
    for f in "ABC":
        rates[f] = falls_of(run, f, variant)
    ra, rb, rc = (rates[f][0] / rates[f][1] for f in "ABC")
    st = {f: strides_of(run, f, variant) for f in "ABC"}  # each foot's strides, read once
    # share of touchdowns that slipped, within CREST_WINDOW_M of a crest and elsewhere
    crest_slip = {}
    for f in "ABC":
        n = [[0, 0], [0, 0]]  # [near, away] x [touchdowns, slipped]
        for s in st[f]:
            k = 0 if abs(crest_offset(run, s)) <= CREST_WINDOW_M else 1
            n[k][0] += 1
            n[k][1] += s["slipped"] == "1"
        crest_slip[f] = n
    claims.append(Claim(
        "feet.order_c_b_a",
        "Foot A slips (premature stance activation); B does better; C does best: fall rates C < B < A.",
        "falls: A %s, B %s, C %s; mean distance (m): A %s, B %s, C %s; touchdowns that slipped within "
        "%.1f m of a crest / elsewhere: %s" % (
            tuple(fmt_rate(*rates[f]) for f in "ABC")
            + tuple(summary_row(run, f, variant)["mean_distance_m"] for f in "ABC")
            + (CREST_WINDOW_M, ", ".join("%s %d/%d / %d/%d" % (f, crest_slip[f][0][1], crest_slip[f][0][0],
                                                                 crest_slip[f][1][1], crest_slip[f][1][0])
                                         for f in "ABC"))),
        rc < rb < ra))
    claims.append(comparison_claim(
        run, "feet.c_below_a",
        "C significantly below A (paired McNemar exact, Holm).", "C/" + variant, "A/" + variant))
    claims.append(comparison_claim(
        run, "feet.b_better_than_a",
        "B, with a round, load-bearing heel and a passive, sprung ground angle probe, was an improvement [over A].",
        "B/" + variant, "A/" + variant))
    # progress: a foot that does not fall may still fail to climb. Mean speed over the run against the
    # commanded speed (not against A's distance: foot A overshoots the commanded speed on ascents)
    want = desired_speed(run)
    speed = {f: [float(r["distance_m"]) / float(r["sim_time_s"]) for r in runs_of(run, f, variant).values()
                 if r["distance_m"] != "" and float(r["sim_time_s"]) > 0] for f in "ABC"}
    ms = {f: mean_ci(speed[f]) for f in "ABC"}
    claims.append(Claim(
        "feet.b_progress_like_a",
        "(implied) B's improvement is in locomotion: B does not buy its low fall rate by stalling, it "
        "crosses the hills (read as: B's mean speed at least 90 % of the commanded speed).",
        "mean speed per run (m/s; commanded %.2f): A %s, B %s, C %s" % (
            (want,) + tuple(fmt_mean(ms[f]) for f in "ABC")),
        not math.isnan(ms["B"][1]) and ms["B"][1] >= 0.9 * want))
    # A's mechanism: a wrong ground angle early in stance
    err = {f: [abs(float(s["ground_angle_error_deg"])) for s in st[f]
               if s["ground_angle_error_deg"] != ""] for f in "ABC"}
    me = {f: mean_ci(err[f]) for f in "ABC"}
    claims.append(Claim(
        "feet.a_wrong_angle_early",
        "Foot A produced reaction forces before the foot had fully aligned with the ground, causing the "
        "stance servo to be activated ... with an incorrect ground angle estimate (read as: while A's "
        "block is still turning flat — the first eval.ground_angle_window_s of stance — A's "
        "|ground-angle error| is the largest of the three feet; the wrong angle is short-lived, so a "
        "window much longer than the block's alignment averages it away).",
        "mean |ground-angle error| over the first %.0f ms of stance (deg): A %s (%d), B %s (%d), C %s (%d)" % (
            (1000 * float(config_value(run, "eval", "ground_angle_window_s")),)
            + tuple(v for f in "ABC" for v in (fmt_mean(me[f]), len(err[f])))),
        not math.isnan(me["A"][1]) and me["A"][1] > me["B"][2] and me["A"][1] > me["C"][2]))
    # slips per 100 hops (A's failure mode), and the link to the wrong angle: A's touchdowns that
    # slipped against those that did not, by early-stance |ground-angle error|
    sl = {f: summary_row(run, f, variant)["slips_per_100_hops"] for f in "ABC"}
    by_slip = {k: [abs(float(s["ground_angle_error_deg"])) for s in st["A"]
                   if s["ground_angle_error_deg"] != "" and s["slipped"] == k] for k in "01"}
    d_slip = diff_ci(by_slip["1"], by_slip["0"])
    claims.append(Claim(
        "feet.a_slips_most",
        "Foot A ... causing the stance servo to be activated prematurely with an incorrect ground angle, "
        "resulting in slip (read as: A slips most, and A's touchdowns that slip are those with the "
        "larger early-stance |ground-angle error|).",
        "slips per 100 hops: A %s, B %s, C %s; A's early |ground-angle error| (deg) on touchdowns that "
        "slipped %s (%d), that did not %s (%d), difference %s (Welch)" % (
            sl["A"], sl["B"], sl["C"], fmt_mean(mean_ci(by_slip["1"])), len(by_slip["1"]),
            fmt_mean(mean_ci(by_slip["0"])), len(by_slip["0"]), fmt_mean(d_slip)),
        float(sl["A"]) > float(sl["B"]) and float(sl["A"]) > float(sl["C"])
        and not math.isnan(d_slip[1]) and d_slip[1] > 0.0))
    # foot B's ground-angle error at crests
    ce = {f: crest_errors(run, st[f]) for f in "ABC"}
    near, away, near_up = ce["B"]
    mn, ma = mean_ci(near), mean_ci(away)
    mu = mean_ci(near_up)
    dm = diff_ci(near, away)
    claims.append(Claim(
        "feet.b_error_at_crests",
        "B was subject to error at the top of hills, when the angle sensor reached over the crest and "
        "underestimated the ascending slope.",
        "foot B |ground-angle error| within %.1f m of a crest %s deg (%d touchdowns), elsewhere %s deg (%d); "
        "difference %s deg (Welch); signed error on the ascent just before a crest %s deg (%d)" % (
            CREST_WINDOW_M, fmt_mean(mn), len(near), fmt_mean(ma), len(away), fmt_mean(dm), fmt_mean(mu),
            len(near_up)),
        not math.isnan(dm[1]) and dm[1] > 0.0))
    # foot C's sole: the fix for B's crest error. On the ascent just before a crest B underestimates
    # the slope (signed error < 0); C's underestimate must be significantly smaller
    up_b, up_c = mean_ci(ce["B"][2]), mean_ci(ce["C"][2])
    d_cb = diff_ci(ce["C"][2], ce["B"][2])
    claims.append(Claim(
        "feet.c_fixes_crest_error",
        "Addressing that problem [B underestimating the ascending slope at crests] yielded foot C ... "
        "a 'sole' to sense tops of hills (read as: on the ascent just before a crest, C's signed "
        "ground-angle error is significantly closer to zero than B's).",
        "signed ground-angle error within %.1f m before a crest (deg): B %s (%d), C %s (%d), "
        "C − B %s (Welch); |error| within %.1f m of a crest: B %s, C %s, elsewhere: B %s, C %s" % (
            CREST_WINDOW_M, fmt_mean(up_b), len(ce["B"][2]), fmt_mean(up_c), len(ce["C"][2]),
            fmt_mean(d_cb), CREST_WINDOW_M, fmt_mean(mn), fmt_mean(mean_ci(ce["C"][0])), fmt_mean(ma),
            fmt_mean(mean_ci(ce["C"][1]))),
        not math.isnan(d_cb[1]) and up_b[0] < 0.0 and d_cb[1] > 0.0))
    return claims


# the table ------------------------------------------------------------------------------------

SCENARIOS = [
    ("1. Hill climb", "hill-climb", lambda r: hill_climb(r)),
    ("1a. Hill climb, default gains (control)", "hill-climb-default-gains", lambda r: hill_climb(r)),
    ("1b. Hill climb, wet clay", "hill-climb-wet", lambda r: hill_climb(r, "A")),
    ("2. Slippery", "slippery", lambda r: slippery(r, SLIPPERY_FOOT)),
    ("3. Feet", "feet", lambda r: feet(r)),
    # the same findings on a leg with a bumper, which never lands on its hard stop (docs/controller.md)
    ("1c. Hill climb, leg with bumper", "hill-climb-bumper", lambda r: hill_climb(r)),
    ("2a. Slippery, leg with bumper", "slippery-bumper", lambda r: slippery(r, SLIPPERY_FOOT)),
    ("3a. Feet, leg with bumper, 20–28° hills", "feet-bumper", lambda r: feet(r)),
]
# the foot of the slippery scenario (the one the scenario runs)
SLIPPERY_FOOT = "A"


def all_claims(root):
    out = []
    for title, name, fn in SCENARIOS:
        out.append((title, name, fn(load(os.path.join(root, name)))))
    return out


def _cell(s):
    return s.replace("|", "\\|").replace("\n", " ")


def markdown(root, notes=None):
    notes = notes or {}
    lines = [
        "# Reproduction of Nagle (1995), anti-slip control",
        "",
        "Generated by `scripts/reproduce` (`scripts/reproduce_table.py`) from the scenario outputs; do not edit by hand.",
        "Intervals are 95 %: Wilson for rates, mean ± 1.96·SE for means; paired comparisons are McNemar exact",
        "(Holm-adjusted in comparisons.csv). Built from hopbench commit(s) %s (manifest.json). Reproduce one scenario with",
        "`build/hopbench run data/scenarios/NAME.toml --out OUT/NAME`, all of them and this page with `scripts/reproduce`.",
        "",
        "| finding | the paper | measured | reproduced | command |",
        "|---|---|---|---|---|",
    ]
    commits = []
    for _, name, _ in SCENARIOS:
        try:
            with open(os.path.join(root, name, "manifest.json")) as f:
                c = json.load(f).get("git_commit", "?")
        except OSError:
            c = "?"
        if c not in commits:
            commits.append(c)
    lines[4] = lines[4] % ", ".join("`%s`" % c for c in commits)
    for title, name, claims in all_claims(root):
        for c in claims:
            verdict = "yes" if c.holds else "**no**"
            note = notes.get(name + ":" + c.key, notes.get(c.key, ""))
            meas = c.measured + ((" — " + note) if (note and not c.holds) else "")
            lines.append("| %s `%s` | %s | %s | %s | `hopbench run data/scenarios/%s.toml --out OUT/%s` |" % (
                title, c.key, _cell(c.paper), _cell(meas), verdict, name, name))
    lines.append("")
    return "\n".join(lines)


# what we think the difference is, for claims that do not hold (shown only when they do not)
NOTES = {
    # hill-climb (stiff stance servo, dry clay)
    "hill-climb:hill.shorter_strides_on_slope":
        "not reproduced: with the constraint, ascent strides are as long as flat ones (the per-run "
        "difference is within a few cm of 0); in this model the stride is set by the flight law's foot "
        "placement from the speed, and the clipped stance torque changes the arm's pitch, not the speed",
    "hill-climb:hill.constraint_shortens_slope_strides":
        "reversed: ascent strides are longer with the constraint than without it — without it the foot "
        "slides back during the stance, and the run soon falls",
    "hill-climb:hill.penalty_3d_costs_slope":
        "not reproduced on dry clay: with K × 0.707 = 0.64 the 3D variant falls where anti_slip falls; "
        "the climbs that fail need more than 0.9 or fail for another reason (tilt on 20+ deg). It does "
        "reproduce on wet clay (1b)",
    # hill-climb-default-gains (the control)
    "hill-climb-default-gains:hill.no_anti_slip_falls_on_climb":
        "with the default (soft) stance servo the stance torques mostly stay inside the clay's friction "
        "cone, so the constraint changes few runs (see the discordant pairs; not significant). The "
        "slips counted are mostly the touchdown skids of the 1 kg·m² leg (docs/controller.md)",
    "hill-climb-default-gains:hill.no_anti_slip_slips_and_falls":
        "as above: with the soft servo the constraint changes few runs",
    "hill-climb-default-gains:hill.shorter_strides_on_slope":
        "ascent strides are longer than flat ones with the soft servo",
    "hill-climb-default-gains:hill.constraint_shortens_slope_strides":
        "the constraint, active in a third of the ascent stances, does not change the stride",
    "hill-climb-default-gains:hill.penalty_3d_costs_slope":
        "the 3D variant falls where anti_slip falls",
    # hill-climb-wet
    "hill-climb-wet:hill.no_anti_slip_falls_on_climb":
        "on wet clay the constraint does prevent falls (next row), but they happen on the descents: without "
        "it the foot slides on landing on the downslope (slip distance 1.3-2.2 m before the falls) and the "
        "leg collapses; on the ascents the falls are the 3D variant's",
    "hill-climb-wet:hill.shorter_strides_on_slope":
        "not reproduced: on the wet clay the constraint is active in about half of the ascent stances, yet "
        "ascent strides are longer than flat ones for every variant (also without the constraint): in this "
        "model the stride on a ramp is set by the flight law's placement, not by the stance torque",
    "hill-climb-wet:hill.constraint_shortens_slope_strides":
        "not reproduced: the ascent strides are the same with and without the constraint",
    # slippery
    "slippery:slippery.k008_chaotic":
        "not reproduced: every k008 run is aperiodic with a high CV, but against shuffled and AR(2) "
        "surrogates only a minority of the series is flagged chaotic (with 600 s runs it was 17/20 in "
        "Dec 2026; shorter runs give the test less power: 6/20 at 120 s)",
    # feet
    "feet:feet.order_c_b_a":
        "not reproduced: B < C < A. B falls on none of 300 terrains although its probe misjudges "
        "slopes at crests as the paper says (feet.b_error_at_crests: about 12 deg under the ascent), and "
        "slips there far more often than elsewhere (the crest / elsewhere shares above), but on clay "
        "(K = 0.9, a 42 deg friction cone) none of them became a fall. C's few falls are all on "
        "descents, where the rope stops the toe before it reaches the ground and C's estimate reads the "
        "slope too level; A's are tilts and collapses on the ascents, after A has sped up",
    "feet:feet.c_below_a":
        "fewer C falls than A, but not significantly so (see the verdict)",
    "feet:feet.b_progress_like_a":
        "not reproduced: B's low fall rate is from not climbing",
    "feet:feet.a_wrong_angle_early":
        "not reproduced: A's |error| is not the largest over this window. A's block turns flat in about "
        "10 ms (feet.toml [eval]); a window much longer than that averages the wrong angle away",
    "feet:feet.a_slips_most":
        "not reproduced: see the slips per 100 hops",
    # the same scenarios on the leg with a bumper
    "hill-climb-bumper:hill.constraint_shortens_slope_strides":
        "not reproduced: with the bumper leg the ascent strides are the same with and without the "
        "constraint",
    "hill-climb-bumper:hill.penalty_3d_costs_slope":
        "not reproduced on dry clay, as with the rigid stop: with K × 0.707 = 0.64 the 3D variant falls "
        "no more often than anti_slip on the steepest terrains",
    "feet-bumper:feet.order_c_b_a":
        "not reproduced: B < C < A, as with the rigid stop. B falls least; C's falls come on ascents "
        "and descents, A's nearly all on ascents",
    "feet-bumper:feet.c_below_a":
        "C does not fall significantly less often than A on these 20–28° hills (see the verdict)",
    "feet-bumper:feet.b_progress_like_a":
        "not reproduced: on these 20–28° hills B keeps from falling by slowing down (mean speed above; "
        "with the probe's stop at 0.8 rad it was 0.77 m/s, at 1.0 it is just above 0.9)",
    "feet-bumper:feet.a_wrong_angle_early":
        "not reproduced: A's |error| is not the largest over this window (see feet.toml [eval])",
}


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    if argv[1] == "--list":
        print("\n".join(name for _, name, _ in SCENARIOS))
        return 0
    root = argv[1]
    md = markdown(root, NOTES)
    if len(argv) >= 4 and argv[2] == "--md":
        with open(argv[3], "w") as f:
            f.write(md)
    else:
        sys.stdout.write(md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
