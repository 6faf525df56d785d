"""Unit tests of scripts/paired_differences.py (pytest): the paired intervals of a step study, and
seeds pooled."""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import paired_differences as P  # noqa: E402

HEADER = "terrain,foot,variant,outcome,hops,slip_events,skid_events,stride_mean_m,stride_cv\n"


def batch(tmp_path, name, rows, simulated=1000.0, cpu=2.0):
    """A batch directory with runs.csv rows (terrain, foot, outcome, hops, slips, skids, stride mean, cv)."""
    d = tmp_path / name
    d.mkdir()
    (d / "runs.csv").write_text(HEADER + "".join("%s,%s,base,%s,%s,%s,%s,%s,%s\n" % r for r in rows))
    (d / "manifest.json").write_text(json.dumps({"simulated_seconds": simulated, "cpu_seconds": cpu}))
    return str(d)


def test_interval_is_the_t_interval_of_the_differences():
    m, lo, hi = P.interval([1.0, 2.0, 3.0])
    # mean 2, sd 1, t(2 df) 4.30: half-width 4.30 / sqrt(3)
    assert m == 2.0
    assert math.isclose(hi - m, 4.30 / math.sqrt(3))
    assert math.isclose(m - lo, 4.30 / math.sqrt(3))
    assert P.interval([5.0]) is None
    # above 30 pairs the normal quantile
    d = [0.0, 1.0] * 20
    m, lo, hi = P.interval(d)
    sd = math.sqrt(sum((x - 0.5) ** 2 for x in d) / 39)
    assert math.isclose(hi - m, 1.96 * sd / math.sqrt(40))


def test_an_interval_that_excludes_zero_is_marked():
    assert P.fmt_interval((0.5, 0.1, 0.9)).endswith(" *")
    assert not P.fmt_interval((0.5, -0.1, 1.1)).endswith("*")
    assert P.fmt_interval(None) == "n/a"


def test_mcnemar_exact():
    assert P.mcnemar_exact(0, 0) == 1.0
    # 10 against 0: 2 / 2^10
    assert math.isclose(P.mcnemar_exact(10, 0), 2 / 1024)
    assert math.isclose(P.mcnemar_exact(3, 3), 1.0)


def test_only_pairs_that_both_completed_enter_the_intervals_but_every_pair_counts_in_the_falls(tmp_path):
    ref = batch(tmp_path, "ref", [(0, "A", "completed", 100, 1, 2, 0.60, 0.10),
                                  (1, "A", "completed", 100, 0, 0, 0.62, 0.12),
                                  (2, "A", "fell", 10, 0, 0, "", "")])
    cand = batch(tmp_path, "cand", [(0, "A", "completed", 100, 2, 2, 0.61, 0.10),
                                    (1, "A", "fell", 20, 0, 0, "", ""),
                                    (2, "A", "fell", 12, 0, 0, "", "")])
    fr, fc, ro, co, p, diffs = P.summary(P.paired([(ref, cand)]))
    assert (fr, fc, ro, co) == (1, 2, 0, 1)
    assert diffs[("A", "base")]["pairs"] == 1
    # one pair: no interval
    assert diffs[("A", "base")]["stride_mean_m"] is None


def test_seeds_pool_by_pairing_within_each_seed(tmp_path):
    # seed 1 and seed 2 use the same terrain numbers for different terrains: pairs never cross seeds
    r1 = batch(tmp_path, "r1", [(t, "B", "completed", 100, 0, 1, 0.60, 0.1) for t in range(5)])
    c1 = batch(tmp_path, "c1", [(t, "B", "completed", 100, 0, 2, 0.60, 0.1) for t in range(5)])
    r2 = batch(tmp_path, "r2", [(t, "B", "completed", 100, 0, 5, 0.60, 0.1) for t in range(5)])
    c2 = batch(tmp_path, "c2", [(t, "B", "completed", 100, 0, 6 + (t % 2), 0.60, 0.1) for t in range(5)])
    _, _, _, _, _, diffs = P.summary(P.paired([(r1, c1), (r2, c2)]))
    m, lo, hi = diffs[("B", "base")]["skids/100 hops"]
    # candidate − reference skids per 100 hops: five of +1 from seed 1, and +1 or +2 from seed 2
    assert diffs[("B", "base")]["pairs"] == 10
    assert math.isclose(m, (5 * 1 + 3 * 1 + 2 * 2) / 10)
    assert lo > 0


def test_the_command_line(tmp_path, capsys, monkeypatch):
    ref = batch(tmp_path, "ref", [(t, "C", "completed", 100, 0, 0, 0.6, 0.1) for t in range(3)])
    cand = batch(tmp_path, "cand", [(t, "C", "completed", 100, 0, 0, 0.6, 0.1) for t in range(3)], 1200.0)
    assert P.main(["paired_differences.py", ref, cand]) == 0
    out = capsys.readouterr().out
    assert out.startswith("0 falls (reference 0) of 3 runs")
    assert "C/base (3 pairs)" in out
    assert "simulated s per CPU s: 600 (reference 500)" in out
    # an odd number of directories, a directory without runs.csv, runs that do not match: exit 2
    assert P.main(["paired_differences.py", ref]) == 2
    assert P.main(["paired_differences.py", ref, str(tmp_path)]) == 2
    # an empty path is no directory, even where the working directory holds a runs.csv
    monkeypatch.chdir(ref)
    assert P.main(["paired_differences.py", ref, ""]) == 2
    other = batch(tmp_path, "other", [(t, "C", "completed", 100, 0, 0, 0.6, 0.1) for t in range(4)])
    assert P.main(["paired_differences.py", ref, other]) == 2
    err = capsys.readouterr().err
    assert "no runs.csv" in err and "do not have the same runs" in err
