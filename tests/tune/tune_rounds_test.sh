#!/usr/bin/env bash
# tune_rounds_test.sh HOPBENCH SCRATCH: `hopbench tune` with cmaes, rounds of several candidates run
# together — the same tune.csv at 1 and 2 threads, every candidate an ordinary batch, a tune killed
# with SIGKILL mid-round resumed to the same files; and the tune folder's lock: a second tune or a
# --resume while one runs is refused (exit 2, naming the folder and the running tune).
. "$(dirname "$0")/tiny_tune.sh" "$@"

# two parameters: a population of 4 + floor(3 ln 2) = 6; the start, then two rounds
printf 'optimizer = "cmaes"\n' >> tiny.toml
sed -i 's/^budget = 6$/budget = 13/' tiny.toml

"$hop" tune tiny.toml --out c1 --threads 1 > c1.log 2>&1 || say "cmaes at 1 thread: exit $? ($(tail -3 c1.log))"
"$hop" tune tiny.toml --out c2 --threads 2 > c2.log 2>&1 || say "cmaes at 2 threads: exit $? ($(tail -3 c2.log))"
[ "$(wc -l < c1/tune.csv)" = 14 ] || say "c1/tune.csv has not 13 evaluations: $(wc -l < c1/tune.csv) lines"
for f in tune.csv B/best.toml B/validation/runs.csv; do
  cmp -s "c1/$f" "c2/$f" || say "$f differs between 1 and 2 threads"
done
# rounds: the start alone (round 1), then rounds 2 and 3 of candidates 0..5
[ "$(cut -d, -f2,3 c1/tune.csv | sed -n '2p;3p;8p;14p' | tr '\n' ' ')" = "1,0 2,0 2,5 3,5 " ] ||
  say "rounds and candidates: $(cut -d, -f2,3 c1/tune.csv | tr '\n' ' ')"
grep -q "^B,1,0,150,0.2," c1/tune.csv || say "the first evaluation is not the config's own values: $(sed -n 2p c1/tune.csv)"
for d in c1/B/evals/0002 c1/B/evals/0013; do
  "$hop" verify "$d" > /dev/null 2>&1 || say "hopbench verify $d: $("$hop" verify "$d" 2>&1 | tail -2)"
done

# the lock: while a tune runs in L (runs of 30 s: it does not end meanwhile), another tune there and a
# --resume of it are refused
start_tune L --set batch.duration_s=30
for mode in "" "--resume"; do
  out=$("$hop" tune tiny.toml --out L --set batch.duration_s=30 $mode 2>&1); rc=$?
  [ "$rc" = 2 ] || say "a second tune ($mode) while one runs: exit $rc, not 2 ($out)"
  grep -qF -- "--out L: a hopbench tune is running there" <<<"$out" || say "the refusal ($mode) does not name L: $out"
  grep -qF -- "pid $pid" <<<"$out" || say "the refusal ($mode) does not name the running tune (pid $pid): $out"
done
kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
# killed with SIGKILL in its second round, then resumed: the same files as a tune never stopped
start_tune k
kill_and_resume k c1
[ ! -e k/.hopbench.lock ] || say "the finished tune left its lock file"
# a population of 1 is refused, naming the key; nothing written
out=$("$hop" tune tiny.toml --out bad-pop --set tune.population=1 2>&1); rc=$?
[ "$rc" = 2 ] && grep -qF "tune.population" <<<"$out" || say "population 1: exit $rc ($out)"
[ ! -e bad-pop ] || say "population 1: bad-pop was written"
exit $fail
