#!/usr/bin/env bash
# The whole test suite from a clean clone: installs dependencies, builds (Release, Ninja), runs every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
ctest --test-dir build -j 2 --output-on-failure --timeout 900
