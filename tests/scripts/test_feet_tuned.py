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
