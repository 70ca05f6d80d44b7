#!/usr/bin/env bash
# The oedometer study: spheres and multi-spheres under displacement-driven and servo-held
# cycles, then its plots.
#   bash studies/oedometer/run.sh [study options]
# With no options it runs the paper's cell (D = 10 mm, H = 5 mm), five cycles, three seeds,
# two threads: hours for the multi-spheres (docs/studies/oedometer.md gives the sizes run and
# their times). Options are passed on, e.g. --height 0.0025 for half the bed, --grains spheres,
# --resume to continue after an interruption (Ctrl-C writes a checkpoint).
# Writes out/studies/oedometer/ and docs/studies/oedometer/*.png.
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
cmake --build build -j "$(nproc)" --target study_oedometer
out=out/studies/oedometer
./build/studies/study_oedometer --control both --seeds 3 --threads 2 --out "$out" "$@"
/usr/bin/python3 studies/oedometer/plot.py "$out" docs/studies/oedometer
echo "plots in docs/studies/oedometer"
