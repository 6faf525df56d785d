#!/usr/bin/env python3
"""Measure the paper's findings from hopbench scenario outputs and write docs/reproduction.md.

Usage: reproduce_table.py OUTROOT [--md FILE]
       reproduce_table.py --list        (the scenario names, one per line, in table order)
       reproduce_table.py --list-tunes  (the tune scenarios' names, one per line: repro_tuned.TUNES)
       reproduce_table.py --check-md FILE   (exit 2 with a message unless --md FILE may be written)
--md FILE is written only where it creates a file or replaces a table this script wrote (a regular
file whose first line is the table's title): never an empty path, a directory, a symlink, a fifo or
device, or another file. It is written whole, through a temporary file in the same directory renamed
over it, so a second writer or a crash never leaves half a table.
OUTROOT holds one run directory per scenario: hill-climb/, slippery/, feet/ (each written by
`hopbench run data/scenarios/NAME.toml --out OUTROOT/NAME`, then `hopbench subsets OUTROOT/NAME`),
and feet-tuned/ and feet-design-tuned/, tune folders (repro_tuned.py; their rows say how to make them
when they are missing).
Every figure in the table comes from runs.csv, summary.csv, comparisons.csv, subsets.csv, the tune's
files and config.toml; nothing is typed in, and nothing is computed here.

The script reads, the tool decides: fall rates with their Wilson intervals, slips, torque-limited
share, mean distance, median stride CV and chaotic share come from summary.csv; the paired fall
comparisons (McNemar exact, Holm) from comparisons.csv; every statistic over a subset (falls on a
climb, strides on ascents and the flat, errors and slips near a crest, paired differences, with
their intervals and exact McNemar p) from subsets.csv, with the rules that draw the subsets
(docs/evaluation.md, "Subset statistics"). Every test is decided at the batch's eval.alpha
(config.toml); a comparison of comparisons.csv is decided on its Holm-adjusted p, as its verdict is;
a test over a subset is one test, on its p_exact, not adjusted, and says so in its row.

What a row cannot say by itself (why a claim does not hold, what limits one that does) is written in
docs/reproduction-notes.md beside the command that measures it; the table points to the entry.

The modules: repro_data.py reads a scenario's files and formats their figures,
repro_findings.py the claims (hill_climb(), slippery(), slippery_sweep() and feet() return lists of
Claim records), this file the table. tests/paper/paper_check.py uses the same functions to assert the
findings (or the measured deviation from them).
"""
import json
import os
import re
import sys

# the readers, statistics and claims, importable from here too (tests/paper/paper_check.py)
from repro_data import *  # noqa: F401,F403
from repro_findings import *  # noqa: F401,F403
from repro_c_features import c_features
# the rows of the feet at their own tuning, from tune folders (OUTROOT/feet-tuned, ...), not runs
import repro_tuned

# the table's first line; a file that begins with it is a table this script wrote (write_table)
TABLE_TITLE = "# Reproduction of Nagle (1995), anti-slip control"
# the notes and caveats of the table's rows (read_notes)
NOTES_DOC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "reproduction-notes.md")


# the table ------------------------------------------------------------------------------------

SCENARIOS = [
    ("1. Hill climb", "hill-climb", lambda r: hill_climb(r)),
    ("1a. Hill climb, default gains (control)", "hill-climb-default-gains", lambda r: hill_climb(r)),
    ("1b. Hill climb, wet clay", "hill-climb-wet", lambda r: hill_climb(r, "A")),
    ("1c. Hill climb, 26–32° on dry clay (foot A)", "hill-climb-steep", lambda r: hill_climb(r, "A")),
    ("2. Slippery", "slippery", lambda r: slippery(r, SLIPPERY_FOOT)),
    ("2a. Slippery, K from 0.10 to 0.20", "slippery-k-sweep", lambda r: slippery_sweep(r, SLIPPERY_FOOT)),
    ("2b. Slippery, a balance arm of 10 kg·m² (Raibert's)", "slippery-heavy-arm", lambda r: slippery(r, SLIPPERY_FOOT)),
    ("2c. Slippery, the 10 kg·m² arm landing at the ground's speed", "slippery-heavy-arm-matched",
     lambda r: slippery(r, SLIPPERY_FOOT)),
    ("3. Feet", "feet", lambda r: feet(r)),
    ("3a. Feet, 20–28° hills", "feet-steep", lambda r: feet(r)),
    ("3c. Foot C, one feature at a time", "c-ablation", lambda r: c_features(r)),
]
# the rows of the feet at their own tuning (3b) follow this scenario's
TUNED_AFTER = "feet-steep"
# the foot of the slippery scenario (the one the scenario runs)
SLIPPERY_FOOT = "A"


def all_claims(root):
    """(title, scenario name, claims) of every scenario under root, in table order."""
    return [(title, name, fn(load(os.path.join(root, name)))) for title, name, fn in SCENARIOS]


def _cell(s):
    """Text for one cell of a markdown table."""
    return s.replace("|", "\\|").replace("\n", " ")


def _commits(root):
    """The hopbench commits the scenario outputs were built from (manifest.json), each once, "?" if unknown."""
    commits = []
    for _, name, _ in SCENARIOS:
        try:
            with open(os.path.join(root, name, "manifest.json")) as f:
                c = json.load(f).get("git_commit", "?")
        except OSError:
            c = "?"
        if c not in commits:
            commits.append(c)
    return commits


def markdown(root, notes=None, caveats=None):
    """docs/reproduction.md from the scenario outputs under root; notes by "scenario:key" or "key"
    (shown when the claim does not hold), caveats by "scenario:key" (shown when it does)."""
    notes = notes or {}
    caveats = caveats or {}
    lines = [
        TABLE_TITLE,
        "",
        "Generated by `scripts/reproduce` (`scripts/reproduce_table.py`) from the scenario outputs; do not edit by hand.",
        "Intervals are 95 %: Wilson for rates, mean ± 1.96·SE for means; paired comparisons are McNemar exact,",
        "decided at each batch's `eval.alpha` (its config.toml): the tool's on their Holm-adjusted p (comparisons.csv),",
        "a test over a subset alone. Notes and caveats: docs/reproduction-notes.md, with the commands that measure them.",
        "Built from hopbench commit(s) %s (manifest.json). Reproduce one scenario with"
        % ", ".join("`%s`" % c for c in _commits(root)),
        "`build/hopbench run data/scenarios/NAME.toml --out OUT/NAME`, all of them and this page with `scripts/reproduce`.",
        "",
        "| finding | the paper | measured | reproduced | command |",
        "|---|---|---|---|---|",
    ]
    for title, name, claims in all_claims(root):
        for c in claims:
            verdict = "yes" if c.holds else "**no**"
            if c.holds:
                note = caveats.get(name + ":" + c.key, "")
            else:
                note = notes.get(name + ":" + c.key, notes.get(c.key, ""))
            meas = c.measured + ((" — " + note) if note else "")
            lines.append("| %s `%s` | %s | %s | %s | `hopbench run data/scenarios/%s.toml --out OUT/%s` |" % (
                title, c.key, _cell(c.paper), _cell(meas), verdict, name, name))
        if name == TUNED_AFTER:
            lines.extend(repro_tuned.table_rows(root, _cell, notes, caveats))
    lines.append("")
    return "\n".join(lines)


def read_notes(path=NOTES_DOC):
    """(notes, caveats) of docs/reproduction-notes.md: for each "### scenario:claim" heading under
    "## Notes" (claims that do not hold) or "## Caveats" (claims that hold), the pointer the table
    shows in that claim's row."""
    found = {"Notes": {}, "Caveats": {}}
    part = None
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"## (Notes|Caveats)\s*$", line)
            if m:
                part = m.group(1)
                continue
            m = re.match(r"### (\S+:\S+)\s*$", line)
            if m and part:
                found[part][m.group(1)] = "%s: docs/reproduction-notes.md, `%s`" % (part[:-1].lower(), m.group(1))
    return found["Notes"], found["Caveats"]


def md_target_problem(path, title=TABLE_TITLE):
    """Why a page may not be written to path (a message naming it), or None if it may: a new file, or
    one whose first line is title (a page this script, or scripts/nightly_figures.py, wrote)."""
    if path == "":
        return "--md: an empty path"
    if os.path.islink(path):
        return "--md %s: a symlink (not followed; name the file itself)" % path
    if os.path.isdir(path):
        return "--md %s: a directory" % path
    parent = os.path.dirname(path) or "."
    if not os.path.isdir(parent):
        return "--md %s: its directory %s does not exist" % (path, parent)
    if os.path.exists(path):
        if not os.path.isfile(path):
            return "--md %s: not a regular file (a fifo, socket or device)" % path
        try:
            with open(path, encoding="utf-8", errors="replace") as f:
                first = f.readline().rstrip("\n")
        except OSError as e:
            return "--md %s: cannot be read (%s)" % (path, e.strerror)
        if first != title:
            return "--md %s: a file that is not a table this script wrote; it is not replaced" % path
    return None


def write_table(path, md):
    """Writes md to path whole (a temporary file in its directory, renamed over it); the caller has
    checked path with md_target_problem."""
    import tempfile
    fd, tmp = tempfile.mkstemp(prefix=".reproduction-", suffix=".md.tmp", dir=os.path.dirname(path) or ".")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(md)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main(argv):
    """The command line (see the module's docstring)."""
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    if argv[1] == "--list":
        print("\n".join(name for _, name, _ in SCENARIOS))
        return 0
    if argv[1] == "--list-tunes":
        print("\n".join(t.name for t in repro_tuned.TUNES))
        return 0
    if argv[1] == "--check-md":
        problem = md_target_problem(argv[2]) if len(argv) >= 3 else "--check-md needs a path"
        if problem:
            print("reproduce_table: " + problem, file=sys.stderr)
            return 2
        return 0
    root = argv[1]
    target = argv[3] if len(argv) >= 4 and argv[2] == "--md" else None
    if target is not None:
        problem = md_target_problem(target)
        if problem:
            print("reproduce_table: " + problem, file=sys.stderr)
            return 2
    md = markdown(root, *read_notes())
    if target is None:
        sys.stdout.write(md)
        return 0
    # checked again just before writing: the path may have changed while the table was computed
    problem = md_target_problem(target)
    if problem:
        print("reproduce_table: " + problem, file=sys.stderr)
        return 2
    write_table(target, md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
