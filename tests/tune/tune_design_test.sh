#!/usr/bin/env bash
# tune_design_test.sh HOPBENCH SOURCE_DIR SCRATCH: data/scenarios/feet-design-tuned.toml, a tune of
# each foot's controller and mechanism, at a tiny size. Each foot's tune moves its own feet.X keys and
# never another foot's; every evaluation runs its candidate's mechanical values, each of which
# changes the runs; the best candidate's values are what best.toml and the held-out batch's "tuned"
# variant hold. feet-margin-tuned.toml, the same on difficulty levels, spreads its terrains over them.
set -u
hop="$1"; src="$2"; scratch="$3"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
say() { echo "FAIL: $*"; fail=1; }

# 18 evaluations: Nelder-Mead's first simplex steps along every one of C's 16 keys
"$hop" tune "$src/data/scenarios/feet-design-tuned.toml" --out t --threads 2 --set tune.budget=18 \
  --set tune.terrains=2 --set tune.validation_terrains=2 --set batch.duration_s=3 > t.log 2>&1 ||
  say "tune: exit $? ($(tail -3 t.log))"
[ -f t/tune.csv ] || { say "no tune.csv"; exit 1; }

# per foot: its own keys filled and moved at least once, the other feet's empty
python3 - t/tune.csv <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
bad = []
for foot in "ABC":
    mine = [r for r in rows if r["foot"] == foot]
    if len(mine) != 18:
        bad.append(f"foot {foot}: {len(mine)} evaluations, not 18")
        continue
    for key in (k for k in rows[0] if k.startswith("feet.")):
        values = {r[key] for r in mine}
        if key.startswith(f"feet.{foot}."):
            if "" in values or len(values) < 2:
                bad.append(f"foot {foot}: {key} not tuned ({sorted(values)[:3]})")
        elif values != {""}:
            bad.append(f"foot {foot}: another foot's {key} has values {sorted(values)[:3]}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY

# foot C: every evaluation ran its row's mechanical values; two evaluations that differ in one key
# alone (a simplex step along it, from whichever vertex) run differently; the best row's values are
# those of best.toml and the held-out "tuned" variant
"$hop" config t/C/best.toml > best-resolved.toml 2>&1 || say "hopbench config t/C/best.toml: exit $?"
python3 - t best-resolved.toml <<'PY' || fail=1
import csv, filecmp, os, sys, tomllib
t, resolved = sys.argv[1], sys.argv[2]
rows = [r for r in csv.DictReader(open(os.path.join(t, "tune.csv"))) if r["foot"] == "C"]
keys = [k for k in rows[0] if k.startswith("feet.C.")]
bad = []
def same(a, b):
    return abs(float(a) - float(b)) <= 1e-6 * max(1.0, abs(float(b)))
def variant(path, name):
    return [v for v in tomllib.load(open(path, "rb"))["variants"] if v["name"] == name][0]["feet"]["C"]
for i, r in enumerate(rows, 1):
    held = variant(os.path.join(t, "C", "evals", f"{i:04d}", "config.toml"), "candidate")
    bad += [f"evaluation {i}: {k} = {held[k[7:]]}, its row {r[k]}" for k in keys if not same(held[k[7:]], r[k])]
runs = lambda i: os.path.join(t, "C", "evals", f"{i:04d}", "runs.csv")
tuned_keys = [j for j in rows[0] if j.startswith("controller.")] + keys
for k in keys:  # two evaluations apart in k alone (a step of the simplex along k)
    pair = next(((i, j) for i in range(len(rows)) for j in range(i + 1, len(rows))
                 if not same(rows[i][k], rows[j][k]) and all(same(rows[i][o], rows[j][o]) for o in tuned_keys if o != k)),
                None)
    if pair is None:
        bad.append(f"no two evaluations differ in {k} alone")
    elif filecmp.cmp(runs(pair[0] + 1), runs(pair[1] + 1), shallow=False):
        bad.append(f"{k} = {rows[pair[0]][k]} and {rows[pair[1]][k]} (evaluations {pair[0] + 1}, {pair[1] + 1}) run alike")
best = min(enumerate(rows), key=lambda e: (float(e[1]["objective"]), e[0]))[1]
got = tomllib.load(open(resolved, "rb"))["feet"]["C"]
tuned = variant(os.path.join(t, "C", "validation", "config.toml"), "tuned")
for what, d in (("best.toml", got), ("the held-out batch's tuned variant", tuned)):
    bad += [f"{what}: {k} = {d[k[7:]]}, the best row {best[k]}" for k in keys if not same(d[k[7:]], best[k])]
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY

# feet-margin-tuned.toml, the same tune on difficulty levels up to 40 deg: feet-design-tuned.toml with
# its three level keys and a budget of 360 set, nothing else (so the two cannot drift apart); its
# training and held-out terrains spread over the 11 levels, the steepest beyond the paper's 28 deg
"$hop" config "$src/data/scenarios/feet-design-tuned.toml" --set batch.levels=11 --set terrain.max_grade_deg=45 \
  --set terrain.difficulty.hills_grade_max_span_deg=32 --set tune.budget=360 > design-on-levels.toml 2>&1 ||
  say "config: exit $?"
"$hop" config "$src/data/scenarios/feet-margin-tuned.toml" > margin.toml 2>&1 || say "config: exit $?"
cmp -s design-on-levels.toml margin.toml ||
  say "feet-margin-tuned.toml is not feet-design-tuned.toml on levels: $(diff design-on-levels.toml margin.toml | head -4)"
"$hop" tune "$src/data/scenarios/feet-margin-tuned.toml" --out m --threads 2 --set tune.feet=C --set tune.budget=2 \
  --set tune.terrains=11 --set tune.validation_terrains=11 --set batch.duration_s=3 > m.log 2>&1 ||
  say "margin tune: exit $? ($(tail -3 m.log))"
python3 - m <<'PY' || fail=1
import csv, os, sys
bad = []
for part in ("evals/0001", "validation"):
    rows = list(csv.DictReader(open(os.path.join(sys.argv[1], "C", part, "terrains.csv"))))
    levels = sorted({round(float(r["difficulty"]), 1) for r in rows})
    if levels != [round(0.1 * k, 1) for k in range(11)]:
        bad.append(f"{part}: difficulties {levels}, not the 11 levels")
    steep = max(float(r["max_slope_deg"]) for r in rows if float(r["difficulty"]) == 1.0)
    if not 34 <= steep <= 40:
        bad.append(f"{part}: the steepest slope at d = 1 is {steep} deg, not up to 40")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
exit $fail
