#!/usr/bin/env bash
# tests/slurm/slurm_test.sh HOPBENCH SOURCE_DIR: data/slurm/nightly.sbatch, as users submit it, on a
# real one-node Slurm cluster (data/slurm/local-cluster/cluster) of the test's own in a temporary
# folder. Two nights of a small batch split into 3 shards, and an adaptive one in 2:
#   night 1  the array and its dependent merge + compare run by themselves: the merged batch has the
#            bytes of the same batch run in one process; the compare ran against `latest` and the
#            merge job's exit code is the verdict's (a regression here: exit 1, `latest` not moved);
#   night 2  a shard killed with scancel part-way and requeued resumes (its finished runs kept) to
#            the same bytes; its merge job, whose dependency can no longer hold, was cancelled and
#            the merge submitted alone (STEP=merge) merges and compares (no regression: `latest` moves).
#   night 3  an adaptive batch in 2 shards: the array's tasks run their parts of every round,
#            reading each other's rounds (--shard-dirs), and merge to the one-process bytes.
# The daemons are stopped by their PIDs on every exit, and by a watchdog if this script is killed.
# Exit 77 (skipped) when not root or when the Slurm packages are missing.
set -euo pipefail

hopbench=$1
src=$2
cluster="$src/data/slurm/local-cluster/cluster"
nightly="$src/data/slurm/nightly.sbatch"

skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (a Slurm cluster with SlurmUser=root and munge)"
for c in sbatch squeue scontrol scancel sinfo slurmctld slurmd munged mungekey runuser python3; do
  command -v "$c" >/dev/null ||
    skip "'$c' not found: scripts/setup with HOPBENCH_TEST_PACKAGES=1 installs slurmctld slurmd slurm-client munge"
done

deadline=$((SECONDS + 240))  # well inside ctest's TIMEOUT (300 s)
work=$(mktemp -d /tmp/hopbench-slurm-XXXXXX)
chmod 755 "$work"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cleanup() {
  local status=$?
  trap - EXIT INT TERM
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    echo "--- logs of $work (kept after a failure until the end of this test) ---"
    for f in "$work"/hopbench-*.log "$work"/cluster/log/*.log; do
      [ -f "$f" ] && { echo "=== $f"; tail -n 40 "$f"; }
    done
    [ -d "$work/cluster" ] && SLURM_CONF=$work/cluster/slurm.conf scontrol show job 2>/dev/null | tail -n 60
  fi
  "$cluster" stop "$work/cluster" || { echo "FAIL: the cluster did not stop" >&2; status=3; }
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
# if ctest kills this script at its timeout, no trap runs: a watchdog stops the cluster then
setsid bash -c 'while kill -0 "$1" 2>/dev/null; do sleep 1; done; "$2" stop "$3/cluster"; rm -rf "$3"' \
  watchdog "$$" "$cluster" "$work" </dev/null >/dev/null 2>&1 &

# wait_until SECONDS WHAT COMMAND...: polls COMMAND every 0.2 s
wait_until() {
  local limit=$(($1 * 5)) what=$2 i
  shift 2
  for ((i = 0; i < limit; i++)); do
    "$@" && return 0
    [ "$SECONDS" -lt "$deadline" ] || fail "out of time waiting for $what"
    sleep 0.2
  done
  fail "waited $((limit / 5)) s for $what"
}

# field JOB KEY: KEY of `scontrol show job` (one job or array task)
field() { scontrol show job -o "$1" 2>/dev/null | head -n 1 | tr ' ' '\n' | sed -n "s/^$2=//p"; }
finished() {
  case "$(field "$1" JobState)" in
    COMPLETED | FAILED | CANCELLED | TIMEOUT | OUT_OF_MEMORY | NODE_FAIL | DEADLINE | BOOT_FAIL | PREEMPTED) return 0 ;;
    *) return 1 ;;
  esac
}
journal_runs() {  # finished runs in the journal of shard folder $1 (0 before it exists)
  local n
  n=$(grep -c '^@run ' "$1/journal.log" 2>/dev/null) || true
  echo "${n:-0}"
}

# same_batch REF DIR: every file of the one-process batch REF, byte for byte, and no other; but
# manifest.json and report.html, which show the invocation's facts (times, shards, command)
same_batch() {
  local ref=$1 dir=$2 f
  [ -f "$dir/manifest.json" ] && [ -f "$dir/report.html" ] || fail "$dir has no manifest.json or report.html"
  for f in $(cd "$ref" && find . -type f ! -name manifest.json ! -name report.html | sort); do
    cmp -s "$ref/$f" "$dir/$f" || fail "$dir/${f#./} differs from the one-process batch's"
  done
  [ "$(cd "$ref" && find . -type f | sort)" = "$(cd "$dir" && find . -type f | sort)" ] ||
    fail "$dir does not hold the files of the one-process batch"
}

# check_shard_logs ARRAY_JOB NIGHT: every task's log ends with the shard's summary line
check_shard_logs() {
  local array=$1 night=$2 k log last runs
  for k in 1 2 3; do
    log="$work/hopbench-${array}_$k.log"
    [ -f "$log" ] || fail "no log $log"
    last=$(tail -n 1 "$log")
    runs=$(($(wc -l <"$night/shard-$k/runs.csv") - 1))
    [[ "$last" == "hopbench: shard $k/3 done, $runs runs ("*" s wall -> $night/shard-$k (open $night/shard-$k/report.html)" ]] ||
      fail "the last line of $log is not shard $k/3's summary of $runs runs with its wall time: '$last'"
  done
}

# --- the batches: small, 3 shards of 4 runs, on slippery ground ---------------------------------
night_config() {  # night_config FILE DURATION FRICTION_ESTIMATE [SIM.FLIGHT_DT]
  cat >"$1" <<EOF
[batch]
seed = 4
terrains = 12
duration_s = $2
feet = ["A"]
levels = 0

[terrain.classes]
flat = 0.0
hills = 0.0
rough = 0.0
steps = 0.0
slippery = 1.0
obstacles = 0.0

[terrain.slippery]
coverage = 1.0
mu_s_min = 0.2
mu_s_max = 0.2
mu_k_ratio_min = 0.5
mu_k_ratio_max = 0.5

[controller]
friction_estimate = $3

[sim]
flight_dt = ${4:-0.005}
EOF
}
# the baseline: last night's, with the friction estimate below the ground's (no slips, no falls: 0.10,
# whose cone with the layer's 0.01 rad margin is 0.089; at 0.08 — a cone of 0.07 — foot A falls here);
# night 1 estimates 0.3 (the hopper slips and falls: a regression), night 2 is long enough that a
# shard is still running when it is killed: 100 s runs at 1 ms throughout (with the 5 ms flight
# step a shard of four 60 s runs took 0.6 s, over before its first progress line)
night_config "$work/base.toml" 12.0 0.10
night_config "$work/night1.toml" 12.0 0.3
night_config "$work/night2.toml" 100.0 0.10 0
quiet=(--progress never --threads 2)
"$hopbench" run "$work/base.toml" "${quiet[@]}" --out "$work/base" 2>/dev/null
"$hopbench" run "$work/night1.toml" "${quiet[@]}" --out "$work/ref1" 2>/dev/null
"$hopbench" run "$work/night2.toml" "${quiet[@]}" --out "$work/ref2" 2>/dev/null
# night 3: adaptive (batch.sampler = "adaptive"), hills and rough, 8 terrains in 4 rounds of 2
printf '%s\n' '[batch]' 'seed = 4' 'terrains = 8' 'duration_s = 8.0' 'feet = ["A"]' 'sampler = "adaptive"' \
  'round_size = 2' '' '[terrain.classes]' 'flat = 0.0' 'hills = 0.5' 'rough = 0.5' 'steps = 0.0' \
  'slippery = 0.0' 'obstacles = 0.0' >"$work/night3.toml"
"$hopbench" run "$work/night3.toml" "${quiet[@]}" --out "$work/ref3" 2>/dev/null
# what each night's compare must say, from the one-process batches
expect1=0
"$hopbench" compare "$work/base" "$work/ref1" --out "$work/verdict1.csv" >/dev/null || expect1=$?
mkdir -p "$work/nightly"
ln -s "$work/base" "$work/nightly/latest"

"$cluster" start "$work/cluster"
export SLURM_CONF=$work/cluster/slurm.conf
cd "$work"  # the jobs' logs go to the folder sbatch is called from
# sbatch options for this 2-CPU node (the script's own ask for 8 CPUs and 4 GB)
options=(--cpus-per-task=1 --mem=500M --time=10)
submit() {  # submit NIGHT CONFIG [VAR=VALUE...]: the README's command, with this test's settings
  local night=$1 config=$2
  shift 2
  env HOPBENCH="$hopbench" CONFIG="$config" SHARDS=3 NIGHTLY_ROOT="$work/nightly" TONIGHT="$night" \
    PROGRESS_INTERVAL=0.5 "$@" bash "$nightly" "${options[@]}"
}
array_of() { sed -n 's/^submitted shards as job \([0-9]*\) .*/\1/p' <<<"$1"; }
merge_of() { sed -n 's/.* as job \([0-9]*\); results in .*/\1/p' <<<"$1"; }

# --- night 1: the array, then the dependent merge + compare ------------------------------------
night1=$work/nightly/night-1
out=$(submit "$night1" "$work/night1.toml")
echo "$out"
array=$(array_of "$out")
merge=$(merge_of "$out")
[ -n "$array" ] && [ -n "$merge" ] || fail "nightly.sbatch did not say which jobs it submitted: $out"
wait_until 90 "night 1's merge job $merge" finished "$merge"
for k in 1 2 3; do
  [ "$(field "${array}_$k" JobState) $(field "${array}_$k" ExitCode)" = "COMPLETED 0:0" ] ||
    fail "night 1's task $k: $(field "${array}_$k" JobState) $(field "${array}_$k" ExitCode)"
done
same_batch "$work/ref1" "$night1/merged"
check_shard_logs "$array" "$night1"
[ "$(field "$merge" ExitCode)" = "$expect1:0" ] ||
  fail "night 1's merge job exited $(field "$merge" ExitCode), the compare of the batch warrants $expect1"
cmp -s "$work/verdict1.csv" "$night1/verdict.csv" || fail "night 1's verdict.csv is not the one-process batch's"
grep -q "^nightly.sbatch: compare $work/nightly/latest $night1/merged: exit $expect1\$" "$work/hopbench-$merge-merge.log" ||
  fail "night 1's merge log does not report the compare"
want=$work/base
[ "$expect1" -eq 0 ] && want=$night1/merged
[ "$(readlink "$work/nightly/latest")" = "$want" ] || fail "after night 1 latest is $(readlink "$work/nightly/latest"), not $want"
echo "night 1: 3 shards merged to the one-process bytes; compare exit $expect1, merge job $(field "$merge" JobState)"

# --- night 2: a shard killed with scancel and requeued -----------------------------------------
expect2=0
"$hopbench" compare "$(readlink "$work/nightly/latest")" "$work/ref2" --out "$work/verdict2.csv" >/dev/null || expect2=$?
night2=$work/nightly/night-2
out=$(submit "$night2" "$work/night2.toml")
echo "$out"
array=$(array_of "$out")
merge=$(merge_of "$out")
[ -n "$array" ] && [ -n "$merge" ] || fail "nightly.sbatch did not say which jobs it submitted: $out"
task=${array}_1
total=$(($(wc -l <"$work/ref2/runs.csv") - 1))
log="$work/hopbench-${task}.log"
# running, a run journalled and a progress line written: then killed part-way
part_done() {
  [ "$(field "$task" JobState)" = RUNNING ] && [ "$(journal_runs "$night2/shard-1")" -ge 1 ] &&
    grep -q "elapsed, [0-9]*/$((total / 3)) runs" "$log" 2>/dev/null
}
wait_until 60 "task $task to have journalled a run and written a progress line" part_done
scancel "$task"
kept=$(journal_runs "$night2/shard-1")
[ "$kept" -lt $((total / 3)) ] || fail "shard 1 had finished all its runs before scancel: make night 2 longer"
wait_until 20 "scancel to end task $task" finished "$task"
[ "$(field "$task" JobState)" = CANCELLED ] || fail "task $task is $(field "$task" JobState) after scancel"
# a requeued task waits about 2 minutes before it may start again: StartTime=now
wait_until 20 "scontrol requeue $task" scontrol requeue "$task"
scontrol update JobId="$task" StartTime=now
wait_until 60 "the requeued task $task" finished "$task"
[ "$(field "$task" JobState) $(field "$task" ExitCode) $(field "$task" Restarts)" = "COMPLETED 0:0 1" ] ||
  fail "the requeued task: $(field "$task" JobState) exit $(field "$task" ExitCode), $(field "$task" Restarts) restarts"
# its log holds both attempts (--open-mode=append): killed, then resumed with the runs it had kept
grep -q "^nightly.sbatch: task 1 of job $array (restart 0)" "$log" || fail "$log lacks the first attempt"
grep -q "^nightly.sbatch: task 1 of job $array (restart 1)" "$log" || fail "$log lacks the requeued attempt"
grep -q "^hopbench: stopped with [0-9]* of $((total / 3)) runs done" "$log" || fail "$log: hopbench did not stop cleanly on scancel"
grep -q "elapsed, [0-9]*/$((total / 3)) runs" "$log" || fail "$log has no progress line"
resumed=$(tail -n 1 "$log" | sed -n 's/.* runs (\([0-9]*\) run now, \([0-9]*\) kept from before.*/\2/p')
[ -n "$resumed" ] && [ "$resumed" -ge "$kept" ] && [ "$resumed" -gt 0 ] ||
  fail "the requeued shard did not resume (it should keep the $kept runs journalled before scancel): $(tail -n 1 "$log")"
echo "--- $log"
cat "$log"
echo "---"
# the merge job's afterok can no longer hold (Slurm keeps the cancelled attempt's exit): cancelled
wait_until 30 "night 2's merge job $merge to be cancelled" finished "$merge"
[ "$(field "$merge" JobState)" = CANCELLED ] || fail "night 2's merge job is $(field "$merge" JobState), not CANCELLED"
check_shard_logs "$array" "$night2"
# the merge alone, as nightly.sbatch's header says
out=$(submit "$night2" "$work/night2.toml" STEP=merge)
echo "$out"
merge=$(merge_of "$out")
[ -n "$merge" ] || fail "STEP=merge nightly.sbatch did not say which job it submitted: $out"
wait_until 60 "night 2's merge job $merge" finished "$merge"
same_batch "$work/ref2" "$night2/merged"
[ "$(field "$merge" ExitCode)" = "$expect2:0" ] ||
  fail "night 2's merge job exited $(field "$merge" ExitCode), the compare of the batch warrants $expect2"
cmp -s "$work/verdict2.csv" "$night2/verdict.csv" || fail "night 2's verdict.csv is not the one-process batch's"
want=$night2/merged
[ "$expect2" -eq 0 ] || want=$(readlink "$work/nightly/latest")
[ "$(readlink "$work/nightly/latest")" = "$want" ] || fail "after night 2 latest is $(readlink "$work/nightly/latest"), not $want"
echo "night 2: shard 1 killed after $kept runs, requeued, resumed ($resumed kept); merged to the one-process bytes; compare exit $expect2"
# --- night 3: an adaptive batch, 2 shards side by side meeting before each round ---------------
# (2 shards: this node runs two 1-CPU tasks at once; a shard waits for the others before a round)
night3=$work/nightly/night-3
out=$(submit "$night3" "$work/night3.toml" SHARDS=2 SHARD_WAIT=60 BASELINE="$work/nightly/none")
echo "$out"
array=$(array_of "$out")
merge=$(merge_of "$out")
[ -n "$array" ] && [ -n "$merge" ] || fail "nightly.sbatch did not say which jobs it submitted: $out"
wait_until 90 "night 3's merge job $merge" finished "$merge"
for k in 1 2; do
  [ "$(field "${array}_$k" JobState) $(field "${array}_$k" ExitCode)" = "COMPLETED 0:0" ] ||
    fail "night 3's task $k: $(field "${array}_$k" JobState) $(field "${array}_$k" ExitCode)"
done
[ "$(field "$merge" ExitCode)" = "0:0" ] || fail "night 3's merge job exited $(field "$merge" ExitCode)"
same_batch "$work/ref3" "$night3/merged"
echo "night 3: an adaptive batch in 2 shards, round by round, merged to the one-process bytes"
echo "PASS in $SECONDS s"
