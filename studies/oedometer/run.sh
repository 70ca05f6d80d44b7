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
bash studies/shared/prepare.sh study_oedometer
out=out/studies/oedometer
./build/studies/study_oedometer --control both --seeds 3 --threads 2 --out "$out" "$@"
/usr/bin/python3 studies/oedometer/plot.py "$out" docs/studies/oedometer
echo "plots in docs/studies/oedometer"
