#!/usr/bin/env bash
# tune_slurm_test.sh HOPBENCH SOURCE_DIR: a tune spread over a Slurm array, one task per foot (the way
# docs/tuning.md spreads the feet over nodes), on the one-node cluster of data/slurm/local-cluster: each
# task's tune.csv holds the rows of its foot in one tune of both feet in one process, byte for byte,
# and so does its held-out batch. Exit 77 (skipped) when not root or without the Slurm packages.
set -u
cluster="$2/data/slurm/local-cluster/cluster"
[ "$(id -u)" -eq 0 ] || { echo "SKIP: needs root (a Slurm cluster with SlurmUser=root and munge)"; exit 77; }
for c in sbatch squeue slurmctld slurmd munged; do
  command -v "$c" >/dev/null || { echo "SKIP: '$c' not found (HOPBENCH_TEST_PACKAGES=1 scripts/setup)"; exit 77; }
done
work=$(mktemp -d /tmp/hopbench-tune-slurm-XXXXXX)
chmod 755 "$work"
trap '"$cluster" stop "$work/cluster" >/dev/null 2>&1; rm -rf "$work"' EXIT
. "$(dirname "$0")/tiny_tune.sh" "$1" "$work/t"
sed -i 's/^feet = \["B"\]$/feet = ["A", "B"]/' tiny.toml

"$hop" tune tiny.toml --out ref --threads 1 > ref.log 2>&1 || say "the one-process tune: exit $? ($(tail -3 ref.log))"
"$cluster" start "$work/cluster" > cluster.log 2>&1 || { cat cluster.log; exit 1; }
export SLURM_CONF=$work/cluster/slurm.conf
cat > per-foot.sh <<'SH'
#!/usr/bin/env bash
# one task of the array per foot: tune.feet from the task's index
feet=(A B)
foot=${feet[$((SLURM_ARRAY_TASK_ID - 1))]}
exec "$HOP" tune tiny.toml --set tune.feet="$foot" --out "node-$foot" --threads "${SLURM_CPUS_PER_TASK:-1}"
SH
job=$(HOP="$hop" sbatch --parsable --array=1-2 --cpus-per-task=1 --mem=500M --time=10 --export=ALL \
  --output=task-%a.log per-foot.sh) || say "sbatch refused the array"
for _ in $(seq 1 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || say "the array $job did not finish in 120 s"
for foot in A B; do
  { head -n 1 ref/tune.csv; grep "^$foot," ref/tune.csv; } > "ref-$foot.csv"
  cmp -s "ref-$foot.csv" "node-$foot/tune.csv" ||
    say "node-$foot/tune.csv is not foot $foot's rows of the one-process tune ($(tail -n 3 task-*.log 2>/dev/null))"
  cmp -s "ref/$foot/validation/runs.csv" "node-$foot/$foot/validation/runs.csv" ||
    say "node-$foot's held-out runs.csv differs from the one-process tune's"
done
exit $fail
