#!/usr/bin/env python3
"""The fair foot comparison after `hopbench tune`: each foot at its own tuning, ranked on held-out
terrains at a quarter, half and the full tuning budget.

Usage: scripts/feet_tuned.py TUNE_DIR [--threads N] [--hopbench PATH]

TUNE_DIR is a finished `hopbench tune` (e.g. of data/scenarios/feet-tuned.toml). For each budget
fraction f in 1/4, 1/2, 1, each foot's best candidate among its first ceil(f * tune.budget)
evaluations of tune.csv (in its order) is taken (of several sharing the best, the one that the tune's
tie-break found best, tiebreak.csv), and one ordinary batch runs on the held-out terrains
(tune.validation_seed, tune.validation_terrains) with every foot and one variant per foot holding
that foot's tuned values ("tunedA", ...): TUNE_DIR/ranking/fNNN. Each foot is read at its own
variant (A/tunedA against B/tunedB: the same terrains and starts, paired by terrain); the pairs'
exact McNemar p (from the batch's comparisons.csv) are Holm-adjusted over the three pairs of feet.
Prints one table per fraction: falls of each foot at its own tuning, the ranking, and the pairs.
Exit 2 on a folder that is not a finished tune.
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import tomllib

FRACTIONS = (0.25, 0.5, 1.0)


def fail(msg):
    print(f"{os.path.basename(sys.argv[0])}: {msg}", file=sys.stderr)  # this script's name, or feet_pooled.py's
    sys.exit(2)


def read_tune(d):
    cfg_path, csv_path = os.path.join(d, "tune-config.toml"), os.path.join(d, "tune.csv")
    for p in (cfg_path, csv_path):
        if not os.path.isfile(p):
            fail(f"{p}: missing (not a finished hopbench tune?)")
    with open(cfg_path, "rb") as f:
        cfg = tomllib.load(f)
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    return cfg, rows


def read_tiebreak(d):
    """tiebreak.csv of the tune (docs/tuning.md, "The tie-break") as {(foot, evaluation): row}, or {}
    when the tune ran none."""
    p = os.path.join(d, "tiebreak.csv")
    if not os.path.isfile(p):
        return {}
    with open(p, newline="") as f:
        return {(r["foot"], int(r["evaluation"])): r for r in csv.DictReader(f)}


def best_within(rows, foot, n, tiebreak=None):
    """The foot's best among its first n evaluations (tune.csv's order; a round of CMA-ES holds several),
    the first of equal objectives; among those of them that the tune's tie-break ran again (`tiebreak`,
    read_tiebreak's), the one best there: the tune's own pick when it is among the first n."""
    mine = [r for r in rows if r["foot"] == foot][:n]
    if not mine:
        return None
    y = min(float(r["objective"]) for r in mine)
    tied = [(e, (tiebreak or {}).get((foot, e))) for e, r in enumerate(mine, 1) if float(r["objective"]) == y]
    again = [(e, t) for e, t in tied if t is not None]
    if not again:
        return mine[tied[0][0] - 1]
    kept = [e for e, t in again if t["kept"] == "1"]
    e = kept[0] if kept else min(again, key=lambda a: (float(a[1]["objective"]), a[0]))[0]
    return mine[e - 1]


def ranking_config(cfg_path, picks, keys):
    """The tune's resolved config without its [[variants]], then one variant per foot."""
    return variants_config(cfg_path, [(f"tuned{foot}", row) for foot, row in picks.items()], keys)


def variants_config(cfg_path, variants, keys):
    """The tune's resolved config without its [[variants]], then a variant (name, tune.csv row) for each of
    `variants` holding the row's values of `keys` (those it has: a key not tuned for its foot is empty)."""
    text = open(cfg_path).read()
    text = text[: text.index("[[variants]]")] if "[[variants]]" in text else text
    for name, row in variants:
        text += f'\n[[variants]]\nname = "{name}"\n'
        for k in keys:
            if row.get(k):
                text += f"{k} = {float(row[k])!r}\n"
    return text


def holm(ps):
    order = sorted(range(len(ps)), key=lambda i: ps[i])
    adj, running = [0.0] * len(ps), 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (len(ps) - rank) * ps[i]))
        adj[i] = running
    return adj


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("tune_dir")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--hopbench", default=os.environ.get("HOPBENCH", "build/hopbench"))
    a = ap.parse_args()
    cfg, rows = read_tune(a.tune_dir)
    tiebreak = read_tiebreak(a.tune_dir)
    t = cfg["tune"]
    feet = t["feet"]
    keys = tuned_keys(rows)
    for f in FRACTIONS:
        n = max(1, math.ceil(f * t["budget"]))
        picks = {foot: best_within(rows, foot, n, tiebreak) for foot in feet}
        if any(p is None for p in picks.values()):
            fail(f"tune.csv lacks evaluations of a foot in {feet}")
        out = os.path.join(a.tune_dir, "ranking", f"f{int(f * 100):03d}")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        conf = out + ".toml"
        with open(conf, "w") as fh:
            fh.write(ranking_config(os.path.join(a.tune_dir, "tune-config.toml"), picks, keys))
        run_batch(a, cfg, conf, out, t["validation_seed"], t["validation_terrains"], "the ranking batch")
        report(out, feet, f"budget {f:g} ({n} evaluations per foot)")


def tuned_keys(rows):
    """The tuned keys of tune.csv: its columns but the evaluation's own."""
    own = ("foot", "round", "candidate", "objective", "falls", "sim_errors", "runs", "distance_m", "distance_share")
    return [c for c in rows[0].keys() if c not in own] if rows else []


def run_batch(a, cfg, conf, out, seed, terrains, what):
    """`hopbench run conf` on `terrains` terrains of `seed` with the tune's feet (and its terrain class),
    into `out`; resumed when a batch is there. `a`: the parsed --hopbench and --threads."""
    t = cfg["tune"]
    cmd = [a.hopbench, "run", conf, "--out", out, "--progress", "never", "--seed", str(seed),
           "--terrains", str(terrains), "--feet", ",".join(t["feet"]), "--threads", str(a.threads)]
    if t.get("terrain_class", "mix") != "mix":
        for c in cfg["terrain"]["classes"]:
            cmd += ["--set", f"terrain.classes.{c}={1.0 if c == t['terrain_class'] else 0.0}"]
    if os.path.isfile(os.path.join(out, "manifest.json")):
        cmd.append("--resume")
    if subprocess.run(cmd).returncode != 0:
        fail(f"{what} {out} failed: {' '.join(cmd)}")


def ranking(out, feet):
    """The ranking batch `out` read: per foot at its own tuning its summary.csv row ("all" terrains) and
    rank (equal falls, equal rank), and the pairs of feet (comparisons.csv rows) with "p_holm3", the
    exact p Holm-adjusted over the pairs of feet."""
    with open(os.path.join(out, "summary.csv"), newline="") as fh:
        summ = {(r["foot"], r["variant"]): r for r in csv.DictReader(fh) if r["terrain_class"] == "all"}
    with open(os.path.join(out, "comparisons.csv"), newline="") as fh:
        comps = {(r["a"], r["b"]): r for r in csv.DictReader(fh) if r["terrain_class"] == "all"}
    own = {foot: summ[(foot, f"tuned{foot}")] for foot in feet}
    rank = {x: 1 + sum(int(own[o]["falls"]) < int(own[x]["falls"]) for o in feet) for x in feet}
    pairs = []
    for i, x in enumerate(feet):
        for y in feet[i + 1:]:
            la, lb = sorted((f"{x}/tuned{x}", f"{y}/tuned{y}"))
            pairs.append(dict(comps[(la, lb)]))
    for c, p in zip(pairs, holm([float(c["p_exact"]) for c in pairs])):
        c["p_holm3"] = p
    return own, rank, pairs


def report(out, feet, title):
    own, rank, pairs = ranking(out, feet)
    print(f"{title}, held-out terrains: {out}")
    for foot in sorted(feet, key=lambda x: (int(own[x]["falls"]), x)):
        s = own[foot]
        print(f"  {rank[foot]}. foot {foot}: falls {s['falls']}/{s['runs']} = {float(s['fall_rate']):.3f} "
              f"[{float(s['fall_ci_low']):.3f}, {float(s['fall_ci_high']):.3f}], mean distance {s['mean_distance_m']} m")
    for c in pairs:
        print(f"  {c['a']} only falls {c['a_only_falls']}, {c['b']} only falls {c['b_only_falls']}: "
              f"p_exact {float(c['p_exact']):.4g}, p_holm (3 pairs) {c['p_holm3']:.4g}")


if __name__ == "__main__":
    main()
