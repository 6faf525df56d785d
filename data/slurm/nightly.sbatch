#!/bin/bash
# hopbench nightly robustness batch on a Slurm cluster: one array task per shard, then a dependent
# merge + compare step against last night's batch.
#
#   bash data/slurm/nightly.sbatch            # submits the array and the dependent merge/compare job
#
# Settings (environment):
#   HOPBENCH        the hopbench executable          (default: build/hopbench of this checkout)
#   CONFIG          the batch config                 (default: data/configs/nightly.toml)
#   SHARDS          number of shards = array tasks   (default: 16)
#   NIGHTLY_ROOT    where nightly batches are kept   (default: $PWD/nightly)
#   BASELINE        the batch to compare against     (default: $NIGHTLY_ROOT/latest)
#SBATCH --job-name=hopbench-nightly
#SBATCH --cpus-per-task=8
#SBATCH --mem=4G
#SBATCH --time=06:00:00
#SBATCH --output=hopbench-%A_%a.log
set -euo pipefail

HOPBENCH=${HOPBENCH:-$PWD/build/hopbench}
CONFIG=${CONFIG:-$PWD/data/configs/nightly.toml}
SHARDS=${SHARDS:-16}
NIGHTLY_ROOT=${NIGHTLY_ROOT:-$PWD/nightly}
TONIGHT=${TONIGHT:-$NIGHTLY_ROOT/$(date +%F)}
BASELINE=${BASELINE:-$NIGHTLY_ROOT/latest}
export HOPBENCH CONFIG SHARDS NIGHTLY_ROOT TONIGHT BASELINE

if [ -z "${SLURM_JOB_ID:-}" ]; then
  # not inside Slurm: submit the shards, then the merge that waits for all of them
  mkdir -p "$TONIGHT"
  array=$(sbatch --parsable --array=1-"$SHARDS" "$0")
  sbatch --dependency=afterok:"$array" --cpus-per-task=1 --export=ALL,STEP=merge "$0"
  echo "submitted shards as job $array; merge waits for it; results in $TONIGHT/merged"
  exit 0
fi

if [ "${STEP:-shard}" = "merge" ]; then
  shards=()
  for k in $(seq 1 "$SHARDS"); do shards+=("$TONIGHT/shard-$k"); done
  "$HOPBENCH" merge "${shards[@]}" --out "$TONIGHT/merged"
  status=0
  if [ -d "$BASELINE" ]; then
    # exit 1 = regression: the job fails, so the scheduler's mail tells someone
    "$HOPBENCH" compare "$BASELINE" "$TONIGHT/merged" --out "$TONIGHT/verdict.csv" || status=$?
  fi
  [ "$status" -eq 0 ] && ln -sfn "$TONIGHT/merged" "$BASELINE"
  exit "$status"
fi

# one shard; a requeued or restarted task finishes its missing runs (--resume starts the shard
# when its folder is new or empty, and is refused, exit 2, while an earlier task still holds it)
k=$SLURM_ARRAY_TASK_ID
out="$TONIGHT/shard-$k"
"$HOPBENCH" run "$CONFIG" --shard "$k/$SHARDS" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --progress never --out "$out" --resume
