#!/usr/bin/env bash
# A big sweep as a Slurm job array: one array task per shard, then one merge job.
#
#   experiments/scripts/slurm_sweep.sh CONFIG OUTDIR [SHARDS]
#
# submits `pdrbench run CONFIG --shard K/SHARDS --out OUTDIR/shard-K` as array tasks (logs in
# OUTDIR/logs/shard-K.log) and `pdrbench merge OUTDIR/shard-1 ... --out OUTDIR/merged` once all
# of them succeeded (--dependency=afterok; --kill-on-invalid-dep=yes cancels the merge when a task
# fails or is cancelled, instead of leaving it pending for ever).
#
# Resume: run the same command again. Only the shards without OUTDIR/shard-K/results.json are
# submitted (none: only the merge), with the split recorded in OUTDIR/sweep; it refuses while
# tasks of the previous submission are still queued or running (see squeue), and cancels its
# previous merge job if that is still pending.
#
# Variables read:
#   PDRBENCH       the pdrbench binary (default: pdrbench on PATH); the nodes must reach it
#   CPUS_PER_TASK  CPUs (and pdrbench --threads) per shard; default: 4, or fewer when the smallest
#                  node `sinfo` lists has fewer CPUs (1 without sinfo). More than the largest node
#                  has is an error here rather than an array that pends for ever.
#   SBATCH_ARGS    site options for both jobs (partition, account, time, ...), word-split; they
#                  come after the script's own flags, so they win (e.g. --cpus-per-task=1)
#   SHARDS         the third argument; default 16 (a resumed sweep keeps its split)
set -euo pipefail
usage="usage: slurm_sweep.sh CONFIG OUTDIR [SHARDS]"
config=${1:?$usage}
out=${2:?$usage}
pdrbench=${PDRBENCH:-pdrbench}
# shellcheck source=experiments/scripts/sweep_shards.sh
source "$(dirname "${BASH_SOURCE[0]}")/sweep_shards.sh"
sweep_init "$config" "$out" "${3:-}" 16
config=$(cd "$(dirname "$config")" && pwd)/$(basename "$config")  # the jobs may start elsewhere
out=$(cd "$out" && pwd)

# CPUs per task: what the nodes can give (sinfo %c: CPUs per node, one line per partition/kind).
node_cpus=$(command -v sinfo > /dev/null && sinfo -h -o %c 2> /dev/null | tr -d '+' | sort -n | uniq || true)
if [[ -n ${CPUS_PER_TASK:-} ]]; then
  cpus=$CPUS_PER_TASK
  largest=$(tail -n1 <<< "$node_cpus")
  if [[ -n $largest ]] && ((cpus > largest)); then
    echo "slurm_sweep.sh: CPUS_PER_TASK=$cpus, but the largest node has $largest CPUs: the array would never start" >&2
    exit 2
  fi
else
  smallest=$(head -n1 <<< "$node_cpus")
  cpus=$((${smallest:-1} < 4 ? ${smallest:-1} : 4))
fi

# A rerun must not race the previous submission.
jobs_file=$out/logs/jobs
if [[ -f $jobs_file ]] && command -v squeue > /dev/null; then
  read -r old_array old_merge < "$jobs_file" || true
  if [[ -n ${old_array:-} ]] && [[ -n $(squeue -h -j "$old_array" -o %i 2> /dev/null) ]]; then
    echo "slurm_sweep.sh: tasks of array $old_array are still queued or running: wait for them, or scancel $old_array" >&2
    exit 2
  fi
  if [[ -n ${old_merge:-} ]] && [[ -n $(squeue -h -j "$old_merge" -o %i 2> /dev/null) ]]; then
    scancel "$old_merge"
    echo "slurm_sweep.sh: cancelled the previous merge job $old_merge" >&2
  fi
fi

# The shards to (re)submit, as an array spec with ranges: 1-3,7,9-10.
missing=$(sweep_missing "$out")
spec=$(awk 'NR == 1 { a = b = $1; next } $1 == b + 1 { b = $1; next }
            { s = s (a == b ? a : a "-" b) ","; a = b = $1 }
            END { if (NR) print s (a == b ? a : a "-" b) }' <<< "$missing")
quoted_pdrbench=$(printf '%q' "$pdrbench")
dirs=$(sweep_dirs "$out" | while read -r d; do printf '%q ' "$d"; done)
merge_cmd="$quoted_pdrbench merge $dirs--out $(printf '%q' "$out/merged")"
# shellcheck disable=SC2086  # SBATCH_ARGS is a list of options
if [[ -n $spec ]]; then
  shard_cmd="$quoted_pdrbench run $(printf '%q' "$config") --threads \${SLURM_CPUS_PER_TASK} \
--shard \${SLURM_ARRAY_TASK_ID}/$shards --out $(printf '%q' "$out")/shard-\${SLURM_ARRAY_TASK_ID}"
  array_id=$(sbatch --parsable --job-name=pdrbench-sweep --array="$spec" --cpus-per-task="$cpus" \
    --output="$out/logs/shard-%a.log" ${SBATCH_ARGS:-} --wrap="$shard_cmd")
  array_id=${array_id%%;*}
  merge_id=$(sbatch --parsable --job-name=pdrbench-merge --dependency=afterok:"$array_id" --kill-on-invalid-dep=yes \
    --output="$out/logs/merge.log" ${SBATCH_ARGS:-} --wrap="$merge_cmd")
  echo "submitted array $array_id (shards $spec of $shards, $cpus CPUs each${SBATCH_ARGS:+ unless SBATCH_ARGS sets them}) and merge job ${merge_id%%;*}"
else
  array_id=""
  merge_id=$(sbatch --parsable --job-name=pdrbench-merge --output="$out/logs/merge.log" ${SBATCH_ARGS:-} --wrap="$merge_cmd")
  echo "all $shards shards have results; submitted merge job ${merge_id%%;*}"
fi
echo "$array_id ${merge_id%%;*}" > "$jobs_file"
echo "merged results will be in $out/merged; if a shard fails or is cancelled, rerun this same command"
