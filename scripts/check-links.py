#!/usr/bin/env python3
"""Checks that every relative link and image in README.md and docs/*.md resolves to a file or folder of the
repository (links to ../shared/ are checked only when it is there). Prints each broken one; exits 1 if any."""
import glob
import os
import re
import sys

root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
broken, checked = [], 0
for page in [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md"))):
    text = open(page, encoding="utf-8").read()
    text = re.sub(r"```.*?```", "", text, flags=re.S)  # code blocks hold commands, not links
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"^(https?:|mailto:|#)", target):
            continue
        path = os.path.normpath(os.path.join(os.path.dirname(page), target.split("#")[0]))
        if "/shared/" in path.replace(os.sep, "/") and not os.path.exists(os.path.join(root, "..", "shared")):
            continue
        checked += 1
        if not os.path.exists(path):
            broken.append(f"{os.path.relpath(page, root)}: {target}")
for b in broken:
    print("broken link:", b)
print(f"links: {checked} checked, {len(broken)} broken")
sys.exit(1 if broken else 0)
