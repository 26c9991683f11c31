"""pinch export's field formats read back as their own tools read them: each grasp's pose comes back within 1e-9
(graspnet, float32 by definition, within its precision), with the frames, units and TCP each format defines."""
import csv
import json
import os
import re
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import yaml

PINCH = os.environ["PINCH_BINARY"]
SOURCE = os.environ["PINCH_SOURCE_DIR"]
SHARED = os.path.join(os.path.dirname(SOURCE), "shared")
CONROD = os.path.join(SOURCE, "assets/parts/conrod")


def run(*args, ok=True):
    r = subprocess.run([PINCH, *args], capture_output=True, text=True)
    if ok and r.returncode != 0:
        raise AssertionError(f"pinch {' '.join(args)} failed: {r.stderr}")
    return r


def quat_wxyz_to_matrix(w, x, y, z):
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def pose(R, t):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, t
    return T


def pose_json(p):
    return pose(quat_wxyz_to_matrix(*p["quaternion_wxyz"]), np.array(p["xyz_mm"]))


class Exports:
    """One database, its JSON export as the reference (G in the part frame, mm) and every field format."""

    gripper = None  # set by the subclasses

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="pinch-exports-")
        cls.db = os.path.join(cls.dir, "db.h5")
        run("generate", os.path.join(CONROD, "conrod.stl"), "--units", "mm", "-s", os.path.join(CONROD, "skeleton.json"),
            "-g", cls.gripper, "-o", cls.db)
        run("export", cls.db, "-f", "json", "-o", os.path.join(cls.dir, "all.json"))
        with open(os.path.join(cls.dir, "all.json")) as f:
            cls.reference = json.load(f)
        cls.G = {i: pose(quat_wxyz_to_matrix(*g["quaternion_wxyz"]), np.array(g["position"]))
                 for i, g in enumerate(cls.reference["grasps"])}
        derived = cls.reference["inputs"]["gripper"].get("derived")
        # the base link's frame in G (mm): the root link's for a described hand; G itself for the box gripper
        cls.G_T_base = np.linalg.inv(pose_json(derived["root_T_gripper"])) if derived else np.eye(4)
        cls.G_T_tcp = pose_json(derived["gripper_T_tcp"]) if derived and derived["gripper_T_tcp"] else np.eye(4)
        cls.out = {}
        for f in ["acronym", "graspnet", "moveit", "moveit-gripper", "graspit", "vgn"]:
            cls.out[f] = os.path.join(cls.dir, "grasps." + f)
            run("export", cls.db, "-f", f, "--limit", "50", "-o", cls.out[f])
        with open(cls.out["moveit"]) as f:
            cls.moveit = yaml.safe_load(f)
        cls.samples = [int(g["id"].split("_")[1]) for g in cls.moveit]

    def test_acronym_transforms_are_the_base_link_in_metres_and_the_object_is_described(self):
        with h5py.File(self.out["acronym"], "r") as f:
            T = f["grasps/transforms"][()]
            success = f["grasps/qualities/flex/object_in_gripper"][()]
            self.assertEqual(T.shape, (len(self.samples), 4, 4))
            self.assertEqual(success.dtype.kind, "i")
            self.assertAlmostEqual(f["object/scale"][()], 0.001)
            self.assertEqual(f["object/file"][()].decode(), self.reference["inputs"]["part_file"])
            self.assertGreater(f["object/mass"][()], 0.05)
            np.testing.assert_allclose(f["object/com"][()], np.array(self.reference["inputs"]["centre_of_mass"]) / 1000, atol=1e-12)
            self.assertAlmostEqual(f["object/friction"][()], self.reference["quality"]["mu"])
            self.assertGreater(f["object/density"][()], 1000)
            self.assertTrue(f["gripper/type"][()].decode())
        for k, i in enumerate(self.samples):
            back = T[k].copy()
            back[:3, 3] *= 1000  # to mm, then from the base link to G
            np.testing.assert_allclose(back @ np.linalg.inv(self.G_T_base), self.G[i], atol=1e-9)
        lam = [self.reference["grasps"][i]["lambda"] >= 1 for i in self.samples]
        self.assertEqual(list(success.astype(bool)), lam, "object_in_gripper is the rule lambda >= 1")

    def test_graspnet_rows_have_x_approach_y_closing_and_the_grasp_point_in_metres(self):
        rows = np.load(self.out["graspnet"])
        self.assertEqual(rows.dtype, np.float32)
        self.assertEqual(rows.shape, (len(self.samples), 17))
        Q = [self.reference["grasps"][i]["Q"] for i in self.samples]
        np.testing.assert_allclose(rows[:, 0], Q, rtol=1e-6)
        self.assertTrue(np.all(np.diff(rows[:, 0]) <= 0), "best first")
        for k, i in enumerate(self.samples):
            R = rows[k, 4:13].reshape(3, 3).astype(float)
            G = self.G[i]
            np.testing.assert_allclose(R[:, 0], G[:3, 2], atol=1e-6)  # approach
            np.testing.assert_allclose(R[:, 1], G[:3, 0], atol=1e-6)  # closing
            np.testing.assert_allclose(np.cross(R[:, 0], R[:, 1]), R[:, 2], atol=1e-6)
            np.testing.assert_allclose(rows[k, 13:16] * 1000, G[:3, 3], atol=1e-4)  # float32 metres
            self.assertGreater(rows[k, 1], 0)
            self.assertLessEqual(rows[k, 1], self.reference["inputs"]["gripper"].get("max_opening", 1e9) / 1000 + 1e-6)
        with open(self.out["graspnet"] + ".pinch.json") as f:
            self.assertIn("x approach", json.load(f)["frame"])

    def test_moveit_grasp_pose_is_the_base_link_in_metres_with_xyzw_quaternions(self):
        for g, i in zip(self.moveit, self.samples):
            p, q = g["grasp_pose"]["pose"]["position"], g["grasp_pose"]["pose"]["orientation"]
            base = pose(quat_wxyz_to_matrix(q["w"], q["x"], q["y"], q["z"]), 1000 * np.array([p["x"], p["y"], p["z"]]))
            np.testing.assert_allclose(base @ np.linalg.inv(self.G_T_base), self.G[i], atol=1e-9)
            self.assertEqual(g["grasp_pose"]["header"]["frame_id"], "part")
            self.assertEqual(g["grasp_quality"], self.reference["grasps"][i]["Q"])
            # the approach, given in the base link's frame, is G's z
            v = g["pre_grasp_approach"]["direction"]["vector"]
            np.testing.assert_allclose(self.G_T_base[:3, :3] @ [v["x"], v["y"], v["z"]], [0, 0, 1], atol=1e-9)
            names = g["grasp_posture"]["joint_names"]
            self.assertEqual(len(names), len(g["grasp_posture"]["points"][0]["positions"]))
        with open(self.out["moveit-gripper"]) as f:
            hand = yaml.safe_load(f)
        self.assertEqual(hand["hand"]["joints"], self.moveit[0]["grasp_posture"]["joint_names"])
        self.assertGreater(hand["hand"]["max_finger_width"], hand["hand"]["min_finger_width"])
        self.assertEqual(len(hand["hand"]["tcp_to_eef_mount_transform"]), 6)

    def test_graspit_full_transforms_are_the_base_link_in_millimetres_w_first(self):
        world = ET.parse(self.out["graspit"]).getroot()
        self.assertEqual(world.tag, "world")
        self.assertEqual(world.find("graspableBody/filename").text, self.reference["inputs"]["part_file"])
        robots = world.findall("robot")
        self.assertEqual(len(robots), len(self.samples))
        for r, i in zip(robots, self.samples):
            m = re.fullmatch(r"\(([^)]*)\)\[([^\]]*)\]", r.find("transform/fullTransform").text)
            w, x, y, z = map(float, m.group(1).split())
            base = pose(quat_wxyz_to_matrix(w, x, y, z), np.array(list(map(float, m.group(2).split()))))
            np.testing.assert_allclose(base @ np.linalg.inv(self.G_T_base), self.G[i], atol=1e-9)
            self.assertTrue(r.find("dofValues").text.split())

    def test_vgn_rows_are_the_tcp_in_metres_y_closing_z_approach(self):
        with open(self.out["vgn"]) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(list(rows[0].keys()), ["scene_id", "qx", "qy", "qz", "qw", "x", "y", "z", "width", "label"])
        for row, i in zip(rows, self.samples):
            R = quat_wxyz_to_matrix(*(float(row[k]) for k in ("qw", "qx", "qy", "qz")))
            tcp = pose(R, 1000 * np.array([float(row[k]) for k in ("x", "y", "z")]))
            # back to G: VGN's y is G's x, its z G's z
            R_G = np.column_stack([tcp[:3, 1], np.cross(tcp[:3, 2], tcp[:3, 1]), tcp[:3, 2]])
            np.testing.assert_allclose(pose(R_G, tcp[:3, 3]) @ np.linalg.inv(self.G_T_tcp), self.G[i], atol=1e-9)
            self.assertEqual(int(row["label"]), int(self.reference["grasps"][i]["lambda"] >= 1))


class BoxGripperExports(Exports, unittest.TestCase):
    gripper = os.path.join(SOURCE, "assets/grippers/parallel_jaw_50.json")


@unittest.skipUnless(os.path.isdir(os.path.join(SHARED, "grippers/real/franka_hand")), "needs ../shared")
class FrankaHandExports(Exports, unittest.TestCase):
    gripper = os.path.join(SOURCE, "assets/grippers/franka_hand.json")

    def test_the_base_link_is_panda_hand_and_the_tcp_is_its_declared_one(self):
        with open(self.out["moveit-gripper"]) as f:
            hand = yaml.safe_load(f)
        self.assertEqual(hand["base_link"], "panda_hand")
        self.assertEqual(hand["hand"]["joints"], ["panda_finger_joint1"])
        self.assertAlmostEqual(hand["hand"]["pregrasp_posture"][0], 0.04)
        # the TCP 103.4 mm along panda_hand's z: the mount is that far back from it
        self.assertAlmostEqual(hand["hand"]["tcp_to_eef_mount_transform"][2], -0.1034, places=6)


class BadExports(unittest.TestCase):
    def test_a_missing_database_or_measure_is_one_line_naming_the_file_and_field(self):
        d = tempfile.mkdtemp(prefix="pinch-exports-bad-")
        r = run("export", os.path.join(d, "nope.h5"), "-f", "acronym", "-o", os.path.join(d, "x.h5"), ok=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("nope.h5", r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1)
        db = os.path.join(d, "db.h5")
        run("generate", os.path.join(CONROD, "conrod.stl"), "--units", "mm", "-s", os.path.join(CONROD, "skeleton.json"),
            "-g", os.path.join(SOURCE, "assets/grippers/parallel_jaw_50.json"), "--delta-d", "10", "-o", db)
        r = run("export", db, "-f", "vgn", "--score", "nosuch", "-o", os.path.join(d, "x.csv"), ok=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--score", r.stderr)
        self.assertFalse(os.path.exists(os.path.join(d, "x.csv")), "nothing half-written")


if __name__ == "__main__":
    unittest.main()
