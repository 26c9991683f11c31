#!/usr/bin/env bash
# Measures every performance target on this machine and writes docs/performance.md: one Markdown table of
# benchmark medians (Google Benchmark, 3 repetitions), pinch generate's wall time and peak memory, and the
# 100-pile experiment and the 100-pile pick experiment end to end, with the date, the machine and the commit.
# The targets are the table's last columns. Takes about 10 minutes on 2 cores. Usage: scripts/performance.sh [--quick] (--quick: 10 piles instead of 100,
# and the figure scaled to 100).
set -euo pipefail
cd "$(dirname "$0")/.."
piles=100
[ "${1:-}" = "--quick" ] && piles=10
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j 2 --target pinch pinch_bench >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out" docs/performance.md.tmp' EXIT

./build/tests/pinch_bench --benchmark_repetitions=3 --benchmark_format=json \
  --benchmark_filter='BM_EpsilonSupport|BM_GenerateAndScoreConrod|BM_GenerateConrodWithHand|BM_EvaluatePile|BM_SimulatePile25|BM_SimulatePileOfSize|BM_RenderConrodRobustGlyphs|BM_StudioFrame|BM_PickConrodPile25|BM_LoadResistanceConrodSet|BM_HoldProbabilityConrod100Draws|BM_DepthFrameWithNoise|BM_PoseEstimationPile25|BM_SensedEvaluation' \
  >"$out/bench.json" 2>/dev/null
# qhull is slow: one run of it, for the speed-up column
./build/tests/pinch_bench --benchmark_filter='BM_EpsilonQhull' --benchmark_format=json >"$out/qhull.json" 2>/dev/null

conrod=assets/parts/conrod
for part in conrod conrod_scan; do
  ./build/pinch generate "$conrod/$part.stl" --units mm -s "$conrod/skeleton.json" \
    --gripper assets/grippers/parallel_jaw_50.json -o "$out/$part.h5" --json >"$out/$part.json"
done
# a fine scanner's export: the scan-like con-rod with every triangle cut in sixteen (1.15 million triangles)
./build/pinch make-test-parts --dense -o "$out/parts" >/dev/null
start=$(date +%s.%N)
./build/pinch generate "$out/parts/conrod_scan_dense.stl" --units mm -s "$conrod/skeleton.json" \
  --gripper assets/grippers/parallel_jaw_50.json -o "$out/dense.h5" --json >"$out/conrod_scan_dense.json"
echo "$start $(date +%s.%N)" >"$out/dense_generate_time"
start=$(date +%s.%N)
./build/pinch pile "$out/parts/conrod_scan_dense.stl" --units mm -s "$conrod/skeleton.json" --seed 1 -o "$out/dense_pile.json" >/dev/null
echo "$start $(date +%s.%N)" >"$out/dense_pile_time"
./build/pinch select "$out/conrod_scan.h5" --top 10% -o "$out/top10.json" >/dev/null
start=$(date +%s.%N)
./build/pinch experiment "$conrod/conrod_scan.stl" --units mm -s "$conrod/skeleton.json" --grasps "$out/top10.json" \
  --nominal "$conrod/nominal.json" --piles "$piles" --seed 1 --no-penetration >"$out/experiment.txt"
end=$(date +%s.%N)
echo "$start $end $piles" >"$out/experiment_time"
# the pick experiment on the CAD con-rod: one clearing in five piles, as in the 100-pile run
./build/pinch select "$out/conrod.h5" --top 10% -o "$out/cad_top10.json" >/dev/null
start=$(date +%s.%N)
./build/pinch experiment "$conrod/conrod.stl" --units mm -s "$conrod/skeleton.json" --grasps "$out/cad_top10.json" \
  --nominal "$conrod/nominal.json" --piles "$piles" --seed 1 --picks --clear-piles $((piles / 5)) --json >"$out/picks.json"
end=$(date +%s.%N)
echo "$start $end $piles" >"$out/picks_time"

python3 - "$out" >docs/performance.md.tmp <<'EOF'
import json, math, os, platform, subprocess, sys, time
out = sys.argv[1]
runs, reps = {}, []
# each benchmark's median, or its one run (qhull's); every repetition kept for the slowest
for f in ("bench.json", "qhull.json"):
    for b in json.load(open(f"{out}/{f}"))["benchmarks"]:
        if b.get("run_type") == "iteration":
            reps.append(b)
            runs.setdefault(b["run_name"], b)
        elif b.get("aggregate_name") == "median":
            runs[b["run_name"]] = b
def in_ms(b):
    return b["real_time"] * {"ms": 1.0, "us": 1e-3, "ns": 1e-6, "s": 1e3}[b["time_unit"]]
def ms(name):
    return in_ms(runs[name])
gen = {p: json.load(open(f"{out}/{p}.json")) for p in ("conrod", "conrod_scan", "conrod_scan_dense")}
start, end = open(f"{out}/dense_pile_time").read().split()
dense_pile_s = float(end) - float(start)
start, end = open(f"{out}/dense_generate_time").read().split()
dense_generate_s = float(end) - float(start)
start, end, piles = open(f"{out}/experiment_time").read().split()
experiment_s = (float(end) - float(start)) * 100 / int(piles)
start, end, _ = open(f"{out}/picks_time").read().split()
picks_s = (float(end) - float(start)) * 100 / int(piles)
picks = json.load(open(f"{out}/picks.json"))
eps = runs["BM_EpsilonSupport/real_time"]
grasps = eps["grasps"]
support_ms = ms("BM_EpsilonSupport/real_time") / grasps
qhull_ms = ms("BM_EpsilonQhull/iterations:1/real_time") / grasps
g = runs["BM_GenerateAndScoreConrod/30/iterations:3/real_time"]
size_s = {n: ms(f"BM_SimulatePileOfSize/{n}/iterations:1/real_time") / 1000 for n in (25, 50, 100)}
pile_exponent = math.log(size_s[100] / size_s[25]) / math.log(4)
def slowest(name):  # the slowest repetition, not the median
    return max(in_ms(b) for b in reps if b["run_name"] == name)
rows = [
    ("exact ε, per con-rod grasp (expanding polytope vs qhull)", f"{support_ms:.3f} ms vs {qhull_ms:.1f} ms: {qhull_ms / support_ms:.0f}x", "<= 0.05 ms, >= 100x", support_ms <= 0.05 and qhull_ms / support_ms >= 100),
    ("ε sets handed to qhull (degenerate steps)", f"{eps.get('fallback%', 0):.2f} %", "-", True),
    ("generation + scoring, CAD con-rod, Table I, 2 threads (bench)", f"{ms('BM_GenerateAndScoreConrod/30/iterations:3/real_time'):.0f} ms", "<= 400 ms", ms('BM_GenerateAndScoreConrod/30/iterations:3/real_time') <= 400),
    ("  phases (s, summed over threads): collision, slicing, contacts, quality, robustness",
     ", ".join(f"{g[k]:.3f}" for k in ("collision_s", "slicing_s", "contacts_s", "quality_s", "robustness_s")), "-", True),
]
for arg in (120, 60, 30):
    b = runs[f"BM_GenerateAndScoreConrod/{arg}/iterations:3/real_time"]
    rows.append((f"  delta_d = {arg / 10:g} mm", f"{ms(b['run_name']):.0f} ms, {b['samples']:.0f} samples", "-", True))
box_ms = ms("BM_GenerateConrodWithHand/0/iterations:5/real_time")
for arg, hand in ((1, "Franka hand"), (2, "Schunk WSG 50"), (3, "Robotiq 2F-85")):
    t = ms(f"BM_GenerateConrodWithHand/{arg}/iterations:5/real_time")
    rows.append((f"generation + scoring with the {hand}'s meshes / the box gripper, CAD con-rod", f"{t:.0f} / {box_ms:.0f} ms: {t / box_ms:.2f}x", "<= 2x", t <= 2 * box_ms))
for p, label, wall, memory in (("conrod", "CAD", 0.5, 300), ("conrod_scan", "scan-like", 1.2, 150)):
    j = gen[p]
    rows.append((f"pinch generate, {label} con-rod: wall, peak memory", f"{j['seconds']:.2f} s, {j['peak_memory_mb']:.0f} MB",
                 f"<= {wall:g} s, <= {memory} MB", j["seconds"] <= wall and j["peak_memory_mb"] <= memory))
j = gen["conrod_scan_dense"]
rows += [
    ("pinch generate, the same scan at 1.15 million triangles (make-test-parts --dense): process wall (of it generating), peak memory", f"{dense_generate_s:.1f} s ({j['seconds']:.1f} s), {j['peak_memory_mb']:.0f} MB", "< 60 s", dense_generate_s < 60),
    ("pinch pile of it, seed 1, end to end", f"{dense_pile_s:.1f} s", "< 60 s", dense_pile_s < 60),
    ("evaluate one pile, 15 candidates x (428 + 6) grasps, one core", f"{ms('BM_EvaluatePile/428/real_time'):.1f} ms", "<= 2 ms", ms('BM_EvaluatePile/428/real_time') <= 2),
    ("simulate one 25-part pile (CAD con-rod)", f"{ms('BM_SimulatePile25/iterations:3/real_time') / 1000:.2f} s", "<= 0.2 s", ms('BM_SimulatePile25/iterations:3/real_time') <= 200),
    ("pile cost against its size, 25 -> 50 -> 100 parts (the model built once)", f"{size_s[25]:.2f}, {size_s[50]:.2f}, {size_s[100]:.2f} s: n^{pile_exponent:.2f}", "<= n^1.2", pile_exponent <= 1.2),
    (f"100-pile experiment end to end (scan-like part{'' if int(piles) == 100 else f', {piles} piles scaled'})", f"{experiment_s:.0f} s", "<= 20 s", experiment_s <= 20),
    ("one simulated pick, 25-part CAD con-rod pile, one core", f"{ms('BM_PickConrodPile25/0/iterations:5/real_time'):.0f} ms", "<= 50 ms", ms('BM_PickConrodPile25/0/iterations:5/real_time') <= 50),
    ("the same pick in MuJoCo, one core", f"{ms('BM_PickConrodPile25/1/iterations:5/real_time'):.0f} ms", "<= 100 ms", ms('BM_PickConrodPile25/1/iterations:5/real_time') <= 100),
    ("λ of every sample with contacts, CAD con-rod, Table I, one thread: share of generation + scoring", f"{ms('BM_LoadResistanceConrodSet/real_time'):.2f} ms: {100 * ms('BM_LoadResistanceConrodSet/real_time') / ms('BM_GenerateAndScoreConrod/30/iterations:3/real_time'):.2f} %", "<= 20 %", ms('BM_LoadResistanceConrodSet/real_time') <= 0.2 * ms('BM_GenerateAndScoreConrod/30/iterations:3/real_time')),
    ("p_hold, 100 draws over the CAD con-rod's robust set, 2 threads", f"{ms('BM_HoldProbabilityConrod100Draws/0/iterations:3/real_time') / 1000:.2f} s", "<= 10 s", ms('BM_HoldProbabilityConrod100Draws/0/iterations:3/real_time') <= 10000),
    ("the same over the scan-like con-rod's (71,780 triangles)", f"{ms('BM_HoldProbabilityConrod100Draws/1/iterations:3/real_time') / 1000:.2f} s", "<= 10 s", ms('BM_HoldProbabilityConrod100Draws/1/iterations:3/real_time') <= 10000),
    (f"100-pile pick experiment, CAD con-rod, 2 cores{'' if int(piles) == 100 else f' ({piles} piles scaled)'}", f"{picks_s:.0f} s, {picks['picks']} picks, {picks['prediction']['trials']} behind the AUCs", "<= 300 s, >= 2,000", picks_s <= 300 and picks['prediction']['trials'] * 100 / int(piles) >= 2000),
    ("headless 1280x720 frame, con-rod + robust glyphs (multisampled, shadows)", f"{ms('BM_RenderConrodRobustGlyphs/real_time'):.1f} ms", "<= 50 ms", ms('BM_RenderConrodRobustGlyphs/real_time') <= 50),
    ("studio frame, all samples shown, orbiting: median, slowest of the 3 repetitions", f"{ms('BM_StudioFrameAllSamples/real_time'):.1f} ms ({1000 / ms('BM_StudioFrameAllSamples/real_time'):.0f} fps), {slowest('BM_StudioFrameAllSamples/real_time'):.1f} ms", "<= 16.7 ms in every run", slowest('BM_StudioFrameAllSamples/real_time') <= 1000 / 60),
    ("studio frame, 140k samples shown, orbiting", f"{ms('BM_StudioFrame140kSamples/real_time'):.1f} ms ({1000 / ms('BM_StudioFrame140kSamples/real_time'):.0f} fps, {runs['BM_StudioFrame140kSamples/real_time']['drawn']:,.0f} of {runs['BM_StudioFrame140kSamples/real_time']['samples']:,.0f} glyphs while moving)", "<= 16.7 ms, or >= 30 fps with 1 in 2 drawn", ms('BM_StudioFrame140kSamples/real_time') <= 1000 / 60 or (ms('BM_StudioFrame140kSamples/real_time') <= 1000 / 30 and 2 * runs['BM_StudioFrame140kSamples/real_time']['drawn'] >= runs['BM_StudioFrame140kSamples/real_time']['samples'])),
    ("studio frame, 140k samples shown, view resting (kept scene image + UI)", f"{ms('BM_StudioFrame140kSamplesResting/real_time'):.1f} ms ({1000 / ms('BM_StudioFrame140kSamplesResting/real_time'):.0f} fps, all {runs['BM_StudioFrame140kSamplesResting/real_time']['drawn']:,.0f})", ">= 30 fps", ms('BM_StudioFrame140kSamplesResting/real_time') <= 1000 / 30),
    ("studio frame, 140k samples rebuilt and drawn every frame (a view option changed)", f"{ms('BM_StudioFrame140kSamplesRedrawn/real_time'):.1f} ms", "-", True),
    ("studio frame while generation runs (UI latency)", f"{ms('BM_StudioFrameWhileGenerating/iterations:100/real_time'):.1f} ms", "-", True),
    ("one 1280x720 depth frame with Dex-Net's noise (D435 over a 25-part con-rod pile)", f"{ms('BM_DepthFrameWithNoise/iterations:10/real_time'):.0f} ms", "<= 100 ms", ms('BM_DepthFrameWithNoise/iterations:10/real_time') <= 100),
    ("pose estimation of a 25-part con-rod pile, 2 cores", f"{ms('BM_PoseEstimationPile25/iterations:3/real_time') / 1000:.2f} s, {runs['BM_PoseEstimationPile25/iterations:3/real_time']['accepted']:.0f} parts", "<= 2 s", ms('BM_PoseEstimationPile25/iterations:3/real_time') <= 2000),
    ("a sensed evaluation end to end (render, estimate, rate)", f"{ms('BM_SensedEvaluation/iterations:3/real_time') / 1000:.2f} s", "<= 3 s", ms('BM_SensedEvaluation/iterations:3/real_time') <= 3000),
]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip() or "unknown"
print("# Performance\n")
print("Written by `scripts/performance.sh` (benchmarks in `tests/bench/`, medians of 3 repetitions; `pinch generate` and")
print("the two experiments end to end). Run it on a quiet machine: a shared one varies by 10 to 20 % between runs.\n")
print(f"Measured {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())} on {os.cpu_count()} cores of {cpu}, commit {commit}.\n")
print("| figure | measured | target | met |")
print("|---|---|---|---|")
for name, value, target, met in rows:
    print(f"| {name} | {value} | {target} | {'' if target == '-' else 'yes' if met else '**no**'} |")
EOF
mv docs/performance.md.tmp docs/performance.md
echo "wrote docs/performance.md"
