#!/usr/bin/env python3
"""The fair foot comparison over several searches: each foot keeps, among the values that several
`hopbench tune` runs found, the set that is best on terrains of a third seed, and the feet are ranked
at those on the held-out terrains.

Usage: scripts/feet_pooled.py --out DIR TUNE_DIR [TUNE_DIR ...] [--seed S] [--terrains N]
                              [--threads N] [--hopbench PATH]

Each TUNE_DIR is a finished tune of the same scenario by another search (another `tune.optimizer`,
`tune.optimizer_seed`, budget or key list: everything outside [tune], and the tune's feet, terrain
class, held-out terrains and distance weight, must be the same, or exit 2). The candidates are each
tune's pick for each foot (its best, as scripts/feet_tuned.py takes it at the full budget), named
"tIF" for tune I (from 1, in the order given) and foot F. Each foot runs every candidate (another
foot's values carry their controller keys over) in one batch of N terrains (the held-out count) of
seed S (the first tune's tie-break seed, 3003; a training or held-out seed is refused): DIR/selection.
Each (foot, candidate) is scored by the tune's objective (docs/tuning.md, "The objective"), and each
foot keeps its lowest (the earliest, in tune and then foot order, of equal scores): DIR/selection.csv.
The feet at their kept values then run on the held-out terrains, paired by terrain: DIR/ranking,
read and printed as scripts/feet_tuned.py reads its ranking batches. DIR is made, or is an empty
folder, or one this script wrote (its .feet_pooled file), and is locked while the script runs; else
exit 2, and nothing is written on any refusal.
"""
import argparse
import csv
import fcntl
import os
import tomllib

import feet_tuned as FT
from feet_tuned import fail

SHARED_TUNE_KEYS = ("feet", "terrain_class", "validation_terrains", "validation_seed", "distance_weight")
MARK = ".feet_pooled"  # in DIR: the folder is this script's, and its lock


def check_same_scenario(tunes):
    """Exit 2 naming the first key in which a tune's config differs from the first's: the sections
    outside [tune], and SHARED_TUNE_KEYS of [tune]."""
    (d0, c0, _), rest = tunes[0], tunes[1:]

    def flat(x, pre=""):
        if isinstance(x, dict):
            return {k2: v2 for k, v in x.items() for k2, v2 in flat(v, f"{pre}{k}.").items()}
        return {pre[:-1]: x}

    def shared(c):
        out = flat({k: v for k, v in c.items() if k != "tune"})
        out.update({f"tune.{k}": c["tune"].get(k) for k in SHARED_TUNE_KEYS})
        return out

    a = shared(c0)
    for d, c, _ in rest:
        b = shared(c)
        for k in sorted(set(a) | set(b)):
            if a.get(k) != b.get(k):
                fail(f"{d} is not a tune of {d0}'s scenario: {k} = {b.get(k)!r} there, {a.get(k)!r} in {d0}")


def claim_out(path):
    """DIR for the script's files: made when absent; an existing one must be empty or this script's (its
    MARK file), so that no file of the user's is replaced. Locked while the script runs (flock on MARK):
    a second process on DIR exits 2. Returns the open MARK, to be held."""
    if not path:
        fail("--out '': an empty path")
    if os.path.lexists(path) and not os.path.isdir(path):
        fail(f"--out {path}: not a folder")
    mark = os.path.join(path, MARK)
    if os.path.isdir(path) and os.listdir(path) and not os.path.isfile(mark):
        fail(f"--out {path}: a folder that feet_pooled.py did not write (no {MARK}); give a new or empty one")
    os.makedirs(path, exist_ok=True)
    fh = open(mark, "a")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        fail(f"--out {path}: another feet_pooled.py runs there")
    return fh


def candidates(tunes):
    """[(name, tune index from 1, foot whose pick it is, tune.csv row)] in tune order, then foot order."""
    out = []
    for i, (d, c, rows) in enumerate(tunes, 1):
        tiebreak = FT.read_tiebreak(d)
        for foot in c["tune"]["feet"]:
            row = FT.best_within(rows, foot, c["tune"]["budget"], tiebreak)
            if row is None:
                fail(f"{d}/tune.csv lacks evaluations of foot {foot}")
            out.append((f"t{i}{foot}", i, foot, row))
    return out


def objective(runs, full_m, weight):
    """The tune's objective of a candidate's runs (src/tune/evaluation.cpp, score_runs): (falls +
    sim_errors) / runs + weight * (1 - distance share), the share each run's distance over full_m,
    clamped to [0, 1]. Returns (objective, falls, sim_errors, runs, mean distance, share)."""
    n = len(runs)
    falls = sum(r["outcome"] in ("fell", "stalled") for r in runs)
    errors = sum(r["outcome"] == "sim_error" for r in runs)
    dist = [float(r["distance_m"]) if r["distance_m"] not in ("", "nan", "inf", "-inf") else 0.0 for r in runs]
    share = sum(min(1.0, max(0.0, d / full_m)) if full_m > 0 else 1.0 for d in dist) / n
    return (falls + errors) / n + weight * (1.0 - share), falls, errors, n, sum(dist) / n, share


def select(runs_csv, cands, cfg):
    """Per foot the candidate of least objective on the selection batch's runs (the earliest of equal):
    ({foot: name}, [selection.csv rows])."""
    with open(runs_csv, newline="") as fh:
        runs = list(csv.DictReader(fh))
    t = cfg["tune"]
    full = abs(cfg["controller"]["desired_speed"]) * cfg["batch"]["duration_s"]  # the config's, as the tune's
    rows, kept = [], {}
    for foot in t["feet"]:
        best = None
        for name, i, src, row in cands:
            mine = [r for r in runs if r["foot"] == foot and r["variant"] == name]
            if not mine:
                fail(f"{runs_csv}: no runs of foot {foot}, variant {name}")
            s = objective(mine, full, t["distance_weight"])
            rows.append({"foot": foot, "candidate": name, "tune": i, "values_of": src, "objective": s[0],
                         "falls": s[1], "sim_errors": s[2], "runs": s[3], "distance_m": s[4], "distance_share": s[5]})
            if best is None or s[0] < best[0]:
                best = (s[0], name)
        kept[foot] = best[1]
    for r in rows:
        r["kept"] = int(kept[r["foot"]] == r["candidate"])
    return kept, rows


def write_selection(path, rows):
    cols = ["foot", "candidate", "tune", "values_of", "objective", "falls", "sim_errors", "runs", "distance_m",
            "distance_share", "kept"]
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as fh:
        fh.write(",".join(cols) + "\n")
        for r in rows:
            fh.write(",".join(f"{r[c]:.6f}" if isinstance(r[c], float) else str(r[c]) for c in cols) + "\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tune_dirs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed", type=int)
    ap.add_argument("--terrains", type=int)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--hopbench", default=os.environ.get("HOPBENCH", "build/hopbench"))
    a = ap.parse_args()
    tunes = [(d, *FT.read_tune(d)) for d in a.tune_dirs]
    check_same_scenario(tunes)
    cfg = tunes[0][1]
    t = cfg["tune"]
    seed = a.seed if a.seed is not None else t.get("tiebreak_seed", 3003)
    used = {c["tune"]["terrain_seed"]: f"{d}'s training seed" for d, c, _ in tunes}
    used[t["validation_seed"]] = "the held-out seed"
    if seed in used:
        fail(f"--seed {seed}: {used[seed]}; the values are chosen on terrains of their own")
    terrains = a.terrains if a.terrains is not None else t["validation_terrains"]
    if terrains < 1:
        fail(f"--terrains {terrains}: at least 1")
    lock = claim_out(a.out)  # noqa: F841 (held until the script ends)
    cands = candidates(tunes)
    keys = list(dict.fromkeys(k for _, _, rows in tunes for k in FT.tuned_keys(rows)))
    base = os.path.join(tunes[0][0], "tune-config.toml")
    conf, sel = os.path.join(a.out, "selection.toml"), os.path.join(a.out, "selection")
    with open(conf, "w") as fh:
        fh.write(FT.variants_config(base, [(n, row) for n, _, _, row in cands], keys))
    FT.run_batch(a, cfg, conf, sel, seed, terrains, "the selection batch")
    kept, rows = select(os.path.join(sel, "runs.csv"), cands, cfg)
    write_selection(os.path.join(a.out, "selection.csv"), rows)
    by_name = {n: row for n, _, _, row in cands}
    for foot, name in kept.items():
        print(f"foot {foot}: keeps {name} (of {len(cands)} candidates, on {terrains} terrains of seed {seed})")
    conf, rank = os.path.join(a.out, "ranking.toml"), os.path.join(a.out, "ranking")
    with open(conf, "w") as fh:
        fh.write(FT.ranking_config(base, {foot: by_name[name] for foot, name in kept.items()}, keys))
    FT.run_batch(a, cfg, conf, rank, t["validation_seed"], t["validation_terrains"], "the ranking batch")
    FT.report(rank, t["feet"], f"pooled over {len(tunes)} tunes")


if __name__ == "__main__":
    main()
