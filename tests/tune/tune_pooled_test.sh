#!/usr/bin/env bash
# tune_pooled_test.sh HOPBENCH SOURCE_DIR SCRATCH: scripts/feet_pooled.py (docs/tuning.md, "Pooled over
# several searches") on two small tunes of feet-tuned.toml, one by the simplex and one by CMA-ES: its
# objective is the tune's (every evaluation of both tune.csv scored again from its runs.csv); each
# foot runs every tune's pick of every foot on the selection terrains, and keeps the one of least
# objective there; the ranking batch holds the kept values; a training or held-out seed, a tune of
# another scenario, an --out that is not its own, or a second process there exits 2 and writes nothing;
# run again, it resumes to the same selection.
set -u
hop="$1"; src="$2"; scratch="$3"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
say() { echo "FAIL: $*"; fail=1; }
pooled=("$src/scripts/feet_pooled.py" --hopbench "$hop" --threads 2)

args=(tune "$src/data/scenarios/feet-tuned.toml" --threads 2 --set tune.budget=4 --set tune.terrains=3
      --set tune.validation_terrains=4 --set tune.tiebreak_terrains=0 --set batch.duration_s=5)
"$hop" "${args[@]}" --out nm > nm.log 2>&1 || say "simplex tune: exit $? ($(tail -3 nm.log))"
"$hop" "${args[@]}" --set tune.optimizer=cmaes --set tune.population=2 --out cm > cm.log 2>&1 ||
  say "cmaes tune: exit $? ($(tail -3 cm.log))"
"$hop" "${args[@]}" --set batch.duration_s=6 --out other > other.log 2>&1 || say "other tune: exit $?"

for seed in 1001 2002; do  # feet-tuned.toml's training and held-out seeds
  out=$(python3 "${pooled[@]}" --out bad-$seed --seed $seed nm cm 2>&1); rc=$?
  [ "$rc" = 2 ] || say "--seed $seed: exit $rc, not 2 ($out)"
  grep -qF "seed" <<<"$out" || say "--seed $seed: the message names no seed: $out"
  [ ! -e bad-$seed ] || say "--seed $seed: bad-$seed was written"
done
out=$(python3 "${pooled[@]}" --out bad-other nm other 2>&1); rc=$?
[ "$rc" = 2 ] || say "a tune of another scenario: exit $rc, not 2 ($out)"
grep -qF "batch.duration_s" <<<"$out" || say "a tune of another scenario: the message names no key: $out"
[ ! -e bad-other ] || say "a tune of another scenario: bad-other was written"

# --out: "", a file, a fifo, a dangling link, a folder of the user's: exit 2, nothing replaced or written
echo mine > file.txt; mkfifo fifo; ln -s nowhere dangling; mkdir users; echo mine > users/notes.txt
for o in "" file.txt fifo dangling users; do
  out=$(timeout 60 python3 "${pooled[@]}" --out "$o" nm cm 2>&1); rc=$?
  [ "$rc" = 2 ] || say "--out '$o': exit $rc, not 2 ($out)"
  grep -qF -- "--out" <<<"$out" || say "--out '$o': the message names no --out: $out"
done
[ "$(cat file.txt)" = mine ] && [ "$(ls users)" = notes.txt ] && [ "$(cat users/notes.txt)" = mine ] ||
  say "--out: a user's file was changed"
[ -p fifo ] && [ -L dangling ] && [ ! -e nowhere ] || say "--out: the fifo or the dangling link was changed"

python3 "${pooled[@]}" --out p --terrains 5 nm cm > p.log 2>&1 || say "feet_pooled.py: exit $? ($(tail -3 p.log))"
# a second process on the folder while one holds it: exit 2
out=$(python3 -c 'import fcntl, subprocess, sys
fh = open("p/.feet_pooled", "a"); fcntl.flock(fh, fcntl.LOCK_EX)
r = subprocess.run(sys.argv[1:], capture_output=True, text=True); print(r.returncode, r.stderr)' \
  python3 "${pooled[@]}" --out p --terrains 5 nm cm 2>&1)
[ "${out%% *}" = 2 ] && grep -qF "another feet_pooled.py runs there" <<<"$out" ||
  say "a second process on p: $out"
# run again on its own folder: both batches resume, the same selection
cp p/selection.csv first-selection.csv
python3 "${pooled[@]}" --out p --terrains 5 nm cm > p2.log 2>&1 || say "again on p: exit $? ($(tail -3 p2.log))"
cmp -s first-selection.csv p/selection.csv || say "again on p: another selection.csv"
[ -f p/selection.csv ] || { say "no selection.csv ($(tail -3 p.log))"; exit 1; }
grep -q "pooled over 2 tunes" p.log || say "no ranking printed: $(tail -3 p.log)"

python3 - "$src/scripts" <<'PY' || fail=1
import csv, os, sys, tomllib
sys.path.insert(0, sys.argv[1])
import feet_pooled as P
bad = []
# the script's objective is the tune's: every evaluation of both tunes, scored again
for t in ("nm", "cm"):
    cfg = tomllib.load(open(os.path.join(t, "tune-config.toml"), "rb"))
    full = cfg["controller"]["desired_speed"] * cfg["batch"]["duration_s"]
    rows = list(csv.DictReader(open(os.path.join(t, "tune.csv"))))
    for foot in cfg["tune"]["feet"]:
        for e, r in enumerate([r for r in rows if r["foot"] == foot], 1):
            runs = list(csv.DictReader(open(os.path.join(t, foot, "evals", f"{e:04d}", "runs.csv"))))
            got = P.objective(runs, full, cfg["tune"]["distance_weight"])[0]
            if abs(got - float(r["objective"])) > 1e-6:
                bad.append(f"{t} {foot} {e}: objective {got} from runs.csv, {r['objective']} in tune.csv")
sel = list(csv.DictReader(open("p/selection.csv")))
names = [f"t{i}{f}" for i in (1, 2) for f in "ABC"]
for foot in "ABC":
    mine = [r for r in sel if r["foot"] == foot]
    if [r["candidate"] for r in mine] != names:
        bad.append(f"{foot}: candidates {[r['candidate'] for r in mine]}, not {names}")
    kept = [r for r in mine if r["kept"] == "1"]
    low = min(mine, key=lambda r: float(r["objective"]))  # the first of the least
    if len(kept) != 1 or kept[0] is not low:
        bad.append(f"{foot}: kept {[r['candidate'] for r in kept]}, the least objective is {low['candidate']}")
    runs = [r for r in csv.DictReader(open("p/selection/runs.csv")) if r["foot"] == foot]
    for r in mine:
        n = sum(x["variant"] == r["candidate"] for x in runs)
        if n != 5 or int(r["runs"]) != 5:
            bad.append(f"{foot} {r['candidate']}: {n} runs, {r['runs']} in selection.csv, not 5")
    # the ranking batch's variant for the foot holds the kept candidate's values
    pick = kept[0]["candidate"] if kept else None
    tune = {"1": "nm", "2": "cm"}[pick[1]] if pick else None
    if pick:
        row = P.FT.best_within(list(csv.DictReader(open(os.path.join(tune, "tune.csv")))), pick[2], 10**6)
        rank = tomllib.load(open("p/ranking.toml", "rb"))
        var = [v for v in rank["variants"] if v["name"] == f"tuned{foot}"][0]
        for k, v in row.items():
            if k.startswith("controller.") and v and abs(var["controller"][k[11:]] - float(v)) > 1e-12:
                bad.append(f"ranking.toml tuned{foot}: {k} = {var['controller'][k[11:]]}, {pick}'s {v}")
sc = tomllib.load(open("p/selection/config.toml", "rb"))["batch"]
if (sc["seed"], sc["terrains"]) != (3003, 5):
    bad.append(f"selection batch: seed {sc['seed']}, {sc['terrains']} terrains, not 3003 and 5")
rc = tomllib.load(open("p/ranking/config.toml", "rb"))["batch"]
if (rc["seed"], rc["terrains"]) != (2002, 4):
    bad.append(f"ranking batch: seed {rc['seed']}, {rc['terrains']} terrains, not the held-out 2002 and 4")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
exit $fail
