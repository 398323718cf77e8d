"""Reference counting: whatever a call returns owns its memory, and an arm outlives what made it."""

import gc
import weakref

import numpy as np

import gravcomp
from conftest import needs_urdf, random_urdf


def test_arrays_outlive_the_arm():
    arm = gravcomp.raven("left")
    tau = arm.compensation([0.5, 1.2, 0.4], [0, 0, -9.81])
    expected = tau.copy()
    lower, y, pose = arm.lower, arm.gravity_regressor([0.5, 1.2, 0.4], [0, 0, -9.81]), arm.tool_pose([0.5, 1.2, 0.4])
    batch = arm.regressor_batch(np.zeros((4, 3)) + 0.3, [0, 0, -9.81])
    watcher = weakref.ref(arm)
    del arm
    gc.collect()
    assert watcher() is None
    np.testing.assert_array_equal(tau, expected)
    assert lower.shape == (3,) and y.shape == (3, 12) and pose.shape == (4, 4) and batch.shape == (4, 3, 12)
    assert np.isfinite(batch).all()


def test_results_are_copies_not_views_of_the_chain():
    arm = gravcomp.raven("left")
    lower = arm.lower
    lower[:] = 99.0
    assert arm.lower[0] != 99.0
    theta = arm.mass_parameters()
    theta[:] = 0.0
    assert arm.mass_parameters()[0] > 0.0


@needs_urdf
def test_an_arm_outlives_its_urdf_file_and_its_envelope(tmp_path):
    path = tmp_path / "arm.urdf"
    random_urdf(path, 3, 81, side_branch=False)
    arm = gravcomp.load_urdf(str(path))
    before = arm.compensation([0.1, 0.2, 0.3], [0, 0, -9.81])
    path.unlink()
    env = gravcomp.envelope(arm, 10.0, grid=4)
    del env
    gc.collect()
    np.testing.assert_array_equal(arm.compensation([0.1, 0.2, 0.3], [0, 0, -9.81]), before)


def test_an_envelope_outlives_its_arm():
    arm = gravcomp.raven("right")
    env = gravcomp.envelope(arm, 5.0, grid=4)
    del arm
    gc.collect()
    assert len(env.joints) == 3 and env.joints[0]["worst_torque"] > 0.0
