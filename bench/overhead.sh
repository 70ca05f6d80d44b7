#!/usr/bin/env bash
# Cost of composition, measured two ways on the settled bed (Hertz-Mindlin, no rolling, spheres):
#  - instructions per step under callgrind, (Ir(S2) - Ir(S1)) / (S2 - S1), which removes the
#    setup and does not depend on the machine's load;
#  - wall time of the steps alone, alternating the two programs ROUNDS times, median of each.
# Both pairs are measured: the scalar programs, and the two whose sphere-sphere contacts are
# evaluated in lanes (the composed vector_contacts simulator and the baseline's hand-written
# vector loop).
# Usage: bench/overhead.sh [build dir] [particles] [rounds]
set -euo pipefail
build=${1:-build}
n=${2:-4000}
rounds=${3:-11}
probe="$build/bench/bench_step_probe"
instructions() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$probe" "$1" "$n" "$2" 2>&1 |
    awk '/Collected/ {print $4}'
}
echo "settled bed, N = $n"
for which in baseline composed baseline_lanes composed_lanes; do
  a=$(instructions "$which" 20)
  b=$(instructions "$which" 220)
  echo "  $which: $(( (b - a) / 200 )) instructions per step"
done
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
steps=$(( 8000000 / n ))
for which in baseline composed baseline_lanes composed_lanes; do : > "/tmp/pebble_overhead_$which"; done
for ((r = 0; r < rounds; ++r)); do
  for which in baseline composed baseline_lanes composed_lanes; do
    "$probe" "$which" "$n" "$steps" >> "/tmp/pebble_overhead_$which"
  done
done
for which in baseline composed baseline_lanes composed_lanes; do
  echo "  $which: median $(median < "/tmp/pebble_overhead_$which") s for $steps steps, $rounds rounds"
done
