"""Unit tests of scripts/compare_verdicts.py (pytest): a step study must see a difference in either direction."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import compare_verdicts as V  # noqa: E402

HEADER = ("foot,variant,terrain_class,pairs,base_falls,cand_falls,base_fall_rate,cand_fall_rate,"
          "base_only_falls,cand_only_falls,p_exact,p_holm,verdict\n")


def write(tmp_path, name, rows):
    p = tmp_path / name
    p.write_text(HEADER + "".join(rows))
    return str(p)


def test_an_improvement_is_a_difference(tmp_path):
    # the candidate falls significantly less: compare exits 0, but the step changed the result
    p = write(tmp_path, "compare.csv", [
        "A,anti_slip,hills,144,92,60,0.64,0.42,40,8,0.000003,0.000010,improvement\n",
        "A,anti_slip_3d,hills,144,135,134,0.94,0.93,2,1,1.0,1.0,no_difference\n",
    ])
    assert V.differing([p]) == [("A/anti_slip", "hills", "improvement")]


def test_a_regression_and_a_boundary_shift_are_differences(tmp_path):
    p = write(tmp_path, "compare.csv", ["C,base,all,300,16,38,0.05,0.13,4,26,0.00001,0.0001,regression\n"])
    b = tmp_path / "compare_boundaries.csv"
    b.write_text("foot,variant,terrain_class,pairs,base_d50,cand_d50,diff,diff_low,diff_high,verdict,note\n"
                 "B,base,hills,120,5.1,4.2,-0.9,-1.4,-0.3,regression,\n"
                 "A,base,hills,120,5.1,5.0,-0.1,-0.5,0.3,no_difference,\n")
    assert V.differing([p, str(b)]) == [("C/base", "all", "regression"), ("B/base", "hills", "regression")]


def test_no_difference_and_a_missing_file_print_nothing(tmp_path, capsys):
    p = write(tmp_path, "compare.csv", ["A,base,all,120,3,4,0.03,0.03,1,2,1.0,1.0,no_difference\n"])
    assert V.differing([p, str(tmp_path / "absent.csv")]) == []
    assert V.main(["compare_verdicts.py", p]) == 0
    assert capsys.readouterr().out == "\n"


def test_no_arguments_is_a_usage_error():
    assert V.main(["compare_verdicts.py"]) == 2
