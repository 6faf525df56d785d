"""Unit tests of scripts/reproduce_table.py: how it reads the tool's figures (summary.csv,
comparisons.csv, subsets.csv) and decides its claims on small synthetic run directories (no hopbench
binary needed; the statistics themselves are the tool's, tested in tests/eval/subsets_test.cpp). Run
with `python3 -m pytest -q` on this file."""
import csv
import math
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import reproduce_table as R  # noqa: E402


def test_the_scripts_compute_no_statistic():
    # Wilson, McNemar, mean and Welch intervals, the fall rule and the terrain geometry are the tool's
    for name in ("repro_data.py", "repro_findings.py", "repro_c_features.py", "reproduce_table.py"):
        with open(os.path.join(os.path.dirname(R.__file__), name)) as f:
            text = f.read()
        for banned in ("def wilson", "def mcnemar", "def mean_ci", "def diff_ci", "def fell", "def crests",
                       "def slope_deg_at", "math.sqrt", "atan2", "FALL_OUTCOMES", "Z95"):
            assert banned not in text, (name, banned)


# reading the tool's figures -------------------------------------------------------------------

def test_fall_rates_are_the_summary_csv_figures_not_recomputed():
    # values that no Wilson interval of 3/8 gives: the formatter must show the columns as written
    row = dict(runs="10", sim_errors="2", falls="3", fall_rate="0.3750", fall_ci_low="0.1111", fall_ci_high="0.6666")
    assert R.fall_counts(row) == (3, 8)
    assert R.fmt_falls(row) == "3/8 = 0.38 [0.11, 0.67]"
    empty = dict(runs="1", sim_errors="1", falls="0", fall_rate="", fall_ci_low="", fall_ci_high="")
    assert R.fmt_falls(empty) == "0/0 = nan [nan, nan]"


def test_a_mean_over_no_values_is_undefined_and_one_value_has_no_interval():
    nan = float("nan")
    assert R.fmt_mean((0.25, 0.125, 0.5)) == "0.250 [0.125, 0.500]"
    assert R.fmt_mean((8.388, nan, nan)) == "8.388 (no interval)"
    assert R.fmt_mean((nan, nan, nan)) == "undefined"


def test_paired_falls_reads_a_comparisons_row_from_either_side():
    row = dict(a="A/base", b="C/base", terrain_class="all", a_only_falls="6", b_only_falls="1",
               p_exact="0.125000", p_holm="0.250000", verdict="b_better")
    run = R.Run("x", comparisons=[dict(row, terrain_class="hills"), row])
    c_vs_a = R.paired_falls(run, "C/base", "A/base")
    assert (c_vs_a.x_only, c_vs_a.y_only, c_vs_a.p_exact, c_vs_a.p_holm, c_vs_a.x_better) == (1, 6, 0.125, 0.25, True)
    a_vs_c = R.paired_falls(run, "A/base", "C/base")
    assert (a_vs_c.x_only, a_vs_c.y_only, a_vs_c.x_better) == (6, 1, False)
    with pytest.raises(KeyError):
        R.paired_falls(run, "A/base", "B/base")


# synthetic run directories --------------------------------------------------------------------

RUN_COLS = ["terrain", "terrain_class", "foot", "variant", "outcome", "fall_cause", "fall_time_s", "fall_x_m",
            "sim_time_s", "distance_m", "hops", "slip_events", "slip_distance_m"]
SUMMARY_COLS = ["foot", "variant", "terrain_class", "runs", "falls", "fall_rate", "fall_ci_low", "fall_ci_high",
                "slips_per_100_hops", "torque_limited_share", "arm_touches_per_100_hops", "mean_distance_m",
                "median_stride_cv", "chaotic_share", "sim_errors", "hops"]
COMPARISON_COLS = ["a", "b", "terrain_class", "pairs", "a_only_falls", "b_only_falls", "both_fall", "neither",
                   "p_exact", "p_holm", "verdict"]
SUBSET_COLS = ["foot", "variant", "b_foot", "b_variant", "measure", "subset", "statistic", "n", "k", "b_k", "value",
               "ci_low", "ci_high", "b_value", "b_ci_low", "b_ci_high", "a_only", "b_only", "p_exact", "p_holm"]
# the tool's rules, as `hopbench subsets` writes them first
RULES = [dict(foot="*", variant="*", measure=m, subset="rules", statistic="rule", n=0, value=v)
         for m, v in (("flat_deg", 2), ("slope_deg", 8), ("crest_drop_deg", 5), ("crest_window_m", 0.3),
                      ("climb_lookback_m", 1), ("min_strides", 3))]
# Wilson 95 % intervals of k of 20 and of 8 (eval/stats.cpp), as the tool writes them
WILSON20 = {0: (0.0, 0.1611), 2: (0.0279, 0.3010), 3: (0.0524, 0.3604), 5: (0.1119, 0.4687),
            15: (0.5313, 0.8881), 16: (0.5840, 0.9193), 18: (0.6990, 0.9721), 20: (0.8389, 1.0)}
WILSON8 = {0: (0.0, 0.3244), 6: (0.4093, 0.9285), 7: (0.5291, 0.9776)}


def _write_csv(path, cols, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, cols, restval="")
        w.writeheader()
        w.writerows(rows)


def run_row(terrain, foot, variant, outcome="completed", **cells):
    """A runs.csv row with plausible defaults."""
    row = dict(terrain=terrain, terrain_class="hills", foot=foot, variant=variant, outcome=outcome,
               sim_time_s="40.0000", distance_m="30.0000", hops="40", slip_distance_m="0.10000")
    row.update(cells)
    return row


def summary_row(foot, variant, runs, falls, lo, hi, **cells):
    """A summary.csv row (class all) with the given falls and interval, as the tool would write it."""
    row = dict(foot=foot, variant=variant, terrain_class="all", runs=runs, falls=falls,
               fall_rate="%.4f" % (falls / runs), fall_ci_low="%.4f" % lo, fall_ci_high="%.4f" % hi,
               slips_per_100_hops="5.000", torque_limited_share="0.5000", arm_touches_per_100_hops="0.000",
               mean_distance_m="30.000", median_stride_cv="0.05000", sim_errors=0, hops=40 * runs)
    row.update(cells)
    return row


def comparison_row(a, b, a_only, b_only, p_exact, p_holm, verdict, pairs=8):
    """A comparisons.csv row (class all)."""
    return dict(a=a, b=b, terrain_class="all", pairs=pairs, a_only_falls=a_only, b_only_falls=b_only,
                both_fall=0, neither=pairs - a_only - b_only, p_exact=p_exact, p_holm=p_holm, verdict=verdict)


def sub(label, measure, subset, statistic, n, value="", lo=None, hi=None, pair=None, **cells):
    """A subsets.csv row of label (or of the pair label, pair); the interval defaults to [value, value]."""
    foot, variant = label.split("/")
    row = dict(foot=foot, variant=variant, measure=measure, subset=subset, statistic=statistic, n=n, value=value,
               ci_low=value if lo is None else lo, ci_high=value if hi is None else hi)
    if pair:
        row["b_foot"], row["b_variant"] = pair.split("/")
    row.update(cells)
    return row


def share(label, measure, subset, k, n, ci, pair=None):
    """A share row: k of n with the interval ci."""
    return sub(label, measure, subset, "share", n, k / n if n else "", ci[0], ci[1], pair, k=k)


def mcnemar(a, b, measure, subset, n, ka, kb, p, ci_a, ci_b):
    """A McNemar row of the pair a < b: ka and kb of n count, none of the pairs both."""
    return sub(a, measure, subset, "mcnemar", n, ka / n, ci_a[0], ci_a[1], b, k=ka, b_k=kb, b_value=kb / n,
               b_ci_low=ci_b[0], b_ci_high=ci_b[1], a_only=ka, b_only=kb, p_exact=p, p_holm=p)


def write_run_dir(path, runs, summary, comparisons, subsets, config=None):
    """A run directory as `hopbench run` and `hopbench subsets` write it, with only the columns the
    script reads filled in."""
    os.makedirs(path, exist_ok=True)
    _write_csv(os.path.join(path, "runs.csv"), RUN_COLS, runs)
    _write_csv(os.path.join(path, "summary.csv"), SUMMARY_COLS, summary)
    _write_csv(os.path.join(path, "comparisons.csv"), COMPARISON_COLS, comparisons)
    _write_csv(os.path.join(path, "subsets.csv"), SUBSET_COLS, RULES + subsets)
    with open(os.path.join(path, "config.toml"), "w") as f:
        f.write(config or "[controller]\ndesired_speed = 1.0\n[eval]\nalpha = 0.05\nground_angle_window_s = 0.01\n")
    return R.load(path)


def claims_by_key(claims):
    return {c.key: c for c in claims}


def test_stat_reads_a_pair_from_either_side(tmp_path):
    rows = [mcnemar("C/a", "C/b", "fall", "climb", 8, 1, 6, 0.125, (0.02, 0.47), (0.41, 0.93)),
            sub("C/a", "slip_per_m", "all", "paired_mean", 8, -0.5, -0.75, -0.25, "C/b")]
    run = write_run_dir(str(tmp_path), [], [], [], rows)
    ab, ba = R.stat(run, "C/a", "fall", "climb", "mcnemar", "C/b"), R.stat(run, "C/b", "fall", "climb", "mcnemar", "C/a")
    assert (ab.k, ab.b_k, ab.x_only, ab.y_only, ab.low) == (1, 6, 1, 6, 0.02)
    assert (ba.k, ba.b_k, ba.x_only, ba.y_only, ba.low, ba.b_low) == (6, 1, 6, 1, 0.41, 0.02)
    assert R.fmt_share(ba) == "6/8 = 0.75 [0.41, 0.93]" and R.fmt_b_share(ba) == "1/8 = 0.12 [0.02, 0.47]"
    # a difference a − b seen from b is b − a
    assert R.stat(run, "C/b", "slip_per_m", "all", "paired_mean", "C/a").triple() == (0.5, 0.25, 0.75)
    assert R.rule(run, "slope_deg") == 8.0
    with pytest.raises(KeyError, match="hopbench subsets"):
        R.stat(run, "C/a", "fall", "descent", "share")


def test_a_run_directory_without_subsets_csv_says_which_command_writes_it(tmp_path):
    write_run_dir(str(tmp_path), [], [], [], [])
    os.remove(os.path.join(str(tmp_path), "subsets.csv"))
    with pytest.raises(FileNotFoundError, match="hopbench subsets"):
        R.load(str(tmp_path))


# hill climb -----------------------------------------------------------------------------------

TERRAINS = range(8)
ON, OFF, P3 = "C/anti_slip", "C/no_anti_slip", "C/anti_slip_3d"


def hill_dir(path, off_fall_x="12.0", ascent_on=0.80):
    """Foot C on 8 hills (a ramp from x = 8 to a crest at 14): no_anti_slip falls at off_fall_x in 7
    of them, anti_slip and anti_slip_3d never. Strides on the flat 0.9 m, on the ascents ascent_on
    (anti_slip) and 0.85 m (no_anti_slip); a run that falls on the ramp crosses no ascent."""
    on_ramp = 8.0 <= float(off_fall_x) < 15.0
    runs = []
    for t in TERRAINS:
        fell = t < 7
        runs.append(run_row(t, "C", "anti_slip"))
        runs.append(run_row(t, "C", "anti_slip_3d"))
        runs.append(run_row(t, "C", "no_anti_slip", "fell" if fell else "completed", fall_x_m=off_fall_x if fell else ""))
    climb = 7 if on_ramp else 0
    crossed = 1 if on_ramp else 8
    d = ascent_on - 0.85
    subsets = [
        mcnemar(ON, OFF, "fall", "climb", 8, 0, climb, 0.015625 if on_ramp else 1.0, WILSON8[0], WILSON8[climb]),
        share(OFF, "fall", "descent", 0, 8, WILSON8[0]),
        sub(ON, "slip_per_m", "all", "paired_mean", 8, -0.027, -0.030, -0.024, OFF),
        sub(ON, "stride_length_m", "ascent", "mean", 32, ascent_on),
        sub(ON, "stride_length_m", "flat", "mean", 40, 0.9),
        sub(ON, "ascent_minus_flat_m", "per_run", "mean", 8, ascent_on - 0.9),
        sub(ON, "stride_length_m", "crossed_ascents", "paired_mean", crossed, d, "" if on_ramp else d,
            "" if on_ramp else d, OFF, k=crossed),
        share(ON, "torque_limited", "ascent", 0, 32, (0.0, 0.1072)),
        sub(ON, "torque_clip_ms", "ascent", "median", 0), sub(ON, "torque_clip_ms", "ascent", "p90", 0),
        sub(ON, "max_ascent_deg", "steep_half", "median", 8, 15.0, "", "", P3),
        mcnemar(ON, P3, "fall", "steep_half", 8, 0, 0, 1.0, WILSON8[0], WILSON8[0]),
        sub(ON, "distance_m", "steep_half", "paired_mean", 8, 0.0, 0.0, 0.0, P3),
    ]
    summary = [summary_row("C", "anti_slip", 8, 0, 0.0, 0.3244),
               summary_row("C", "anti_slip_3d", 8, 0, 0.0, 0.3244),
               summary_row("C", "no_anti_slip", 8, 7, 0.5293, 0.9776)]
    comparisons = [comparison_row("C/anti_slip", "C/no_anti_slip", 0, 7, "0.015625", "0.031250", "a_better")]
    return write_run_dir(path, runs, summary, comparisons, subsets)


def test_hill_falls_on_climb_holds_when_no_anti_slip_falls_on_the_ramp(tmp_path):
    c = claims_by_key(R.hill_climb(hill_dir(str(tmp_path))))["hill.no_anti_slip_falls_on_climb"]
    assert c.holds
    assert "no_anti_slip 7/8 = 0.88" in c.measured and "discordant 7 vs 0, McNemar exact p = 0.0156" in c.measured
    # the all-falls figures are summary.csv's, not recomputed
    assert "All falls: no_anti_slip 7/8 = 0.88 [0.53, 0.98], anti_slip 0/8 = 0.00 [0.00, 0.32]" in c.measured


def test_hill_falls_on_climb_does_not_hold_when_the_falls_are_on_the_flat(tmp_path):
    c = claims_by_key(R.hill_climb(hill_dir(str(tmp_path), off_fall_x="25.0")))["hill.no_anti_slip_falls_on_climb"]
    assert not c.holds
    assert "no_anti_slip 0/8 = 0.00" in c.measured


def test_hill_slips_and_falls_reads_the_paired_test_from_comparisons_csv(tmp_path):
    run = hill_dir(str(tmp_path))
    c = claims_by_key(R.hill_climb(run))["hill.no_anti_slip_slips_and_falls"]
    assert c.holds
    assert "discordant 7 vs 0, McNemar exact p = 0.0156" in c.measured
    # the same runs, but the tool's comparison says the difference is not significant
    run.comparisons = [comparison_row("C/anti_slip", "C/no_anti_slip", 0, 7, "0.200000", "0.400000",
                                      "no_difference")]
    assert not claims_by_key(R.hill_climb(run))["hill.no_anti_slip_slips_and_falls"].holds


def _with_alpha(run, alpha):
    """The run's config.toml with eval.alpha set to alpha."""
    with open(os.path.join(run.path, "config.toml"), "w") as f:
        f.write("[controller]\ndesired_speed = 1.0\n[eval]\nalpha = %s\nground_angle_window_s = 0.01\n" % alpha)
    return run


def test_tests_are_decided_at_the_batchs_eval_alpha(tmp_path):
    run = hill_dir(str(tmp_path))
    assert R.alpha(run) == 0.05
    # the climb falls' own test (p = 0.0156) and the tool's comparison (p_holm = 0.03125) hold at 0.05 ...
    assert claims_by_key(R.hill_climb(run))["hill.no_anti_slip_falls_on_climb"].holds
    # ... and not at the batch's stricter 0.01
    claims = claims_by_key(R.hill_climb(_with_alpha(run, 0.01)))
    assert not claims["hill.no_anti_slip_falls_on_climb"].holds
    assert not claims["hill.no_anti_slip_slips_and_falls"].holds
    assert "not adjusted" in claims["hill.no_anti_slip_falls_on_climb"].measured


def test_the_tools_comparison_is_decided_on_its_holm_adjusted_p(tmp_path):
    run = hill_dir(str(tmp_path))
    # significant alone (p_exact 0.0156), not after Holm's adjustment (0.06)
    run.comparisons = [comparison_row("C/anti_slip", "C/no_anti_slip", 0, 7, "0.015625", "0.060000",
                                      "no_difference")]
    c = claims_by_key(R.hill_climb(run))["hill.no_anti_slip_slips_and_falls"]
    assert not c.holds and "Holm-adjusted 0.0600" in c.measured


def test_a_config_without_eval_alpha_is_refused_by_name(tmp_path):
    run = hill_dir(str(tmp_path))
    with open(os.path.join(run.path, "config.toml"), "w") as f:
        f.write("[controller]\ndesired_speed = 1.0\n")
    with pytest.raises(KeyError, match="config.toml has no eval.alpha"):
        R.hill_climb(run)


def test_read_notes_points_each_row_to_its_entry(tmp_path):
    doc = tmp_path / "notes.md"
    doc.write_text("# t\n\n## Notes\n\n### feet:feet.a_slips_most\n\ntext 1.5\n\n"
                   "## Caveats\n\n### feet-steep:feet.b_better_than_a\n\ntext\n### not a key\n")
    notes, caveats = R.read_notes(str(doc))
    assert notes == {"feet:feet.a_slips_most": "note: docs/reproduction-notes.md, `feet:feet.a_slips_most`"}
    assert list(caveats) == ["feet-steep:feet.b_better_than_a"]


def test_every_entry_of_the_notes_doc_names_a_scenario_and_a_claim_of_it():
    notes, caveats = R.read_notes()
    assert notes and caveats
    names = [name for _, name, _ in R.SCENARIOS]
    findings = ""
    for name in ("repro_findings.py", "repro_c_features.py"):  # the modules that name the claims
        with open(os.path.join(os.path.dirname(R.__file__), name)) as f:
            findings += f.read()
    tunes = {t.name: t.prefix for t in R.repro_tuned.TUNES}  # tune scenarios: keys are prefix + ".claim"
    with open(os.path.join(os.path.dirname(R.__file__), "repro_tuned.py")) as f:
        tuned = f.read()
    for key in list(notes) + list(caveats):
        scenario, claim = key.split(":")
        if scenario in tunes:
            prefix, _, rest = claim.partition(".")
            assert prefix == tunes[scenario] and '".%s"' % rest in tuned, key
            continue
        assert scenario in names, key
        assert '"%s"' % claim in findings, key


def test_the_script_types_in_no_measured_figure():
    # the prose with measured numbers lives in docs/reproduction-notes.md, beside its commands
    for name in ("reproduce_table.py", "repro_findings.py", "repro_c_features.py"):
        with open(os.path.join(os.path.dirname(R.__file__), name)) as f:
            text = f.read()
        assert "NOTES = {" not in text and "CAVEATS = {" not in text and "p = 0.0008" not in text


def test_hill_shorter_strides_on_slope_flips_with_the_ascent_stride(tmp_path):
    short = claims_by_key(R.hill_climb(hill_dir(str(tmp_path / "short"))))
    assert short["hill.shorter_strides_on_slope"].holds
    assert "per-run difference ascent − flat -0.100 [-0.100, -0.100] m over 8 runs" in \
        short["hill.shorter_strides_on_slope"].measured
    # no_anti_slip falls on the ramp in 7 of the 8 terrains: only one ascent is crossed by both runs
    c = short["hill.constraint_shortens_slope_strides"]
    assert not c.holds and "(1 ascents)" in c.measured
    # falling after the hill, both runs cross every ascent: anti_slip's ascent strides (0.80 m) are
    # shorter than no_anti_slip's (0.85 m) on each
    after = claims_by_key(R.hill_climb(hill_dir(str(tmp_path / "after"), off_fall_x="25.0")))
    c = after["hill.constraint_shortens_slope_strides"]
    assert c.holds and "(8 ascents)" in c.measured and "-0.050 [-0.050, -0.050] m over 8 terrains" in c.measured
    assert "50 % of the ascent's shortening against the flat (-0.100 m)" in c.measured
    # significantly shorter, but by 5 mm of a 55 mm shortening (9 %): not the shortening's cause
    small = claims_by_key(R.hill_climb(hill_dir(str(tmp_path / "small"), off_fall_x="25.0", ascent_on=0.845)))
    c = small["hill.constraint_shortens_slope_strides"]
    assert not c.holds and "-0.005 [-0.005, -0.005] m" in c.measured and "9 % of the ascent's shortening" in c.measured
    long = claims_by_key(R.hill_climb(hill_dir(str(tmp_path / "long"), ascent_on=0.95)))
    assert not long["hill.shorter_strides_on_slope"].holds


def test_hill_penalty_3d_does_not_hold_when_the_3d_variant_never_falls(tmp_path):
    c = claims_by_key(R.hill_climb(hill_dir(str(tmp_path))))["hill.penalty_3d_costs_slope"]
    assert not c.holds
    assert "max grade ≥ 15.0 deg, 8 terrains" in c.measured


# slippery -------------------------------------------------------------------------------------

def slippery_dir(path, k008_falls=0, k010_hops="6", chaotic_share="0.8000", k008_slips="0.100", k010_slips="5.000"):
    """Foot A on 20 flat terrains: k008 falls in k008_falls runs (after 30 hops), 16 of its runs are flagged
    chaotic, all aperiodic; k010 falls in every run after k010_hops hops. Stance slips per 100 hops: k008_slips, k010_slips."""
    runs = []
    for t in range(20):
        runs.append(run_row(t, "A", "k008", "fell" if t < k008_falls else "completed"))
        runs.append(run_row(t, "A", "k010", "fell", hops=k010_hops, fall_x_m="5.0"))
    lo, hi = WILSON20[k008_falls]
    summary = [summary_row("A", "k008", 20, k008_falls, lo, hi, torque_limited_share="0.9800",
                           median_stride_cv="0.30000", chaotic_share=chaotic_share, slips_per_100_hops=k008_slips),
               summary_row("A", "k010", 20, 20, 0.8389, 1.0, slips_per_100_hops=k010_slips)]
    comparisons = [comparison_row("A/k008", "A/k010", 0, 20, "0.000002", "0.000002", "a_better", pairs=20)]
    k8, k10 = "A/k008", "A/k010"
    subsets = [share(k8, "chaotic", "defined", 16, 20, WILSON20[16]),
               share(k8, "aperiodic", "defined", 20, 20, WILSON20[20]),
               share(k8, "periodic", "defined", 0, 20, WILSON20[0]),
               sub(k8, "stride_period", "periodic", "min", 0), sub(k8, "stride_period", "periodic", "max", 0),
               sub(k8, "hops", "all", "min", 20, 40), sub(k8, "hops", "all", "max", 20, 40),
               sub(k8, "stride_cv", "all", "mean", 20, 0.3),
               sub(k8, "stride_lyapunov", "all", "mean", 20, 0.395, 0.37, 0.42),
               sub(k8, "stride_sampen", "all", "mean", 20, 1.0)]
    subsets += [sub(k10, "hops", "fell", st, 20, int(k010_hops)) for st in ("median", "min", "max")]
    subsets += [sub(k8, "hops", "fell", st, k008_falls, 30 if k008_falls else "") for st in ("median", "min", "max")]
    return write_run_dir(path, runs, summary, comparisons, subsets)


def test_slippery_claims_hold_on_a_chaotic_k008_that_does_not_fall(tmp_path):
    claims = claims_by_key(R.slippery(slippery_dir(str(tmp_path)), "A"))
    assert all(c.holds for c in claims.values()), [c.key for c in claims.values() if not c.holds]
    assert "falls 0/20 = 0.00 [0.00, 0.16]" in claims["slippery.k008_no_fall"].measured
    assert "chaotic flag 16/20 = 0.80 [0.58, 0.92]" in claims["slippery.k008_chaotic"].measured
    assert "hops before the fall median 6, range 6–6" in claims["slippery.k010_falls_after_strides"].measured


def test_slippery_k008_no_fall_flips_when_k008_falls(tmp_path):
    c = claims_by_key(R.slippery(slippery_dir(str(tmp_path), k008_falls=3), "A"))["slippery.k008_no_fall"]
    assert not c.holds
    assert "falls 3/20 = 0.15 [0.05, 0.36]" in c.measured


def test_slippery_k008_stays_up_reads_the_falls_alone(tmp_path):
    # stance slips make "slip was avoided" false, not "didn't fall down"; falls make both false
    slips = claims_by_key(R.slippery(slippery_dir(str(tmp_path / "a"), k008_slips="2.000"), "A"))
    assert slips["slippery.k008_stays_up"].holds and not slips["slippery.k008_no_fall"].holds
    assert "falls 0/20 = 0.00 [0.00, 0.16]; hops before the fall none" in slips["slippery.k008_stays_up"].measured
    falls = claims_by_key(R.slippery(slippery_dir(str(tmp_path / "b"), k008_falls=3), "A"))["slippery.k008_stays_up"]
    assert not falls.holds
    assert "falls 3/20 = 0.15 [0.05, 0.36]; hops before the fall median 30, range 30–30" in falls.measured


def test_slippery_chaotic_reads_the_share_from_summary_csv(tmp_path):
    c = claims_by_key(R.slippery(slippery_dir(str(tmp_path), chaotic_share="0.4000"), "A"))["slippery.k008_chaotic"]
    assert not c.holds


def test_slippery_slip_avoided_is_read_from_stance_slips(tmp_path):
    # k008 with stance slips is not "slip was avoided"; k010 falling without stance slips is not "slip and fall"
    c8 = claims_by_key(R.slippery(slippery_dir(str(tmp_path / "a"), k008_slips="2.000"), "A"))["slippery.k008_no_fall"]
    assert not c8.holds
    c10 = claims_by_key(R.slippery(slippery_dir(str(tmp_path / "b"), k010_slips="0.000"), "A"))[
        "slippery.k010_falls_after_strides"]
    assert not c10.holds


def sweep_dir(path, falls_by_k):
    """Foot A on 20 flat terrains, one variant per K (name kNNN), each falling in falls_by_k[name] runs
    after 6 hops."""
    runs, summary, subsets = [], [], []
    for v, falls in falls_by_k.items():
        runs += [run_row(t, "A", v, "fell" if t < falls else "completed", hops="6") for t in range(20)]
        lo, hi = WILSON20[falls]
        summary.append(summary_row("A", v, 20, falls, lo, hi, slips_per_100_hops="0.200"))
        subsets.append(sub("A/" + v, "max_friction_use", "all", "median", 20, 0.15))
        subsets.append(sub("A/" + v, "hops", "fell", "median", falls, 6 if falls else ""))
    return write_run_dir(path, runs, summary, [], subsets)


def test_slippery_sweep_holds_on_a_boundary_just_above_the_sliding_friction(tmp_path):
    c = R.slippery_sweep(sweep_dir(str(tmp_path), {"k010": 0, "k0105": 5, "k011": 18, "k015": 20}), "A")[0]
    assert c.holds
    assert "K 0.105: falls 5/20" in c.measured and "hops before the fall median 6" in c.measured
    assert "median peak |Ft|/Fn 0.150" in c.measured


def test_slippery_sweep_fails_when_k010_falls_or_a_larger_k_stays_up(tmp_path):
    assert not R.slippery_sweep(sweep_dir(str(tmp_path / "a"), {"k010": 15, "k011": 20}), "A")[0].holds
    assert not R.slippery_sweep(sweep_dir(str(tmp_path / "b"), {"k010": 0, "k011": 20, "k020": 2}), "A")[0].holds


def test_slippery_k010_does_not_hold_when_it_falls_at_once(tmp_path):
    c = claims_by_key(R.slippery(slippery_dir(str(tmp_path), k010_hops="1"), "A"))["slippery.k010_falls_after_strides"]
    assert not c.holds


# feet -----------------------------------------------------------------------------------------

def feet_dir(path, b_crest_error=-10.0, c_verdict="b_better"):
    """Feet A, B, C on 8 hills. B's touchdowns just before a crest have a ground-angle error of about
    b_crest_error deg, C's of about -1; elsewhere every foot's error is about 1 deg. A falls on 6
    terrains, slips on a quarter of its touchdowns, those with the smaller error."""
    runs = [run_row(t, f, "base", "fell" if f == "A" and t < 6 else "completed") for t in TERRAINS for f in "ABC"]
    summary = [summary_row("A", "base", 8, 6, 0.4093, 0.9285, slips_per_100_hops="12.000"),
               summary_row("B", "base", 8, 0, 0.0, 0.3244, slips_per_100_hops="3.000"),
               summary_row("C", "base", 8, 0, 0.0, 0.3244, slips_per_100_hops="2.000")]
    comparisons = [comparison_row("A/base", "B/base", 6, 0, "0.031250", "0.062500", "no_difference"),
                   comparison_row("A/base", "C/base", 6, 0, "0.031250", "0.031250", c_verdict)]
    err = "ground_angle_error_abs_deg"
    subsets = []
    for f in "ABC":
        crest = b_crest_error if f == "B" else -1.0
        x = "%s/base" % f
        subsets += [share(x, "slipped", "near_crest", 0, 32, (0.0, 0.1072)),
                    share(x, "slipped", "away_crest", 8 if f == "A" else 0, 32, (0.13, 0.42) if f == "A" else (0.0, 0.1072)),
                    sub(x, "speed_m_s", "all", "mean", 8, 0.98, 0.97, 0.99),
                    sub(x, err, "all", "mean", 64, (1.0 + abs(crest)) / 2, 0.9, 1.1 + abs(crest) / 2),
                    sub(x, err, "near_crest", "mean", 32, abs(crest), abs(crest) - 0.1, abs(crest) + 0.1),
                    sub(x, err, "away_crest", "mean", 32, 1.0, 0.9, 1.1),
                    sub(x, err, "near_crest-away_crest", "welch", 64, abs(crest) - 1.0, abs(crest) - 1.15,
                        abs(crest) - 0.85),
                    sub(x, "ground_angle_error_deg", "before_crest", "mean", 32, crest, crest - 0.1, crest + 0.1)]
    a = "A/base"
    subsets += [sub(a, err, "slipped", "mean", 8, 0.7, 0.6, 0.8), sub(a, err, "not_slipped", "mean", 56, 1.1, 1.0, 1.2),
                sub(a, err, "slipped-not_slipped", "welch", 64, -0.4, -0.55, -0.25)]
    d = b_crest_error + 1.0  # B − C before a crest
    subsets.append(sub("B/base", "ground_angle_error_deg", "before_crest", "welch", 64, d, d - 0.2, d + 0.2, "C/base"))
    return write_run_dir(path, runs, summary, comparisons, subsets)


def test_feet_b_error_at_crests_flips_with_b_s_error_before_the_crest(tmp_path):
    big = claims_by_key(R.feet(feet_dir(str(tmp_path / "big"))))
    assert big["feet.b_error_at_crests"].holds
    assert big["feet.c_fixes_crest_error"].holds
    small = claims_by_key(R.feet(feet_dir(str(tmp_path / "small"), b_crest_error=-1.0)))
    assert not small["feet.b_error_at_crests"].holds
    assert not small["feet.c_fixes_crest_error"].holds


def test_feet_comparisons_are_read_from_either_order(tmp_path):
    claims = claims_by_key(R.feet(feet_dir(str(tmp_path / "sig"))))
    # comparisons.csv has A/base before C/base: C's "only falls" are the row's b_only_falls
    assert claims["feet.c_below_a"].holds
    assert "C/base only falls 0, A/base only falls 6" in claims["feet.c_below_a"].measured
    assert not claims["feet.b_better_than_a"].holds  # Holm-adjusted p 0.0625
    ns = claims_by_key(R.feet(feet_dir(str(tmp_path / "ns"), c_verdict="no_difference")))
    assert not ns["feet.c_below_a"].holds


def test_feet_order_and_progress_use_summary_and_runs(tmp_path):
    claims = claims_by_key(R.feet(feet_dir(str(tmp_path))))
    # B and C both 0.0000: C < B does not hold
    assert not claims["feet.order_c_b_a"].holds
    assert "falls: A 6/8 = 0.75 [0.41, 0.93]" in claims["feet.order_c_b_a"].measured
    assert claims["feet.b_progress_like_a"].holds  # about 0.98 m/s against 1.0 commanded
    assert claims["feet.a_slips_most"].holds is False  # A's slipped touchdowns have the smaller error


def test_markdown_shows_notes_on_claims_that_fail_and_caveats_on_claims_that_hold(tmp_path, monkeypatch):
    run = feet_dir(str(tmp_path))
    monkeypatch.setattr(R, "all_claims", lambda root: [("3. Feet", "feet", R.feet(run))])
    monkeypatch.setattr(R, "_commits", lambda root: ["abc"])
    notes = {"feet:feet.b_better_than_a": "NOTE-FAIL", "feet:feet.b_error_at_crests": "NOTE-HOLD"}
    caveats = {"feet:feet.b_error_at_crests": "CAVEAT-HOLD", "feet:feet.b_better_than_a": "CAVEAT-FAIL"}
    rows = {line.split("`")[1]: line for line in R.markdown("root", notes, caveats).splitlines()
            if line.startswith("| 3. Feet")}
    assert "NOTE-FAIL" in rows["feet.b_better_than_a"] and "CAVEAT-FAIL" not in rows["feet.b_better_than_a"]
    assert "CAVEAT-HOLD" in rows["feet.b_error_at_crests"] and "NOTE-HOLD" not in rows["feet.b_error_at_crests"]
    # without caveats a holding claim shows its figures alone
    plain = [line for line in R.markdown("root", notes).splitlines() if "`feet.b_error_at_crests`" in line][0]
    assert " — " not in plain


# --md: where the table may be written (md_target_problem, write_table, --check-md)

def test_md_target_refuses_what_is_not_a_new_file_or_an_earlier_table(tmp_path):
    user = tmp_path / "notes.md"
    user.write_text("# my notes\n")
    table = tmp_path / "old-table.md"
    table.write_text(R.TABLE_TITLE + "\n\nold\n")
    link = tmp_path / "link.md"
    link.symlink_to(table)
    fifo = tmp_path / "fifo.md"
    os.mkfifo(fifo)
    assert "empty path" in R.md_target_problem("")
    assert "a directory" in R.md_target_problem(str(tmp_path))
    assert "symlink" in R.md_target_problem(str(link))
    assert "not a regular file" in R.md_target_problem(str(fifo))
    assert "does not exist" in R.md_target_problem(str(tmp_path / "no" / "t.md"))
    assert "not replaced" in R.md_target_problem(str(user))
    assert R.md_target_problem(str(table)) is None
    assert R.md_target_problem(str(tmp_path / "new.md")) is None
    # the command line says so with exit 2, and the user's file is untouched
    assert R.main(["reproduce_table.py", "--check-md", str(user)]) == 2
    assert R.main(["reproduce_table.py", "--check-md", str(tmp_path / "new.md")]) == 0
    assert R.main(["reproduce_table.py", str(tmp_path), "--md", str(user)]) == 2
    assert R.main(["reproduce_table.py", str(tmp_path), "--md", str(link)]) == 2
    assert user.read_text() == "# my notes\n"
    assert table.read_text() == R.TABLE_TITLE + "\n\nold\n"


def test_write_table_replaces_an_earlier_table_whole_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "t.md"
    R.write_table(str(target), R.TABLE_TITLE + "\nfirst\n")
    assert R.md_target_problem(str(target)) is None
    R.write_table(str(target), R.TABLE_TITLE + "\nsecond\n")
    assert target.read_text() == R.TABLE_TITLE + "\nsecond\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.md"]
