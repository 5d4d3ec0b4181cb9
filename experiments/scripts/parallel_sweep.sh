#!/usr/bin/env bash
# A big sweep on one machine (or over ssh hosts) with GNU parallel, then the merge.
#
#   experiments/scripts/parallel_sweep.sh CONFIG OUTDIR [SHARDS] [JOBS]
#
# runs `pdrbench run CONFIG --shard K/SHARDS --threads 1 --out OUTDIR/shard-K` for the shards,
# JOBS at a time (logs in OUTDIR/logs/shard-K.log, GNU parallel's joblog in OUTDIR/logs/joblog),
# then `pdrbench merge OUTDIR/shard-1 ... --out OUTDIR/merged` when all have succeeded (its
# tables on stdout).
#
# Resume: run the same command again. Only the shards without OUTDIR/shard-K/results.json (failed,
# interrupted or never run) are rerun, with the split recorded in OUTDIR/sweep, then the merge.
#
# Variables read:
#   PDRBENCH       the pdrbench binary (default: pdrbench on PATH)
#   PARALLEL_ARGS  extra options for GNU parallel, word-split; e.g. `-S host1,host2` spreads the
#                  shards over machines sharing OUTDIR
#   SHARDS         the third argument; default: one per core (nproc; a resumed sweep keeps its split)
#   JOBS           the fourth argument; shards at once, default one per core (nproc)
set -euo pipefail
usage="usage: parallel_sweep.sh CONFIG OUTDIR [SHARDS] [JOBS]"
config=${1:?$usage}
out=${2:?$usage}
jobs=${4:-$(nproc)}
pdrbench=${PDRBENCH:-pdrbench}
# shellcheck source=experiments/scripts/sweep_shards.sh
source "$(dirname "${BASH_SOURCE[0]}")/sweep_shards.sh"
sweep_init "$config" "$out" "${3:-}" "$(nproc)"
missing=$(sweep_missing "$out")
if [[ -n $missing ]]; then
  echo "running shards $(tr '\n' ' ' <<< "$missing")of $shards" >&2
  rc=0
  # shellcheck disable=SC2086  # PARALLEL_ARGS is a list of options
  parallel ${PARALLEL_ARGS:-} --jobs "$jobs" --joblog "$out/logs/joblog" \
    "$pdrbench" run "$config" --threads 1 --shard {}/"$shards" --out "$out"/shard-{} \
    '>' "$out"/logs/shard-{}.log '2>&1' <<< "$missing" || rc=$?
  if ((rc != 0)); then
    echo "parallel_sweep.sh: $rc shard(s) failed (see $out/logs/shard-K.log); fix the cause and rerun this same command" >&2
    exit 1
  fi
fi
mapfile -t dirs < <(sweep_dirs "$out")
"$pdrbench" merge "${dirs[@]}" --out "$out/merged"  # Tables III and IV on stdout
echo "merged $shards shards into $out/merged" >&2
