"""The pinch Python module: the same database bytes as the command line, numpy views of the data, Python exceptions
with the command line's messages, and a progress callback that cancels."""
import hashlib
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import pinch

PINCH = os.environ["PINCH_BINARY"]
SOURCE = os.environ["PINCH_SOURCE_DIR"]
CONROD = os.path.join(SOURCE, "assets/parts/conrod")
PART = os.path.join(CONROD, "conrod.stl")
SKELETON = os.path.join(CONROD, "skeleton.json")
GRIPPER = os.path.join(SOURCE, "assets/grippers/parallel_jaw_50.json")


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class Pipeline(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="pinch-python-")
        cls.part = pinch.load_part(PART, units="mm")
        cls.skeleton = pinch.read_skeleton(SKELETON)
        cls.gripper = pinch.load_gripper(GRIPPER)
        cls.set = pinch.generate(cls.part, cls.skeleton, cls.gripper, params={"delta_d": 4.0})
        cls.db = os.path.join(cls.dir, "python.h5")
        cls.set.write(cls.db)

    def test_the_database_is_the_same_bytes_as_the_command_lines(self):
        cli = os.path.join(self.dir, "cli.h5")
        params = os.path.join(self.dir, "params.json")
        with open(params, "w") as f:
            f.write('{"format": "pinch-params", "version": 1, "delta_d": 4.0}')
        r = subprocess.run([PINCH, "generate", PART, "--units", "mm", "-s", SKELETON, "-g", GRIPPER, "-p", params, "-o", cli],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(sha(cli), sha(self.db))

    def test_arrays_are_views_in_the_part_frame_in_millimetres(self):
        v = self.part.vertices
        self.assertEqual(v.shape[1], 3)
        self.assertFalse(v.flags.owndata, "a view of the mesh, not a copy")
        self.assertGreater(np.ptp(v, axis=0).max(), 100)  # the con-rod is about 150 mm long
        poses = self.set.poses
        self.assertEqual(poses.shape, (len(self.set), 4, 4))
        self.assertFalse(poses.flags.owndata)
        np.testing.assert_allclose(poses[:, 3, :], np.tile([0, 0, 0, 1], (len(self.set), 1)))
        R = poses[:, :3, :3]
        np.testing.assert_allclose(R @ R.transpose(0, 2, 1), np.tile(np.eye(3), (len(self.set), 1, 1)), atol=1e-9)
        for name in ("q", "r", "Q"):
            self.assertEqual(self.set.measure(name).shape, (len(self.set),))
        self.assertEqual(self.set.lambda_.shape, (len(self.set),))
        pts = self.set.contact_points
        self.assertEqual(pts.shape[:2][0], len(self.set))
        with_contacts = [i for i, s in enumerate(self.set.status) if s == "contacts"]
        self.assertTrue(with_contacts)
        self.assertFalse(np.isnan(pts[with_contacts[0], 0]).any())

    def test_select_closed_under_the_parts_half_turn(self):
        top = pinch.select(self.set, top_percent=10.0, database=self.db)
        closed = pinch.select(self.set, top_percent=10.0, database=self.db, symmetric_part=self.part)
        self.assertEqual(len(closed), 2 * len(top), "the con-rod has one turn onto itself: each grasp and its image")
        self.assertIn("closed under the part's 1 turn onto itself", closed.rule)
        np.testing.assert_allclose(closed.poses[0::2], top.poses)
        # the image of each grasp is the same grasp with the part turned half about its long axis (y)
        S = closed.poses[1] @ np.linalg.inv(closed.poses[0])
        np.testing.assert_allclose(S[:3, :3], np.diag([-1.0, 1.0, -1.0]), atol=1e-6)
        for k in range(0, len(closed), 2):
            np.testing.assert_allclose(closed.poses[k + 1], S @ closed.poses[k], atol=1e-9)
        cli = os.path.join(self.dir, "closed.json")
        r = subprocess.run([PINCH, "select", self.db, "--top", "10%", "--symmetric", "-o", cli], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        np.testing.assert_allclose(pinch.read_selection(cli).poses, closed.poses, atol=1e-9)
        other = pinch.load_part(os.path.join(CONROD, "conrod_scan.stl"), units="mm")
        with self.assertRaises(pinch.InputError):
            pinch.select(self.set, database=self.db, symmetric_part=other)

    def test_select_pile_evaluate_pick_and_render(self):
        top = pinch.select(self.set, top_percent=10.0, database=self.db)
        self.assertGreater(len(top), 0)
        self.assertTrue(np.all(np.diff(top.Q) <= 0), "best first")
        pile = pinch.make_pile(self.part, self.skeleton, count=25, seed=3)
        self.assertEqual(pile.poses.shape, (25, 4, 4))
        path = os.path.join(self.dir, "pile.json")
        r = subprocess.run([PINCH, "pile", PART, "--units", "mm", "-s", SKELETON, "--count", "25", "--seed", "3", "-o", path],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        np.testing.assert_allclose(pile.poses, pinch.read_pile(path).poses, atol=1e-9, err_msg="the command line's pile (its file rounds the poses)")
        options = pinch.evaluate(pile, self.part, self.gripper, top.poses)
        self.assertTrue(options, "a pile of 25 con-rods has a valid picking option")
        best = options[0]
        world_T_gripper = pile.poses[best["part"]] @ top.poses[best["best"]]
        result = pinch.pick(pile, self.part, self.skeleton, self.gripper, best["part"], world_T_gripper)
        # the command line's pick of the same part with the same grasp of the same set: the same outcome and figures
        top_path = os.path.join(self.dir, "top.json")
        top.write(top_path)
        picks = os.path.join(self.dir, "picks.json")
        r = subprocess.run([PINCH, "pick", path, "--units", "mm", "-s", SKELETON, "--grasps", top_path, "--part", str(best["part"]),
                            "--grasp", str(best["best"]), "-o", picks], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(picks) as f:
            cli = json.load(f)["picks"][0]
        self.assertIn(result["outcome"], pinch.PICK_OUTCOMES)
        self.assertEqual(result["outcome"], cli["outcome"])
        self.assertAlmostEqual(result["lifted_mm"], cli["lifted_mm"], places=6)
        self.assertGreater(result["mass_kg"], 0.05)
        image = pinch.render(part=self.part, grasps=top, width=160, height=90)
        self.assertEqual(image.shape, (90, 160, 4))
        self.assertEqual(image.dtype, np.uint8)
        self.assertGreater(len(np.unique(image.reshape(-1, 4), axis=0)), 10, "the part and its glyphs were drawn")

    def test_a_skeleton_made_in_python_round_trips_through_its_file(self):
        s = pinch.Skeleton(np.array([[0.0, 0, 0], [10, 0, 0], [10, 5, 0]]), [(0, 1), (1, 2)])
        path = os.path.join(self.dir, "skeleton.json")
        pinch.write_skeleton(path, s)
        back = pinch.read_skeleton(path)
        np.testing.assert_array_equal(back.nodes, s.nodes)
        self.assertEqual(back.segments, [[0, 1], [1, 2]])
        self.assertAlmostEqual(back.total_length(), 15.0)


class Errors(unittest.TestCase):
    def test_bad_input_raises_the_command_lines_one_line_message(self):
        d = tempfile.mkdtemp(prefix="pinch-python-bad-")
        bad = os.path.join(d, "garbage.stl")
        with open(bad, "wb") as f:
            f.write(b"solid x\nfacet normal nan\n")
        with self.assertRaises(pinch.InputError) as e:
            pinch.load_part(bad)
        self.assertIn("garbage.stl", str(e.exception))
        r = subprocess.run([PINCH, "info", bad], capture_output=True, text=True)
        self.assertEqual(r.stderr.strip(), "pinch: error: " + str(e.exception))
        self.assertTrue(issubclass(pinch.InputError, ValueError))
        with self.assertRaises(pinch.InputError):
            pinch.load_part(os.path.join(d, "missing.stl"))
        with self.assertRaises(pinch.InputError) as e:
            pinch.generate(pinch.load_part(PART, units="mm"), pinch.read_skeleton(SKELETON), pinch.load_gripper(GRIPPER),
                           params={"delta_d": -1})
        self.assertIn("delta_d", str(e.exception))
        with self.assertRaises(pinch.InputError):
            pinch.Skeleton(np.array([[0.0, 0, 0], [np.nan, 0, 0]]), [(0, 1)])
        with self.assertRaises(pinch.InputError):
            pinch.Skeleton(np.zeros((2, 3)), [(0, 5)])


class Progress(unittest.TestCase):
    def test_a_callback_sees_progress_and_cancels(self):
        part, skeleton, gripper = pinch.load_part(PART, units="mm"), pinch.read_skeleton(SKELETON), pinch.load_gripper(GRIPPER)
        calls = []

        def stop(done, total):
            calls.append((done, total))
            return False

        with self.assertRaises(pinch.Cancelled):
            pinch.generate(part, skeleton, gripper, params={"delta_d": 0.5}, progress=stop)
        self.assertTrue(calls)

        seen = []
        pinch.generate(part, skeleton, gripper, params={"delta_d": 8.0}, progress=lambda d, t: seen.append((d, t)))
        self.assertTrue(all(d <= t for d, t in seen))


if __name__ == "__main__":
    unittest.main()
