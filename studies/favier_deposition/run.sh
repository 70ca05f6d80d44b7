#!/usr/bin/env bash
# The deposition study at the paper's size: every set, both representations, both mass models,
# five seeds (about five minutes on one core), then its plots.
#   bash studies/favier_deposition/run.sh [study options, e.g. --seeds 3 or --resume]
# Writes out/studies/favier_deposition/ (results.csv, shapes.csv, per run deposit.pvd,
# settling.csv, side_view.svg) and docs/studies/favier_deposition/*.png. Interrupted (Ctrl-C),
# it continues with --resume.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash studies/shared/prepare.sh study_favier_deposition
out=out/studies/favier_deposition
./build/studies/study_favier_deposition --seeds 5 --out "$out" "$@"
/usr/bin/python3 studies/favier_deposition/plot.py "$out/results.csv" docs/studies/favier_deposition
echo "plots in docs/studies/favier_deposition"
