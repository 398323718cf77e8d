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
    HoldsError,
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
    "Arm", "Error", "ModelError", "ArgumentError", "HoldsError", "apparent_gravity", "load_urdf", "raven", "envelope",
    "Envelope", "read_holds", "identify", "IdentifyResult", "has_urdf", "batch_path",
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


def read_holds(path):
    """A holds CSV as gravcomp-identify reads it: {"names", "q" (K, n), "tau" (K, n), "f" (K, 3),
    "folded_names", "folded_q", "source"}. Raises HoldsError (a ValueError) naming the line."""
    return _gravcomp.read_holds(str(path))


class IdentifyResult:
    """What gravcomp-identify finds and prints (summary), as numbers.

    chain: the identified arm (an Arm of its own); rank, condition, condition_level; sigma (4n,)
    per mass parameter; residual_rms and held_out_rms (n,) per joint (held_out_rms None with fewer
    than 10 holds); sensor_rpy, sensor_bias; offsets (n,) or None; kept_nominal: the combinations
    the holds cannot see; parameters: one dict per parameter; write_urdf(path)."""

    def __init__(self, outcome, arm):
        for key, value in outcome.items():
            if key != "xml":
                setattr(self, key, value)
        self.urdf = outcome["xml"]
        reading = arm._urdf_reading()
        self.chain = _gravcomp._arm_from_urdf_text(self.urdf, "identified from " + arm.source, *reading)

    def write_urdf(self, path):
        """Writes the identified URDF (the nominal one with the chain links' masses identified)."""
        with open(path, "w", encoding="utf-8") as out:
            out.write(self.urdf)

    def __repr__(self):
        return "<gravcomp.IdentifyResult: rank %d of %d, %d holds>" % (self.rank, self.parameter_count, self.holds)


def identify(arm, holds, sensor_rpy=(0.0, 0.0, 0.0), estimate_mounting=False, estimate_bias=False, offsets=False):
    """The link masses and centres of mass from static holds, as gravcomp-identify computes them
    (the same digits). holds: what read_holds returns, or a list of them. The arm must come from
    load_urdf (the identified model is its URDF, rewritten)."""
    outcome = _gravcomp._identify(arm, holds, sensor_rpy, bool(estimate_mounting), bool(estimate_bias), bool(offsets))
    return IdentifyResult(outcome, arm)
