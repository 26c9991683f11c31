#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) in build-fuzz/ (or PINCH_FUZZ_BUILD) and runs each from a seed corpus (the
# project's own valid files plus the bad-input corpus). Fails on any crash, leak, timeout or runaway memory; prints
# the executions per target. Usage: scripts/fuzz.sh [SCALE] [SECONDS_PER_TARGET] [repeat|search]
#   repeat (the default, what CI runs): each target runs a fixed number of inputs (about 20 s a target here, times
#     SCALE) from a fresh working corpus with seed 1, and without the two things that make libFuzzer differ from run
#     to run: the comparison-operand dictionary (it holds stack and heap addresses, which ASLR moves) and the
#     re-reading of the corpus folder every second. So CI tries exactly the inputs a local run tried.
#   search: the full libFuzzer (comparison dictionary on), seed 1 unless FUZZ_SEED is set: a stronger search that
#     no two runs repeat; use it with a SCALE of 10 or more to look for new faults before they reach CI.
# PINCH_FUZZ_TARGETS="mesh hand" runs only those targets. SECONDS_PER_TARGET (default 120) only caps a slow machine. Needs a normal build in build/ (scripts/test.sh makes
# it) for the seed database, pile and scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scale=${1:-1}
seconds=${2:-120}
mode=${3:-repeat}
case "$mode" in
  repeat) mode_flags="-seed=1 -use_cmp=0 -reload=0" ;;
  search) mode_flags="-seed=${FUZZ_SEED:-1}" ;;
  *) echo "fuzz.sh: mode must be repeat or search, not '$mode'" >&2; exit 2 ;;
esac
# inputs per target: about 20 s each on this 2-core machine, but mesh (it forks a child for assimp: about 100 s) and
# grasp_db (about 85 s)
declare -A inputs=([mesh]=400 [skeleton]=12000 [gripper]=70000 [params]=100000 [nominal]=25000 [scene]=20000
  [pile]=16000 [grasp_db]=50000 [description]=2500 [hand]=200000 [batch]=20000 [camera]=30000 [grasp_set]=20000)
# PINCH_FUZZ_BUILD names a build folder configured with -DPINCH_FUZZ=ON already (scripts/test.sh passes its
# sanitizer build, which is instrumented for libFuzzer too, so CI compiles the libraries once for both); without it
# the fuzzers get a folder of their own, without the tests
build=${PINCH_FUZZ_BUILD:-build-fuzz}
if [ -z "${PINCH_FUZZ_BUILD:-}" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPINCH_FUZZ=ON \
    -DPINCH_BUILD_TESTS=OFF >/dev/null
fi
cmake --build "$build" -j 2 --target pinch_fuzzers

seeds=$build/seeds
rm -rf "$seeds" && mkdir -p "$seeds"
for t in mesh skeleton gripper params nominal scene pile grasp_db description hand batch camera grasp_set; do mkdir -p "$seeds/$t"; done
conrod=assets/parts/conrod
cp "$conrod/skeleton.json" "$seeds/skeleton/"
cp assets/grippers/*.json "$seeds/gripper/"
cp "$conrod/nominal.json" "$seeds/nominal/"
cp assets/cameras/*.json "$seeds/camera/"
echo '{"format":"pinch-params","version":1,"delta_d":3,"epsilon":3,"alpha":2,"mu":0.5}' >"$seeds/params/table1.json"
# mesh seeds: the first byte picks the format (0 STL, 1 OBJ, 2 PLY, 3 OFF). The hard parts of make-test-parts are
# not among them: each of their mutations goes through the whole repair (4 inputs a second here, so the target
# would stop at its time cap, not at its count); the test suite runs them under the sanitizers instead
{ printf '\x00'; cat "$conrod/conrod.stl"; } >"$seeds/mesh/conrod.stl.bin"
printf '\x01v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' >"$seeds/mesh/tetra.obj.bin"
printf '\x02ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$seeds/mesh/tri.ply.bin"
printf '\x03OFF\n4 4 0\n0 0 0\n10 0 0\n0 10 0\n0 0 10\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' >"$seeds/mesh/tetra.off.bin"
# outputs of the real program: a small database, a pile, a scene
./build/pinch generate "$conrod/conrod.stl" --units mm -s "$conrod/skeleton.json" -g assets/grippers/parallel_jaw_50.json \
  --delta-d 12 -o "$seeds/grasp_db/conrod.h5" >/dev/null
# a grasp set needs robust grasps, which the coarse seed database above has none of: Table I's, 5 %, closed
./build/pinch generate "$conrod/conrod.stl" --units mm -s "$conrod/skeleton.json" -g assets/grippers/parallel_jaw_50.json \
  -o "$build/table1.h5" >/dev/null
./build/pinch select "$build/table1.h5" --top 5% --symmetric -o "$seeds/grasp_set/set.json" >/dev/null
./build/pinch pile "$conrod/conrod.stl" --units mm -s "$conrod/skeleton.json" --count 3 --seed 1 -o "$seeds/pile/pile.json" >/dev/null
./build/pinch render --part "$conrod/conrod.stl" --units mm -s "$conrod/skeleton.json" --size 64x48 -o $build/seed.png \
  --save-scene "$seeds/scene/scene.json" >/dev/null
# the scene names its files by absolute path; made relative, the seed (and so every input tried) is the same
# whatever folder the clone is in
sed -i "s#\"$PWD/#\"#g" "$seeds/scene/scene.json"
# and every hand-made bad file of the same kind
for t in skeleton gripper params nominal scene pile batch camera grasp_set; do cp tests/data/bad/$t/* "$seeds/$t/"; done
cp tests/data/bad/db/* "$seeds/grasp_db/"
# descriptions: the first byte picks the reader (0 URDF, 1 xacro, 2 SDF); the real hands of ../shared and the bad ones
real=../shared/grippers/real
{ printf '\x01'; cat "$real/franka_hand/robots/hand.xacro"; } >"$seeds/description/franka.xacro.bin"
{ printf '\x01'; cat "$real/robotiq_2f_85/urdf/robotiq_arg2f_85_model_macro.xacro"; } >"$seeds/description/robotiq.xacro.bin"
{ printf '\x02'; cat "$real/schunk_wsg_50/sdf/schunk_wsg_50_with_tip.sdf"; } >"$seeds/description/wsg.sdf.bin"
for f in tests/data/bad/description/*; do
  case "$f" in *.urdf) k='\x00' ;; *.xacro) k='\x01' ;; *) k='\x02' ;; esac
  { printf "$k"; cat "$f"; } >"$seeds/description/$(basename "$f").bin"
done
# Pinch gripper files (version 2): the bad hands and a good one, the target anchoring paths in tests/data/bad/hand/support
cp tests/data/bad/hand/*.json tests/data/bad/hand/support/good.json "$seeds/hand/"

# leaks inside assimp's own error paths (its PLY reader on a bad number) are assimp's: tests/sanitizers/lsan.supp
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
# corpus: a fingerprint of the working corpus a target ended with (its files are named by their SHA-1); two
# repeat-mode runs that tried the same inputs print the same fingerprints
# one target: its row (executions, rate, corpus fingerprint) goes to $build/fuzz_$t.row; non-zero on a fault
fuzz_one() {
  local t=$1 work=$build/corpus/$1 log=$build/fuzz_$1.log timeout=20
  rm -rf "$work" && mkdir -p "$work" $build/crashes
  # a hang inside assimp is cut by the import's own deadline (60 s and more), so mesh allows longer than that
  [ "$t" = mesh ] && timeout=150
  if ! "$build"/tests/fuzz/fuzz_$t "$work" "$seeds/$t" -runs=$((inputs[$t] * scale)) -max_total_time="$seconds" $mode_flags -timeout=$timeout -rss_limit_mb=2048 \
      -max_len=1048576 -artifact_prefix=$build/crashes/$t- -print_final_stats=1 >"$log" 2>&1; then
    echo "fuzz_$t failed; the input is in $build/crashes/:" >&2
    grep -E "ERROR|SUMMARY|uncaught|Test unit written" "$log" | head -20 >&2
    return 1
  fi
  # the last report is the fuzzer's own (a forked import child that libFuzzer stops may print one before it)
  local runs rate corpus
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' | tail -n1 || echo 0)
  rate=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' | tail -n1 || echo 0)
  corpus=$(ls "$work" | sort | sha1sum | cut -c1-12)
  printf '%-10s %12s %10s %14s\n' "$t" "$runs" "$rate" "$corpus" >"$build/fuzz_$t.row"
}
# two lanes, one per core, of about equal time: the two slowest targets (mesh forks a child per input, grasp_db opens
# HDF5 files) in one, the rest in the other; each target tries a fixed list of inputs, so running beside another
# changes only its rate
targets=(${PINCH_FUZZ_TARGETS:-mesh skeleton gripper params nominal scene pile grasp_db description hand batch camera grasp_set})
lane() {
  for t in "$@"; do fuzz_one "$t" || return 1; done
}
slow=() fast=()
for t in "${targets[@]}"; do
  case "$t" in mesh | grasp_db) slow+=("$t") ;; *) fast+=("$t") ;; esac
done
lane "${slow[@]}" &
slow_lane=$!
lane_failed=0
lane "${fast[@]}" || lane_failed=1
wait "$slow_lane" || lane_failed=1
[ "$lane_failed" = 0 ] || exit 1
printf '%-10s %12s %10s %14s\n' target executions exec/s corpus
total=0
for t in "${targets[@]}"; do
  cat "$build/fuzz_$t.row"
  total=$((total + $(awk '{print $2}' "$build/fuzz_$t.row")))
done
echo "fuzz executions in all: $total ($mode mode, scale $scale, no crash)"
