# Sourced by slurm_sweep.sh and parallel_sweep.sh (not run on its own): the shard bookkeeping of a
# sharded sweep in OUTDIR, so that rerunning the same command reruns only what is missing.
#
#   OUTDIR/sweep        the split (SHARDS) and the config's checksum, written by the first run;
#                       a rerun keeps that split, and refuses another config or split
#   OUTDIR/shard-K/     `pdrbench run CONFIG --shard K/SHARDS --out OUTDIR/shard-K`; complete once
#                       its results.json exists (pdrbench writes that file last, atomically)
#   OUTDIR/logs/        one log per shard and the merge's (so OUTDIR/shard-* matches only shards)
#   OUTDIR/merged/      `pdrbench merge OUTDIR/shard-1 ... OUTDIR/shard-SHARDS --out OUTDIR/merged`

# sweep_init CONFIG OUTDIR SHARDS_OR_EMPTY DEFAULT_SHARDS: sets `shards`, creates OUTDIR/logs.
sweep_init() {
  local config=$1 out=$2 asked=$3 default=$4 sum
  [[ -f $config ]] || { echo "$0: config $config not found" >&2; exit 2; }
  sum=$(cksum < "$config")
  mkdir -p "$out/logs"
  if [[ -f $out/sweep ]]; then
    local old_shards old_sum
    old_shards=$(sed -n 's/^shards=//p' "$out/sweep")
    old_sum=$(sed -n 's/^config_cksum=//p' "$out/sweep")
    if [[ $old_sum != "$sum" ]]; then
      echo "$0: $out holds shards of another config (or $config changed since): use a new OUTDIR" >&2
      exit 2
    fi
    if [[ -n $asked && $asked != "$old_shards" ]]; then
      echo "$0: $out was split into $old_shards shards, not $asked: rerun with $old_shards or use a new OUTDIR" >&2
      exit 2
    fi
    shards=$old_shards
  else
    shards=${asked:-$default}
    [[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "$0: SHARDS must be a positive integer, not '$shards'" >&2; exit 2; }
    printf 'shards=%s\nconfig_cksum=%s\n' "$shards" "$sum" > "$out/sweep"
  fi
}

# sweep_missing OUTDIR: the shard numbers (1-based, ascending) without a results.json.
sweep_missing() {
  local k
  for ((k = 1; k <= shards; ++k)); do
    [[ -f $1/shard-$k/results.json ]] || echo "$k"
  done
}

# sweep_dirs OUTDIR: every shard folder, in order, for the merge.
sweep_dirs() {
  local k
  for ((k = 1; k <= shards; ++k)); do printf '%s\n' "$1/shard-$k"; done
}
