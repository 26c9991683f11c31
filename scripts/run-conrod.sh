#!/usr/bin/env bash
# The main job: installs dependencies, builds, then on the bundled (scan-like) con-rod generates and scores its
# grasps with Table I's parameters, selects the top 10 %, simulates one pile and rates its candidates; then, when a
# display is present, opens pinch-studio on the con-rod.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j 2 --target pinch pinch-studio pinch_python
# `import pinch` in Debian's python3: the build's module folder on the user's site path
site=$(/usr/bin/python3 -m site --user-site)
mkdir -p "$site" && echo "$PWD/build/python" > "$site/pinch.pth"
mkdir -p out
part=assets/parts/conrod/conrod_scan.stl
./build/pinch generate "$part" --units mm \
  --skeleton assets/parts/conrod/skeleton.json --gripper assets/grippers/parallel_jaw_50.json -o out/conrod_scan.h5
./build/pinch select out/conrod_scan.h5 --top 10% -o out/conrod_scan_top10.json
./build/pinch pile "$part" --units mm --skeleton assets/parts/conrod/skeleton.json --count 25 --seed 1 -o out/pile_1.json
./build/pinch evaluate out/pile_1.json --units mm --grasps out/conrod_scan_top10.json \
  --nominal assets/parts/conrod/nominal.json
echo "The paper's 100-pile experiment (about a minute on 2 cores):"
echo "  ./build/pinch experiment $part --units mm -s assets/parts/conrod/skeleton.json \\"
echo "    --grasps out/conrod_scan_top10.json --nominal assets/parts/conrod/nominal.json --piles 100 --csv out/experiment.csv"
./build/pinch render --part "$part" --units mm -s assets/parts/conrod/skeleton.json --grasps out/conrod_scan.h5 \
  --filter robust --alpha 0.3 --view iso -o out/conrod_scan_robust.png
if [ -n "${DISPLAY:-}" ] && [ "${CI:-}" != "true" ]; then
  exec ./build/pinch-studio "$part" --units mm --skeleton assets/parts/conrod/skeleton.json \
    --gripper assets/grippers/parallel_jaw_50.json
fi
