"""Shared fixtures: where the tree and the built command-line tools are, and random URDFs.

ctest sets GRAVCOMP_SOURCE_DIR and GRAVCOMP_BINARY_DIR; run by hand, they default to this tree
and its build/.
"""

import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import gravcomp

SOURCE_DIR = Path(os.environ.get("GRAVCOMP_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY_DIR = Path(os.environ.get("GRAVCOMP_BINARY_DIR", SOURCE_DIR / "build"))
URDF_DIR = SOURCE_DIR / "urdf"

needs_urdf = pytest.mark.skipif(not gravcomp.has_urdf, reason="this gravcomp was built without urdfdom (no URDF loader)")


def tool(name):
    """The path of a built gravcomp-* program; the test is skipped, saying why, when it was not built."""
    path = BINARY_DIR / "bin" / name
    if not path.exists():
        pytest.skip("%s was not built (GRAVCOMP_BUILD_APPS=OFF or its dependencies missing): nothing to compare with" % name)
    return str(path)


def run_tool(name, *args, check=True):
    """Runs a gravcomp-* program; returns its CompletedProcess (text)."""
    result = subprocess.run([tool(name), *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and result.returncode != 0:
        raise AssertionError("%s %s failed (%d): %s" % (name, " ".join(map(str, args)), result.returncode, result.stderr))
    return result


def csv(values):
    return ",".join(repr(float(v)) for v in values)


def eval_torques(urdf, q, gravity=None, *extra):
    """gravcomp-eval's torques for one pose."""
    args = ["--urdf", urdf, "--q", csv(q)]
    if gravity is not None:
        args += ["--gravity", csv(gravity)]
    return np.array(json.loads(run_tool("gravcomp-eval", *args, *extra).stdout)["tau"])


def _numbers(values):
    """'x y z' with every digit (numpy 2's repr of a float64 is not a number)."""
    return " ".join(repr(float(v)) for v in values)


def _origin(rng, scale=0.3):
    xyz = rng.uniform(-scale, scale, 3)
    rpy = rng.uniform(-math.pi, math.pi, 3)
    return '<origin xyz="%s" rpy="%s"/>' % (_numbers(xyz), _numbers(rpy))


def _inertial(rng):
    mass = float(rng.uniform(0.1, 3.0))
    com = rng.uniform(-0.2, 0.2, 3)
    d = [float(v) for v in rng.uniform(0.01, 0.1, 3)]
    return ('<inertial><origin xyz="%s" rpy="0 0 0"/><mass value="%r"/>'
            '<inertia ixx="%r" iyy="%r" izz="%r" ixy="0" ixz="0" iyz="0"/></inertial>'
            % (_numbers(com), mass, d[0] + d[1], d[1] + d[2], d[0] + d[2]))


def random_urdf(path, joints, seed, prismatic_every=3, side_branch=True):
    """A random serial chain of `joints` movable joints (every `prismatic_every`-th prismatic),
    random axes, placements and inertials, a fixed tool link at the tip, and optionally a folded
    side branch (a movable joint off the chain) on the second link. Returns the path."""
    rng = np.random.default_rng(seed)
    parts = ['<?xml version="1.0"?>', '<robot name="random_%d_%d">' % (joints, seed), '<link name="base"/>']
    parent = "base"
    for i in range(joints):
        link = "link%d" % i
        prismatic = prismatic_every and (i % prismatic_every == prismatic_every - 1)
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        kind = "prismatic" if prismatic else "revolute"
        limits = '<limit lower="-0.2" upper="0.3" effort="200" velocity="1"/>' if prismatic else \
            '<limit lower="-2.5" upper="2.5" effort="80" velocity="2"/>'
        parts.append('<link name="%s">%s</link>' % (link, _inertial(rng)))
        parts.append('<joint name="j%d" type="%s"><parent link="%s"/><child link="%s"/>%s<axis xyz="%s"/>%s</joint>'
                     % (i, kind, parent, link, _origin(rng), _numbers(axis), limits))
        parent = link
    parts.append('<link name="tool">%s</link>' % _inertial(rng))
    parts.append('<joint name="tool_mount" type="fixed"><parent link="%s"/><child link="tool"/>%s</joint>' % (parent, _origin(rng)))
    if side_branch and joints >= 2:
        parts.append('<link name="side">%s</link>' % _inertial(rng))
        parts.append('<joint name="side_joint" type="revolute"><parent link="link1"/><child link="side"/>%s'
                     '<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="5" velocity="1"/></joint>' % _origin(rng))
    parts.append("</robot>")
    Path(path).write_text("\n".join(parts))
    return str(path)


@pytest.fixture
def raven_left():
    return gravcomp.raven("left")


def random_configurations(arm, count, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(np.maximum(arm.lower, -3.0), np.minimum(arm.upper, 3.0), size=(count, arm.num_joints))
