#!/usr/bin/env bash
# The seed-coater study: the spheres' rolling-friction ladder and the clumps of 5 to 20 spheres
# in the rotary batch seed coater at the paper's 4200 seeds, then the plots.
#   bash studies/seed_coater/run.sh [study options]
# With no options (or --resume alone): every sphere case and the 5-sphere clumps with three
# seeds each, 4 s of process time measured from 1 s, and the 10-, 15- and 20-sphere clumps with
# three seeds each, 2 s measured from 1 s; two runs at a time (one thread each), about 2.5 hours
# on two cores
# (docs/studies/seed_coater.md); --resume continues after an interruption (Ctrl-C writes a
# checkpoint) and keeps the finished runs. Other options run one stream with them, e.g.
# --case spheres-0.1,clumps-5 --repetitions 3 --time 25.
# Writes out/studies/seed_coater/ and docs/studies/seed_coater/*.png.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash studies/shared/prepare.sh study_seed_coater
out=out/studies/seed_coater
study=./build/studies/study_seed_coater
if [ $# -eq 0 ] || [ "$*" = "--resume" ]; then
  # Two streams of about equal cost: the spheres and the 20-sphere clumps in one, the other
  # clumps in the other (plot.py collects the runs of both).
  ( "$study" --case spheres-0.01,spheres-0.05,spheres-0.1,spheres-0.2,spheres-0.3 \
      --repetitions 3 --out "$out" "$@"
    "$study" --case clumps-20 --time 2 --repetitions 3 --out "$out" "$@" ) &
  ( "$study" --case clumps-5 --repetitions 3 --out "$out" "$@"
    "$study" --case clumps-10,clumps-15 --time 2 --repetitions 3 --out "$out" "$@" ) &
  wait
else
  "$study" --repetitions 3 --out "$out" "$@"
fi
/usr/bin/python3 studies/seed_coater/plot.py "$out" docs/studies/seed_coater
echo "plots in docs/studies/seed_coater"
