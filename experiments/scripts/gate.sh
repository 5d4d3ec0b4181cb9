#!/usr/bin/env bash
# The CI regression gate of one dataset kind: run its sweep, check it against the committed
# baseline (exit 1 = a mean significantly worse by more than the kind's tolerance; regenerate
# reports/baselines/KIND.json when a change is intended). .ci/run runs all three kinds; the
# sensitivity table (sensitivity.sh) sources this file, so both judge with the same settings.
#
#   experiments/scripts/gate.sh paper|real|field-gate [OUTDIR]
#     PDRBENCH = the binary (build/pdrbench), DATA_ROOT = the datasets (../shared/datasets)

gate_root=${DATA_ROOT:-../shared/datasets}

# The sweep's extra arguments: where its recordings are.
gate_data_args() {  # KIND
  case $1 in
    real) echo --data "$gate_root/iez" ;;
    field-gate) echo --data-root "$gate_root" ;;
  esac
}

# The relative worsening a significant change must exceed. Simulated walks and the catalog's
# datasets: 10 %. The 14 real walks are the same files in every run (the paired differences of
# unchanged code are exactly 0, no false alarm is possible), so their gate is tighter: 5 %, the
# size of a 1 mm/s velocity bias there (9IEZ EP over all configurations +5.6 %, Holm p 0.002,
# docs/results/gate-sensitivity.md).
gate_tolerance() {  # KIND
  case $1 in
    real) echo 0.05 ;;
    *) echo 0.10 ;;
  esac
}

if [[ "${BASH_SOURCE[0]}" == "$0" ]]; then
  set -euo pipefail
  cd "$(dirname "$0")/../.."
  pdrbench=${PDRBENCH:-build/pdrbench}
  kind=${1:?usage: gate.sh paper|real|field-gate [OUTDIR]}
  out=${2:-build/$kind-results}
  # shellcheck disable=SC2046
  "$pdrbench" run "configs/$kind.yaml" $(gate_data_args "$kind") --out "$out" --threads 2
  "$pdrbench" check "$out/results.json" --baseline "reports/baselines/${kind%-gate}.json" \
    --tolerance "$(gate_tolerance "$kind")"
fi
