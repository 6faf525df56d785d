#!/usr/bin/env python3
"""Which rows of `hopbench compare`'s CSVs differ, in either direction.

Usage: scripts/compare_verdicts.py COMPARE.csv [COMPARE_BOUNDARIES.csv ...]

Prints "FOOT/VARIANT CLASS VERDICT" for every row whose verdict is not no_difference, joined by
"; ", and nothing when none differs. compare's exit status is about regressions only (exit 1 when
the candidate falls significantly more often or its d50 is lower); a candidate that falls
significantly less ("improvement") differs from the baseline as much, which is what a step study
(scripts/step-study) must see. A file that does not exist is skipped (compare writes the boundaries
only when both batches have difficulty levels).
"""
import csv
import os
import sys

SAME = ("no_difference", "")


def differing(paths):
    """The (label, class, verdict) of every row of the CSVs at paths whose verdict is not no_difference."""
    out = []
    for path in paths:
        if not os.path.exists(path):
            continue
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                verdict = row.get("verdict", "")
                if verdict not in SAME:
                    out.append(("%s/%s" % (row["foot"], row["variant"]), row["terrain_class"], verdict))
    return out


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    print("; ".join("%s %s %s" % d for d in differing(argv[1:])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
