"""The paper's three findings as claims over a scenario's outputs (scripts/reproduce_table.py): one
function per claim, each returning a Claim with the figures it was decided on. Every figure is read
from the tool's files (summary.csv, comparisons.csv, subsets.csv); a claim only compares them."""
import math
from dataclasses import dataclass

from repro_data import *  # noqa: F401,F403 (the readers and formatters the claims use)


# finding 1: hill climb ------------------------------------------------------------------------

ON, OFF, P3 = "anti_slip", "no_anti_slip", "anti_slip_3d"


@dataclass
class Hill:
    """One foot of the hill-climb scenario."""
    run: Run
    foot: str

    def summary(self, variant):
        """The summary.csv row (all terrains) of this foot and variant."""
        return summary_row(self.run, self.foot, variant)

    def stat(self, variant, measure, subset, statistic, other=None):
        """The subsets.csv figure of this foot's variant (or of the pair variant, other, seen from variant)."""
        return stat(self.run, label(self.foot, variant), measure, subset, statistic,
                    label(self.foot, other) if other else None)


def hill_climb(run, foot="C"):
    """Claims of finding 1 from the hill-climb scenario (variants anti_slip, no_anti_slip, anti_slip_3d)."""
    h = Hill(run, foot)
    return [_falls_on_climb(h), _slips_and_falls(h), _shorter_strides_on_slope(h),
            _constraint_shortens_slope_strides(h), _penalty_3d_costs_slope(h)]


def _falls_on_climb(h):
    """Falls on a climb, paired by terrain (subsets.csv fall/climb/mcnemar: the site of a fall is in no summary)."""
    climb = h.stat(OFF, "fall", "climb", "mcnemar", ON)
    s_on, s_off = h.summary(ON), h.summary(OFF)
    return Claim(
        "hill.no_anti_slip_falls_on_climb",
        "Without the anti-slip constraint the hopper slips and falls on the climb; with it, it climbs.",
        "falls on a climb (> %g deg): %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f "
        "(one test on this subset, at eval.alpha, not adjusted). "
        "All falls: %s %s, %s %s. Slips per 100 hops: %s %s, %s %s" % (
            rule(h.run, "slope_deg"), OFF, fmt_share(climb), ON, fmt_b_share(climb), climb.x_only, climb.y_only,
            climb.p_exact, OFF, fmt_falls(s_off), ON, fmt_falls(s_on), OFF, s_off["slips_per_100_hops"],
            ON, s_on["slips_per_100_hops"]),
        climb.k > climb.b_k and climb.p_exact < alpha(h.run))


def _slips_and_falls(h):
    """All falls paired by terrain (comparisons.csv) and the slip distance per metre, wherever on the hills."""
    pf = paired_falls(h.run, label(h.foot, OFF), label(h.foot, ON))
    ms = h.stat(OFF, "slip_per_m", "all", "paired_mean", ON)
    descent = h.stat(OFF, "fall", "descent", "share").k
    return Claim(
        "hill.no_anti_slip_slips_and_falls",
        "Without the anti-slip constraint the hopper slips and falls (anywhere on the hills).",
        "all falls: %s %s, %s %s; discordant %d vs %d, McNemar exact p = %.4f, Holm-adjusted %.4f; "
        "%s falls on a descent "
        "(< −%g deg): %d; slip distance per metre travelled, %s − %s: %s m/m over %d runs" % (
            OFF, fmt_falls(h.summary(OFF)), ON, fmt_falls(h.summary(ON)), pf.x_only, pf.y_only, pf.p_exact,
            pf.p_holm, OFF, rule(h.run, "slope_deg"), descent, OFF, ON, "%.4f [%.4f, %.4f]" % ms.triple(), ms.n),
        pf.x_only > pf.y_only and pf.p_holm < alpha(h.run) and not math.isnan(ms.low) and ms.low > 0.0)


def _shorter_strides_on_slope(h):
    """Stride length on the ascents against the flat, per run, with the anti-slip constraint."""
    up, fl = h.stat(ON, "stride_length_m", "ascent", "mean"), h.stat(ON, "stride_length_m", "flat", "mean")
    m = h.stat(ON, "ascent_minus_flat_m", "per_run", "mean")
    return Claim(
        "hill.shorter_strides_on_slope",
        "The shortened stride length on the hill is a consequence of the anti-slip constraint.",
        "%s: mean stride on ascents (> %g deg) %.3f m (%d strides), on the flat (< %g deg) %.3f m (%d strides); "
        "per-run difference ascent − flat %s m over %d runs" % (
            ON, rule(h.run, "slope_deg"), value_or(up, 0.0), up.n, rule(h.run, "flat_deg"), value_or(fl, 0.0), fl.n,
            fmt_mean(m), m.n),
        not math.isnan(m.high) and m.high < 0.0)


# The constraint "causes" the shortening only if it accounts for a material part of it: at least this
# share of the ascent-against-flat shortening (hill.shorter_strides_on_slope) in the same scenario. A
# significant 1 mm on a 150 mm shortening is not the shortening's cause.
CONSEQUENCE_SHARE = 0.1


def _constraint_shortens_slope_strides(h):
    """The constraint's own effect on ascent strides, targeted: the same ascents with and without it,
    only those that neither run falls on (both cross them), paired per ascent and averaged per terrain
    (subsets.csv stride_length_m/crossed_ascents). Holds if the strides are significantly shorter with
    it, by at least CONSEQUENCE_SHARE of the ascent's shortening against the flat."""
    mp = h.stat(ON, "stride_length_m", "crossed_ascents", "paired_mean", OFF)
    shortening = h.stat(ON, "ascent_minus_flat_m", "per_run", "mean").value
    share = mp.value / shortening if shortening < 0 and not math.isnan(mp.value) else float("nan")
    share_txt = ("%.0f %% of the ascent's shortening against the flat (%.3f m)" % (100 * share, shortening)
                 if not math.isnan(share) else "the ascent strides are not shorter than the flat's")
    tl_up = h.stat(ON, "torque_limited", "ascent", "share")
    # how long each clip lasts (events.csv torque_limit), on the ascents
    med, p90 = h.stat(ON, "torque_clip_ms", "ascent", "median"), h.stat(ON, "torque_clip_ms", "ascent", "p90")
    clip_txt = ("median %.0f ms, 90th percentile %.0f ms (%d clips)" % (med.value, p90.value, med.n)
                if med.n else "none")
    return Claim(
        "hill.constraint_shortens_slope_strides",
        "The shortened stride length on the hill is a consequence of the anti-slip constraint "
        "(read as: on the same ascents, crossed by both runs, the strides are significantly shorter with "
        "the constraint than without it, by at least %.0f %% of the ascent's shortening against the flat)."
        % (100 * CONSEQUENCE_SHARE),
        "mean ascent stride, %s − %s, paired per ascent that neither run falls on (%d ascents), averaged "
        "per terrain: %s m over %d terrains, %s; the constraint clipped Tb in %s of the ascent stances, "
        "each clip lasting %s" % (
            ON, OFF, mp.k, fmt_mean(mp), mp.n, share_txt, fmt_share(tl_up), clip_txt),
        not math.isnan(mp.high) and mp.high < 0.0 and not math.isnan(share) and share >= CONSEQUENCE_SHARE)


def _penalty_3d_costs_slope(h):
    """The 3D penalty (friction_share 0.707) on the half of the terrains with the steepest ascents
    (subsets.csv steep_half of the pair)."""
    lim = h.stat(P3, "max_ascent_deg", "steep_half", "median", ON)
    falls = h.stat(P3, "fall", "steep_half", "mcnemar", ON)
    dd = h.stat(P3, "distance_m", "steep_half", "paired_mean", ON)
    return Claim(
        "hill.penalty_3d_costs_slope",
        "The 3D penalty (K × 0.707): some hills that should be climbable will not be.",
        "terrains with the steepest ascents (max grade ≥ %.1f deg, %d terrains): falls %s %s, %s %s; "
        "discordant %d vs %d, McNemar exact p = %.4f (one test on this subset, at eval.alpha, not adjusted); "
        "distance %s − %s %s m. All terrains: %s %s, %s %s" % (
            value_or(lim, 0.0), lim.n, P3, fmt_share(falls), ON, fmt_b_share(falls), falls.x_only, falls.y_only,
            falls.p_exact, P3, ON, fmt_mean(dd), P3, fmt_falls(h.summary(P3)), ON, fmt_falls(h.summary(ON))),
        falls.p_exact < alpha(h.run) and falls.x_only > falls.y_only or (not math.isnan(dd.high) and dd.high < 0.0))


# finding 2: slippery --------------------------------------------------------------------------

def slippery(run, foot):
    """Claims of finding 2 from the slippery scenario (variants k008, k010)."""
    s8, s10 = summary_row(run, foot, "k008"), summary_row(run, foot, "k010")
    k8 = Sub(run, label(foot, "k008"))
    return [_k008_no_fall(foot, s8), _k008_stays_up(foot, s8, k8), _k008_torque_limited(s8),
            _k008_irregular_strides(s8, k8), _k008_chaotic(s8, k8),
            _k010_falls_after_strides(Sub(run, label(foot, "k010")), foot, s10)]


@dataclass
class Sub:
    """The subsets.csv figures of one label."""
    run: Run
    label: str

    def __call__(self, measure, subset, statistic):
        return stat(self.run, self.label, measure, subset, statistic)


# stance slips per 100 hops read as "near zero" (slip avoided); the touchdown skids are counted apart
STANCE_SLIPS_NEAR_ZERO = 1.0


def _stays_up(row):
    """A summary.csv row's runs do not fall: the upper end of the fall rate's interval below 0.25."""
    return number(row["fall_ci_high"]) < 0.25


def _k008_no_fall(foot, s8):
    """k008 does not fall (_stays_up) and its stance slips are near zero (summary.csv)."""
    return Claim(
        "slippery.k008_no_fall",
        "With K = 0.08 slip was avoided ... but the hopper didn't fall down.",
        "foot %s, k008: falls %s; stance slips per 100 hops %s (touchdown skids apart: %s)" % (
            foot, fmt_falls(s8), s8["slips_per_100_hops"], s8.get("skids_per_100_hops", "?")),
        _stays_up(s8) and number(s8["slips_per_100_hops"]) < STANCE_SLIPS_NEAR_ZERO)


def _k008_stays_up(foot, s8, sub):
    """The falls half of k008_no_fall alone (_stays_up), whatever the stance slips (summary.csv)."""
    return Claim(
        "slippery.k008_stays_up",
        "With K = 0.08 ... the hopper didn't fall down (read as: the falls alone, whatever the slips).",
        "foot %s, k008: falls %s; hops before the fall %s; hops in all %s" % (
            foot, fmt_falls(s8), _hops_before_fall(sub), s8["hops"]),
        _stays_up(s8))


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


def _chaotic_flags(sub):
    """The runs flagged chaotic among those where the flag is defined, or "undefined"."""
    ch = sub("chaotic", "defined", "share")
    return fmt_share(ch) if ch.n else "undefined"


def _periods(sub):
    """"P/N periodic (periods a–b)" of the runs.csv stride_period cells: the runs whose stride series
    repeats in its second half."""
    per = sub("periodic", "defined", "share")
    lo, hi = sub("stride_period", "periodic", "min"), sub("stride_period", "periodic", "max")
    return "%s%s" % (fmt_share(per), " (periods %d–%d)" % (lo.value, hi.value) if lo.n else "")


def _k008_irregular_strides(s8, sub):
    """Every k008 run aperiodic (runs.csv stride_period 0: no period up to a quarter of the strides in the
    second half) and the median stride CV (summary.csv) above 0.1."""
    aper = sub("aperiodic", "defined", "share")
    lo, hi = sub("hops", "all", "min"), sub("hops", "all", "max")
    return Claim(
        "slippery.k008_irregular_strides",
        "The stride length appears to have become chaotic (read as: irregular — aperiodic, high CV).",
        "k008: median stride CV %s (runs' CV mean %s); aperiodic (period 0) %s; periodic in the second half %s; "
        "chaotic flag %s; strides per run %d–%d" % (
            s8["median_stride_cv"], fmt_mean(sub("stride_cv", "all", "mean")), fmt_share(aper),
            _periods(sub), _chaotic_flags(sub), value_or(lo, 0), value_or(hi, 0)),
        aper.n > 0 and aper.k == aper.n and float(s8["median_stride_cv"] or 0) > 0.1)


# measured on linear Gaussian nulls: `hopbench_chaos_null 100 --strides 100,130` and `hopbench_chaos_null 40
# --strides 400,800` (docs/evaluation.md, "The chaos test"), Dec 23. A property of the test, not of these
# runs: the test's rate on surrogates of the k008 series themselves (`hopbench_chaos_null 0 OUT/slippery k008`)
# needs series of 50 strides or more, which the k008 runs no longer have since the layer's cone margin
CHAOS_FALSE_ALARMS = "0–2.5 % on linear Gaussian nulls of 100–800 strides (hopbench_chaos_null)"


def _k008_chaotic(s8, sub):
    """Most k008 runs flagged chaotic (summary.csv's chaotic_share) by the chaos test."""
    return Claim(
        "slippery.k008_chaotic",
        "The stride length appears to have become chaotic (read as: most runs flagged chaotic by the chaos "
        "test: no period, and the Lyapunov exponent and the prediction error beyond all but one of 39 "
        "Gaussian-copula surrogates).",
        "k008: chaotic flag %s; periodic in the second half %s; Lyapunov exponent %s per stride; sample "
        "entropy %s. The test's false-alarm rate: %s" % (
            _chaotic_flags(sub), _periods(sub), fmt_mean(sub("stride_lyapunov", "all", "mean")),
            fmt_mean(sub("stride_sampen", "all", "mean")), CHAOS_FALSE_ALARMS),
        number(s8["chaotic_share"]) >= 0.5)


def _hops_before_fall(sub, with_range=True):
    """"median M, range a–b" of the hops of the runs that fell (subsets.csv hops/fell), or "none"."""
    med = sub("hops", "fell", "median")
    if not med.n:
        return "none"
    if not with_range:
        return "median %d" % med.value
    return "median %d, range %d–%d" % (med.value, sub("hops", "fell", "min").value, sub("hops", "fell", "max").value)


def _k010_falls_after_strides(sub, foot, s10):
    """k010's stances slip (stance slips not near zero), and it falls (summary.csv), after a median of 3
    or more hops (subsets.csv, the runs that fell)."""
    med = sub("hops", "fell", "median")
    return Claim(
        "slippery.k010_falls_after_strides",
        "If the friction estimate is set to 0.10, the hopper does slip and fall. It takes a few strides.",
        "foot %s, k010: falls %s; hops before the fall %s; stance slips per 100 hops %s (touchdown skids "
        "apart: %s)" % (
            foot, fmt_falls(s10), _hops_before_fall(sub),
            s10["slips_per_100_hops"], s10.get("skids_per_100_hops", "?")),
        number(s10["slips_per_100_hops"]) >= STANCE_SLIPS_NEAR_ZERO and number(s10["fall_ci_low"]) > 0.5
        and med.n > 0 and med.value >= 3)


# finding 2, the K sweep: slippery-k-sweep -----------------------------------------------------

def slippery_sweep(run, foot):
    """The K at which the hopper on the slippery surface begins to fall (variants kNNN: K = 0.NNN)."""
    ks = sorted({r["variant"] for r in run.runs if r["foot"] == foot}, key=_sweep_k)
    cells, rows = [], {}
    for v in ks:
        row = summary_row(run, foot, v)
        rows[v] = row
        sub = Sub(run, label(foot, v))
        use = sub("max_friction_use", "all", "median")
        cells.append("K %.3g: falls %s, hops before the fall %s, stance slips %s and touchdown skids %s per "
                     "100 hops, median peak |Ft|/Fn %.3f" % (
                         _sweep_k(v), fmt_falls(row), _hops_before_fall(sub, False),
                         row["slips_per_100_hops"], row.get("skids_per_100_hops", "?"),
                         use.value if use.n else float("nan")))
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
    sub = {f: Sub(run, label(f, variant)) for f in "ABC"}
    return [
        _order_c_b_a(run, variant, sub),
        comparison_claim(
            run, "feet.c_below_a",
            "C significantly below A (paired McNemar exact, Holm).", label("C", variant), label("A", variant)),
        comparison_claim(
            run, "feet.b_better_than_a",
            "B, with a round, load-bearing heel and a passive, sprung ground angle probe, was an improvement [over A].",
            label("B", variant), label("A", variant)),
        _b_progress_like_a(run, sub),
        _a_wrong_angle_early(run, sub),
        _a_slips_most(run, variant, sub),
        _b_error_at_crests(run, sub["B"]),
        _c_fixes_crest_error(run, variant, sub),
    ]


def _order_c_b_a(run, variant, sub):
    """Fall rates (summary.csv) in the order C < B < A."""
    rows = {f: summary_row(run, f, variant) for f in "ABC"}
    ra, rb, rc = (number(rows[f]["fall_rate"]) for f in "ABC")
    # touchdowns that slipped, within crest_window_m of a crest and elsewhere (subsets.csv)
    cs = {f: (sub[f]("slipped", "near_crest", "share"), sub[f]("slipped", "away_crest", "share")) for f in "ABC"}
    return Claim(
        "feet.order_c_b_a",
        "Foot A slips (premature stance activation); B does better; C does best: fall rates C < B < A.",
        "falls: A %s, B %s, C %s; mean distance (m): A %s, B %s, C %s; touchdowns that slipped within "
        "%.1f m of a crest / elsewhere: %s" % (
            tuple(fmt_falls(rows[f]) for f in "ABC")
            + tuple(rows[f]["mean_distance_m"] for f in "ABC")
            + (rule(run, "crest_window_m"),
               ", ".join("%s %d/%d / %d/%d" % (f, cs[f][0].k, cs[f][0].n, cs[f][1].k, cs[f][1].n) for f in "ABC"))),
        rc < rb < ra)


def _b_progress_like_a(run, sub):
    """Progress: a foot that does not fall may still fail to climb. Mean speed over the run against the
    commanded speed (not against A's distance: foot A overshoots the commanded speed on ascents)."""
    want = desired_speed(run)
    ms = {f: sub[f]("speed_m_s", "all", "mean") for f in "ABC"}
    return Claim(
        "feet.b_progress_like_a",
        "(implied) B's improvement is in locomotion: B does not buy its low fall rate by stalling, it "
        "crosses the hills (read as: B's mean speed at least 90 % of the commanded speed).",
        "mean speed per run (m/s; commanded %.2f): A %s, B %s, C %s" % (
            (want,) + tuple(fmt_mean(ms[f]) for f in "ABC")),
        not math.isnan(ms["B"].low) and ms["B"].low >= 0.9 * want)


def _a_wrong_angle_early(run, sub):
    """A's mechanism: a wrong ground angle early in stance."""
    me = {f: sub[f]("ground_angle_error_abs_deg", "all", "mean") for f in "ABC"}
    return Claim(
        "feet.a_wrong_angle_early",
        "Foot A produced reaction forces before the foot had fully aligned with the ground, causing the "
        "stance servo to be activated ... with an incorrect ground angle estimate (read as: while A's "
        "block is still turning flat — the first eval.ground_angle_window_s of stance — A's "
        "|ground-angle error| is the largest of the three feet; the wrong angle is short-lived, so a "
        "window much longer than the block's alignment averages it away).",
        "mean |ground-angle error| over the first %.0f ms of stance (deg): A %s (%d), B %s (%d), C %s (%d)" % (
            (1000 * float(config_value(run, "eval", "ground_angle_window_s")),)
            + tuple(v for f in "ABC" for v in (fmt_mean(me[f]), me[f].n))),
        not math.isnan(me["A"].low) and me["A"].low > me["B"].high and me["A"].low > me["C"].high)


def _a_slips_most(run, variant, sub):
    """Slips per 100 hops (A's failure mode), and the link to the wrong angle: A's touchdowns that
    slipped against those that did not, by early-stance |ground-angle error|."""
    sl = {f: summary_row(run, f, variant)["slips_per_100_hops"] for f in "ABC"}
    a = sub["A"]
    err = "ground_angle_error_abs_deg"
    slipped, not_slipped = a(err, "slipped", "mean"), a(err, "not_slipped", "mean")
    d_slip = a(err, "slipped-not_slipped", "welch")
    return Claim(
        "feet.a_slips_most",
        "Foot A ... causing the stance servo to be activated prematurely with an incorrect ground angle, "
        "resulting in slip (read as: A slips most, and A's touchdowns that slip are those with the "
        "larger early-stance |ground-angle error|).",
        "slips per 100 hops: A %s, B %s, C %s; A's early |ground-angle error| (deg) on touchdowns that "
        "slipped %s (%d), that did not %s (%d), difference %s (Welch)" % (
            sl["A"], sl["B"], sl["C"], fmt_mean(slipped), slipped.n, fmt_mean(not_slipped), not_slipped.n,
            fmt_mean(d_slip)),
        float(sl["A"]) > float(sl["B"]) and float(sl["A"]) > float(sl["C"])
        and not math.isnan(d_slip.low) and d_slip.low > 0.0)


def _b_error_at_crests(run, b):
    """Foot B's ground-angle error at crests against elsewhere."""
    err = "ground_angle_error_abs_deg"
    near, away, dm = b(err, "near_crest", "mean"), b(err, "away_crest", "mean"), b(err, "near_crest-away_crest", "welch")
    near_up = b("ground_angle_error_deg", "before_crest", "mean")
    return Claim(
        "feet.b_error_at_crests",
        "B was subject to error at the top of hills, when the angle sensor reached over the crest and "
        "underestimated the ascending slope.",
        "foot B |ground-angle error| within %.1f m of a crest %s deg (%d touchdowns), elsewhere %s deg (%d); "
        "difference %s deg (Welch); signed error on the ascent just before a crest %s deg (%d)" % (
            rule(run, "crest_window_m"), fmt_mean(near), near.n, fmt_mean(away), away.n, fmt_mean(dm),
            fmt_mean(near_up), near_up.n),
        not math.isnan(dm.low) and dm.low > 0.0)


def _c_fixes_crest_error(run, variant, sub):
    """Foot C's sole, the fix for B's crest error: on the ascent just before a crest B underestimates
    the slope (signed error < 0); C's underestimate must be significantly smaller."""
    up_b, up_c = (sub[f]("ground_angle_error_deg", "before_crest", "mean") for f in "BC")
    d_cb = stat(run, label("C", variant), "ground_angle_error_deg", "before_crest", "welch", label("B", variant))
    err = "ground_angle_error_abs_deg"
    w = rule(run, "crest_window_m")
    return Claim(
        "feet.c_fixes_crest_error",
        "Addressing that problem [B underestimating the ascending slope at crests] yielded foot C ... "
        "a 'sole' to sense tops of hills (read as: on the ascent just before a crest, C's signed "
        "ground-angle error is significantly closer to zero than B's).",
        "signed ground-angle error within %.1f m before a crest (deg): B %s (%d), C %s (%d), "
        "C − B %s (Welch); |error| within %.1f m of a crest: B %s, C %s, elsewhere: B %s, C %s" % (
            w, fmt_mean(up_b), up_b.n, fmt_mean(up_c), up_c.n,
            fmt_mean(d_cb), w, fmt_mean(sub["B"](err, "near_crest", "mean")), fmt_mean(sub["C"](err, "near_crest", "mean")),
            fmt_mean(sub["B"](err, "away_crest", "mean")), fmt_mean(sub["C"](err, "away_crest", "mean"))),
        not math.isnan(d_cb.low) and up_b.value < 0.0 and d_cb.low > 0.0)
