#!/usr/bin/env bash
# The gate's sensitivity table. Each injected regression is set on every
# algorithm entry of the three gated sweeps: configs/paper.yaml (simulated walks),
# configs/real.yaml (the prototype's 14 real walks) and configs/field-gate.yaml (the catalog's
# ground-truth datasets); each run is checked against a baseline of the unchanged code made here
# (so the table does not depend on how fresh reports/baselines/ is; the script says whether the
# unchanged runs pass the committed baselines, as .ci/run demands). Then the false-alarm rate:
# unchanged code on 20 other seed sets of the paper sweep (walks the baseline does not hold:
# the Welch path), the fraction of tested means flagged.
#
#   experiments/scripts/sensitivity.sh [--docs] [WORKDIR]
#     PDRBENCH = the binary (build/pdrbench), DATA_ROOT = the datasets (../shared/datasets)
#     --docs: also replace the table between the sensitivity markers of
#               docs/results/gate-sensitivity.md (--readme: the old name of --docs)
#
# Prints a Markdown table: per dataset kind, "caught" with the means flagged WORSE (and cells
# whose walks stopped running), or "missed" with the largest worsening of any mean.
set -euo pipefail
cd "$(dirname "$0")/../.."
write_docs=false
if [[ "${1:-}" == "--docs" || "${1:-}" == "--readme" ]]; then write_docs=true; shift; fi
pdrbench=${PDRBENCH:-build/pdrbench}
# shellcheck source=gate.sh
source experiments/scripts/gate.sh  # the gate's data arguments and tolerances
work=${1:-$(mktemp -d)}
mkdir -p "$work"

# label | parameters (field units, as `pdrbench algorithms --parameters` lists them)
regressions=(
  "detector threshold x0.5|stance.gyro_threshold: 0.3"
  "detector threshold x2|stance.gyro_threshold: 1.2"
  "ZUPT noise x30|ekf.sigma_zupt: 0.3"
  "Madgwick beta x3|madgwick.beta: 0.099"
  "gyro-bias prior x10|ekf.prior_gyro_bias: 0.001"
  "integration step +1 %|fault.step_error: 0.01"
  "alignment 1 s shorter|fault.alignment_shortfall: 1"
  "1 mm/s velocity bias|fault.velocity_bias: 0.001"
)
kinds=(paper real field-gate)

# Writes CONFIG with PARAMS on every algorithm entry.
inject() {  # SRC PARAMS OUT
  sed -E "s/^  - \{label: ([^,]+), id: ([^}]+)\}/  - {label: \1, id: \2, parameters: {$2}}/" "$1" >"$3"
}

run() {  # KIND CONFIG OUT
  # shellcheck disable=SC2046
  "$pdrbench" run "$2" $(gate_data_args "$1") --out "$3" --threads 2 >/dev/null 2>&1
}

# "caught: N (by algorithm; by quantity)" or "missed (largest worsening)", one run against a baseline.
verdict() {  # RESULTS BASELINE KIND
  local out worse
  out=$("$pdrbench" check "$1" --baseline "$2" --tolerance "$(gate_tolerance "$3")" || true)
  worse=$(grep -E '^(WORSE|FAILED)' <<<"$out" || true)
  if [[ -z "$worse" ]]; then
    # How far the means moved at all, and the largest significant worsening: the tolerance at
    # which the gate would have caught it.
    out=$("$pdrbench" check "$1" --baseline "$2" --tolerance 0 || true)
    awk '/^(WORSE|moved)/ {match($0, /\(\+[0-9.]+ %\)/); v = substr($0, RSTART + 2, RLENGTH - 5) + 0
                           if (v > max) max = v; if ($1 == "WORSE" && v > sig) sig = v}
         END {printf "missed (largest worsening %+.1f %%, ", max
              if (sig > 0) printf "largest significant %+.1f %%)", sig; else printf "none significant)"}' <<<"$out"
    return
  fi
  sort <<<"$worse" | awk '$1 == "FAILED" {failed++; next}
       {if (!($2 in alg)) algs[++na] = $2; alg[$2]++
        q = $4; sub(/:$/, "", q); if (q == "|ED|") q = "abs(ED)"; if (!(q in quantity)) qs[++nq] = q; quantity[q]++; n++}
       END {printf "caught: %d (", n + failed
            for (i = 1; i <= na; i++) printf "%s%s %d", (i > 1 ? ", " : ""), algs[i], alg[algs[i]]
            for (i = 1; i <= nq; i++) printf "%s%s %d", (i > 1 ? ", " : "; "), qs[i], quantity[qs[i]]
            if (failed) printf "%s%d cells with walks failing", (n ? "; " : ""), failed
            printf ")"}'
}

# The unchanged code: the baselines of the table, and whether it passes the committed ones.
for k in "${kinds[@]}"; do
  run "$k" "configs/$k.yaml" "$work/base-$k"
  committed=reports/baselines/${k%-gate}.json
  if ! "$pdrbench" check "$work/base-$k" --baseline "$committed" --tolerance "$(gate_tolerance "$k")" >"$work/base-$k.check"; then
    echo "warning: the unchanged code fails $committed (see $work/base-$k.check): refresh it" >&2
  fi
done

table=$(
  echo "| injected regression | simulated (paper sweep) | real walks | field (catalog truth) |"
  echo "|---|---|---|---|"
  for r in "${regressions[@]}"; do
    label=${r%%|*}
    params=${r#*|}
    slug=$(tr -c 'a-zA-Z0-9' '_' <<<"$label")
    row="| $label (\`$params\`)"
    for k in "${kinds[@]}"; do
      inject "configs/$k.yaml" "$params" "$work/$slug-$k.yaml"
      run "$k" "$work/$slug-$k.yaml" "$work/$slug-$k"
      row+=" | $(verdict "$work/$slug-$k" "$work/base-$k" "$k")"
    done
    echo "$row |"
  done
)

# False alarms: seeds 2..21 against the seed-1 baseline (no walk shared: Welch).
flagged=0
flagged0=0
raw=0
tested=0
runs_flagged=0
for seed in $(seq 2 21); do
  sed -E "s/^    seed: 1 /    seed: $seed /" configs/paper.yaml >"$work/seed$seed.yaml"
  run paper "$work/seed$seed.yaml" "$work/seed$seed"
  out=$("$pdrbench" check "$work/seed$seed" --baseline "$work/base-paper" || true)
  grep -q 'no walks shared with the baseline: Welch' <<<"$out" || { echo "seed $seed: not the Welch path" >&2; exit 1; }
  n=$(grep -c '^WORSE' <<<"$out" || true)
  all=$("$pdrbench" check "$work/seed$seed" --baseline "$work/base-paper" --tolerance 0 || true)
  flagged0=$((flagged0 + $(grep -c '^WORSE' <<<"$all" || true)))
  # Before Holm: the means whose own Welch p is below alpha (any direction), the test's calibration.
  raw=$((raw + $(grep -cE 'Welch p = (< 1e-4|0\.0[0-4])' <<<"$all" || true)))
  flagged=$((flagged + n))
  runs_flagged=$((runs_flagged + (n > 0)))
  tested=$((tested + $(sed -nE 's/.*Holm across the ([0-9]+) tested.*/\1/p' <<<"$out")))
done
alarms=$(awk -v f="$flagged" -v f0="$flagged0" -v raw="$raw" -v t="$tested" -v r="$runs_flagged" \
  'BEGIN {printf "False alarms, unchanged code on seeds 2-21 against seed 1 (Welch path, alpha 0.05): %d of %d tested means flagged (%.2f %%), %d of 20 runs with any flag; on significance alone (--tolerance 0) %d (%.2f %%); before Holm, Welch p < 0.05 in %d (%.1f %%, nominal 5 %%).", f, t, 100 * f / t, r, f0, 100 * f0 / t, raw, 100 * raw / t}')
printf '%s\n\n%s\n' "$table" "$alarms"
if $write_docs; then
  /usr/bin/python3 - "$table" "$alarms" <<'EOF'
import re, sys
page = "docs/results/gate-sensitivity.md"
text = open(page).read()
block = "<!-- sensitivity:begin (experiments/scripts/sensitivity.sh --docs) -->\n" + sys.argv[1] + "\n\n" + sys.argv[2] + "\n<!-- sensitivity:end -->"
new, n = re.subn(r"<!-- sensitivity:begin.*?<!-- sensitivity:end -->", lambda m: block, text, flags=re.S)
if n != 1:
    sys.exit(page + ": no sensitivity markers")
open(page, "w").write(new)
EOF
fi
