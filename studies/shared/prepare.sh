#!/usr/bin/env bash
# What a study's run.sh needs before it runs: the build's packages and matplotlib (Debian's),
# a Release configuration with the studies, and the study's program built.
#   bash studies/shared/prepare.sh <target>
set -euo pipefail
cd "$(dirname "$0")/../.."
bash scripts/install_deps.sh
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq python3-matplotlib >/dev/null
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPEBBLE_BUILD_STUDIES=ON >/dev/null
cmake --build build -j "$(nproc)" --target "$1"
