#!/usr/bin/env bash
# The gate's sensitivity table (issue 18 item 3): each injected regression, set on every algorithm
# entry of configs/paper.yaml (simulated walks) and configs/real.yaml (the 14 real walks), run and
# checked against the committed baseline; then the false-alarm rate: unchanged code on 20 other
# seed sets of the paper sweep (walks the baseline does not hold: the Welch path).
#
#   experiments/scripts/sensitivity.sh [WORKDIR]      (PDRBENCH = the binary, DATA = the real walks)
#
# Prints a Markdown table: per dataset, "caught" with the cells flagged WORSE, or "missed".
set -euo pipefail
cd "$(dirname "$0")/../.."
pdrbench=${PDRBENCH:-build/pdrbench}
data=${DATA:-../shared/datasets/iez}
work=${1:-$(mktemp -d)}
mkdir -p "$work"

# label | parameters (field units, as in configs/algorithms.yaml)
regressions=(
  "detector threshold x0.5|stance.gyro_threshold: 0.3"
  "detector threshold x2|stance.gyro_threshold: 1.2"
  "ZUPT noise x30|ekf.sigma_zupt: 0.3"
  "Madgwick beta x3|madgwick.beta: 0.099"
  "gyro-bias prior x10|ekf.prior_gyro_bias: 0.001"
  "integration step +1 %|dt: 0.0101"
  "alignment 1 s shorter|alignment.samples: 100"
)

# Writes CONFIG with PARAMS on every algorithm entry.
inject() {  # SRC PARAMS OUT
  sed -E "s/^  - \{label: ([^,]+), id: ([^}]+)\}/  - {label: \1, id: \2, parameters: {$2}}/" "$1" >"$3"
}

# "caught: N (per algorithm: the means flagged WORSE)" or "missed", for one run against a baseline;
# the means are cells and per-algorithm rows ("all") of EP and abs(ED).
verdict() {  # RESULTS BASELINE
  local out worse
  out=$("$pdrbench" check "$1" --baseline "$2" || true)
  worse=$(grep '^WORSE' <<<"$out" || true)
  if [[ -z "$worse" ]]; then echo "missed"; return; fi
  sort -k2,2 <<<"$worse" | awk '{count[$2]++; if (!($2 in seen)) {seen[$2] = 1; order[++k] = $2}; n++}
       END {printf "caught: %d (", n; for (i = 1; i <= k; i++) printf "%s%s %d", (i > 1 ? ", " : ""), order[i], count[order[i]]; printf ")"}'
}

echo "| injected regression | simulated (paper sweep) | real walks |"
echo "|---|---|---|"
for r in "${regressions[@]}"; do
  label=${r%%|*}
  params=${r#*|}
  slug=$(tr -c 'a-zA-Z0-9' '_' <<<"$label")
  inject configs/paper.yaml "$params" "$work/$slug-paper.yaml"
  inject configs/real.yaml "$params" "$work/$slug-real.yaml"
  "$pdrbench" run "$work/$slug-paper.yaml" --out "$work/$slug-paper" >/dev/null 2>&1
  "$pdrbench" run "$work/$slug-real.yaml" --data "$data" --out "$work/$slug-real" >/dev/null 2>&1
  echo "| $label (\`$params\`) | $(verdict "$work/$slug-paper" reports/baselines/paper.json) | $(verdict "$work/$slug-real" reports/baselines/real.json) |"
done
echo "| 1 mm/s velocity bias | not expressible as a parameter | not expressible as a parameter |"

# False alarms: seeds 2..21 against the seed-1 baseline.
flagged=0
tested=0
for seed in $(seq 2 21); do
  sed -E "s/^    seed: 1 /    seed: $seed /" configs/paper.yaml >"$work/seed$seed.yaml"
  "$pdrbench" run "$work/seed$seed.yaml" --out "$work/seed$seed" >/dev/null 2>&1
  out=$("$pdrbench" check "$work/seed$seed" --baseline reports/baselines/paper.json || true)
  flagged=$((flagged + $(grep -c '^WORSE' <<<"$out" || true)))
  tested=$((tested + $(sed -nE 's/.*Holm across the ([0-9]+) tested.*/\1/p' <<<"$out")))
done
echo
echo "False alarms, unchanged code on seeds 2-21 (Welch path): $flagged of $tested tested means flagged."
