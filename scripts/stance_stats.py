#!/usr/bin/env python3
"""Per-stance figures from replay traces: how many stances reach the leg's lower hard stop, and
the peak ground force.

Usage: scripts/stance_stats.py [--stop-length M] [--load N] TRACE.csv ...

TRACE.csv comes from `hopbench replay DIR --terrain I --foot F --trace TRACE.csv --strobe-ms 1`
(sample every physics step: the stop impact lasts a few ms). A stance starts when the ground force
`fn` exceeds --load (default 20 N, controller.touchdown_load) and ends when it has stayed below it
for 50 ms (so a bounce at touchdown is one stance). A stance reaches the stop when `leg_length`
comes within 5 mm of --stop-length (default 0.70 m = hopper.leg_rest_length - hopper.leg_travel).
"""
import argparse
import csv
import sys


def stances(path, load):
    """(min leg length, peak ground force) of each stance of one trace."""
    out = []
    cur = None       # [min length, peak force] of the open stance
    last_loaded = None
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            t, fn, length = float(row["t"]), float(row["fn"]), float(row["leg_length"])
            if fn > load:
                if cur is None or t - last_loaded > 0.05:
                    if cur is not None:
                        out.append(tuple(cur))
                    cur = [length, fn]
                cur[0] = min(cur[0], length)
                cur[1] = max(cur[1], fn)
                last_loaded = t
    if cur is not None:
        out.append(tuple(cur))
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop-length", type=float, default=0.70, help="leg length at the lower stop, m")
    ap.add_argument("--load", type=float, default=20.0, help="ground force that starts a stance, N")
    ap.add_argument("traces", nargs="+")
    a = ap.parse_args(argv[1:])
    all_st = []
    for p in a.traces:
        try:
            all_st += stances(p, a.load)
        except (OSError, KeyError, ValueError) as e:
            print("stance_stats: %s: %s" % (p, e), file=sys.stderr)
            return 2
    if not all_st:
        print("stance_stats: no stance in the traces", file=sys.stderr)
        return 2
    at_stop = sum(1 for m, _ in all_st if m < a.stop_length + 0.005)
    peaks = sorted(p for _, p in all_st)
    print("stances %d; reaching the lower stop %d (%.2f); peak ground force median %.0f N, 90th percentile %.0f N"
          % (len(all_st), at_stop, at_stop / len(all_st), peaks[len(peaks) // 2], peaks[int(0.9 * (len(peaks) - 1))]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
