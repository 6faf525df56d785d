#!/bin/bash
# hopbench nightly robustness batch on a Slurm cluster: one array task per shard, then a dependent
# merge + compare step against last night's batch.
#
#   bash data/slurm/nightly.sbatch [SBATCH OPTIONS...]   # submits the array and the dependent merge/compare job
#
# Options given are passed to both sbatch calls, after this file's #SBATCH lines, so they override
# them (e.g. --partition=long --cpus-per-task=16 --mem=8G). Each task's log is
# LOGS/hopbench-JOBID_TASK.log, the merge job's LOGS/hopbench-JOBID-merge.log; a requeued task
# appends to its log (--open-mode=append).
#
# Settings (environment; the jobs get them through sbatch's --export=ALL):
#   HOPBENCH        the hopbench executable          (default: build/hopbench of this checkout)
#   CONFIG          the batch config                 (default: data/configs/nightly.toml)
#   SHARDS          number of shards = array tasks   (default: 16)
#   NIGHTLY_ROOT    where nightly batches are kept   (default: $PWD/nightly)
#   TONIGHT         tonight's batch folder           (default: $NIGHTLY_ROOT/YYYY-MM-DD)
#   BASELINE        the batch to compare against; a symbolic link moved to tonight's merged batch
#                   when it shows no regression      (default: $NIGHTLY_ROOT/latest)
#   LOGS            the folder of the jobs' logs     (default: the current folder)
#   PROGRESS_INTERVAL  seconds between two progress lines in a task's log (default: 60)
#   SHARD_WAIT      seconds a shard of an adaptive batch waits for the others before a round
#                   (default: 3600; its tasks must run at the same time)
#
# Task K runs shard K/N (`hopbench run --shard auto`: K and N from Slurm's array variables). A task
# that is killed and requeued resumes its shard, keeping its finished runs: `scontrol requeue
# JOBID_TASK` on a running task (as Slurm does on preemption or node failure) keeps the merge's
# dependency; a task ended by `scancel` fails it for good (Slurm keeps the cancelled attempt's exit
# status), so the merge job is cancelled: requeue the task (`scontrol requeue JOBID_TASK`; Slurm
# holds a requeued task about 2 minutes, `scontrol update JobId=JOBID_TASK StartTime=now` starts it
# at once) and, once it has finished, submit the merge alone with the same settings:
#   STEP=merge TONIGHT=... SHARDS=... bash data/slurm/nightly.sbatch [SBATCH OPTIONS...]
#SBATCH --job-name=hopbench-nightly
#SBATCH --cpus-per-task=8
#SBATCH --mem=4G
#SBATCH --time=06:00:00
#SBATCH --output=hopbench-%A_%a.log
#SBATCH --open-mode=append
set -euo pipefail

HOPBENCH=${HOPBENCH:-$PWD/build/hopbench}
CONFIG=${CONFIG:-$PWD/data/configs/nightly.toml}
SHARDS=${SHARDS:-16}
NIGHTLY_ROOT=${NIGHTLY_ROOT:-$PWD/nightly}
TONIGHT=${TONIGHT:-$NIGHTLY_ROOT/$(date +%F)}
BASELINE=${BASELINE:-$NIGHTLY_ROOT/latest}
LOGS=${LOGS:-$PWD}
PROGRESS_INTERVAL=${PROGRESS_INTERVAL:-60}
SHARD_WAIT=${SHARD_WAIT:-3600}
export HOPBENCH CONFIG SHARDS NIGHTLY_ROOT TONIGHT BASELINE LOGS PROGRESS_INTERVAL SHARD_WAIT

if [ -z "${SLURM_JOB_ID:-}" ]; then
  # not inside Slurm: submit the shards, then the merge that waits for all of them to succeed
  case "$SHARDS" in '' | *[!0-9]* | 0*) echo "nightly.sbatch: SHARDS='$SHARDS' is not a positive integer" >&2; exit 2 ;; esac
  [ -x "$HOPBENCH" ] || { echo "nightly.sbatch: HOPBENCH=$HOPBENCH is not an executable" >&2; exit 2; }
  [ -f "$CONFIG" ] || { echo "nightly.sbatch: CONFIG=$CONFIG is not a file" >&2; exit 2; }
  submit_merge() {  # the merge + compare job; its options after the caller's, so they hold
    local id
    id=$(sbatch --parsable --export=ALL,STEP=merge "$@" --job-name=hopbench-merge --cpus-per-task=1 \
           --output="$LOGS/hopbench-%j-merge.log" "$0")
    echo "${id%%;*}"  # --parsable prints "JOBID" or "JOBID;CLUSTER"
  }
  if [ "${STEP:-}" = "merge" ]; then
    # only the merge + compare of finished shards (e.g. after a task was cancelled and requeued)
    mkdir -p "$LOGS"
    merge=$(submit_merge "$@")
    echo "submitted merge and compare of $TONIGHT as job $merge; results in $TONIGHT/merged"
    exit 0
  fi
  mkdir -p "$TONIGHT" "$LOGS"
  array=$(sbatch --parsable --export=ALL,STEP=shard --output="$LOGS/hopbench-%A_%a.log" "$@" \
            --array=1-"$SHARDS" "$0")
  array=${array%%;*}
  # afterok: only when every task succeeded; a dependency that can no longer hold cancels the job
  merge=$(submit_merge "$@" --dependency=afterok:"$array" --kill-on-invalid-dep=yes)
  echo "submitted shards as job $array (tasks 1-$SHARDS), merge and compare as job $merge; results in $TONIGHT/merged"
  exit 0
fi

if [ "${STEP:-shard}" = "merge" ]; then
  shards=()
  for k in $(seq 1 "$SHARDS"); do shards+=("$TONIGHT/shard-$k"); done
  # a merge killed half-way is finished by running it again (requeue this job)
  "$HOPBENCH" merge "${shards[@]}" --out "$TONIGHT/merged"
  status=0
  if [ -d "$BASELINE" ]; then
    # exit 1 = regression: the job fails, so the scheduler's mail tells someone
    "$HOPBENCH" compare "$BASELINE" "$TONIGHT/merged" --out "$TONIGHT/verdict.csv" || status=$?
    echo "nightly.sbatch: compare $BASELINE $TONIGHT/merged: exit $status"
  else
    echo "nightly.sbatch: no baseline at $BASELINE: nothing to compare"
  fi
  if [ "$status" -eq 0 ]; then
    if [ -e "$BASELINE" ] && [ ! -L "$BASELINE" ]; then
      echo "nightly.sbatch: $BASELINE is not a symbolic link; not moved" >&2
    else
      ln -sfn "$TONIGHT/merged" "$BASELINE"
      echo "nightly.sbatch: $BASELINE -> $TONIGHT/merged"
    fi
  fi
  exit "$status"
fi

# one shard: task K of the array runs shard K/N (--shard auto). A requeued or restarted task
# finishes its missing runs: --resume starts the shard when its folder is new or empty, and is
# refused (exit 2) while an earlier task still holds the folder. --shard-dirs: the shards of an
# adaptive batch read each other's earlier rounds there (a grid batch ignores it).
if [ "${SLURM_ARRAY_TASK_COUNT:-}" != "$SHARDS" ]; then
  echo "nightly.sbatch: this array has ${SLURM_ARRAY_TASK_COUNT:-no} tasks, SHARDS=$SHARDS: requeue a task" \
       "(scontrol requeue JOBID_TASK) rather than submitting part of the array" >&2
  exit 2
fi
k=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1))
out="$TONIGHT/shard-$k"
echo "nightly.sbatch: task $SLURM_ARRAY_TASK_ID of job $SLURM_ARRAY_JOB_ID (restart ${SLURM_RESTART_COUNT:-0})" \
     "on $(hostname -s): shard $k/$SHARDS into $out"
exec "$HOPBENCH" run "$CONFIG" --shard auto --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --progress plain --progress-interval "$PROGRESS_INTERVAL" --out "$out" --resume \
  --shard-dirs "$TONIGHT/shard-%K" --shard-wait "$SHARD_WAIT"
