#!/usr/bin/env python3
"""CTest check of the paper's trends on terrains written outside the project's terrain generator.

Usage: external_terrains_check.py HOPBENCH SOURCE_DIR OUT_DIR

The paper scenarios run on terrains from hopbench's own (CGAL) generator. Here the profiles come from
the few formulas below instead, written as `--terrain-file` CSVs (the format of terrains/T*.csv), and
the same scenarios run on them:
- hill climb (data/scenarios/hill-climb.toml): 288 profiles of clay (mu_s 0.9, mu_k 0.7) with an 8 m
  run-up, then sharp-crested hills, each side 4-10 m long at 12-22 deg, with 2-6 m of flat between;
  ground stiffness 120-200 kN/m and restitution 0-0.1 per profile (288: on the first 144 the
  interval of the extra slip distance per metre had its lower end within 0.001 m/m of 0 at every
  contact step tried, docs/controller.md);
- slippery K sweep (data/scenarios/slippery-k-sweep.toml): 48 flat 700 m profiles of mu_s 0.20,
  mu_k 0.10, stiffness 120-200 kN/m.
The claims checked on them (scripts/reproduce_table.py's, as in docs/reproduction.md):
hill.no_anti_slip_falls_on_climb, hill.no_anti_slip_slips_and_falls (finding 1: without the
constraint the climb slips and falls) and slippery.falls_above_sliding_friction (finding 2: a K
above the sliding friction falls). Each must come out as it does on the generator's terrains
(paper_check.EXPECTED), so that no verdict of the table is an artefact of the generator: today the
two hill rows hold and the sweep's does not (with the layer's 0.01 rad cone margin K 0.11 holds a
cone of 0.0999, below the sliding friction, and the falls start at 0.12). Exit 0 when every verdict
agrees, 1 otherwise.
(docs/controller.md, "The paper's trends on terrains from outside the generator", has the figures,
and those of hills with flat tops, on which the falls trend is weaker.)
"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paper_check import EXPECTED, scenario_claims  # noqa: E402

HEADER = "x0,y0,x1,y1,mu_s,mu_k,restitution,stiffness,damping\n"


def write_profile(path, points, mu_s, mu_k, restitution, stiffness):
    """One terrain CSV: the polyline through points, one material."""
    with open(path, "w") as f:
        f.write(HEADER)
        for (x0, y0), (x1, y1) in zip(points, points[1:]):
            f.write("%.4f,%.4f,%.4f,%.4f,%g,%g,%.3f,%.1f,2000\n" % (x0, y0, x1, y1, mu_s, mu_k, restitution,
                                                                   stiffness))


def hill_profiles(out, n=288, seed=20261218):
    """Sharp-crested hills on clay (see the module's docstring); returns the file paths."""
    rng = random.Random(seed)
    os.makedirs(out, exist_ok=True)
    paths = []
    for i in range(n):
        stiffness, restitution = rng.uniform(1.2e5, 2.0e5), rng.uniform(0.0, 0.1)
        x, y = 8.0, 0.0
        points = [(0.0, 0.0), (x, y)]
        while x < 60:
            for sign in (1, -1):  # up to the crest, then down
                run = rng.uniform(4, 10)
                x += run
                y += sign * run * math.tan(math.radians(rng.uniform(12, 22)))
                points.append((x, y))
            x += rng.uniform(2, 6)
            points.append((x, y))
        path = os.path.join(out, "hill%03d.csv" % i)
        write_profile(path, points, 0.9, 0.7, restitution, stiffness)
        paths.append(path)
    return paths


def slippery_profiles(out, n=48, seed=20261219):
    """Flat slippery ground, mu_s 0.20 and mu_k 0.10; returns the file paths."""
    rng = random.Random(seed)
    os.makedirs(out, exist_ok=True)
    paths = []
    for i in range(n):
        path = os.path.join(out, "slippery%02d.csv" % i)
        write_profile(path, [(0.0, 0.0), (8.0, 0.0), (700.0, 0.0)], 0.2, 0.1, 0.0, rng.uniform(1.2e5, 2.0e5))
        paths.append(path)
    return paths


CHECKS = [
    # (scenario, profile writer, claims whose verdict must be the generator's)
    ("hill-climb", hill_profiles, ["hill.no_anti_slip_falls_on_climb", "hill.no_anti_slip_slips_and_falls"]),
    ("slippery-k-sweep", slippery_profiles, ["slippery.falls_above_sliding_friction"]),
]


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    hopbench, src, out = argv[1:]
    bad = 0
    for scenario, profiles, keys in CHECKS:
        files = profiles(os.path.join(out, "external-terrains", scenario))
        extra = [arg for f in files for arg in ("--terrain-file", f)]
        claims = scenario_claims(hopbench, src, scenario, os.path.join(out, "external-" + scenario), extra)
        if claims is None:
            return 1
        for key in keys:
            c = claims.get(key)
            if c is None:
                print("MISSING %s" % key)
                bad += 1
                continue
            want = EXPECTED[scenario][key]
            print("%s %s: holds=%s (on the generator's terrains: %s); %s"
                  % ("ok  " if c.holds == want else "FAIL", key, c.holds, want, c.measured))
            bad += c.holds != want
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
