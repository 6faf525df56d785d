#!/usr/bin/env bash
# tune_tiebreak_test.sh HOPBENCH SOURCE_DIR SCRATCH: the tie-break of `hopbench tune` (docs/tuning.md,
# "The tie-break") on a small tune of feet-tuned.toml where several evaluations cross both training
# terrains: a seed shared with the training or held-out terrains exits 2 and writes nothing; each
# distinct candidate that shares the best objective runs again on the tie-break terrains, in its own
# batch; the best there is kept (best.toml, the held-out "tuned" variant); the files are the same at 1
# and 2 threads and after a kill mid-tie-break and its resume.
set -u
hop="$1"; src="$2"; scratch="$3"
rm -rf "$scratch"; mkdir -p "$scratch"; cd "$scratch" || exit 1
fail=0
say() { echo "FAIL: $*"; fail=1; }

args=(tune "$src/data/scenarios/feet-tuned.toml" --set tune.feet=B --set tune.budget=16 --set tune.terrains=2
      --set tune.validation_terrains=2 --set tune.tiebreak_terrains=8 --set tune.tiebreak_seed=3003
      --set batch.duration_s=4)

for seed in 1001 2002; do  # the training and the held-out seeds of feet-tuned.toml
  out=$("$hop" "${args[@]}" --set tune.tiebreak_seed=$seed --out bad-$seed 2>&1); rc=$?
  [ "$rc" = 2 ] || say "tiebreak_seed $seed: exit $rc, not 2 ($out)"
  grep -qF "tune.tiebreak_seed" <<<"$out" || say "tiebreak_seed $seed: the message names no key: $out"
  [ ! -e bad-$seed ] || say "tiebreak_seed $seed: bad-$seed was written"
done

"$hop" "${args[@]}" --out t2 --threads 2 > t2.log 2>&1 || say "tune at 2 threads: exit $? ($(tail -3 t2.log))"
"$hop" "${args[@]}" --out t1 --threads 1 > t1.log 2>&1 || say "tune at 1 thread: exit $? ($(tail -3 t1.log))"
[ -f t2/tiebreak.csv ] || { say "no tiebreak.csv ($(tail -3 t2.log))"; exit 1; }
for f in tune.csv tiebreak.csv B/best.toml B/validation/runs.csv; do
  cmp -s "t1/$f" "t2/$f" || say "$f differs at 1 and 2 threads"
done
grep -q "share the best objective 0 on the training terrains" t2.log || say "no tie-break warning: $(tail -3 t2.log)"

python3 - t2 <<'PY' || fail=1
import csv, os, sys, tomllib
t = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(t, "tune.csv"))))
tb = list(csv.DictReader(open(os.path.join(t, "tiebreak.csv"))))
keys = [k for k in rows[0] if k.startswith("controller.")]
values = lambda r: tuple(r[k] for k in keys)
bad = []
best = min(r["objective"] for r in rows)  # 0.000000: exact
tied, seen = [], set()
for e, r in enumerate(rows, 1):
    if r["objective"] == best and values(r) not in seen:
        tied.append(e), seen.add(values(r))
if len(tied) < 2:
    bad.append(f"only {len(tied)} evaluations share the best: the test's tune has no tie to break")
if [int(r["evaluation"]) for r in tb] != tied:
    bad.append(f"tiebreak.csv runs evaluations {[r['evaluation'] for r in tb]}, the distinct tied ones are {tied}")
def variant(path, name):
    return [v for v in tomllib.load(open(path, "rb"))["variants"] if v["name"] == name][0]["controller"]
for r in tb:
    d = os.path.join(t, "B", "tiebreak", f"{int(r['evaluation']):04d}")
    conf = tomllib.load(open(os.path.join(d, "config.toml"), "rb"))
    if (conf["batch"]["seed"], conf["batch"]["terrains"]) != (3003, 8):
        bad.append(f"{d}: seed {conf['batch']['seed']}, terrains {conf['batch']['terrains']}, not 3003 and 8")
    held = variant(os.path.join(d, "config.toml"), "candidate")
    row = rows[int(r["evaluation"]) - 1]
    bad += [f"{d}: {k} = {held[k[11:]]}, its row {row[k]}" for k in keys
            if abs(held[k[11:]] - float(row[k])) > 1e-6 * max(1.0, abs(float(row[k])))]
    runs = list(csv.DictReader(open(os.path.join(d, "runs.csv"))))
    falls = sum(x["outcome"] in ("fell", "stalled") for x in runs)
    if (len(runs), falls) != (int(r["runs"]), int(r["falls"])):
        bad.append(f"{d}: {len(runs)} runs, {falls} falls; tiebreak.csv says {r['runs']}, {r['falls']}")
kept = [r for r in tb if r["kept"] == "1"]
if len(kept) != 1:
    bad.append(f"{len(kept)} rows kept, not one")
else:
    k = kept[0]
    low = min(float(r["objective"]) for r in tb)
    first_low = next(r for r in tb if float(r["objective"]) == low)
    if k is not first_low:
        bad.append(f"kept evaluation {k['evaluation']}, the earliest of the lowest there is {first_low['evaluation']}")
    if k is tb[0]:
        bad.append("the first tied evaluation is kept: the tie-break terrains did not choose (the test's tune changed?)")
    tuned = variant(os.path.join(t, "B", "validation", "config.toml"), "tuned")
    row = rows[int(k["evaluation"]) - 1]
    bad += [f"held-out 'tuned' {k2} = {tuned[k2[11:]]}, the kept row's {row[k2]}" for k2 in keys
            if abs(tuned[k2[11:]] - float(row[k2])) > 1e-6 * max(1.0, abs(float(row[k2])))]
    head = open(os.path.join(t, "B", "best.toml")).readline()
    if f"evaluation {k['evaluation']}, the tie-break's pick of {len(tb)}" not in head:
        bad.append(f"best.toml's first line does not name the tie-break's pick: {head.strip()}")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY

# killed with SIGKILL during the tie-break (a larger one), resumed: the files of a tune never stopped
big=("${args[@]}" --set tune.tiebreak_terrains=60)
"$hop" "${big[@]}" --out ref --threads 1 > ref.log 2>&1 || say "the larger tie-break: exit $? ($(tail -3 ref.log))"
"$hop" "${big[@]}" --out k --threads 1 > k.log 2>&1 &
pid=$!
third=$(sed -n 4p ref/tiebreak.csv | cut -d, -f2)
for _ in $(seq 1 2000); do [ -e "k/B/tiebreak/$(printf %04d "$third")" ] && break; sleep 0.01; done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
[ -e k/tiebreak.csv ] && say "the killed tune had finished already (no kill mid-tie-break)"
"$hop" "${big[@]}" --out k --resume > k-resume.log 2>&1 || say "resume: exit $? ($(tail -3 k-resume.log))"
for f in tune.csv tiebreak.csv B/best.toml B/validation/runs.csv; do
  cmp -s "ref/$f" "k/$f" || say "$f of the killed and resumed tune differs from the uninterrupted one"
done
[ "$fail" = 0 ] && echo "ok: tie-break"
exit "$fail"
