#!/usr/bin/env bash
# experiments/scripts/slurm_sweep.sh end to end with a stand-in sbatch (no Slurm needed): the flags
# it passes (CPUs per task, SBATCH_ARGS last so they win), a cancelled shard leaving no merge, the
# rerun submitting only that shard, and the merged outputs equal to one process, figures off.
source "$(dirname "$0")/sweep_test_lib.sh"
small_config s false
# The stand-ins: sbatch records each call's arguments, runs the array tasks it is given at once (skipping
# those in CANCEL, as scancel would), and runs a dependent job only if all its tasks succeeded.
mkdir -p "$tmp/bin"
cat > "$tmp/bin/sbatch" <<'SB'
#!/usr/bin/env bash
set -u
printf '%s\n' "$*" >> "$SBATCH_LOG"
array="" cpus=1 output=/dev/null wrap="" dep=""
for a in "$@"; do
  case $a in
    --array=*) array=${a#*=} ;; --cpus-per-task=*) cpus=${a#*=} ;; --output=*) output=${a#*=} ;;
    --wrap=*) wrap=${a#*=} ;; --dependency=afterok:*) dep=${a#*afterok:} ;;
  esac
done
id=$(( $(cat "$SBATCH_STATE/next" 2> /dev/null || echo 100) + 1 )); echo "$id" > "$SBATCH_STATE/next"
state=ok
if [[ -n $dep && $(cat "$SBATCH_STATE/$dep") != ok ]]; then state=cancelled  # --kill-on-invalid-dep
elif [[ -n $array ]]; then
  for k in $(for p in ${array//,/ }; do if [[ $p == *-* ]]; then seq "${p%-*}" "${p#*-}"; else echo "$p"; fi; done); do
    if [[ " ${CANCEL:-} " == *" $k "* ]]; then state=cancelled; continue; fi
    SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=$cpus bash -c "$wrap" > "${output//%a/$k}" 2>&1 || state=failed
  done
else
  SLURM_CPUS_PER_TASK=$cpus bash -c "$wrap" > "$output" 2>&1 || state=failed
fi
echo "$state" > "$SBATCH_STATE/$id"
echo "$id"
SB
# sinfo: one partition of 2-CPU nodes; squeue: nothing queued (every stand-in job has finished).
printf '#!/bin/sh\necho 2\n' > "$tmp/bin/sinfo"
printf '#!/bin/sh\nexit 0\n' > "$tmp/bin/squeue"
chmod +x "$tmp/bin/sbatch" "$tmp/bin/sinfo" "$tmp/bin/squeue"
export PATH="$tmp/bin:$PATH" SBATCH_LOG=$tmp/sbatch.log SBATCH_STATE=$tmp/state PDRBENCH=$pdrbench
mkdir -p "$SBATCH_STATE"
script=$source_dir/experiments/scripts/slurm_sweep.sh

# 0. More CPUs per task than any node has: refused before anything is submitted.
if CPUS_PER_TASK=8 "$script" "$tmp/s.yaml" "$tmp/sweep" 3 2> "$tmp/err" > /dev/null; then fail "CPUS_PER_TASK=8 on 2-CPU nodes accepted"; fi
grep -q "largest node has 2 CPUs" "$tmp/err" || fail "wrong message for CPUS_PER_TASK=8: $(cat "$tmp/err")"
[[ ! -s $SBATCH_LOG ]] || fail "CPUS_PER_TASK=8 still submitted"

# 1. Three shards, shard 2 cancelled; SBATCH_ARGS overrides the script's CPUs per task.
CANCEL=2 CPUS_PER_TASK=2 SBATCH_ARGS="--cpus-per-task=1 --time=10" "$script" "$tmp/s.yaml" "$tmp/sweep" 3 > /dev/null
first=$(sed -n 1p "$SBATCH_LOG")
[[ $first == *"--array=1-3 --cpus-per-task=2 "*"--cpus-per-task=1 --time=10 --wrap="* ]] ||
  fail "array call: CPUS_PER_TASK, then SBATCH_ARGS after the script's flags; got: $first"
[[ $(sed -n 2p "$SBATCH_LOG") == *"--dependency=afterok:101 --kill-on-invalid-dep=yes"* ]] ||
  fail "merge call: afterok on the array, cancelled with it; got: $(sed -n 2p "$SBATCH_LOG")"
[[ -f $tmp/sweep/shard-1/results.json && -f $tmp/sweep/shard-3/results.json ]] || fail "shards 1 and 3 did not run"
[[ ! -e $tmp/sweep/shard-2/results.json && ! -e $tmp/sweep/merged ]] || fail "a cancelled shard left a result or a merge"
[[ $(jq -r .provenance.threads "$tmp/sweep/shard-1/results.json") == 1 ]] || fail "the shard did not run --threads SLURM_CPUS_PER_TASK"
[[ $(jq -r '.partial.shard' "$tmp/sweep/shard-1/results.json") == 1/3 ]] || fail "a shard's results.json is not marked partial"
[[ $(jq 'has("cells")' "$tmp/sweep/shard-1/results.json") == false ]] || fail "a shard computed statistics of its partial data"
# merging by hand now fails, names the shard, and leaves no folder
if "$pdrbench" merge "$tmp"/sweep/shard-* --out "$tmp/bad" 2> "$tmp/err"; then fail "merge without shard 2 succeeded"; fi
grep -q "shard 2/3: no results.json" "$tmp/err" || fail "merge error does not name the shard: $(cat "$tmp/err")"
[[ ! -e $tmp/bad ]] || fail "a failed merge left its output folder"

# 2. The same command again: only shard 2 and the merge are submitted; the result equals one process.
: > "$SBATCH_LOG"
"$script" "$tmp/s.yaml" "$tmp/sweep" > /dev/null
[[ $(wc -l < "$SBATCH_LOG") == 2 && $(sed -n 1p "$SBATCH_LOG") == *"--array=2 --cpus-per-task=2 "* ]] ||
  fail "the rerun did not submit shard 2 alone (default: the 2 CPUs sinfo lists): $(cat "$SBATCH_LOG")"
same_as_one s "$tmp/sweep/merged"

# 3. Everything present: only the merge; another split or config is refused.
: > "$SBATCH_LOG"
"$script" "$tmp/s.yaml" "$tmp/sweep" 3 > /dev/null
[[ $(wc -l < "$SBATCH_LOG") == 1 && $(cat "$SBATCH_LOG") == *"merge"* && $(cat "$SBATCH_LOG") != *"--array"* ]] ||
  fail "a complete sweep resubmitted shards: $(cat "$SBATCH_LOG")"
if "$script" "$tmp/s.yaml" "$tmp/sweep" 4 2> "$tmp/err" > /dev/null; then fail "another split was accepted"; fi
grep -q "split into 3 shards" "$tmp/err" || fail "wrong message for another split: $(cat "$tmp/err")"
echo "slurm_sweep.sh: stand-in sbatch path OK"
