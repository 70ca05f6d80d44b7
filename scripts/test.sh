#!/usr/bin/env bash
# Quick start 2: builds the library's tests and examples and runs the test suite. The
# benchmarks are built by their own scripts (bench/*.sh), which configure with
# PEBBLE_BUILD_BENCHMARKS=ON; the suite compiles and checks the hand-written baseline itself.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPEBBLE_BUILD_TESTS=ON -DPEBBLE_BUILD_EXAMPLES=ON -DPEBBLE_BUILD_STUDIES=ON \
      -DPEBBLE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build -j "$(nproc)"
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
