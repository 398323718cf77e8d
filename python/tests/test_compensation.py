"""The single calls against gravcomp-eval (the C++ tool) and against closed forms."""

import json
import math

import numpy as np
import pytest

import gravcomp
from conftest import URDF_DIR, csv, eval_torques, needs_urdf, random_configurations, random_urdf, run_tool


def rpy_matrix(roll, pitch, yaw):
    """URDF roll-pitch-yaw: Rz(yaw) Ry(pitch) Rx(roll), written out here."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


@needs_urdf
@pytest.mark.parametrize("joints,seed", [(1, 11), (3, 12), (6, 13), (7, 14), (12, 15)])
def test_compensation_matches_gravcomp_eval_on_random_urdfs(tmp_path, joints, seed):
    urdf = random_urdf(tmp_path / "arm.urdf", joints, seed)
    arm = gravcomp.load_urdf(urdf, tip="tool")
    rng = np.random.default_rng(seed)
    for q in random_configurations(arm, 4, seed):
        g = rng.normal(size=3) * 5.0
        expected = eval_torques(urdf, q, g, "--tip", "tool")
        assert arm.compensation(q, g).tolist() == expected.tolist()  # the same digits


@needs_urdf
def test_folded_joints_and_describe_match_gravcomp_eval(tmp_path):
    urdf = random_urdf(tmp_path / "arm.urdf", 4, 21)
    arm = gravcomp.load_urdf(urdf, tip="tool", folded={"side_joint": 0.7})
    assert arm.folded_joints == {"side_joint": 0.7}
    q = [0.1, -0.4, 0.9, 0.05]
    g = [0.3, -1.0, -9.7]
    expected = eval_torques(urdf, q, g, "--tip", "tool", "--folded", "side_joint=0.7")
    assert arm.compensation(q, g).tolist() == expected.tolist()
    # Moving the folded joint changes the load, as the tool sees it too.
    arm.set_folded_joint("side_joint", -0.3)
    assert arm.compensation(q, g).tolist() == eval_torques(urdf, q, g, "--tip", "tool", "--folded", "side_joint=-0.3").tolist()
    described = run_tool("gravcomp-eval", "--urdf", urdf, "--tip", "tool", "--folded", "side_joint=-0.3", "--describe").stdout
    assert arm.describe() == described


@needs_urdf
def test_shipped_raven_urdf_and_builtin_model_agree_with_the_tool():
    urdf = str(URDF_DIR / "raven_left.urdf")
    from_file = gravcomp.load_urdf(urdf)
    builtin = gravcomp.raven("left")
    q, g = [0.5, 1.2, 0.4], [0.0, 0.0, -9.81]
    assert from_file.compensation(q, g).tolist() == eval_torques(urdf, q, g).tolist()
    model = json.loads(run_tool("gravcomp-eval", "--model", "raven-left", "--q", csv(q), "--gravity", csv(g)).stdout)["tau"]
    np.testing.assert_allclose(builtin.compensation(q, g), model, rtol=1e-14, atol=1e-14)
    assert from_file.joint_names == builtin.joint_names == ["shoulder", "elbow", "insertion"]
    assert builtin.joint_types == ["revolute", "revolute", "prismatic"]


@needs_urdf
def test_a_pendulum_holds_m_g_l_cos_q(tmp_path):
    """One revolute joint about y, a point mass m at distance l along x: G = -m g l cos(q) with z up."""
    m, l, g0 = 2.5, 0.4, 9.81
    urdf = tmp_path / "pendulum.urdf"
    urdf.write_text('<robot name="p"><link name="base"/><link name="arm"><inertial><origin xyz="%r 0 0"/><mass value="%r"/>'
                    '<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>'
                    '<joint name="swing" type="continuous"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/></joint>'
                    '</robot>' % (l, m))
    arm = gravcomp.load_urdf(str(urdf))
    for q in np.linspace(-3.0, 3.0, 13):
        # Rotating about +y by q lifts the mass to z = -l sin q; holding it takes tau = -m g l cos q.
        tau = arm.compensation([q], [0.0, 0.0, -g0])
        assert tau[0] == pytest.approx(-m * g0 * l * math.cos(q), abs=1e-12)
    # The regressor of the same pendulum: its mass parameters (m, m l, 0, 0) reproduce the torque.
    theta = arm.mass_parameters()
    np.testing.assert_allclose(theta, [m, m * l, 0.0, 0.0], atol=1e-12)
    y = arm.gravity_regressor([0.3], [0.0, 0.0, -g0])
    assert y.shape == (1, 4)
    assert (y @ theta)[0] == pytest.approx(-m * g0 * l * math.cos(0.3), abs=1e-12)


@needs_urdf
def test_exact_compensation_matches_the_tool_on_a_rotating_base(tmp_path):
    urdf = random_urdf(tmp_path / "arm.urdf", 5, 31, side_branch=False)
    arm = gravcomp.load_urdf(urdf)
    q = [0.2, -0.3, 0.5, 0.1, -0.7]
    f, s, w, a = [0.4, -0.2, 9.9], [0.1, 0.0, -0.05], [0.2, -0.1, 0.3], [1.0, -0.5, 0.25]
    expected = eval_torques(urdf, q, None, "--accel", csv(f), "--omega", csv(w), "--alpha", csv(a), "--sensor-pos", csv(s))
    got = arm.exact_compensation(q, f, sensor_position=s, angular_velocity=w, angular_acceleration=a)
    np.testing.assert_allclose(got, expected, rtol=1e-14, atol=1e-13)
    # Still and without rotation it is the compensation with g_B = -f.
    np.testing.assert_allclose(arm.exact_compensation(q, f), arm.compensation(q, -np.array(f)), rtol=1e-13, atol=1e-13)


@needs_urdf
def test_apparent_gravity_through_a_mounting_matches_the_tool(tmp_path):
    urdf = random_urdf(tmp_path / "arm.urdf", 3, 41, side_branch=False)
    arm = gravcomp.load_urdf(urdf)
    f, rpy = np.array([0.3, -0.8, 9.7]), (0.1, -0.2, 0.7)
    g_B = gravcomp.apparent_gravity(f, rpy_matrix(*rpy))
    np.testing.assert_allclose(g_B, -(rpy_matrix(*rpy) @ f), rtol=0, atol=1e-15)
    np.testing.assert_allclose(gravcomp.apparent_gravity(f), -f, rtol=0, atol=0)
    q = [0.4, 0.8, -1.1]
    expected = eval_torques(urdf, q, None, "--accel", csv(f), "--sensor-rpy", csv(rpy))
    np.testing.assert_allclose(arm.compensation(q, g_B), expected, rtol=1e-13, atol=1e-13)


@needs_urdf
def test_payload_on_the_tool_link_matches_a_urdf_with_that_mass(tmp_path):
    """set_payload(link, m, c) against the same mass written into the URDF as a fixed child link."""
    urdf = random_urdf(tmp_path / "arm.urdf", 4, 51, side_branch=False)
    text = open(urdf).read()
    heavy = text.replace("</robot>", '<link name="load"><inertial><origin xyz="0 0 0"/><mass value="1.7"/>'
                         '<inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>'
                         '<joint name="load_mount" type="fixed"><parent link="link3"/><child link="load"/>'
                         '<origin xyz="0.05 -0.1 0.2"/></joint></robot>')
    heavy_path = tmp_path / "heavy.urdf"
    heavy_path.write_text(heavy)
    arm = gravcomp.load_urdf(urdf, tip="tool")
    loaded = gravcomp.load_urdf(str(heavy_path), tip="tool")
    arm.set_payload("link3", 1.7, [0.05, -0.1, 0.2])
    mass, com = arm.payload(3)
    assert mass == 1.7 and np.allclose(com, [0.05, -0.1, 0.2], atol=1e-15)
    for q in random_configurations(arm, 5, 52):
        np.testing.assert_allclose(arm.compensation(q, [0, 0, -9.81]), loaded.compensation(q, [0, 0, -9.81]), rtol=1e-12, atol=1e-12)
    arm.set_payload(3, 0.0)
    assert arm.payload("link3")[0] == 0.0


@needs_urdf
def test_tool_pose_and_jacobian_of_a_planar_two_link_arm(tmp_path):
    """Two revolute joints about z, links of 0.5 m and 0.3 m along x, tool at the second's end."""
    urdf = tmp_path / "planar.urdf"
    inertial = '<inertial><mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>'
    urdf.write_text('<robot name="planar"><link name="base"/><link name="a">%s</link><link name="b">%s</link><link name="tip"/>'
                    '<joint name="j0" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>'
                    '<joint name="j1" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/></joint>'
                    '<joint name="t" type="fixed"><parent link="b"/><child link="tip"/><origin xyz="0.3 0 0"/></joint></robot>'
                    % (inertial, inertial))
    arm = gravcomp.load_urdf(str(urdf))
    q1, q2 = 0.7, -1.2
    pose = arm.tool_pose([q1, q2])
    expected_position = [0.5 * math.cos(q1) + 0.3 * math.cos(q1 + q2), 0.5 * math.sin(q1) + 0.3 * math.sin(q1 + q2), 0.0]
    np.testing.assert_allclose(pose[:3, 3], expected_position, atol=1e-14)
    c, s = math.cos(q1 + q2), math.sin(q1 + q2)
    np.testing.assert_allclose(pose[:3, :3], [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-14)
    np.testing.assert_allclose(pose[3], [0, 0, 0, 1], atol=0)
    jacobian = arm.tool_jacobian([q1, q2])
    assert jacobian.shape == (6, 2)
    # Linear rows by central differences of the closed-form position.
    for k, dq in enumerate(np.eye(2) * 1e-6):
        plus = arm.tool_pose([q1, q2] + dq)[:3, 3]
        minus = arm.tool_pose([q1, q2] - dq)[:3, 3]
        np.testing.assert_allclose(jacobian[:3, k], (plus - minus) / 2e-6, atol=1e-8)
    np.testing.assert_allclose(jacobian[3:], [[0, 0], [0, 0], [1, 1]], atol=1e-15)
