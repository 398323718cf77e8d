"""gravcomp: gravity and base-acceleration compensation for serial arms on moving bases.

A thin binding over the C++ library of the same name: every number is computed by the code its
C++ tests check. Arrays are numpy float64 (float32 where stated); a wrong shape, dtype or a NaN
raises ValueError with one line saying which argument, never zeros.

    import gravcomp
    arm = gravcomp.load_urdf("robot.urdf")
    g_B = gravcomp.apparent_gravity(accelerometer_reading)
    tau = arm.compensation(q, g_B)
"""

import json as _json

from . import _gravcomp
from ._gravcomp import (  # noqa: F401  (the public names)
    Arm,
    ArgumentError,
    Error,
    ModelError,
    apparent_gravity,
    batch_path,
    has_urdf,
    load_urdf,
    raven,
)

if has_urdf:
    from ._gravcomp import UrdfError  # noqa: F401

__all__ = [
    "Arm", "Error", "ModelError", "ArgumentError", "apparent_gravity", "load_urdf", "raven", "envelope", "Envelope",
    "has_urdf", "batch_path",
]


class Envelope:
    """The worst-case holding torques of an arm on a moving base (gravcomp-envelope's result).

    joints, motors: lists of dicts with the keys of gravcomp-envelope --json; text: the table it
    prints; data: the whole JSON document.
    """

    def __init__(self, json_text, text):
        self.data = _json.loads(json_text)
        self.joints = self.data.get("joints", [])
        self.motors = self.data.get("motors", [])
        self.text = text

    def __repr__(self):
        return "<gravcomp.Envelope: %d joints, %d motors>" % (len(self.joints), len(self.motors))


def envelope(arm, tilt_max_deg, accel_vertical=(0.0, 0.0), accel_horizontal=0.0, payload=None, grid=16):
    """The worst static holding torque of each joint (and motor) over the joint ranges, with the
    base tilting by up to tilt_max_deg about any horizontal axis and accelerating within
    accel_vertical = (min, max) (m/s^2, up positive) and up to accel_horizontal in any horizontal
    direction. payload: None or (link, kg_max), link a name, an index or "tool". As
    gravcomp-envelope computes it (the same digits)."""
    return Envelope(*_gravcomp._envelope(arm, float(tilt_max_deg), accel_vertical, float(accel_horizontal), payload, int(grid)))
