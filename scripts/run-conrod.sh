#!/usr/bin/env bash
# The main job: installs dependencies, builds, and generates the bundled con-rod's grasps with Table I's parameters.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2 --target pinch
mkdir -p out
./build/pinch generate assets/parts/conrod/conrod.stl --units mm \
  --skeleton assets/parts/conrod/skeleton.json --gripper assets/grippers/parallel_jaw_50.json \
  -o out/conrod.h5
