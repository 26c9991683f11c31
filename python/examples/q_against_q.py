#!/usr/bin/env python3
"""Generates the con-rod's grasps, selects the top 10 % and plots q against Q (matplotlib if Debian's
python3-matplotlib is installed, else prints a table). Run from the checkout after the README's build:
    python3 python/examples/q_against_q.py [OUT.png]
"""
import os
import sys

import numpy as np

import pinch

here = os.path.dirname(os.path.abspath(__file__))
conrod = os.path.join(here, "..", "..", "assets", "parts", "conrod")
part = pinch.load_part(os.path.join(conrod, "conrod.stl"), units="mm")
skeleton = pinch.read_skeleton(os.path.join(conrod, "skeleton.json"))
gripper = pinch.load_gripper(os.path.join(here, "..", "..", "assets", "grippers", "parallel_jaw_50.json"))


def progress(done, total):
    print(f"\rgenerating {done}/{total} positions", end="", file=sys.stderr)
    return True  # False would cancel


grasps = pinch.generate(part, skeleton, gripper, progress=progress)  # Table I's parameters
print(file=sys.stderr)
top = pinch.select(grasps, top_percent=10.0)
robust = np.array(grasps.robust)
q, Q = grasps.q[robust], grasps.Q[robust]
print(f"{len(grasps)} samples, {robust.sum()} robust, {len(top)} selected ({top.rule})")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print(f"{'q':>10} {'Q':>10}   (no matplotlib: the 10 robust grasps of highest Q)")
    for k in np.argsort(-Q)[:10]:
        print(f"{q[k]:10.4f} {Q[k]:10.4f}")
else:
    out = sys.argv[1] if len(sys.argv) > 1 else "q_against_Q.png"
    plt.scatter(q, Q, s=4)
    plt.xlabel("q (Ferrari-Canny epsilon)")
    plt.ylabel("Q = q^alpha r, normalised")
    plt.title("the con-rod's robust grasps")
    plt.savefig(out, dpi=120)
    print(f"wrote {out}")
