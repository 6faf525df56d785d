"""Unit tests of scripts/repro_tuned.py (pytest): the rows of the feet each at its own tuning, read from a
small tune folder written here (its held-out comparisons and the ranking batches of feet_tuned.py)."""
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import repro_tuned as R  # noqa: E402

FEET = ("A", "B", "C")
PAIRS = (("A", "B"), ("A", "C"), ("B", "C"))


def _csv(path, rows):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


def comparison(a, b, a_only, b_only, p, both=0, cls="all"):
    return {"a": a, "b": b, "terrain_class": cls, "pairs": 100, "a_only_falls": a_only, "b_only_falls": b_only,
            "both_fall": both, "neither": 100 - a_only - b_only - both, "p_exact": "%.6f" % p}


def tune_folder(root, falls, pair_p, held=((30, 0), (4, 0), (97, 28)), name="feet-tuned"):
    """root/name: falls {foot: n} of each foot at its own tuning in every ranking batch (of 100
    terrains, no terrain on which two feet fall), pair_p {(x, y): exact p}, held per foot (default, tuned)."""
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, "tune-config.toml"), "w") as f:
        f.write('[eval]\nalpha = 0.05\n\n[tune]\nfeet = ["A", "B", "C"]\nbudget = 8\n')
    for name in ("tune.csv", "report.html"):
        open(os.path.join(d, name), "w").write("x\n")
    for foot, (dflt, tuned) in zip(FEET, held):
        _csv(os.path.join(d, foot, "validation", "comparisons.csv"),
             [comparison(foot + "/default", foot + "/tuned", dflt - tuned, 0, 0.001 if dflt > tuned else 1.0,
                         both=tuned, cls="hills"),
              comparison(foot + "/default", foot + "/tuned", dflt - tuned, 0, 0.001 if dflt > tuned else 1.0,
                         both=tuned)])
    for tag in ("f025", "f050", "f100"):
        out = os.path.join(d, "ranking", tag)
        _csv(os.path.join(out, "summary.csv"),
             [{"foot": f, "variant": "tuned" + f, "terrain_class": "all", "runs": 100, "falls": falls[f],
               "fall_rate": falls[f] / 100, "fall_ci_low": 0, "fall_ci_high": 1, "mean_distance_m": 20}
              for f in FEET])
        _csv(os.path.join(out, "comparisons.csv"),
             [comparison("%s/tuned%s" % (x, x), "%s/tuned%s" % (y, y), falls[x], falls[y], pair_p[(x, y)])
              for x, y in PAIRS])
    return d


def by_key(d):
    return {c.key: c for c in R.claims(d)}


def test_the_papers_order_holds_when_c_falls_least_and_not_as_measured(tmp_path):
    good = tune_folder(str(tmp_path / "good"), {"A": 30, "B": 10, "C": 2},
                       {("A", "B"): 0.001, ("A", "C"): 0.0001, ("B", "C"): 0.01})
    c = by_key(good)
    assert c["feet_tuned.order_c_b_a"].holds
    assert c["feet_tuned.c_below_a"].holds and c["feet_tuned.c_below_b"].holds and c["feet_tuned.b_better_than_a"].holds
    # the full-budget figures of docs/tuning.md: A 0, B 0, C 31 of 100
    measured = tune_folder(str(tmp_path / "measured"), {"A": 0, "B": 0, "C": 31},
                           {("A", "B"): 1.0, ("A", "C"): 0.0, ("B", "C"): 0.0})
    c = by_key(measured)
    assert not any(x.holds for x in c.values())
    assert "full: 0/100, 0/100, 31/100" in c["feet_tuned.order_c_b_a"].measured
    assert "C 97 → 28 (p 0.001)" in c["feet_tuned.order_c_b_a"].measured  # the held-out default → tuned
    assert "full: C only 31, A only 0, p_holm < 1e-06" in c["feet_tuned.c_below_a"].measured


def test_a_pair_is_decided_on_its_p_holm_adjusted_over_the_three_pairs(tmp_path):
    falls = {"A": 20, "B": 15, "C": 5}
    # C against A: exact p 0.02; Holm over 0.01, 0.02, 0.5: 0.03, 0.04, 0.5 -> below 0.05
    c = by_key(tune_folder(str(tmp_path / "a"), falls, {("A", "B"): 0.5, ("A", "C"): 0.02, ("B", "C"): 0.01}))
    assert c["feet_tuned.c_below_a"].holds
    # exact p 0.03: Holm 0.06, not significant although the exact p is below alpha
    c = by_key(tune_folder(str(tmp_path / "b"), falls, {("A", "B"): 0.5, ("A", "C"): 0.03, ("B", "C"): 0.01}))
    assert not c["feet_tuned.c_below_a"].holds
    assert "full: C only 5, A only 20, p_holm 0.06" in c["feet_tuned.c_below_a"].measured


def test_rows_without_a_finished_tune_say_how_to_make_it(tmp_path):
    rows = R.table_rows(str(tmp_path), lambda s: s)
    assert len(rows) == len(R.TUNES) == 2  # one row per tune scenario
    for r, tune in zip(rows, R.TUNES):
        assert r.startswith("| %s |" % tune.title)
        assert "not measured" in r and "scripts/reproduce --tuned" in r and R.command(tune) in r
    d = tune_folder(str(tmp_path), {"A": 0, "B": 0, "C": 31}, {("A", "B"): 1.0, ("A", "C"): 0.0, ("B", "C"): 0.0})
    os.remove(os.path.join(d, "ranking", "f100", "comparisons.csv"))  # the ranking unfinished
    assert "not measured" in R.table_rows(str(tmp_path), lambda s: s)[0]


def test_rows_of_a_finished_tune_are_table_rows_with_the_tune_command(tmp_path):
    tune_folder(str(tmp_path), {"A": 0, "B": 0, "C": 31}, {("A", "B"): 1.0, ("A", "C"): 0.0, ("B", "C"): 0.0})
    rows = R.table_rows(str(tmp_path), lambda s: s.replace("|", "\\|"))
    assert len(rows) == 5  # feet-tuned's four claims; feet-design-tuned not made
    for r in rows[:4]:
        assert r.startswith("| 3b. Feet, each at its own tuning `feet_tuned.")
        assert r.count(" | ") == 4  # five cells
        assert r.endswith("| **no** | `%s` |" % R.command(R.TUNES[0]))
    assert "not measured" in rows[4] and "feet-design-tuned" in rows[4]


def test_the_mechanism_tune_has_its_own_rows_keys_and_notes(tmp_path):
    design = R.TUNES[1]
    tune_folder(str(tmp_path), {"A": 4, "B": 0, "C": 13}, {("A", "B"): 0.125, ("A", "C"): 0.049, ("B", "C"): 0.0002},
                name=design.name)
    notes = {"feet-design-tuned:feet_design_tuned.c_below_b": "note: here"}
    rows = R.table_rows(str(tmp_path), lambda s: s, notes)
    assert "not measured" in rows[0]  # feet-tuned not made
    assert len(rows) == 5
    for r in rows[1:]:
        assert r.startswith("| 3b. Feet, each at its own tuning of controller and mechanism `feet_design_tuned.")
        assert r.endswith("`%s` |" % R.command(design))
        assert "own tuning of controller and mechanism" in r
    c = {x.key: x for x in R.claims(os.path.join(str(tmp_path), design.name), design)}
    # Holm over 0.0002, 0.049, 0.125: 0.0006, 0.098, 0.125 -- C above A is not significant, above B it is
    assert not c["feet_design_tuned.c_below_a"].holds and not c["feet_design_tuned.c_below_b"].holds
    assert "full: C only 13, A only 4, p_holm 0.098" in c["feet_design_tuned.c_below_a"].measured
    assert "— note: here" in rows[3]  # c_below_b's row
