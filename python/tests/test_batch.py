"""The batch calls against the single calls: double, float32, one gravity or one per row, payloads."""

import numpy as np
import pytest

import gravcomp
from conftest import needs_urdf, random_configurations, random_urdf


def arms(tmp_path):
    out = [gravcomp.raven("left"), gravcomp.raven("right")]
    if gravcomp.has_urdf:
        out.append(gravcomp.load_urdf(random_urdf(tmp_path / "seven.urdf", 7, 61), tip="tool"))
    return out


def test_batch_equals_the_single_calls(tmp_path):
    rng = np.random.default_rng(62)
    for arm in arms(tmp_path):
        q = random_configurations(arm, 257, 63)  # not a multiple of any SIMD width
        g = rng.normal(size=(257, 3)) * 6.0
        batch = arm.compensation_batch(q, g)
        assert batch.shape == (257, arm.num_joints) and batch.dtype == np.float64
        single = np.array([arm.compensation(qk, gk) for qk, gk in zip(q, g)])
        scale = np.abs(single).max()
        np.testing.assert_allclose(batch, single, rtol=0, atol=1e-12 * scale)
        # One gravity for every row is the same as that gravity repeated.
        np.testing.assert_array_equal(arm.compensation_batch(q, g[5]), arm.compensation_batch(q, np.tile(g[5], (257, 1))))
        np.testing.assert_array_equal(arm.compensation_batch(q, list(g[5])), arm.compensation_batch(q, np.tile(g[5], (257, 1))))


def test_float32_in_float32_out_close_to_double(tmp_path):
    for arm in arms(tmp_path):
        q = random_configurations(arm, 100, 64)
        g = np.array([0.5, -0.3, -9.81])
        out32 = arm.compensation_batch(q.astype(np.float32), g)
        assert out32.dtype == np.float32
        out64 = arm.compensation_batch(q, g)
        scale = np.abs(out64).max()
        np.testing.assert_allclose(out32, out64, rtol=0, atol=2e-5 * scale)


def test_a_payload_reaches_both_the_double_chain_and_its_float32_mirror():
    arm = gravcomp.raven("left")
    q = random_configurations(arm, 50, 65)
    g = [0.0, 0.0, -9.81]
    before64, before32 = arm.compensation_batch(q, g), arm.compensation_batch(q.astype(np.float32), g)
    arm.set_payload(2, 0.8, [0.0, 0.0, -0.47])
    after64, after32 = arm.compensation_batch(q, g), arm.compensation_batch(q.astype(np.float32), g)
    single = np.array([arm.compensation(qk, g) for qk in q])
    np.testing.assert_allclose(after64, single, rtol=0, atol=1e-12)
    assert np.abs(after64 - before64).max() > 0.1  # 0.8 kg at the tool is felt
    np.testing.assert_allclose(after32, after64, rtol=0, atol=2e-5 * np.abs(after64).max())
    assert np.abs(after32 - before32).max() > 0.1


def test_regressor_batch_equals_the_single_regressor(tmp_path):
    rng = np.random.default_rng(66)
    for arm in arms(tmp_path):
        n = arm.num_joints
        q = random_configurations(arm, 33, 67)
        g = rng.normal(size=(33, 3)) * 5.0
        ys = arm.regressor_batch(q, g)
        assert ys.shape == (33, n, 4 * n)
        for k in range(33):
            y = arm.gravity_regressor(q[k], g[k])
            np.testing.assert_allclose(ys[k], y, rtol=0, atol=1e-12 * max(1.0, np.abs(y).max()))
            # And the regressor times the mass parameters is the compensation.
            np.testing.assert_allclose(y @ arm.mass_parameters(), arm.compensation(q[k], g[k]), rtol=0, atol=1e-12 * max(1.0, np.abs(y).max()))


def test_views_and_lists_are_read_as_what_they_show():
    arm = gravcomp.raven("left")
    q = random_configurations(arm, 20, 68)
    wide = np.zeros((20, 6))
    wide[:, ::2] = q  # a strided view
    g = np.array([0.1, 0.2, -9.8])
    np.testing.assert_array_equal(arm.compensation_batch(wide[:, ::2], g), arm.compensation_batch(q, g))
    np.testing.assert_array_equal(arm.compensation_batch(q.tolist(), g), arm.compensation_batch(q, g))
    np.testing.assert_array_equal(arm.compensation_batch(np.asfortranarray(q), g), arm.compensation_batch(q, g))
    assert arm.compensation_batch(np.zeros((0, 3)), g).shape == (0, 3)
    np.testing.assert_array_equal(arm.compensation(wide[3, ::2], g), arm.compensation(q[3], g))
