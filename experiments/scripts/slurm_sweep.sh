#!/usr/bin/env bash
# A big sweep as a Slurm job array: one array task per shard, then one merge job.
#
#   experiments/scripts/slurm_sweep.sh CONFIG OUTDIR [SHARDS]
#
# submits `pdrbench run CONFIG --shard K/SHARDS --out OUTDIR/shard-K` as array tasks 1..SHARDS
# and `pdrbench merge OUTDIR/shard-* --out OUTDIR/merged` once all of them succeeded
# (--dependency=afterok). Shards are deterministic contiguous slices of the job list, so a
# failed task can simply be resubmitted (sbatch --array=K ...). Set PDRBENCH to the binary and
# SBATCH_ARGS for site options (partition, account, time).
set -euo pipefail
config=${1:?usage: slurm_sweep.sh CONFIG OUTDIR [SHARDS]}
out=${2:?usage: slurm_sweep.sh CONFIG OUTDIR [SHARDS]}
shards=${3:-16}
pdrbench=${PDRBENCH:-pdrbench}
mkdir -p "$out/logs"
array_id=$(sbatch --parsable ${SBATCH_ARGS:-} --job-name=pdrbench-sweep --array=1-"$shards" \
  --cpus-per-task="${CPUS_PER_TASK:-4}" --output="$out/logs/shard-%a.log" \
  --wrap="$pdrbench run '$config' --threads \${SLURM_CPUS_PER_TASK} --shard \${SLURM_ARRAY_TASK_ID}/$shards --out '$out'/shard-\${SLURM_ARRAY_TASK_ID}")
dirs=$(for k in $(seq 1 "$shards"); do printf "'%s/shard-%s' " "$out" "$k"; done)
sbatch ${SBATCH_ARGS:-} --job-name=pdrbench-merge --dependency=afterok:"$array_id" --output="$out/logs/merge.log" \
  --wrap="$pdrbench merge $dirs --out '$out/merged'"
echo "submitted array $array_id ($shards shards); merged results will be in $out/merged"
