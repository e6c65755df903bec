"""Forward kinematics against protocol.md section 8, read literally and by hand."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest

from app.robot.kinematics import Kinematics
from app.robot.params.model import DH, RobotParameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

POWER_ON = (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)


def turn(axis: tuple[float, float, float], deg: float) -> np.ndarray:
    """4×4 rotation about a unit axis (Rodrigues)."""
    k = np.array(axis, dtype=float)
    skew = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    t = math.radians(deg)
    out = np.eye(4)
    out[:3, :3] = np.eye(3) + math.sin(t) * skew + (1.0 - math.cos(t)) * skew @ skew
    return out


def shift(offset: tuple[float, float, float]) -> np.ndarray:
    out = np.eye(4)
    out[:3, 3] = offset
    return out


def section8_frames(dh: DH, joints: tuple[float, ...]) -> list[np.ndarray]:
    """Section 8's table as it reads: each joint's origin offset from the previous joint, then its turn
    about its axis; the TCP d6 beyond the flange."""
    table = [
        ((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
        ((dh.d1, 0.0, dh.h0), (0.0, -1.0, 0.0)),
        ((0.0, 0.0, dh.h2), (0.0, -1.0, 0.0)),
        ((-dh.d3, 0.0, 0.0), (0.0, 0.0, 1.0)),
        ((0.0, 0.0, dh.h4), (0.0, -1.0, 0.0)),
        ((0.0, 0.0, dh.h5), (0.0, 0.0, 1.0)),
    ]
    placement = np.eye(4)
    frames = [placement]
    for (offset, axis), angle in zip(table, joints, strict=True):
        placement = placement @ shift(offset) @ turn(axis, angle)
        frames.append(placement)
    frames.append(placement @ shift((0.0, 0.0, dh.d6)))
    return frames


def rotation_of(a: float, b: float, c: float) -> np.ndarray:
    return (turn((0, 0, 1), a) @ turn((0, 1, 0), b) @ turn((0, 0, 1), c))[:3, :3]


def test_power_on_pose_is_the_documented_one(kin: Kinematics) -> None:
    pose = kin.fk(POWER_ON)
    assert pose.as_tuple() == pytest.approx((368.0, 0.0, 438.5, 0.0, 180.0, 0.0), abs=1e-9)


def test_power_on_joint_origins_worked_out_by_hand(kin: Kinematics) -> None:
    # J2 at (d1, 0, h0); J3 h2 above; J3 −90 turns the forearm forward: J4 d3 above J3 (the −d3 step
    # turned up), J5 h4 ahead; J5 −90 turns the flange down: J6 h5 below J5, the TCP d6 below that.
    origins = [frame[:3, 3] for frame in kin.frames(POWER_ON)]
    expected = [
        (0, 0, 0), (0, 0, 0), (80, 0, 203), (80, 0, 463), (80, 0, 543), (368, 0, 543), (368, 0, 478.5),
        (368, 0, 438.5),
    ]  # fmt: skip
    assert np.allclose(origins, expected, atol=1e-9)


def test_all_joints_zero_stands_straight_up(kin: Kinematics, params: RobotParameters) -> None:
    dh = params.dh
    pose = kin.fk((0.0,) * 6)
    height = dh.h0 + dh.h2 + dh.h4 + dh.h5 + dh.d6
    assert pose.as_tuple() == pytest.approx((dh.d1 - dh.d3, 0.0, height, 0.0, 0.0, 0.0), abs=1e-9)


def test_tool_up_reports_the_turn_about_z_in_a(kin: Kinematics) -> None:
    pose = kin.fk((30.0, 0.0, 0.0, 10.0, 0.0, 20.0))
    assert (pose.a, pose.b, pose.c) == pytest.approx((60.0, 0.0, 0.0), abs=1e-9)


def test_tool_down_reports_the_difference_in_a(kin: Kinematics) -> None:
    pose = kin.fk((30.0, 0.0, -90.0, 0.0, -90.0, 20.0))
    assert (pose.a, pose.b, pose.c) == pytest.approx((10.0, 180.0, 0.0), abs=1e-9)


@pytest.mark.parametrize("joint", [1, 2, 4])
def test_negative_j2_j3_j5_bend_forward(kin: Kinematics, joint: int) -> None:
    joints = [0.0] * 6
    joints[joint] = -10.0
    bent = kin.fk(joints)
    # The TCP comes forward and the tool tilts forward: B 10° towards A = 0 (the base X axis).
    assert bent.x > kin.fk((0.0,) * 6).x
    assert (bent.a, bent.b, bent.c) == pytest.approx((0.0, 10.0, 0.0), abs=1e-9)


def test_fk_matches_section_8_on_random_poses(kin: Kinematics, params: RobotParameters) -> None:
    rng = np.random.default_rng(11)
    for joints in rng.uniform(-180.0, 180.0, size=(1000, 6)):
        q = tuple(joints.tolist())
        expected = section8_frames(params.dh, q)
        pose = kin.fk(q)
        assert math.dist((pose.x, pose.y, pose.z), expected[7][:3, 3]) < 1e-6
        assert np.allclose(rotation_of(pose.a, pose.b, pose.c), expected[7][:3, :3], atol=1e-9)
        assert 0.0 <= pose.b <= 180.0
        assert all(-180.0 < v <= 180.0 for v in (pose.a, pose.c))


def test_frames_match_section_8_on_random_poses(
    kin: Kinematics, params: RobotParameters, sample_joints: Callable[[int, int], np.ndarray]
) -> None:
    for joints in sample_joints(300, 12):
        q = tuple(joints.tolist())
        frames = kin.frames(q)
        assert len(frames) == 8
        for got, expected in zip(frames, section8_frames(params.dh, q), strict=True):
            assert got.shape == (4, 4)
            assert np.allclose(got, expected, atol=1e-6)
