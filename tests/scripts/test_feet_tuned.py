"""Unit tests of scripts/feet_tuned.py (pytest): each foot's best within a budget, the ranking batch's
config, Holm over the pairs of feet."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import feet_tuned as F  # noqa: E402


def row(foot, rnd, objective, kp="150"):
    return {"foot": foot, "round": str(rnd), "objective": str(objective), "controller.stance_kp": kp,
            "feet.C.toe_preload": ""}


def test_best_within_takes_the_first_of_equal_objectives_among_the_first_evaluations():
    rows = [row("C", 1, 0.5), row("C", 2, 0.2, "300"), row("C", 3, 0.2, "310"), row("C", 4, 0.1), row("A", 1, 0.0)]
    assert F.best_within(rows, "C", 3)["controller.stance_kp"] == "300"
    assert F.best_within(rows, "C", 4)["round"] == "4"
    assert F.best_within(rows, "B", 4) is None


def test_ranking_config_replaces_the_variants_with_one_per_foot(tmp_path):
    cfg = tmp_path / "tune-config.toml"
    cfg.write_text('[batch]\nseed = 1\n\n[[variants]]\nname = "base"\n')
    text = F.ranking_config(str(cfg), {"A": row("A", 1, 0), "C": row("C", 2, 0.1, "335.5")},
                            ["controller.stance_kp", "feet.C.toe_preload"])
    assert 'name = "base"' not in text
    assert '[[variants]]\nname = "tunedC"\ncontroller.stance_kp = 335.5\n' in text
    assert "toe_preload" not in text  # a key not tuned for the foot is left as it is


def test_holm_adjusts_in_order_and_keeps_monotone():
    assert F.holm([0.01, 0.04, 0.03]) == [0.03, 0.06, 0.06]
    assert F.holm([0.5]) == [0.5]


def test_best_within_counts_evaluations_not_rounds_of_several_candidates():
    # cmaes: round 1 the start alone, round 2 six candidates
    rows = [row("C", 1, 0.5)] + [row("C", 2, 0.4 - 0.01 * j, str(200 + j)) for j in range(6)]
    assert F.best_within(rows, "C", 3)["controller.stance_kp"] == "201"
    assert F.best_within(rows, "C", 7)["controller.stance_kp"] == "205"


def test_best_within_takes_the_tiebreaks_pick_among_the_first_evaluations_that_share_the_best():
    rows = [row("C", 1, 0.5), row("C", 2, 0.0, "300"), row("C", 3, 0.0, "310"), row("C", 4, 0.0, "320"),
            row("C", 5, 0.0, "330")]
    tb = {("C", e): {"objective": str(y), "kept": k} for e, y, k in ((2, 0.3, "0"), (3, 0.1, "0"), (4, 0.2, "0"),
                                                                     (5, 0.05, "1"))}
    assert F.best_within(rows, "C", 5, tb)["controller.stance_kp"] == "330"  # the tune's own pick
    assert F.best_within(rows, "C", 4, tb)["controller.stance_kp"] == "310"  # best there of the first four
    assert F.best_within(rows, "C", 2, tb)["controller.stance_kp"] == "300"
    assert F.best_within(rows, "C", 1, tb)["round"] == "1"  # not tied: no tie-break row
    assert F.best_within(rows, "C", 5, {})["controller.stance_kp"] == "300"  # no tie-break: the first
    # a tie-break that ties again: the earliest
    tb2 = {("C", e): {"objective": "0.1", "kept": "0"} for e in (2, 3, 4)}
    assert F.best_within(rows, "C", 4, tb2)["controller.stance_kp"] == "300"


def test_read_tiebreak_is_empty_without_the_file(tmp_path):
    assert F.read_tiebreak(str(tmp_path)) == {}
    (tmp_path / "tiebreak.csv").write_text("foot,evaluation,objective,falls,sim_errors,runs,distance_m,"
                                           "distance_share,kept\nB,3,0.010000,1,0,100,25.000,0.990000,1\n")
    assert F.read_tiebreak(str(tmp_path))[("B", 3)]["kept"] == "1"
