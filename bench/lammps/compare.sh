#!/usr/bin/env bash
# pebble and LAMMPS side by side on the scene of bench/lammps/scene.cpp (docs/benchmarks.md):
# particle-steps per second of both, one and two threads for pebble and one and two MPI ranks for
# LAMMPS, and the settled state (mean body height, kinetic energy) of LAMMPS against the scatter
# of pebble over seeds. The timing is also taken in `rounds` interleaved rounds on seed 1 (pebble
# one thread, LAMMPS one rank, pebble two threads, LAMMPS two ranks), whose median ratios do not
# depend on how fast this shared machine happens to be during one block of runs.
#   bash bench/lammps/compare.sh [steps] [seeds] [shapes] [rounds]
# PEBBLE_ARCH=native (or x86-64-v3, ...) in the environment builds pebble for that instruction
# set (cmake/pebble_helpers.cmake); empty, the portable default. PEBBLE_LANES=1 times pebble with
# its pair contacts in lanes (bench_lammps_scene_lanes).
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-20000}
seeds=${2:-3}
shapes=${3:-sphere tri}
rounds=${4:-3}
work=out/lammps
bash scripts/install_deps.sh
if ! command -v lmp >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq lammps
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPEBBLE_BUILD_BENCHMARKS=ON -DPEBBLE_ARCH="${PEBBLE_ARCH:-}" >/dev/null
scene=bench_lammps_scene
[ "${PEBBLE_LANES:-0}" = 1 ] && scene=bench_lammps_scene_lanes
cmake --build build -j "$(nproc)" --target "$scene"
mkdir -p "$work"
mpi=(mpirun --allow-run-as-root --oversubscribe)

for shape in $shapes; do
  elements=1; [ "$shape" = tri ] && elements=3
  for seed in $(seq 1 "$seeds"); do
    for threads in 1 2; do
      ./build/bench/"$scene" "$shape" "$seed" "$work" "$steps" "$threads" \
        >"$work/pebble_${shape}_${seed}_${threads}.txt"
    done
  done
  for ranks in 1 2; do
    (cd "$work" && "${mpi[@]}" -np "$ranks" lmp -in "../../bench/lammps/in.${shape}.lmp" \
       -var data "${shape}_1.data" -var steps "$steps" -log "lammps_${shape}_${ranks}.log" >/dev/null)
  done
  awk -v shape="$shape" -v elements="$elements" -v seeds="$seeds" '
    # Kinetic energy every 2000 steps: pebble prints "step energy" lines, LAMMPS thermo rows
    # "step energy terms... height" (its one-rank log only).
    FILENAME ~ /_1\.txt$/ && NF == 2 && $1 ~ /^[0-9]+$/ {
      ke[FILENAME, $1] = $2; files[FILENAME] = 1
      if (!($1 in listed)) { listed[$1] = 1; checkpoints++; step_at[checkpoints] = $1 }
    }
    /^ *Step / { thermo = FILENAME ~ /_1\.log$/; next }
    thermo && $1 ~ /^[0-9]+$/ { e = 0; for (i = 2; i < NF; i++) e += $i; lke[$1] = e }
    /^pebble/ {
      for (i = 1; i <= NF; i++) if ($i == "threads,") threads = $(i - 1)
      rate[threads] += $(NF-8); runs[threads]++
      if (threads == 1) { n++; h[n] = $(NF-1); sum_h += h[n] }
    }
    /^Loop time of/ { thermo = 0; ranks = $6; lrate[ranks] = $12 * $9 / $4 / elements }
    /^lammps mean body height/ { lh = $5 }
    END {
      mean_h = sum_h / n; var = 0
      for (i = 1; i <= n; i++) var += (h[i] - mean_h)^2
      sd = n > 1 ? sqrt(var / (n - 1)) : 0
      p1 = rate[1] / runs[1]; p2 = rate[2] / runs[2]
      printf "%s: pebble %.3g body-steps/s (1 thread), %.3g (2 threads), mean of %d seeds; LAMMPS %.3g (1 rank), %.3g (2 ranks)\n", shape, p1, p2, n, lrate[1], lrate[2]
      printf "%s: pebble / LAMMPS per core %.2f, on two cores %.2f; 2 / 1 threads: pebble %.2f, LAMMPS %.2f\n", shape, p1 / lrate[1], p2 / lrate[2], p2 / p1, lrate[2] / lrate[1]
      tolerance = 3 * sd > 0.002 ? 3 * sd : 0.002
      verdict = (lh - mean_h)^2 <= tolerance^2 ? "agree" : "DISAGREE"
      printf "%s: mean body height pebble %.5f +- %.5f m (seeds), LAMMPS %.5f m: %s within %.4f m\n", shape, mean_h, sd, lh, verdict, tolerance
      # Decay: the first checkpoint at which the kinetic energy is below 1 % of its peak.
      first = 1e30; last = -1
      for (f in files) {
        peak = 0
        for (k = 1; k <= checkpoints; k++) if (ke[f, step_at[k]] > peak) peak = ke[f, step_at[k]]
        for (k = 1; k <= checkpoints; k++) if (ke[f, step_at[k]] < 0.01 * peak) break
        d = k <= checkpoints ? step_at[k] : 1e30
        if (d < first) first = d
        if (d > last) last = d
      }
      peak = 0
      for (k = 1; k <= checkpoints; k++) if (lke[step_at[k]] > peak) peak = lke[step_at[k]]
      for (k = 1; k <= checkpoints; k++) if (lke[step_at[k]] < 0.01 * peak) break
      ld = k <= checkpoints ? step_at[k] : 1e30
      spacing = checkpoints > 1 ? step_at[2] - step_at[1] : 0
      for (k = 1; k <= checkpoints; k++) {
        sum = 0; count = 0
        for (f in files) { sum += ke[f, step_at[k]]; count++ }
        printf "%s: kinetic energy at step %d: pebble %.3e J (mean of seeds), LAMMPS %.3e J\n", shape, step_at[k], sum / count, lke[step_at[k]]
      }
      verdict = ld >= first - spacing && ld <= last + spacing ? "agree" : "DISAGREE"
      printf "%s: kinetic energy below 1 %% of its peak from step %d to %d (pebble seeds), %d (LAMMPS): %s within one checkpoint\n", shape, first, last, ld, verdict
    }' "$work"/pebble_${shape}_*_[12].txt "$work/lammps_${shape}_1.log" "$work/lammps_${shape}_2.log"
done

# Interleaved rounds: body-steps per second of each run, then the median of each ratio.
pebble_rate() {  # shape threads
  ./build/bench/"$scene" "$1" 1 "$work" "$steps" "$2" | awk '/^pebble/ { print $(NF-8) }'
}
lammps_rate() {  # shape ranks elements
  (cd "$work" && "${mpi[@]}" -np "$2" lmp -in "../../bench/lammps/in.$1.lmp" -var data "$1_1.data" \
     -var steps "$steps" -log "round_$1_$2.log" >/dev/null)
  awk -v elements="$3" '/^Loop time of/ { print $12 * $9 / $4 / elements }' "$work/round_$1_$2.log"
}
median() { sort -g | awk '{ v[NR] = $1 } END { print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
for shape in $shapes; do
  elements=1; [ "$shape" = tri ] && elements=3
  : >"$work/rounds_$shape.txt"
  for round in $(seq 1 "$rounds"); do
    p1=$(pebble_rate "$shape" 1); l1=$(lammps_rate "$shape" 1 "$elements")
    p2=$(pebble_rate "$shape" 2); l2=$(lammps_rate "$shape" 2 "$elements")
    echo "$p1 $l1 $p2 $l2" >>"$work/rounds_$shape.txt"
  done
  per_core=$(awk '{ print $1 / $2 }' "$work/rounds_$shape.txt" | median)
  two_cores=$(awk '{ print $3 / $4 }' "$work/rounds_$shape.txt" | median)
  pebble_threads=$(awk '{ print $3 / $1 }' "$work/rounds_$shape.txt" | median)
  lammps_ranks=$(awk '{ print $4 / $2 }' "$work/rounds_$shape.txt" | median)
  printf "%s, median of %d interleaved rounds (seed 1): pebble / LAMMPS per core %.2f, on two cores %.2f; 2 / 1 threads: pebble %.2f, LAMMPS %.2f\n" \
    "$shape" "$rounds" "$per_core" "$two_cores" "$pebble_threads" "$lammps_ranks"
done
