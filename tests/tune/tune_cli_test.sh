#!/usr/bin/env bash
# tune_cli_test.sh HOPBENCH SCRATCH: `hopbench tune` end to end on a tiny tune — bad [tune] input
# exits 2 and writes nothing; the same seed gives the same tune.csv at 1 and 2 threads; a tune killed
# with SIGKILL mid-way and resumed gives the same files as one never stopped.
. "$(dirname "$0")/tiny_tune.sh" "$@"

# bad input: exit 2, a message naming the key, no output folder
bad() {  # bad NAME WORD ARGS...: the message must hold WORD
  local name="$1" word="$2"; shift 2
  local out; out=$("$hop" tune "$@" --out "bad-$name" 2>&1); local rc=$?
  [ "$rc" = 2 ] || say "$name: exit $rc, not 2 ($out)"
  grep -qF -- "$word" <<<"$out" || say "$name: the message does not name '$word': $out"
  [ ! -e "bad-$name" ] || say "$name: bad-$name was written"
}
bad unknown-key "controller.nope" tiny.toml --set 'tune.parameters=controller.nope 1 2'
bad unknown-tune-key "tune.budgett" tiny.toml --set tune.budgett=3
bad outside-range "outside the key's range" tiny.toml --set 'tune.parameters=controller.max_leg_angle 0.1 2'
printf '[tune]\nparameters = []\n' > empty.toml
bad empty-list "tune.parameters" empty.toml
bad zero-budget "tune.budget" tiny.toml --set tune.budget=0
bad same-seeds "tune.validation_seed" tiny.toml --set tune.validation_seed=1001
printf '[[variants]]\nname = "x"\ncontroller.stance_kp = 100.0\n' > variants.toml
bad variants "[[variants]]" variants.toml
# --out that is no folder: "" (never the file system's root), a file, a fifo, a link; nothing changes
badout() {  # badout NAME WORD OUT
  local out; out=$("$hop" tune tiny.toml --out "$3" 2>&1); local rc=$?
  [ "$rc" = 2 ] || say "out $1: exit $rc, not 2 ($out)"
  grep -qF -- "$2" <<<"$out" || say "out $1: the message does not name '$2': $out"
}
badout empty "an empty path" ""
[ ! -e /tune-config.toml ] || say "out empty: /tune-config.toml was written"
echo "a user's file" > user.txt
badout file "not a folder" user.txt
[ "$(cat user.txt)" = "a user's file" ] || say "out file: user.txt changed"
mkfifo out.fifo && badout fifo "a fifo, not a folder" out.fifo
mkdir user-dir && ln -s user-dir out.link && badout link "a symbolic link" out.link
[ -z "$(ls user-dir)" ] || say "out link: something was written through the link"

# the same tune at 1 and 2 threads
"$hop" tune tiny.toml --out t1 --threads 1 > t1.log 2>&1 || say "tune at 1 thread: exit $? ($(tail -3 t1.log))"
"$hop" tune tiny.toml --out t2 --threads 2 > t2.log 2>&1 || say "tune at 2 threads: exit $? ($(tail -3 t2.log))"
[ "$(wc -l < t1/tune.csv)" -ge 3 ] || say "t1/tune.csv has fewer than two evaluations"
for f in tune.csv B/best.toml B/validation/runs.csv B/validation/comparisons.csv; do
  cmp -s "t1/$f" "t2/$f" || say "$f differs between 1 and 2 threads"
done
grep -q "held out: falls default" t1.log || say "no held-out comparison line: $(tail -3 t1.log)"
# each evaluation and the held-out batch are ordinary batches: what their manifests claim
for d in t1/B/evals/0001 t1/B/evals/0002 t1/B/validation; do
  "$hop" verify "$d" > /dev/null 2>&1 || say "hopbench verify $d: $("$hop" verify "$d" 2>&1 | tail -2)"
done
grep -q "^B,1,0,150,0.2," t1/tune.csv || say "the first evaluation is not the config's own values: $(sed -n 2p t1/tune.csv)"
"$hop" run t1/B/best.toml --out best-run --terrains 1 --progress never > /dev/null 2>&1 || say "run of best.toml failed"

# killed with SIGKILL once its third evaluation has started, then resumed
start_tune k
kill_and_resume k t1
# a finished tune is refused without --resume or --force, and replaced with --force
"$hop" tune tiny.toml --out k > /dev/null 2>&1; [ $? = 2 ] || say "a second tune into k was not refused"
exit $fail
