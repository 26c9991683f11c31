#!/usr/bin/env python3
"""Writes the hostile hand descriptions of the bad-input corpus: text that multiplies without end and link chains
far longer than any hand. Each must be refused in one line, at once. The files are committed; run this again only
after changing it."""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write(kind, name, text):
    with open(os.path.join(HERE, kind, name), "w") as f:
        f.write(text)


def doubling_properties(levels):
    lines = ['<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">', '<xacro:property name="p0" value="ab"/>']
    lines += [f'<xacro:property name="p{k}" value="${{p{k - 1}}}${{p{k - 1}}}"/>' for k in range(1, levels + 1)]
    lines += [f'<link name="${{p{levels}}}"/>', "</robot>", ""]
    return "\n".join(lines)


def chain(n, head, joint, tail):
    """A chain of n fixed joints from link l0: `joint` formats link k and its joint to link k - 1."""
    return "\n".join([head, '<link name="l0"/>'] + [joint.format(k=k, p=k - 1) for k in range(1, n + 1)] + [tail, ""])


def urdf_chain(n):
    return chain(n, '<robot name="chain">',
                 '<link name="l{k}"/><joint name="j{k}" type="fixed"><parent link="l{p}"/><child link="l{k}"/></joint>',
                 "</robot>")


def sdf_chain(n):
    return chain(n, '<sdf version="1.9"><model name="chain">',
                 '<link name="l{k}"/><joint name="j{k}" type="fixed"><parent>l{p}</parent><child>l{k}</child></joint>',
                 "</model></sdf>")


write("description", "doubling_string_60.xacro", doubling_properties(60))
write("description", "doubling_string_200.xacro", doubling_properties(200))
write("description", "chain_20000.urdf", urdf_chain(20000))
write("description", "chain_20000.sdf", sdf_chain(20000))
write("hand", "future_version.json", json.dumps({"format": "pinch-gripper", "version": 99, "units": "mm", "name": "x"}) + "\n")
