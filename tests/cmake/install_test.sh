#!/usr/bin/env bash
# The install (CMakeLists.txt): `cmake --install BUILD --prefix P` gives P/bin/pdrbench and the
# shipped configs in P/share/pdrbench/configs, and the installed binary runs them from another
# folder, by path and by bare name.
set -euo pipefail
build=${1:?usage: install_test.sh BUILD_DIR}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/pdrbench_install_test_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$tmp/P" > /dev/null
[[ -x $tmp/P/bin/pdrbench ]] || fail "no P/bin/pdrbench"
for f in paper.yaml real.yaml datasets/iez.yaml; do
  [[ -f $tmp/P/share/pdrbench/configs/$f ]] || fail "no P/share/pdrbench/configs/$f"
done
mkdir "$tmp/elsewhere" && cd "$tmp/elsewhere"
"$tmp/P/bin/pdrbench" run "$tmp/P/share/pdrbench/configs/paper.yaml" --out by-path > by-path.md 2> err ||
  fail "the installed pdrbench could not run the installed paper.yaml: $(cat err)"
grep -q "480 walk runs" err || fail "unexpected run: $(cat err)"
"$tmp/P/bin/pdrbench" run paper.yaml --out by-name > by-name.md 2> err || fail "pdrbench run paper.yaml: $(cat err)"
cmp -s by-path/tables.md by-name/tables.md || fail "the bare name ran another config than the installed one"
[[ -f by-path/figures/trajectories_C03.svg ]] || fail "no figures"
echo "install OK"
