#!/usr/bin/env bash
# Builds and runs the Google Benchmark suite; prints medians of 5 repetitions.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j 2 --target pinch_bench >/dev/null
./build/tests/pinch_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@" | grep -E "median|Benchmark|---"
