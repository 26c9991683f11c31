#!/usr/bin/env bash
# The whole test suite from a clean clone: installs dependencies, builds (Release, Ninja), runs every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2
# the window tests need a display: without one, the suite runs under a virtual X server (Xvfb)
if [ -z "${DISPLAY:-}" ]; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build -j 2 --output-on-failure --timeout 900
fi
ctest --test-dir build -j 2 --output-on-failure --timeout 900
