#!/usr/bin/env bash
# Installs the Debian 12 packages pdrbench needs to build and test, only those missing.
# Used by both README Quick start commands and by .ci/run.
set -euo pipefail
packages=(cmake g++ ninja-build libeigen3-dev libboost-dev nlohmann-json3-dev libyaml-cpp-dev
          catch2 libcli11-dev libtbb-dev libbenchmark-dev libmatio-dev libssl-dev pkg-config
          python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas
          python3-matplotlib python3-sklearn
          parallel jq   # the sweep scripts' tests: GNU parallel, and jq to compare results.json
          clang-format)  # the format test (.clang-format)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then exit 0; fi
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "installing: ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
