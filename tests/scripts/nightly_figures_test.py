#!/usr/bin/env python3
"""Test of scripts/nightly_figures.py on a small batch: the page's figures are the batches' own,
--reuse runs nothing again, and a page or folder it did not write is refused before any batch runs.

Usage: nightly_figures_test.py HOPBENCH BENCH_DIR SOURCE_DIR WORK_DIR
"""
import csv
import os
import re
import shutil
import subprocess
import sys

SMALL = ["--seeds", "1", "--terrains", "36", "--duration", "12", "--power-trials", "3", "--psi-seeds", "2",
         "--verdict-seeds", "2"]


def run(script, hopbench, bench, out, md, extra=()):
    cmd = [sys.executable, script, "--hopbench", hopbench, "--bench-dir", bench, "--out", out, "--md", md]
    p = subprocess.run(cmd + SMALL + list(extra), capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def falls_of(runs_csv):
    with open(runs_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    return {ft: sum(r["outcome"] == "fell" for r in rows if r["foot"] == ft) for ft in "ABC"}


def check(bad, ok, what, detail=""):
    if not ok:
        print(f"FAIL {what} {detail}")
    return bad + (not ok)


def main(argv):
    hopbench, bench, src, work = argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    script = os.path.join(src, "scripts", "nightly_figures.py")
    out, md = os.path.join(work, "out"), os.path.join(work, "nightly.md")
    bad = 0

    rc, log = run(script, hopbench, bench, out, md)
    bad = check(bad, rc == 0, "first run", log[-2000:])
    page = open(md).read() if os.path.exists(md) else ""
    for section in ("# The nightly batch, measured", "## The default batch", "## What compare flags",
                    "## Re-runs that change nothing", "## d50 intervals over seeds",
                    "## Power (models of seed 1's grid batch)"):
        bad = check(bad, section in page, "section", section)
    # the grid row's falls are runs.csv's
    f = falls_of(os.path.join(out, "s1", "G-base", "runs.csv"))
    want = f"| grid, logistic fit | A {f['A']}, B {f['B']}, C {f['C']} of 36 |"
    bad = check(bad, want in page, "grid falls", want)
    # gains 30 % lower fall more than the baseline, and the page says so for the grid
    g = falls_of(os.path.join(out, "s1", "G-gains", "runs.csv"))
    bad = check(bad, sum(g.values()) > sum(f.values()), "gains fall more", f"{g} vs {f}")
    want = "falls " + ", ".join(f"{ft} {f[ft]} → {g[ft]}" for ft in "ABC") + " of 36"
    bad = check(bad, want in page, "gains falls on the page", want)
    bad = check(bad, re.search(r"hopbench_psi_power G 2 0\.2`:\n\n```\nsampler,shift", page) is not None,
                "psi power table")
    bad = check(bad, re.search(r"hopbench_psi_power G 2 0\.1 12 verdict 0\.7`:\n\n```\nsampler,reading,shift,seeds,redraw,"
                               r"(.|\n)*\ngrid,logistic,0\.10,2,0\.70,(.|\n)*\nadaptive,adaptive,0\.10,2,0\.70,"
                               r"(.|\n)*\nreplayed,adaptive,0\.10,2,0\.70,", page)
                is not None, "psi power verdict table")

    # --reuse: no batch runs again (their manifests stay as they were), the page is written again
    manifest = os.path.join(out, "s1", "A-k05", "manifest.json")
    before = os.stat(manifest).st_mtime_ns
    os.remove(md)
    rc, log = run(script, hopbench, bench, out, md, ["--reuse"])
    bad = check(bad, rc == 0 and os.path.exists(md), "reuse", log[-2000:])
    bad = check(bad, os.stat(manifest).st_mtime_ns == before, "reuse ran a batch again")
    bad = check(bad, " run --seed" not in log, "reuse logged a run", log[-2000:])

    # without --reuse, batches that exist are refused (exit 2), the page untouched
    rc, log = run(script, hopbench, bench, out, md)
    bad = check(bad, rc == 2 and "exists" in log, "existing batches refused", f"rc {rc}: {log[-500:]}")

    # a page this script did not write: refused before any batch, the file as it was
    user = os.path.join(work, "notes.md")
    with open(user, "w") as fh:
        fh.write("# my notes\n")
    fresh = os.path.join(work, "fresh")
    rc, log = run(script, hopbench, bench, fresh, user)
    bad = check(bad, rc == 2 and "not replaced" in log, "user page refused", f"rc {rc}: {log[-500:]}")
    bad = check(bad, open(user).read() == "# my notes\n", "user page changed")
    bad = check(bad, not os.path.exists(os.path.join(fresh, "s1")), "a batch ran before the refusal")

    # an --out that is a file: refused, the file as it was
    rc, log = run(script, hopbench, bench, user, md)
    bad = check(bad, rc == 2 and "not a folder" in log, "file as --out refused", f"rc {rc}: {log[-500:]}")
    bad = check(bad, open(user).read() == "# my notes\n", "file given as --out changed")

    if bad == 0:
        shutil.rmtree(work, ignore_errors=True)
        print("ok")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
