"""Every wrong input raises ValueError with one line naming it: never zeros, never a crash."""

import numpy as np
import pytest

import gravcomp
from conftest import needs_urdf

Q = np.array([0.5, 1.2, 0.4])
G = np.array([0.0, 0.0, -9.81])

BAD_VECTORS = [
    (np.array([1, 2, 3]), "dtype int64"),
    (np.array([1, 2, 3], dtype=np.float32), "dtype float32"),
    (np.array([1, 2, 3], dtype=np.complex128), "dtype complex128"),
    (np.array([True, False, True]), "dtype bool"),
    (np.array([0.1, 0.2]), "has 2 entries; it needs 3"),
    ([0.1, 0.2, 0.3, 0.4], "has 4 entries; it needs 3"),
    (np.zeros((3, 1)), "2 dimensions"),
    (np.array([0.1, np.nan, 0.3]), "[1] is nan"),
    (np.array([0.1, 0.2, np.inf]), "[2] is inf"),
    ([0.1, -np.inf, 0.3], "[1] is -inf"),
    (["a", 0.2, 0.3], "is not a number"),
    ("0.1,0.2,0.3", "not str"),
    (None, "not NoneType"),
]


@pytest.mark.parametrize("bad,words", BAD_VECTORS)
def test_a_bad_q_raises_value_error_naming_it(raven_left, bad, words):
    for call in (lambda: raven_left.compensation(bad, G), lambda: raven_left.gravity_regressor(bad, G),
                 lambda: raven_left.tool_pose(bad), lambda: raven_left.tool_jacobian(bad),
                 lambda: raven_left.exact_compensation(bad, -G)):
        with pytest.raises(ValueError) as error:
            call()
        assert "q" in str(error.value) and words in str(error.value)
        assert "\n" not in str(error.value)


@pytest.mark.parametrize("bad", [np.array([0.0, np.nan, -9.8]), [0.0, -9.8], np.array([0, 0, -9]), np.zeros(4)])
def test_a_bad_gravity_raises(raven_left, bad):
    with pytest.raises(ValueError, match="g_B"):
        raven_left.compensation(Q, bad)
    with pytest.raises(ValueError, match="specific_force"):
        raven_left.exact_compensation(Q, bad)
    with pytest.raises(ValueError, match="specific_force"):
        gravcomp.apparent_gravity(bad)


def test_exact_compensation_names_each_bad_vector(raven_left):
    for name in ("sensor_position", "angular_velocity", "angular_acceleration"):
        with pytest.raises(ValueError, match=name):
            raven_left.exact_compensation(Q, -G, **{name: [0.0, np.nan, 0.0]})


def test_batch_names_the_first_bad_row_and_how_many(raven_left):
    q = np.tile(Q, (10, 1))
    q[3, 1] = np.nan
    q[7, 0] = np.inf
    with pytest.raises(ValueError, match=r"row 3 of Q or G .* 2 of 10 rows are bad"):
        raven_left.compensation_batch(q, G)
    g = np.tile(G, (10, 1))
    g[6, 2] = np.nan
    with pytest.raises(ValueError, match=r"row 6 of Q or G .* 1 of 10 rows are bad"):
        raven_left.compensation_batch(np.tile(Q, (10, 1)), g)
    with pytest.raises(ValueError, match=r"row 3 .* 2 of 10 rows"):
        raven_left.regressor_batch(q, G)
    with pytest.raises(ValueError, match=r"row 3 .* 2 of 10 rows"):
        raven_left.compensation_batch(q.astype(np.float32), G)


@pytest.mark.parametrize("q,words", [
    (np.zeros((5, 4)), "shape (5, 4)"), (np.zeros(3), "1 dimensions"), (np.zeros((2, 3, 1)), "3 dimensions"),
    (np.zeros((5, 3), dtype=np.int32), "dtype int32"), (np.zeros((5, 3), dtype=np.float16), "dtype float16"),
    ([[0.1, 0.2], [0.3]], "not an array of numbers"), ("Q", "not str"),
])
def test_batch_refuses_bad_shapes_and_dtypes(raven_left, q, words):
    with pytest.raises(ValueError) as error:
        raven_left.compensation_batch(q, G)
    assert words in str(error.value)


def test_batch_refuses_a_gravity_of_the_wrong_rows(raven_left):
    with pytest.raises(ValueError, match=r"G has shape \(4, 3\)"):
        raven_left.compensation_batch(np.zeros((5, 3)), np.zeros((4, 3)))
    with pytest.raises(ValueError, match="G has 2 entries"):
        raven_left.compensation_batch(np.zeros((5, 3)), [0.0, -9.8])


def test_payload_and_folded_joint_errors(raven_left):
    with pytest.raises(ValueError, match="not a link of the chain"):
        raven_left.set_payload("no_such_link", 1.0, [0, 0, 0])
    with pytest.raises(ValueError, match="outside 0..2"):
        raven_left.set_payload(3, 1.0, [0, 0, 0])
    with pytest.raises(ValueError, match="bad value"):
        raven_left.set_payload(2, -1.0, [0, 0, 0])
    with pytest.raises(ValueError, match="bad value"):
        raven_left.set_payload(2, float("nan"), [0, 0, 0])
    with pytest.raises(ValueError, match="com"):
        raven_left.set_payload(2, 1.0, [0, np.inf, 0])
    with pytest.raises(ValueError, match="not a movable joint off the chain"):
        raven_left.set_folded_joint("elbow", 0.1)
    # Nothing was changed by the refused calls.
    assert raven_left.payload(2)[0] == 0.0
    np.testing.assert_array_equal(raven_left.compensation(Q, G), gravcomp.raven("left").compensation(Q, G))


def test_rotation_and_model_errors():
    with pytest.raises(ValueError, match="R_BS is not a rotation"):
        gravcomp.apparent_gravity([0, 0, 9.81], np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="R_BS has shape"):
        gravcomp.apparent_gravity([0, 0, 9.81], np.eye(4))
    with pytest.raises(ValueError, match='"left" or "right"'):
        gravcomp.raven("middle")


@needs_urdf
def test_load_errors_are_value_errors_with_one_line(tmp_path):
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'></robot>")
    for path in (str(broken), str(tmp_path / "missing.urdf"), "/dev/zero", str(tmp_path)):
        with pytest.raises(gravcomp.UrdfError) as error:
            gravcomp.load_urdf(path)
        assert isinstance(error.value, ValueError) and isinstance(error.value, gravcomp.Error)
        assert "\n" not in str(error.value) and str(error.value)
    arm_urdf = tmp_path / "arm.urdf"
    arm_urdf.write_text('<robot name="r"><link name="base"/><link name="a"><inertial><mass value="1"/>'
                        '<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>'
                        '<joint name="j" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint></robot>')
    with pytest.raises(ValueError, match="not a movable joint off the chain"):
        gravcomp.load_urdf(str(arm_urdf), folded={"nope": 1.0})
    with pytest.raises(gravcomp.UrdfError, match="no_such_tip"):
        gravcomp.load_urdf(str(arm_urdf), tip="no_such_tip")


def test_byte_order_and_alignment_are_never_misread(raven_left):
    swapped = Q.astype(">f8")
    with pytest.raises(ValueError, match="byte order"):
        raven_left.compensation(swapped, G)
    with pytest.raises(ValueError, match="byte order"):
        raven_left.compensation_batch(np.tile(Q, (4, 1)).astype(">f8"), G)
    # A float64 array one byte off its alignment reads the same numbers.
    misaligned = np.frombuffer(bytearray(1) + Q.tobytes(), dtype=np.float64, offset=1)
    assert not misaligned.flags.aligned
    np.testing.assert_array_equal(raven_left.compensation(misaligned, G), raven_left.compensation(Q, G))
    rows = np.tile(Q, (5, 1))
    misaligned_rows = np.frombuffer(bytearray(1) + rows.tobytes(), dtype=np.float64, offset=1).reshape(5, 3)
    np.testing.assert_array_equal(raven_left.compensation_batch(misaligned_rows, G), raven_left.compensation_batch(rows, G))
