"""read_holds and identify against gravcomp-identify on the same files, and against the truth the
holds were made from."""

import gc

import numpy as np
import pytest

import gravcomp
from conftest import needs_urdf, random_urdf, run_tool

pytestmark = needs_urdf


def perturbed(text, seed):
    """The same URDF with every mass scaled by 0.7 .. 1.3 (the 'true' robot the holds come from)."""
    rng = np.random.default_rng(seed)
    out, rest = [], text
    while '<mass value="' in rest:
        head, rest = rest.split('<mass value="', 1)
        value, rest = rest.split('"', 1)
        out.append(head + '<mass value="%r"' % (float(value) * float(rng.uniform(0.7, 1.3))))
    return "".join(out) + rest


def write_holds(path, arm, count, seed, tilt=0.3):
    """Holds of `arm` itself: random poses, the base tilted up to `tilt` rad, a level-mounted
    accelerometer (f = -g_B), the torque that holds each pose."""
    rng = np.random.default_rng(seed)
    names = arm.joint_names
    rows = []
    for _ in range(count):
        q = rng.uniform(np.maximum(arm.lower, -2.5), np.minimum(arm.upper, 2.5))
        axis = rng.normal(size=3)
        axis[2] = 0.0
        axis /= np.linalg.norm(axis)
        angle = rng.uniform(0.0, tilt)
        g = -9.81 * (np.cos(angle) * np.array([0, 0, 1.0]) + np.sin(angle) * np.cross(axis, [0, 0, 1.0]))
        tau = arm.compensation(q, g)
        rows.append([*q, *tau, *(-g)])
    header = ["q_" + n for n in names] + ["tau_" + n for n in names] + ["f_x", "f_y", "f_z"]
    with open(path, "w") as out:
        out.write(",".join(header) + "\n")
        for row in rows:
            out.write(",".join(repr(float(v)) for v in row) + "\n")
    return str(path)


@pytest.fixture
def robot(tmp_path):
    nominal = random_urdf(tmp_path / "nominal.urdf", 4, 101, side_branch=False)
    truth_path = tmp_path / "truth.urdf"
    truth_path.write_text(perturbed(open(nominal).read(), 102))
    truth = gravcomp.load_urdf(str(truth_path))
    holds = write_holds(tmp_path / "holds.csv", truth, 40, 103)
    return nominal, truth, holds


def test_read_holds_gives_the_numbers_written(robot):
    _, truth, holds_path = robot
    holds = gravcomp.read_holds(holds_path)
    assert holds["names"] == truth.joint_names
    assert holds["q"].shape == (40, 4) and holds["tau"].shape == (40, 4) and holds["f"].shape == (40, 3)
    first = [float(v) for v in open(holds_path).read().splitlines()[1].split(",")]
    assert holds["q"][0].tolist() == first[:4] and holds["tau"][0].tolist() == first[4:8] and holds["f"][0].tolist() == first[8:]


def test_identify_matches_gravcomp_identify_digit_for_digit(robot, tmp_path):
    nominal, _, holds_path = robot
    out = tmp_path / "cli.urdf"
    printed = run_tool("gravcomp-identify", "--urdf", nominal, "--holds", holds_path, "--out-urdf", out).stdout
    result = gravcomp.identify(gravcomp.load_urdf(nominal), gravcomp.read_holds(holds_path))
    written = tmp_path / "python.urdf"
    result.write_urdf(written)
    assert written.read_text() == out.read_text()
    expected = [line for line in printed.splitlines() if not line.startswith("wrote ")]
    assert result.summary.splitlines() == expected
    assert result.rank == result.parameter_count - len(result.kept_nominal)
    assert result.sigma.shape == (16,) and result.residual_rms.shape == (4,) and result.held_out_rms.shape == (4,)
    assert result.offsets is None


def test_the_identified_chain_holds_the_true_robot(robot):
    nominal, truth, holds_path = robot
    result = gravcomp.identify(gravcomp.load_urdf(nominal), gravcomp.read_holds(holds_path))
    rng = np.random.default_rng(104)
    for _ in range(20):
        q = rng.uniform(np.maximum(truth.lower, -2.5), np.minimum(truth.upper, 2.5))
        g = np.array([0.5, -0.8, -9.7])
        np.testing.assert_allclose(result.chain.compensation(q, g), truth.compensation(q, g), rtol=1e-7, atol=1e-7)
    assert np.all(result.residual_rms < 1e-8)
    assert np.all(result.residual_rms_nominal > result.residual_rms)


def test_options_reach_the_identification(robot, tmp_path):
    nominal, _, holds_path = robot
    arm = gravcomp.load_urdf(nominal)
    out = tmp_path / "cli.urdf"
    printed = run_tool("gravcomp-identify", "--urdf", nominal, "--holds", holds_path, "--offsets", "--estimate-bias",
                       "--out-urdf", out).stdout
    result = gravcomp.identify(arm, [gravcomp.read_holds(holds_path)], offsets=True, estimate_bias=True)
    assert result.summary.splitlines() == [line for line in printed.splitlines() if not line.startswith("wrote ")]
    assert result.offsets.shape == (4,) and np.all(np.abs(result.offsets) < 1e-6)
    assert np.all(np.abs(result.sensor_bias) < 1e-6)


def test_the_identified_chain_outlives_the_result_and_the_arm(robot):
    nominal, truth, holds_path = robot
    arm = gravcomp.load_urdf(nominal)
    result = gravcomp.identify(arm, gravcomp.read_holds(holds_path))
    chain = result.chain
    del result, arm
    gc.collect()
    q = [0.1, 0.2, 0.05, -0.3]
    np.testing.assert_allclose(chain.compensation(q, [0, 0, -9.81]), truth.compensation(q, [0, 0, -9.81]), rtol=1e-7, atol=1e-7)


def test_bad_holds_raise_value_errors(robot, tmp_path):
    nominal, _, holds_path = robot
    arm = gravcomp.load_urdf(nominal)
    holds = gravcomp.read_holds(holds_path)
    bad = dict(holds, q=holds["q"][:, :3])
    with pytest.raises(ValueError, match=r'holds\["q"\] has shape \(40, 3\)'):
        gravcomp.identify(arm, bad)
    nan = dict(holds, tau=holds["tau"].copy())
    nan["tau"][5, 2] = np.nan
    with pytest.raises(ValueError, match=r"\[5, 2\] is nan"):
        gravcomp.identify(arm, nan)
    with pytest.raises(gravcomp.HoldsError, match="names no joint|no_such"):
        gravcomp.identify(arm, dict(holds, names=["no_such", *holds["names"][1:]]))
    with pytest.raises(ValueError, match="not loaded from a URDF"):
        gravcomp.identify(gravcomp.raven("left"), holds)
    broken = tmp_path / "broken.csv"
    broken.write_text("q_j0,tau_j0\n1,2\n")
    with pytest.raises(gravcomp.HoldsError) as error:
        gravcomp.read_holds(str(broken))
    assert isinstance(error.value, ValueError) and "broken.csv" in str(error.value)
