"""The paper's three findings as claims over a scenario's outputs (scripts/reproduce_table.py): one
function per claim, each returning a Claim with the figures it was decided on."""
import math
from dataclasses import dataclass

from repro_data import *  # noqa: F401,F403 (the readers and statistics the claims use)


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
        "falls on a climb (> %g deg): %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f "
        "(one test on this subset, at eval.alpha, not adjusted). "
        "All falls: %s %s, %s %s. Slips per 100 hops: %s %s, %s %s" % (
            SLOPE_DEG, OFF, fmt_share(c_off, len(h.common)), ON, fmt_share(c_on, len(h.common)), b, c, p,
            OFF, fmt_falls(s_off), ON, fmt_falls(s_on), OFF, s_off["slips_per_100_hops"],
            ON, s_on["slips_per_100_hops"]),
        c_off > c_on and p < alpha(h.run))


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
        "all falls: %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f, Holm-adjusted %.4f; "
        "%s falls on a descent "
        "(< −%g deg): %d; slip distance per metre travelled, %s − %s: %s m/m over %d runs" % (
            OFF, fmt_falls(h.summary(OFF)), ON, fmt_falls(h.summary(ON)), pf.x_only, pf.y_only, pf.p_exact,
            pf.p_holm, OFF, SLOPE_DEG, descent, OFF, ON, "%.4f [%.4f, %.4f]" % ms, len(sd)),
        pf.x_only > pf.y_only and pf.p_holm < alpha(h.run) and not math.isnan(ms[1]) and ms[1] > 0.0)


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
        "discordant %d vs %d, McNemar exact p = %.4f (one test on this subset, at eval.alpha, not adjusted); "
        "distance %s − %s %s m. All terrains: %s %s, %s %s" % (
            lim, len(hard), P3, fmt_share(h_3d, len(hard)), ON, fmt_share(h_on, len(hard)), b3, c3,
            p, P3, ON, fmt_mean(dd), P3, fmt_falls(h.summary(P3)), ON, fmt_falls(h.summary(ON))),
        p < alpha(h.run) and b3 > c3 or (not math.isnan(dd[2]) and dd[2] < 0.0))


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
