#!/usr/bin/env bash
# experiments/scripts/parallel_sweep.sh end to end with GNU parallel: a shard that fails leaves no
# merge; the same command again reruns that shard alone, and the merge equals one process.
source "$(dirname "$0")/sweep_test_lib.sh"
command -v parallel > /dev/null || { echo "GNU parallel is not installed (.ci/install-deps.sh installs it)" >&2; exit 77; }
small_config p true
script=$source_dir/experiments/scripts/parallel_sweep.sh
# A wrapper failing shard 2 once, as a killed node would.
cat > "$tmp/flaky" <<FL
#!/usr/bin/env bash
if [[ " \$* " == *" --shard 2/3 "* && ! -e "$tmp/failed-once" ]]; then touch "$tmp/failed-once"; exit 9; fi
exec "$pdrbench" "\$@"
FL
chmod +x "$tmp/flaky"
if PDRBENCH=$tmp/flaky "$script" "$tmp/p.yaml" "$tmp/sweep" 3 2 > /dev/null 2> "$tmp/err"; then fail "a failed shard still merged"; fi
grep -q "1 shard(s) failed" "$tmp/err" || fail "the failure is not reported: $(cat "$tmp/err")"
[[ ! -e $tmp/sweep/merged && ! -e $tmp/sweep/shard-2/results.json ]] || fail "a failed shard left a result or a merge"
stamp1=$(stat -c %Y.%s "$tmp/sweep/shard-1/results.json")
sleep 1
PDRBENCH=$tmp/flaky "$script" "$tmp/p.yaml" "$tmp/sweep" > "$tmp/merged.md" 2> "$tmp/err" || fail "resume failed: $(cat "$tmp/err")"
grep -q "running shards 2 of 3" "$tmp/err" || fail "the resume did not rerun shard 2 alone: $(cat "$tmp/err")"
[[ $(stat -c %Y.%s "$tmp/sweep/shard-1/results.json") == "$stamp1" ]] || fail "the resume reran shard 1"
same_as_one p "$tmp/sweep/merged"
cmp -s "$tmp/merged.md" "$tmp/p-one.md" || fail "merge's stdout differs from the one-process run's"
# the merge glob of the docs matches the shard folders and nothing else
[[ $(printf '%s\n' "$tmp"/sweep/shard-* | wc -l) == 3 ]] || fail "OUTDIR/shard-* matches more than the shards"
echo "parallel_sweep.sh: OK"
