# Sourced by the sweep script tests: a small sweep (paper.yaml at 4 walks per configuration, 64
# jobs, figures as asked) run once in one process, and the comparison of a merged folder with it.
set -euo pipefail
pdrbench=${1:?usage: TEST PDRBENCH SOURCE_DIR}
source_dir=${2:?usage: TEST PDRBENCH SOURCE_DIR}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/pdrbench_sweep_test_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# small_config NAME FIGURES(true|false): writes $tmp/NAME.yaml and runs it whole into $tmp/NAME-one.
small_config() {
  sed -e 's/^\( *walks:\) 30 .*/\1 4  # per configuration/' -e "s/^\( *figures:\) true/\1 $2/" \
    "$source_dir/configs/paper.yaml" > "$tmp/$1.yaml"
  grep -q "walks: 4" "$tmp/$1.yaml" && grep -q "figures: $2" "$tmp/$1.yaml" || fail "could not shrink paper.yaml"
  "$pdrbench" run "$tmp/$1.yaml" --out "$tmp/$1-one" > "$tmp/$1-one.md" 2> /dev/null
}

# same_as_one NAME MERGED: every output of MERGED equals the one-process run byte for byte
# (results.json: all but the provenance, which names the command and the timings).
same_as_one() {
  local one=$tmp/$1-one merged=$2 f
  diff <(cd "$one" && find . -type f | sort) <(cd "$merged" && find . -type f | sort) > /dev/null ||
    fail "$merged holds other files than $one: $(diff <(cd "$one" && find . | sort) <(cd "$merged" && find . | sort) | tr '\n' ' ')"
  while read -r f; do
    [[ $f == ./results.json ]] && continue
    cmp -s "$one/$f" "$merged/$f" || fail "$merged/$f differs from the one-process run"
  done < <(cd "$one" && find . -type f)
  cmp -s <(jq -S 'del(.provenance)' "$one/results.json") <(jq -S 'del(.provenance)' "$merged/results.json") ||
    fail "$merged/results.json: walks or statistics differ from the one-process run"
}
