#!/usr/bin/env bash
# Builds and runs the accuracy sweep, then draws its plots (docs/accuracy.md):
#   bash bench/accuracy/run.sh [csv directory] [png directory] [seeds] [one case]
set -euo pipefail
cd "$(dirname "$0")/../.."
csv=${1:-out/accuracy}
png=${2:-docs/accuracy}
seeds=${3:-3}
case=${4:-}
bash scripts/install_deps.sh
if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-matplotlib
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPEBBLE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j "$(nproc)" --target bench_accuracy
./build/bench/bench_accuracy "$csv" "$seeds" $case
/usr/bin/python3 bench/accuracy/plot.py "$csv" "$png"
echo "plots in $png"
