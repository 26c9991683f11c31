#!/usr/bin/env bash
# The hands' tables: Table II of the con-rod and two parts of ../shared/parts/real generated with the box gripper and
# each real hand of assets/grippers (its maker's description), one Markdown row each, plus the figure of each hand's
# best con-rod grasp (screenshots/hand_best_*.png). Usage: scripts/hands-table.sh [OUT_DIR] (default out/hands).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/hands}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j 2 --target pinch >/dev/null
mkdir -p "$out"
python3 - "$out" <<'PY'
import json, os, subprocess, sys
out = sys.argv[1]
pinch = "./build/pinch"
grippers = ["parallel_jaw_50", "franka_hand", "schunk_wsg_50", "robotiq_2f_85"]
parts = [("conrod (CAD)", "assets/parts/conrod/conrod.stl", "assets/parts/conrod/skeleton.json"),
         ("bracket_wrs", "../shared/parts/real/bracket_wrs.stl", None),
         ("plate_featuretype_trimesh", "../shared/parts/real/plate_featuretype_trimesh.stl", None)]
def run(*args):
    p = subprocess.run([pinch, *args], capture_output=True, text=True)
    if p.returncode: sys.exit(f"pinch {' '.join(args)}: {p.stderr.strip()}")
    return p.stdout
def js(text):
    return json.loads(text[text.index("{"):])
print("| part | gripper | opening | samples | feasible | collision | too wide | stable and feasible | robust | \\|{G}\\| (top 10 %) | `generate` (collision) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for label, part, skel in parts:
    name = os.path.splitext(os.path.basename(part))[0]
    if skel is None:  # one suggested skeleton per part, the same for every gripper
        skel = os.path.join(out, name + ".skel.json")
        run("suggest-skeleton", part, "-o", skel)
    for g in grippers:
        gfile = f"assets/grippers/{g}.json"
        opening = js(run("describe-gripper", gfile, "--json")).get("derived", {}).get("max_opening") or 50.0
        db = os.path.join(out, f"{name}_{g}.h5")
        r = js(run("generate", part, "-s", skel, "-g", gfile, "-o", db, "--json"))
        n = r["samples"]
        pct = lambda k: f"{k:,} ({100.0 * k / n:.1f} %)"
        top = "0"
        if r["robust"]:
            sel = os.path.join(out, f"{name}_{g}.top.json")
            run("select", db, "--top", "10%", "-o", sel)
            top = str(len(json.load(open(sel))["grasps"]))
        print(f"| {label} | {g} | {opening:.1f} mm | {n:,} | {pct(r['feasible'])} | {pct(r['status']['collision'])} | "
              f"{pct(r['status']['too_wide'])} | {pct(r['stable_feasible'])} | {pct(r['robust'])} | {top} | "
              f"{r['seconds']:.2f} s ({r['phases_seconds']['collision']:.2f} s) |")
        if part.startswith("assets/parts/conrod"):
            run("render", "--part", part, "--units", "mm", "-s", skel, "--grasps", db, "--inspect", "best", "--view", "front",
                "--alpha", "0.5", "--size", "480x360", "-o", f"screenshots/hand_best_{g}.png")
PY
