"""gravcomp.envelope against gravcomp-envelope --json: the same document, digit for digit."""

import json

import numpy as np
import pytest

import gravcomp
from conftest import needs_urdf, random_urdf, run_tool


def tool_json(tmp_path, *args):
    out = tmp_path / "env.json"
    text = run_tool("gravcomp-envelope", *args, "--json", out).stdout
    return json.loads(out.read_text()), text


def test_raven_on_a_ship_matches_the_tool(tmp_path):
    arm = gravcomp.raven("left")
    env = gravcomp.envelope(arm, 15.0, accel_vertical=(-2.0, 3.0), accel_horizontal=1.5, payload=("tool", 0.5), grid=8)
    expected, text = tool_json(tmp_path, "--model", "raven-left", "--tilt-max", "15", "--accel-vertical", "-2,3",
                               "--accel-horizontal", "1.5", "--payload", "tool,0.5", "--grid", "8")
    assert env.data == expected
    assert env.joints == expected["joints"] and env.motors == expected["motors"] and len(env.motors) == 3
    # The printed table differs only in the model's name.
    assert env.text.splitlines()[1:] == text.splitlines()[1:]


@needs_urdf
def test_a_random_urdf_with_a_payload_link_matches_the_tool(tmp_path):
    urdf = random_urdf(tmp_path / "arm.urdf", 4, 91, side_branch=False)
    arm = gravcomp.load_urdf(urdf)
    env = gravcomp.envelope(arm, 30.0, accel_horizontal=2.0, payload=("link2", 1.0), grid=6)
    expected, _ = tool_json(tmp_path, "--urdf", urdf, "--tilt-max", "30", "--accel-horizontal", "2", "--payload", "link2,1", "--grid", "6")
    assert env.data == expected
    assert env.motors == []


def test_the_worst_case_is_attained_by_the_compensation_it_reports():
    """Independent of the tool: each joint's worst torque is the compensation at its q and g_B."""
    arm = gravcomp.raven("right")
    env = gravcomp.envelope(arm, 20.0, accel_vertical=(0.0, 2.0), grid=6)
    for i, joint in enumerate(env.joints):
        tau = arm.compensation(np.array(joint["q"]), np.array(joint["gravity_base"]))
        assert abs(tau[i]) == pytest.approx(joint["worst_torque"], rel=1e-9)


@pytest.mark.parametrize("kwargs,words", [
    (dict(tilt_max_deg=91.0), "0 to 90"), (dict(tilt_max_deg=float("nan")), "0 to 90"),
    (dict(tilt_max_deg=10.0, accel_vertical=(2.0, 1.0)), "min <= max"),
    (dict(tilt_max_deg=10.0, accel_horizontal=-1.0), "magnitude"),
    (dict(tilt_max_deg=10.0, payload=("nowhere", 1.0)), "not a link"),
    (dict(tilt_max_deg=10.0, payload=("tool", -1.0)), "0 to 1e6"),
    (dict(tilt_max_deg=10.0, grid=1), "grid"),
])
def test_bad_envelope_arguments_raise(kwargs, words):
    with pytest.raises(ValueError, match=words):
        gravcomp.envelope(gravcomp.raven("left"), **kwargs)
