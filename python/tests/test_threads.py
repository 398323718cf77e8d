"""Threads: a pool batching on one arm while another thread changes its payload sees either the
old payload or the new one in each call, never a mix; results do not depend on the thread."""

import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import gravcomp
from conftest import random_configurations


def test_batches_beside_payload_changes_see_one_payload_or_the_other():
    arm = gravcomp.raven("left")
    q = random_configurations(arm, 2000, 71)
    g = np.array([0.2, -0.1, -9.81])
    arm.set_payload(2, 0.0)
    light = arm.compensation_batch(q, g)
    arm.set_payload(2, 1.5, [0.0, 0.0, -0.47])
    heavy = arm.compensation_batch(q, g)
    stop = threading.Event()

    def toggle():
        heavy_now = True
        while not stop.is_set():
            heavy_now = not heavy_now
            arm.set_payload(2, 1.5 if heavy_now else 0.0, [0.0, 0.0, -0.47])

    def batch(_):
        out = arm.compensation_batch(q, g)
        return "light" if np.array_equal(out, light) else "heavy" if np.array_equal(out, heavy) else "torn"

    writer = threading.Thread(target=toggle)
    writer.start()
    try:
        with ThreadPoolExecutor(max_workers=4) as pool:
            seen = list(pool.map(batch, range(200)))
    finally:
        stop.set()
        writer.join()
    assert "torn" not in seen


def test_single_calls_from_many_threads_give_the_serial_results():
    arm = gravcomp.raven("right")
    q = random_configurations(arm, 300, 72)
    g = np.array([0.0, 0.3, -9.7])
    serial = np.array([arm.compensation(qk, g) for qk in q])
    with ThreadPoolExecutor(max_workers=4) as pool:
        parallel = np.array(list(pool.map(lambda qk: arm.compensation(qk, g), q)))
    np.testing.assert_array_equal(parallel, serial)


def test_envelopes_computed_side_by_side_equal_the_serial_one():
    """The analyses release the GIL; run from a pool they give the serial digits."""
    arm = gravcomp.raven("left")
    serial = gravcomp.envelope(arm, 12.0, accel_vertical=(-1.0, 1.0), grid=6).data
    with ThreadPoolExecutor(max_workers=3) as pool:
        results = list(pool.map(lambda _: gravcomp.envelope(arm, 12.0, accel_vertical=(-1.0, 1.0), grid=6).data, range(3)))
    assert all(result == serial for result in results)
