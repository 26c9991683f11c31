#!/usr/bin/env python3
"""Writes the hand-made bad-input corpus beside this script: one folder per input type, one file per way to be wrong.

Run it again after changing it; the files are committed, so the tests need no Python. Each file must make Pinch
refuse with one line naming the file (and the field, where there is one), a non-zero exit and no output written.
"""
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))


def write(kind, name, data):
    os.makedirs(os.path.join(HERE, kind), exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, kind, name), mode) as f:
        f.write(data)


def load(path):
    with open(os.path.join(ROOT, path)) as f:
        return json.load(f)


def variants(kind, good, ext=".json", optional=(), long_lists_allowed=()):
    """The ways a JSON file of this kind can go wrong, from the valid file `good` (a dict); leaving out an
    `optional` key is no error, so those get no _missing file."""
    text = json.dumps(good, indent=1)
    write(kind, "empty" + ext, "")
    write(kind, "truncated" + ext, text[: len(text) // 2])
    write(kind, "garbage" + ext, bytes(range(256)) * 4)
    write(kind, "not_an_object" + ext, "[1, 2, 3]")
    write(kind, "wrong_format" + ext, json.dumps({**good, "format": "pinch-something-else"}))
    write(kind, "no_format" + ext, json.dumps({k: v for k, v in good.items() if k != "format"}))
    write(kind, "future_version" + ext, json.dumps({**good, "version": 99}))
    # the header fields of the wrong type or beyond any integer: a refusal, not a library exception or an
    # undefined float-to-int conversion (CI's fuzzer found both in the scene reader)
    write(kind, "format_wrong_type" + ext, json.dumps({**good, "format": 3}))
    write(kind, "version_wrong_type" + ext, json.dumps({**good, "version": "1"}))
    write(kind, "version_huge" + ext, json.dumps({**good, "version": 1.5e76}))
    write(kind, "nul_bytes" + ext, text[:20] + "\0\0\0" + text[20:])
    write(kind, "deep_nesting" + ext, "[" * 20000 + "]" * 20000)
    for key, value in good.items():
        if key in ("format", "version"):
            continue
        if key not in optional:
            write(kind, f"{key}_missing{ext}", json.dumps({k: v for k, v in good.items() if k != key}))
        write(kind, f"{key}_wrong_type{ext}", json.dumps({**good, key: {"a": "b"}}))
        # NaN and Inf are not JSON; Python writes them as NaN and Infinity, which a strict reader refuses
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            write(kind, f"{key}_nan{ext}", json.dumps({**good, key: math.nan}))
            write(kind, f"{key}_inf{ext}", json.dumps({**good, key: math.inf}))
            write(kind, f"{key}_negative{ext}", json.dumps({**good, key: -abs(value) - 1}))
            write(kind, f"{key}_huge{ext}", json.dumps({**good, key: 1e308}))
        if isinstance(value, list) and value and key not in long_lists_allowed:
            write(kind, f"{key}_empty{ext}", json.dumps({**good, key: []}))
            # many entries, but no file over about 200 kB in the repository
            repeat = max(1000, 200000 // len(json.dumps(value[0])))
            write(kind, f"{key}_huge{ext}", json.dumps({**good, key: [value[0]] * repeat}))
            write(kind, f"{key}_nan_inside{ext}", json.dumps({**good, key: [[math.nan] * 3] + value[1:]}))


skeleton = load("assets/parts/conrod/skeleton.json")
variants("skeleton", skeleton, optional=("frame", "part", "units"))
write("skeleton", "zero_length_segment.json", json.dumps({**skeleton, "segments": [[0, 0]]}))
write("skeleton", "node_index_out_of_range.json", json.dumps({**skeleton, "segments": [[0, 10**9]]}))
write("skeleton", "negative_node_index.json", json.dumps({**skeleton, "segments": [[-1, 0]]}))
write("skeleton", "outside_the_part.json", json.dumps({**skeleton, "nodes": [[500.0 + i, 0.0, 0.0] for i in range(len(skeleton["nodes"]))]}))
write("skeleton", "in_metres.json", json.dumps({**skeleton, "nodes": [[x / 1000 for x in n] for n in skeleton["nodes"]]}))

gripper = load("assets/grippers/parallel_jaw_50.json")
variants("gripper", gripper, optional=("name", "units"))
write("gripper", "too_small.json", json.dumps({**gripper, "max_opening": 2.0}))
write("gripper", "zero_fingers.json", json.dumps({**gripper, "finger_length": 0.0}))

params = {"format": "pinch-params", "version": 1, "delta_d": 3.0, "epsilon": 3.0, "alpha": 2.0, "mu": 0.5}
variants("params", params, optional=("delta_d", "epsilon", "alpha", "mu"))
write("params", "grid_too_fine.json", json.dumps({**params, "delta_d": 1e-4}))
# the load and the Monte Carlo outside their table limits (param_table.h)
for key, value in (("density", 0.0), ("grip_force", -5.0), ("lift_acceleration", 1e3), ("pad_radius", -1.0),
                   ("sigma_translation", -0.1), ("sigma_rotation", 2.0), ("sigma_mu", 1.5), ("sigma_mass", -1.0),
                   ("sigma_com", 1e3), ("draws", -1), ("draws", 10**6), ("mu", 11.0)):
    write("params", f"{key}_out_of_range_{str(value).replace('-', 'minus').replace('.', '_')}.json",
          json.dumps({**params, key: value}))

nominal = load("assets/parts/conrod/nominal.json")
variants("nominal", nominal, optional=("conventions", "frame", "part", "units"), long_lists_allowed=("grasps",))
write("nominal", "parallel_axes.json", json.dumps({**nominal, "grasps": [{**nominal["grasps"][0], "pinch": nominal["grasps"][0]["approach"]}]}))

scene = {"format": "pinch-scene", "version": 1, "part": "../../../../assets/parts/conrod/conrod.stl", "units": "mm",
         "skeleton": "../../../../assets/parts/conrod/skeleton.json", "size": [320, 200]}
variants("scene", scene, optional=("part", "size", "skeleton", "units"))
write("scene", "missing_part_file.json", json.dumps({**scene, "part": "no/such/part.stl"}))
write("scene", "huge_image.json", json.dumps({**scene, "size": [100000, 100000]}))
write("scene", "unknown_filter.json", json.dumps({**scene, "filter": "sparkly"}))
write("scene", "inspect_huge.json", json.dumps({**scene, "inspect": 1e30}))
write("scene", "candidates_fraction.json", json.dumps({**scene, "candidates": 2.5}))
write("scene", "camera_unknown_field.json", json.dumps({**scene, "view": "camera", "camera": {"eye": [0, 0, 100], "target": [0, 0, 0], "lens": 3}}))
write("scene", "unknown_view.json", json.dumps({**scene, "view": "sideways"}))

pile = {"format": "pinch-pile", "version": 1, "part": {"file": "../../../../assets/parts/conrod/conrod.stl", "sha256": ""},
        "seed": 1, "count": 2, "frame": "world",
        "parts": [{"order": 0, "position": [0, 0, 5], "quaternion_wxyz": [1, 0, 0, 0]},
                  {"order": 1, "position": [0, 0, 15], "quaternion_wxyz": [1, 0, 0, 0]}]}
variants("pile", pile, optional=("frame",))
write("pile", "count_mismatch.json", json.dumps({**pile, "count": 5}))
write("pile", "zero_quaternion.json", json.dumps({**pile, "parts": [{"order": 0, "position": [0, 0, 5], "quaternion_wxyz": [0, 0, 0, 0]}] * 2}))

turn = [-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]  # the con-rod's half turn about its long axis
grasp = {"index": [0, 5, 10, 1], "transform": [1, 0, 0, 0, 0, -1, 0, 39.5, 0, 0, -1, 0, 0, 0, 0, 1],
         "q": 0.027, "r": 201.9, "Q": 0.21, "lambda": 5.7}
grasp_set = {"format": "pinch-grasp-set", "version": 1, "units": "mm", "frame": "part", "conventions": "", "rule": "by hand",
             "symmetries": [turn], "grasps": [grasp, {**grasp, "symmetry": 1}]}
variants("grasp_set", grasp_set, optional=("conventions", "rule", "symmetries"), long_lists_allowed=("grasps",))
write("grasp_set", "symmetry_out_of_range.json", json.dumps({**grasp_set, "grasps": [{**grasp, "symmetry": 2}]}))
write("grasp_set", "symmetry_without_symmetries.json", json.dumps({**{k: v for k, v in grasp_set.items() if k != "symmetries"}}))
write("grasp_set", "symmetry_negative.json", json.dumps({**grasp_set, "grasps": [{**grasp, "symmetry": -1}]}))
write("grasp_set", "symmetry_a_mirror.json", json.dumps({**grasp_set, "symmetries": [[-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]]}))
write("grasp_set", "symmetry_not_rigid.json", json.dumps({**grasp_set, "symmetries": [[2] + turn[1:]]}))
write("grasp_set", "transform_nan.json", json.dumps({**grasp_set, "grasps": [{**grasp, "transform": [math.nan] * 16}]}))
write("grasp_set", "Q_above_one.json", json.dumps({**grasp_set, "grasps": [{**grasp, "Q": 1.5}]}))

# grasp databases (HDF5 behind a checksum line) and meshes: binary files
write("db", "empty.h5", b"")
write("db", "garbage.h5", bytes(range(256)) * 64)
write("db", "plain_hdf5_signature.h5", b"\x89HDF\r\n\x1a\n" + b"\0" * 2000)
write("db", "checksum_line_only.h5", b"pinch-grasp-db sha256 " + b"0" * 64 + b"\n")
write("db", "wrong_checksum.h5", (b"pinch-grasp-db sha256 " + b"0" * 64 + b"\n").ljust(512, b"\0") + b"\x89HDF\r\n\x1a\n" + b"\0" * 4000)
write("db", "a_json_file.h5", json.dumps(skeleton))

tri = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 10, 0, 0, 0, 10, 0, 0)
write("mesh", "empty.stl", b"")
write("mesh", "garbage.stl", bytes(range(256)) * 16)
write("mesh", "header_only.stl", b"\0" * 80)
write("mesh", "huge_count.stl", b"\0" * 80 + struct.pack("<I", 0xFFFFFFF0) + tri)
write("mesh", "truncated_binary.stl", b"\0" * 80 + struct.pack("<I", 100) + tri * 3)
write("mesh", "nan_vertex.stl", b"\0" * 80 + struct.pack("<I", 1) + struct.pack("<12fH", 0, 0, 1, math.nan, 0, 0, 10, 0, 0, 0, 10, 0, 0))
write("mesh", "inf_vertex.stl", b"\0" * 80 + struct.pack("<I", 1) + struct.pack("<12fH", 0, 0, 1, math.inf, 0, 0, 10, 0, 0, 0, 10, 0, 0))
write("mesh", "degenerate_only.stl", b"\0" * 80 + struct.pack("<I", 1) + struct.pack("<12fH", 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0))
write("mesh", "ascii_truncated.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0")
write("mesh", "ascii_upper_truncated.stl", "SOLID X\r\n FACET NORMAL 0 0 1\r\n  OUTER LOOP\r\n   VERTEX 0 0 0\r\n   VERTEX 1 0")
write("mesh", "ascii_words.stl", "solid x\n facet normal a b c\n  outer loop\n   vertex x y z\n")
write("mesh", "obj_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n")
write("mesh", "obj_no_faces.obj", "v 0 0 0\nv 1 0 0\n")
# a scanner's point cloud saved as PLY, and a wire frame as OBJ lines: no surface (assimp said "No meshes remaining")
write("mesh", "ply_points_only.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")
write("mesh", "obj_lines_only.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n")
write("mesh", "ply_truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n")
write("mesh", "off_huge_count.off", "OFF\n999999999 999999999 0\n0 0 0\n")
write("mesh", "a_json_file.stl", json.dumps(skeleton))
# glTF, read in metres by its specification: cut off mid-way, a buffer whose file is not there, an accessor past it
gltf_box = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "buffers": [{"byteLength": 36, "uri": "no_such_buffer.bin"}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]}
write("mesh", "gltf_missing_buffer.gltf", json.dumps(gltf_box))
write("mesh", "gltf_truncated.gltf", json.dumps(gltf_box)[:120])
# a CAD file where a mesh belongs (assimp's IFC reader claims STEP), a 3MF archive cut short, an unknown extension
write("mesh", "cad_part.step", "ISO-10303-21;\nHEADER;\nFILE_NAME('part.step');\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n")
write("mesh", "zip_cut_short.3mf", b"PK\x03\x04" + b"\x14\x00" * 10)
write("mesh", "unknown_format.xyz123", "0 0 0\n1 0 0\n0 1 0\n")
gltf_box["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"
gltf_box["accessors"][0]["count"] = 1000000000
write("mesh", "gltf_accessor_past_buffer.gltf", json.dumps(gltf_box))
# found by fuzz_mesh: a property line run into end_header made assimp's PLY reader loop for ever
write("mesh", "ply_broken_property.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int verSt13runtime_end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
# found by fuzz_mesh: two vertices declared, so the third vertex line is read as a face of 0 vertices and
# assimp's post-processing aborted the process (faces are now checked before it runs)
write("mesh", "ply_face_of_no_vertices.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")
# found by fuzz_mesh: a vertex line with five numbers shifts the faces, one index runs past the vertices, and
# assimp's post-processing aborted the process (now validated first)
write("mesh", "off_face_index_beyond.off", "OFF\n4 4 0\n0 0 0\n10 0 0\n0 10 0\n0 0 1 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n")
# found by fuzz_mesh (in CI): faces of no numbers after an "OFF4 4 0" header crash assimp's OFF reader with a SEGV.
# No check before assimp can foresee every such fault, so assimp now reads in a child process (src/io/child_process)
write("mesh", "off_assimp_segv.off", "OFF4 4 0\n0 0 0\n0 1 0\n0 0 1\n0 1 0\n \nf\n \nf\n ")

# batch manifests: paths are relative to the manifest's folder (tests/data/bad/batch/)
up = "../../../../"
job = {"name": "conrod", "part": up + "assets/parts/conrod/conrod.stl", "skeleton": up + "assets/parts/conrod/skeleton.json"}
batch = {"format": "pinch-batch", "version": 1, "defaults": {"units": "mm", "gripper": up + "assets/grippers/parallel_jaw_50.json"},
         "jobs": [job]}
variants("batch", batch, optional=("defaults",), long_lists_allowed=("jobs",))
for name, change in (("name_with_slash", {"name": "../escape"}), ("name_empty", {"name": ""}), ("part_not_there", {"part": "nope.stl"}),
                     ("skeleton_not_there", {"skeleton": "nope.json"}), ("piles_too_many", {"piles": 10**6}),
                     ("count_zero", {"count": 0}), ("units_unknown", {"units": "furlong"}), ("params_bad", {"params": {"delta_d": -1}}),
                     ("params_not_an_object", {"params": [1]}), ("picks_not_boolean", {"picks": 1}), ("unknown_field", {"colour": "red"})):
    write("batch", name + ".json", json.dumps({**batch, "jobs": [{**job, **change}]}))
write("batch", "names_twice.json", json.dumps({**batch, "jobs": [job, job]}))
write("batch", "job_not_an_object.json", json.dumps({**batch, "jobs": [job, 3]}))

# depth cameras (pinch sense --camera): a preset and every field over it
camera = {"format": "pinch-camera", "version": 1, "units": "mm", "preset": "d435",
          "intrinsics": {"model": "Intel RealSense D435", "width": 1280, "height": 720, "fx": 645.0, "fy": 645.0,
                         "cx": 639.5, "cy": 359.5, "near_mm": 280.0, "far_mm": 3000.0, "baseline_mm": 50.0},
          "pose": {"frame": "world", "quaternion_order": "w x y z", "position_mm": [0.0, 0.0, 700.0],
                   "quaternion_wxyz": [0.0, 1.0, 0.0, 0.0]}}
variants("camera", camera, optional=("units", "preset", "intrinsics", "pose"))
for name, change in (("fx_zero", {"fx": 0.0}), ("fy_negative", {"fy": -645.0}), ("near_beyond_far", {"near_mm": 900.0, "far_mm": 800.0}),
                     ("near_zero", {"near_mm": 0.0}), ("width_zero", {"width": 0}), ("height_huge", {"height": 10**6}),
                     ("centre_outside", {"cx": 5000.0}), ("baseline_negative", {"baseline_mm": -1.0}),
                     ("width_not_integer", {"width": 12.5}), ("unknown_field", {"focal": 3.0})):
    write("camera", name + ".json", json.dumps({**camera, "intrinsics": {**camera["intrinsics"], **change}}))
for name, change in (("below_ground", {"position_mm": [0.0, 0.0, -10.0]}), ("not_unit_quaternion", {"quaternion_wxyz": [1.0, 1.0, 0.0, 0.0]}),
                     ("position_short", {"position_mm": [0.0, 700.0]}), ("frame_not_world", {"frame": "camera"}),
                     ("quaternion_order_xyzw", {"quaternion_order": "x y z w"})):
    write("camera", name + ".json", json.dumps({**camera, "pose": {**camera["pose"], **change}}))
write("camera", "preset_unknown.json", json.dumps({**camera, "preset": "kinect"}))
write("camera", "units_metres.json", json.dumps({**camera, "units": "m"}))
