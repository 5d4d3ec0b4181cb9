#!/usr/bin/env bash
# A big sweep on one machine (or over ssh hosts) with GNU parallel, then the merge.
#
#   experiments/scripts/parallel_sweep.sh CONFIG OUTDIR [SHARDS] [JOBS]
#
# runs `pdrbench run CONFIG --shard K/SHARDS --threads 1 --out OUTDIR/shard-K` for K = 1..SHARDS,
# JOBS at a time (default: one per core), and `pdrbench merge` on the result. With --joblog,
# a rerun (`--resume-failed`) repeats only the shards that failed. Add `-S host1,host2` to
# PARALLEL_ARGS to spread shards over machines sharing OUTDIR.
set -euo pipefail
config=${1:?usage: parallel_sweep.sh CONFIG OUTDIR [SHARDS] [JOBS]}
out=${2:?usage: parallel_sweep.sh CONFIG OUTDIR [SHARDS] [JOBS]}
shards=${3:-$(nproc)}
jobs=${4:-$(nproc)}
pdrbench=${PDRBENCH:-pdrbench}
mkdir -p "$out"
seq 1 "$shards" | parallel ${PARALLEL_ARGS:-} --jobs "$jobs" --halt now,fail=1 --joblog "$out/joblog" --resume-failed \
  "$pdrbench" run "$config" --threads 1 --shard {}/"$shards" --out "$out"/shard-{} '>' "$out"/shard-{}.md
dirs=()
for k in $(seq 1 "$shards"); do dirs+=("$out/shard-$k"); done
"$pdrbench" merge "${dirs[@]}" --out "$out/merged"
