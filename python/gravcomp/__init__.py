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
import warnings as _warnings

from . import _gravcomp
from ._gravcomp import (  # noqa: F401  (the public names)
    Arm,
    ArgumentError,
    Error,
    HoldsError,
    ModelError,
    apparent_gravity,
    batch_path,
    has_lcm,
    has_urdf,
    load_urdf,
    raven,
)

if has_urdf:
    from ._gravcomp import UrdfError  # noqa: F401

__all__ = [
    "Arm", "Error", "ModelError", "ArgumentError", "HoldsError", "apparent_gravity", "load_urdf", "raven", "envelope",
    "Envelope", "read_holds", "identify", "IdentifyResult", "read_log", "Log", "holds_from_log", "has_urdf", "has_lcm",
    "batch_path",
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


class Log(dict):
    """read_log's result: {channel: numpy structured array}, one per gravcomp channel with a
    well-formed event, and what was left out.

    types: {channel: its lcmt_* type}; warnings: one line per malformed event or framing fault (as
    `gravcomp-log check` lists them; those events are not in the arrays) and for a partial last
    event; unknown: {channel: events} of channels with no gravcomp type; events: every event read."""

    def __repr__(self):
        return "<gravcomp.Log: %s; %d warnings>" % (", ".join("%s %d" % (c, len(a)) for c, a in self.items()) or "no channel",
                                                   len(self.warnings))


def read_log(path):
    """An LCM log of the gravcomp apps (lcm-logger's file), decoded as `gravcomp-log csv` decodes it.

    Returns a Log: {channel: numpy structured array}, one row per well-formed event, with the
    fields of `gravcomp-log csv`'s header (t: s since the log's first event, then the message's
    fields, e.g. utime, num_joints, position_0, ..., specific_force_x, ...) and timestamp (the
    event's receive time, us). Reals are float64 (a joint array's entry past the event's
    num_joints is NaN), integers int64, strings str (object fields). Malformed events are left out
    and listed in log.warnings, as the command skips and reports them. Raises gravcomp.Error (a
    ValueError) when the file cannot be opened, or holds no event at all but bytes that are not
    one (not an LCM log)."""
    import numpy as np

    raw = _gravcomp._read_log(str(path))
    problems = list(raw["problems"])
    if raw["events"] == 0 and problems:
        raise Error("read_log: '%s' is not an LCM log (%s)" % (path, problems[0]))
    log = Log()
    log.types = {}
    for channel, (type_name, rows, columns) in raw["channels"].items():
        dtype = [(name, values.dtype if isinstance(values, np.ndarray) else object) for name, values in columns]
        array = np.empty(rows, dtype=dtype)
        for name, values in columns:
            array[name] = values
        log[channel] = array
        log.types[channel] = type_name
    if raw["truncated_end"]:
        problems.append("the log ends in a partial event (%s), as a logger stopped mid-write leaves it; ignored"
                        % raw["truncated_end"])
    log.warnings = problems
    log.unknown = dict(raw["unknown"])
    log.events = raw["events"]
    return log


def _option_number(value):
    return repr(float(value))


def holds_from_log(path, max_velocity=0.01, max_rate=0.005, settle=0.5, trim_end=0.1, min_duration=0.5, torque="state",
                   joint_names=None):
    """The static holds in an LCM log, as `gravcomp-log holds` finds them (the same code, the same
    digits), read as read_holds reads a holds file: {"names", "q", "tau", "f", "folded_names",
    "folded_q", "source"}.

    A hold: every joint slower than max_velocity (rad/s or m/s) and the gyro, when logged, below
    max_rate (rad/s); of each still stretch the first settle s and the last trim_end s dropped and
    at least min_duration s left. torque: "state" (the joint state's torque) or "command" (the
    commands that answered those states). joint_names: a list, when the log has no robot
    description. The options are checked as the command checks them (ValueError naming its
    option). Raises gravcomp.Error when the log cannot be read or has no hold (with the command's
    summary); malformed events skipped, the holds found are returned with a UserWarning."""
    options = ["--max-velocity", _option_number(max_velocity), "--max-rate", _option_number(max_rate),
               "--settle", _option_number(settle), "--trim-end", _option_number(trim_end),
               "--min-duration", _option_number(min_duration), "--torque", str(torque)]
    if joint_names is not None:
        options += ["--joint-names", joint_names if isinstance(joint_names, str) else ",".join(map(str, joint_names))]
    status, csv, summary = _gravcomp._holds_from_log(str(path), options)
    lines = [line[len("gravcomp-log: "):] if line.startswith("gravcomp-log: ") else line for line in summary.splitlines()]
    if status == 2 or (status == 1 and csv.count("\n") < 2):
        raise Error("holds_from_log: " + "; ".join(lines))
    if status == 1:
        _warnings.warn("holds_from_log: " + "; ".join(lines), stacklevel=2)
    return _gravcomp._read_holds_text(csv, "holds of %s" % path)

