#!/usr/bin/env bash
# The any-part table: every part of ../shared/parts/real and every messy variant of the project's hex nut and con-rod
# (pinch make-test-parts) through info -> suggest-skeleton -> generate -> select -> pile -> evaluate with Table I's
# parameters, one Markdown row each. Usage: scripts/any-part-table.sh [OUT_DIR] (default out/any-part).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/any-part}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j 2 --target pinch >/dev/null
mkdir -p "$out"
./build/pinch make-test-parts -o "$out/parts" >/dev/null
python3 - "$out" ../shared/parts/real <<'PY'
import glob, json, os, subprocess, sys, tempfile, time
out, real = sys.argv[1], sys.argv[2]
pinch, gripper = "./build/pinch", "assets/grippers/parallel_jaw_50.json"
parts = sorted(glob.glob(os.path.join(real, "*.stl")) + glob.glob(os.path.join(real, "*.obj")))
parts += sorted(glob.glob(os.path.join(out, "parts", "*.stl")) + glob.glob(os.path.join(out, "parts", "*.dae")))
peak = {}  # verb -> largest resident set of any of its processes, MB
def run(*args):
    # wait4 reaps the child with its own resource usage: peak memory per process, not per script
    with tempfile.TemporaryFile("w+") as o, tempfile.TemporaryFile("w+") as e:
        t0 = time.time()
        p = subprocess.Popen([pinch, *args], stdout=o, stderr=e, text=True)
        _, status, usage = os.wait4(p.pid, 0)
        run.seconds = time.time() - t0
        peak[args[0]] = max(peak.get(args[0], 0), usage.ru_maxrss / 1024)
        o.seek(0), e.seek(0)
        return os.waitstatus_to_exitcode(status), o.read(), e.read()
def js(text):
    return json.loads(text[text.index("{"):])
def repairs(r):
    said = []
    for key, name in (("duplicate_faces", "dup. faces"), ("degenerate_faces", "degenerate"), ("reoriented_faces", "reoriented"),
                      ("split_vertices", "split vertices"), ("stitched_edges", "stitched"), ("t_junctions", "T-junctions closed"), ("holes_filled", "holes filled"),
                      ("openings_capped", "flat openings closed"),
                      ("holes_left", "holes left"), ("stray_pieces", "stray pieces dropped"), ("united_shells", "crossing shells united"),
                      ("crossing_shells_left", "crossing shells left"),
                      ("self_intersections", "self-int. pairs")):
        if r[key]: said.append(f"{r[key]:,} {name}")
    if r["wrapped"]: said.append(f"wrapped (alpha {r['wrap_alpha_mm']:.3g} mm, {r['wrap_distance_mm']:.2g} mm off)")
    return ", ".join(said) or "none"
print("| part | repairs | unit | suggestion | nodes / segments | samples | robust | `generate` | \\|{G}\\| | `pinch pile` | valid options, seed 1 ({G}) | deepest interpenetration | peak memory |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
def emit(row, fill):
    print("| " + " | ".join(row + [""] * fill + [f"{max(peak.values()):.0f} MB"]) + " |")
for part in parts:
    name = os.path.splitext(os.path.basename(part))[0]
    base = os.path.join(out, name)
    rc, o, e = run("info", part, "--json")
    info = js(o)
    # COLLADA declares its unit; assimp has scaled its numbers to metres by it
    unit = "declared (COLLADA)" if part.endswith(".dae") else info["units"] + (" (guessed)" if info["units_guessed"] else "")
    row = [name, repairs(info["repair"]), unit]
    peak.clear()
    rc, o, e = run("suggest-skeleton", part, "-o", base + ".skel.json")
    if rc:
        emit(row + ["refused: " + e.strip().splitlines()[-1]], 8); continue
    method = "principal axis" if "principal axis" in o else "MCF on a wrap" if "an alpha wrap of the part" in e else "MCF"
    row.append(f"{method}, {run.seconds:.2f} s")
    skel = json.load(open(base + ".skel.json"))
    row.append(f"{len(skel['nodes'])} / {len(skel['segments'])}")
    rc, o, e = run("generate", part, "-s", base + ".skel.json", "-g", gripper, "-o", base + ".h5", "--json")
    if rc:
        emit(row + ["refused: `" + e.strip().splitlines()[-1].split(": ", 3)[-1] + "`"], 5); continue
    g = js(o)
    row += [f"{g['samples']:,}", f"{g['robust']:,}", f"{g['seconds']:.2f} s"]
    rc, o, e = run("select", base + ".h5", "-o", base + ".top.json")
    if rc:
        emit(row + ["0: `" + e.strip().splitlines()[-1].split("(", 1)[-1].rstrip(")") + "`"], 3); continue
    row.append(str(len(json.load(open(base + ".top.json"))["grasps"])))
    t0 = time.time()
    rc, o, e = run("pile", part, "-s", base + ".skel.json", "--seed", "1", "-o", base + ".pile.json", "--json")
    wall = time.time() - t0
    pile = js(o)
    rc, o, e = run("evaluate", base + ".pile.json", "--grasps", base + ".top.json", "--json")
    ev = js(o)
    row += [f"{wall:.2f} s (simulation {pile['simulation_seconds']:.2f} s)", str(ev["generated"]["valid_options"]),
            f"{pile['max_penetration_mm']:.2f} mm"]
    emit(row, 0)
PY
