#!/usr/bin/env bash
# Quick start 2: builds the library's tests, examples and benchmarks and runs the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPEBBLE_BUILD_TESTS=ON -DPEBBLE_BUILD_EXAMPLES=ON \
      -DPEBBLE_BUILD_BENCHMARKS=ON >/dev/null
cmake --build build -j "$(nproc)"
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
