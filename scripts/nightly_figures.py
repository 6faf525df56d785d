#!/usr/bin/env python3
"""Measure the default (nightly) batch and write docs/nightly.md from the measurements.

Usage: scripts/nightly_figures.py [--hopbench PATH] [--bench-dir DIR] [--out DIR] [--md FILE]
                                  [--seeds N] [--reuse] [--terrains N --duration S]
                                  [--power-trials N] [--psi-seeds N] [--verdict-seeds N]

The figures that docs/evaluation.md reasons about (falls, cost, d50 intervals, what `compare` flags,
power) were measured by hand, each on the model of its day, and went stale when the model changed.
This script makes them one measurement at one commit, which a reader can repeat:

  * the default batch (`hopbench run --seed S`) for seeds 1 .. N, three ways: the grid with its
    logistic fit (G), the same runs read by the posterior (P, `batch.boundary_fit=posterior`) and
    the adaptive sampler (A, `batch.sampler=adaptive`);
  * seed 1's candidates of the nightly sensitivity (a jittered re-run, friction estimate 0.5, stance
    gains 30 % lower), each way, and `hopbench compare` of each against its baseline;
  * each seed's two jittered re-runs (`batch.jitter_seed` 0 and 1), compared with the unjittered
    batch and with each other: compare's false alarms on a change that changes nothing;
  * the power models of seed 1's grid batch (tests/bench: hopbench_power, hopbench_psi_power, the
    latter per cell and by compare's verdict per batch).

About 35 minutes on 2 cores at the default size (38 batches of about 30 s, and the power models). --reuse keeps every
batch already complete in --out (its manifest says so) and only measures what is missing.
--terrains / --duration make a small version (the test runs one); the page says so.
"""
import argparse
import csv
import filecmp
import functools
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reproduce_table import md_target_problem, write_table  # noqa: E402  (one rule for a user's page)

FEET = ("A", "B", "C")
READINGS = {  # name: (what the page calls it, the keys that make it)
    "G": ("grid, logistic fit", []),
    "P": ("grid, posterior", ["batch.boundary_fit=posterior"]),
    "A": ("adaptive, posterior", ["batch.sampler=adaptive"]),
}
CANDIDATES = {  # name: (what the page calls it, keys, readings that run it)
    "jitter": ("`batch.jitter = 0.001` (no change)", ["batch.jitter=0.001"], "GPA"),
    "k05": ("`controller.friction_estimate = 0.5`", ["controller.friction_estimate=0.5"], "GPA"),
    "gains": ("stance gains −30 % (`stance_kp` 105, `stance_kd` 52.5)",
              ["controller.stance_kp=105", "controller.stance_kd=52.5"], "GPA"),
}
TITLE = "# The nightly batch, measured"
NULL_JITTER = "batch.jitter=0.001"  # the null re-runs of each seed: jitter_seed 0 and 1 (seed 1's 0 is "jitter")
# hopbench_psi_power's verdict study draws each run of the null and the candidate anew with this
# probability, else as in the baseline: the jittered re-runs of docs/nightly.md (6 seeds, Dec 24)
# changed 353 of 4320 outcomes (8.2 %), independent draws of seed 1's model 11.8 %; 8.2 / 11.8 = 0.7
VERDICT_REDRAW = "0.7"
OPEN_WIDTH = 1.5  # a missing or open interval counts as wider than any (docs/evaluation.md)


def fail(msg):
    print(f"nightly_figures: {msg}", file=sys.stderr)
    sys.exit(2)


def complete(path):
    try:
        with open(os.path.join(path, "manifest.json")) as f:
            return json.load(f).get("complete") is True
    except (OSError, ValueError):
        return False


def run_batch(args, path, seed, keys):
    if os.path.exists(path):
        if args.reuse and complete(path):
            return
        fail(f"{path} exists and is not a complete batch to reuse (remove it, or pass --reuse)")
    cmd = [args.hopbench, "run", "--seed", str(seed), "--out", path, "--progress", "never"]
    cmd += args.size
    for k in keys:
        cmd += ["--set", k]
    print("nightly_figures: " + " ".join(cmd[1:]), file=sys.stderr)
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail(f"`{' '.join(cmd)}` exited {r.returncode}: {r.stderr.strip()[-400:]}")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@functools.lru_cache(maxsize=None)  # a batch is read once, whichever table needs it
def batch_facts(path):
    """Falls per foot, cost and the d50 intervals of one batch."""
    runs = read_csv(os.path.join(path, "runs.csv"))
    with open(os.path.join(path, "manifest.json")) as f:
        man = json.load(f)
    falls = {ft: sum(r["outcome"] == "fell" for r in runs if r["foot"] == ft) for ft in FEET}
    per_foot = {ft: sum(r["foot"] == ft for r in runs) for ft in FEET}
    cells = [b for b in read_csv(os.path.join(path, "boundaries.csv")) if b["terrain_class"] != "flat"]
    widths, with_d50, closed, notes = [], 0, 0, {}
    for b in cells:
        with_d50 += b["d50"] != ""
        is_closed = b["d50_low"] != "" and b["d50_high"] != "" and "open_interval" not in b["note"]
        closed += is_closed
        widths.append(float(b["d50_high"]) - float(b["d50_low"]) if is_closed else OPEN_WIDTH)
        for n in filter(None, b["note"].split(";")):
            notes[n] = notes.get(n, 0) + 1
    return {
        "runs": runs, "falls": falls, "per_foot": per_foot, "man": man, "cells": len(cells),
        "with_d50": with_d50, "closed": closed, "notes": notes,
        "width": statistics.median(widths) if widths else float("nan"),
    }


def compare(args, base, cand):
    """compare's exit status, its verdict tables (written to a folder of its own, nothing beside the
    batches) and its first output line."""
    with tempfile.TemporaryDirectory(prefix="nightly-figures-") as tmp:
        rates, bounds = os.path.join(tmp, "rates.csv"), os.path.join(tmp, "d50.csv")
        r = subprocess.run([args.hopbench, "compare", base, cand, "--out", rates, "--out-boundaries", bounds],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if r.returncode not in (0, 1):
            fail(f"compare {base} {cand} exited {r.returncode}: {r.stderr.strip()[-400:]}")
        d50 = read_csv(bounds) if os.path.exists(bounds) else []
        return {"exit": r.returncode, "rates": read_csv(rates), "d50": d50,
                "first": r.stdout.splitlines()[0] if r.stdout else ""}


def whole_batch(cmp):
    """compare's fall-rate rows over all terrain classes, by foot."""
    return {r["foot"]: r for r in cmp["rates"] if r["terrain_class"] == "all"}


def falls_text(f, n):
    return ", ".join(f"{ft} {f[ft]}" for ft in FEET) + f" of {n}"


def verdict_text(base, cand, cmp):
    """One cell of the sensitivity table: falls, the fall-rate rows flagged, the d50 regressions."""
    whole = list(whole_batch(cmp).values())
    flagged = [r["foot"] for r in whole if r["verdict"] == "regression"]
    least = min((float(r["p_holm"]) for r in whole), default=float("nan"))
    d50 = [r for r in cmp["d50"] if r["verdict"] == "regression"]
    n = base["per_foot"]["A"]
    parts = [f"exit {cmp['exit']}",
             "falls " + ", ".join(f"{ft} {base['falls'][ft]} → {cand['falls'][ft]}" for ft in FEET) + f" of {n}"]
    parts.append(("fall rate flagged: " + " ".join(flagged)) if flagged
                 else f"no fall rate flagged (least p_holm {least:.3f})")
    if d50:
        cells = ", ".join(f"{r['foot']} {r['terrain_class']} {float(r['diff']):+.2f}" for r in d50)
        parts.append(f"{len(d50)} d50 regressions ({cells})")
    else:
        parts.append("no d50 regression")
    alike = re.search(r"(\d+) terrains ran alike", cmp["first"])  # adaptive batches: the paired terrains
    if alike:
        parts.append(f"fall rates paired on the {alike.group(1)} terrains run alike")
    return "; ".join(parts)


def changed_outcomes(a, b):
    key = lambda r: (r["terrain"], r["foot"], r["variant"])
    fell = {key(r): r["outcome"] for r in a["runs"]}
    return sum(fell.get(key(r)) != r["outcome"] for r in b["runs"])


def page_null(args, null):
    """compare's verdicts on re-runs that change nothing: per seed, its two jittered re-runs against the
    unjittered batch and against each other. Their false alarms are compare's on a null change; and
    the unjittered batch is a sample like its re-runs when its fall counts are as far from theirs as
    theirs from each other (the squares' ratio 0.75 for exchangeable samples)."""
    rows = ["| seed | baseline | candidate | "
            + " | ".join(f"{ft}: base only / cand only" for ft in FEET) + " | exit |",
            "|---|---|---|" + "---|" * len(FEET) + "---|"]
    found = {"base": [0, 0], "reruns": [0, 0]}
    apart = [0.0, 0.0]  # sum over (seed, foot) of (base - mean of re-runs)^2 and of (re-run 0 - re-run 1)^2
    for seed, (base, r0, r1) in sorted(null.items()):
        for kind, bname, bdir, cname, cdir in (("base", "jitter 0", base, "jitter_seed 0", r0),
                                               ("base", "jitter 0", base, "jitter_seed 1", r1),
                                               ("reruns", "jitter_seed 0", r0, "jitter_seed 1", r1)):
            cmp = compare(args, bdir, cdir)
            whole = whole_batch(cmp)
            found[kind][0] += any(r["verdict"] != "no_difference" for r in whole.values())
            found[kind][1] += 1
            cells = [f"{whole[ft]['base_only_falls']} / {whole[ft]['cand_only_falls']}"
                     + (f" ({whole[ft]['verdict']}, p_holm {float(whole[ft]['p_holm']):.3f})"
                        if whole[ft]["verdict"] != "no_difference" else "") for ft in FEET]
            rows.append(f"| {seed} | {bname} | {cname} | " + " | ".join(cells) + f" | {cmp['exit']} |")
        falls = [batch_facts(x)["falls"] for x in (base, r0, r1)]
        for ft in FEET:
            apart[0] += (falls[0][ft] - (falls[1][ft] + falls[2][ft]) / 2) ** 2
            apart[1] += (falls[1][ft] - falls[2][ft]) ** 2
    b, r = found["base"], found["reruns"]
    ratio = apart[0] / apart[1] if apart[1] else float("nan")
    return ([f"Each seed's batch with `--set {NULL_JITTER}` and `batch.jitter_seed` 0 and 1: runs that change "
             "nothing but the start, by at most a millimetre. `hopbench compare` (fall rates, McNemar exact, "
             f"Holm over the feet) finds a difference in either direction in {b[0]} of {b[1]} comparisons of a "
             f"re-run with the unjittered batch and in {r[0]} of {r[1]} of the two re-runs with each other. "
             f"Over the (seed, foot) cells, Σ (unjittered − mean of the re-runs)² = {apart[0]:.1f} and "
             f"Σ (re-run 0 − re-run 1)² = {apart[1]:.1f}: a ratio of {ratio:.2f}, where samples alike give 0.75.",
             ""] + rows)


def tool_output(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail(f"`{' '.join(cmd)}` exited {r.returncode}: {r.stderr.strip()[-400:]}")
    return r.stdout.strip()


def page_default(seed1):
    g = seed1["G"]
    m = g["man"]
    rows = ["| reading | falls | d50 (of non-flat cells) | closed | median width | notes | CPU s | wall s | "
            "simulated s per CPU s | peak RSS MB |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for name, (label, _) in READINGS.items():
        f = seed1[name]
        notes = ", ".join(f"{k} {v}" for k, v in sorted(f["notes"].items())) or "none"
        mm = f["man"]
        rows.append(f"| {label} | {falls_text(f['falls'], f['per_foot']['A'])} | {f['with_d50']} of {f['cells']} | "
                    f"{f['closed']} | {f['width']:.3f} | {notes} | {mm['cpu_seconds']:.1f} | "
                    f"{mm['wall_seconds']:.1f} | "
                    f"{mm['simulated_seconds'] / mm['cpu_seconds']:.0f} | {mm.get('peak_rss_mb', 0):.0f} |")
    total = sum(g["falls"].values())
    runs = len(g["runs"])
    return [f"Seed 1: {total} of {runs} runs of the grid batch fall ({100 * total / runs:.1f} %). "
            f"Widths: the median over the non-flat (foot, class) cells of the 95 % interval's width, a "
            f"missing or open interval counted as {OPEN_WIDTH}.", ""] + rows


def page_sensitivity(seed1, sens):
    rows = ["| candidate | " + " | ".join(READINGS[r][0] for r in READINGS) + " |",
            "|---|" + "---|" * len(READINGS)]
    for cname, (label, _, readings) in CANDIDATES.items():
        cells = []
        for r in READINGS:
            cells.append(verdict_text(seed1[r], sens[(r, cname)][0], sens[(r, cname)][1]) if r in readings else "—")
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    g = seed1["G"]
    changed = changed_outcomes(g, sens[("G", "jitter")][0])
    return (["`hopbench compare BASE CAND` with BASE the seed-1 batch of the same reading; exit 1 = "
             f"regression. The jittered re-run changed the outcome of {changed} of {len(g['runs'])} runs (grid).", ""]
            + rows)


def page_seeds(per_seed):
    rows = ["| seed | grid, logistic: d50 / closed / width | grid, posterior: closed / width | "
            "adaptive: d50 / closed / width | adaptive / grid logistic, / grid posterior | "
            "CPU s grid, adaptive (of which the choice) |",
            "|---|---|---|---|---|---|"]
    for s, f in sorted(per_seed.items()):
        g, p, a = f["G"], f["P"], f["A"]
        rows.append(f"| {s} | {g['with_d50']} / {g['closed']} / {g['width']:.3f} | {p['closed']} / {p['width']:.3f} | "
                    f"{a['with_d50']} / {a['closed']} / {a['width']:.3f} | {a['width'] / g['width']:.2f}, "
                    f"{a['width'] / p['width']:.2f} | {g['man']['cpu_seconds']:.1f}, {a['man']['cpu_seconds']:.1f} "
                    f"({a['man'].get('adaptive_choice_cpu_seconds', 0):.2f}) |")
    med = {r: statistics.median(f[r]["width"] for f in per_seed.values()) for r in READINGS}
    fall_share = {r: sum(sum(f[r]["falls"].values()) for f in per_seed.values()) /
                  sum(len(f[r]["runs"]) for f in per_seed.values()) for r in ("G", "A")}
    return (rows + ["", "Median over the seeds of the per-batch median width: " +
                    ", ".join(f"{READINGS[r][0]} {med[r]:.3f}" for r in READINGS) +
                    f". Fall share over the seeds: grid {100 * fall_share['G']:.1f} %, adaptive "
                    f"{100 * fall_share['A']:.1f} %."])


def page_power(args, gdir):
    bench = args.bench_dir
    out = []
    for reading in ("logistic", "posterior"):
        text = tool_output([os.path.join(bench, "hopbench_power"), gdir, str(args.power_trials), reading])
        out += [f"`hopbench_power G {args.power_trials} {reading}`:", "", "```", text, "```", ""]
    for shift in ("0.1", "0.2"):
        text = tool_output([os.path.join(bench, "hopbench_psi_power"), gdir, str(args.psi_seeds), shift])
        out += [f"`hopbench_psi_power G {args.psi_seeds} {shift}`:", "", "```", text, "```", ""]
    # compare's own verdict per batch, each run coupled to the baseline's as a jittered re-run is
    # (VERDICT_REDRAW), the shifts side by side
    shifts = ("0.05", "0.1", "0.2")
    procs = [subprocess.Popen([os.path.join(bench, "hopbench_psi_power"), gdir, str(args.verdict_seeds), shift, "12",
                               "verdict", VERDICT_REDRAW], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for shift in shifts]
    for shift, p in zip(shifts, procs):
        text, err = p.communicate()
        if p.returncode != 0:
            fail(f"hopbench_psi_power verdict {shift} exited {p.returncode}: {err.strip()[-400:]}")
        out += [f"`hopbench_psi_power G {args.verdict_seeds} {shift} 12 verdict {VERDICT_REDRAW}`:", "", "```",
                text.strip(), "```", ""]
    return out


def main():
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hopbench", default=os.path.join(here, "build", "hopbench"))
    ap.add_argument("--bench-dir", default=os.path.join(here, "build", "tests", "bench"))
    ap.add_argument("--out", default=os.path.join(here, "build", "nightly-figures"))
    ap.add_argument("--md", default=os.path.join(here, "docs", "nightly.md"))
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--terrains", type=int)
    ap.add_argument("--duration", type=float)
    ap.add_argument("--power-trials", type=int, default=400)
    ap.add_argument("--psi-seeds", type=int, default=60)
    ap.add_argument("--verdict-seeds", type=int, default=400)
    args = ap.parse_args()
    if not os.access(args.hopbench, os.X_OK):
        fail(f"no executable {args.hopbench} (build it, or pass --hopbench)")
    problem = md_target_problem(args.md, TITLE)  # before the minutes of batches, not after
    if problem:
        fail(problem)
    if args.seeds < 1:
        fail(f"--seeds {args.seeds}: at least 1")
    args.size = (["--terrains", str(args.terrains)] if args.terrains else []) + \
                (["--duration", str(args.duration)] if args.duration else [])
    if args.out == "" or (os.path.exists(args.out) and not os.path.isdir(args.out)):
        fail(f"--out {args.out!r}: not a folder")
    os.makedirs(args.out, exist_ok=True)
    d = lambda seed, reading, cand="base": os.path.join(args.out, f"s{seed}", f"{reading}-{cand}")

    for seed in range(1, args.seeds + 1):
        for r, (_, keys) in READINGS.items():
            run_batch(args, d(seed, r), seed, keys)
    for cname, (_, ckeys, readings) in CANDIDATES.items():
        for r in readings:
            run_batch(args, d(1, r, cname), 1, READINGS[r][1] + ckeys)
    null = {}  # seed: (the unjittered batch, its re-runs of jitter_seed 0 and 1)
    for seed in range(1, args.seeds + 1):
        reruns = [d(1, "G", "jitter") if seed == 1 and k == 0 else d(seed, "G", f"null{k}") for k in (0, 1)]
        for k, path in enumerate(reruns):
            if path != d(1, "G", "jitter"):
                run_batch(args, path, seed, [NULL_JITTER, f"batch.jitter_seed={k}"])
        null[seed] = (d(seed, "G"), reruns[0], reruns[1])

    per_seed = {s: {r: batch_facts(d(s, r)) for r in READINGS} for s in range(1, args.seeds + 1)}
    for s in per_seed:  # the posterior reading changes boundaries.csv only (docs/evaluation.md)
        grid_runs, post_runs = (os.path.join(d(s, r), "runs.csv") for r in ("G", "P"))
        if not filecmp.cmp(grid_runs, post_runs, shallow=False):
            fail(f"{d(s, 'P')}/runs.csv differs from {d(s, 'G')}/runs.csv: the reading changed the runs")
    sens = {}
    for cname, (_, _, readings) in CANDIDATES.items():
        for r in readings:
            sens[(r, cname)] = (batch_facts(d(1, r, cname)), compare(args, d(1, r), d(1, r, cname)))
    man = per_seed[1]["G"]["man"]
    size = " ".join(args.size) or "the default size"
    lines = [TITLE, "",
             "<!-- generated by scripts/nightly_figures.py: edits are overwritten -->", "",
             f"Generated by `scripts/nightly_figures.py` at commit {man['git_commit']} (hopbench "
             f"{man['version']}, {size}, {args.seeds} seeds): every figure below is from the batches it "
             "ran. Do not edit by hand; run the script again (about 35 minutes on 2 cores). "
             "docs/evaluation.md says what the figures mean.", "",
             "## The default batch", ""] + page_default(per_seed[1]) + \
            ["", "## What compare flags", ""] + page_sensitivity(per_seed[1], sens) + \
            ["", "## Re-runs that change nothing", ""] + page_null(args, null) + \
            ["", "## d50 intervals over seeds", ""] + page_seeds(per_seed) + \
            ["", "## Power (models of seed 1's grid batch)", ""] + page_power(args, d(1, "G"))
    write_table(args.md, "\n".join(lines).rstrip() + "\n")
    print(f"nightly_figures: wrote {args.md}", file=sys.stderr)


if __name__ == "__main__":
    main()
