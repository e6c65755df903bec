"""Cartesian jog steps (`TX+` … `TC-`): the TCP moves rate·dt along a base axis, or one A B C angle turns."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from app.robot.kinematics import CartesianAxis, Kinematics, make_kinematics
from app.robot.kinematics.orientation import matrix_from_abc
from app.robot.params.model import JointLimit, RobotParameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

START = (10.0, 20.0, -80.0, 30.0, -60.0, 40.0)
POWER_ON = (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)
UNIT = {CartesianAxis.X: (1.0, 0.0, 0.0), CartesianAxis.Y: (0.0, 1.0, 0.0), CartesianAxis.Z: (0.0, 0.0, 1.0)}


def turn_between(first: tuple[float, float, float], second: tuple[float, float, float]) -> float:
    """Angle (°) between two A B C orientations."""
    relative = matrix_from_abc(*first).T @ matrix_from_abc(*second)
    sin_angle = np.linalg.norm(relative - relative.T) / (2.0 * math.sqrt(2.0))
    return math.degrees(math.atan2(sin_angle, (np.trace(relative) - 1.0) / 2.0))


@pytest.mark.parametrize("start", [START, POWER_ON])
@pytest.mark.parametrize("axis", [CartesianAxis.X, CartesianAxis.Y, CartesianAxis.Z])
@pytest.mark.parametrize("rate", [50.0, -50.0])
def test_linear_jog_moves_rate_times_dt_along_the_axis(
    kin: Kinematics, start: tuple[float, ...], axis: CartesianAxis, rate: float
) -> None:
    before = kin.fk(start)
    joints = kin.cartesian_step(start, axis, rate, 0.02)
    assert joints is not None
    after = kin.fk(joints)
    moved = np.subtract(after.as_tuple()[:3], before.as_tuple()[:3])
    assert moved == pytest.approx(np.multiply(UNIT[axis], rate * 0.02), abs=1e-6)
    assert turn_between(before.as_tuple()[3:], after.as_tuple()[3:]) < 1e-6


@pytest.mark.parametrize(
    ("axis", "index"), [(CartesianAxis.A, 3), (CartesianAxis.B, 4), (CartesianAxis.C, 5)]
)
@pytest.mark.parametrize("rate", [45.0, -45.0])
def test_turning_jog_changes_its_angle_only(
    kin: Kinematics, axis: CartesianAxis, index: int, rate: float
) -> None:
    before = kin.fk(START)
    joints = kin.cartesian_step(START, axis, rate, 0.02)
    assert joints is not None
    after = kin.fk(joints)
    expected = list(before.as_tuple())
    expected[index] += rate * 0.02
    assert after.as_tuple() == pytest.approx(tuple(expected), abs=1e-6)


def test_ta_with_the_tool_down_turns_about_base_z(kin: Kinematics) -> None:
    joints = kin.cartesian_step(POWER_ON, CartesianAxis.A, 45.0, 0.1)
    assert joints is not None
    assert kin.fk(joints).as_tuple() == pytest.approx((368.0, 0.0, 438.5, 4.5, 180.0, 0.0), abs=1e-6)


def test_tb_tilts_the_tool_in_its_vertical_plane(kin: Kinematics) -> None:
    # From straight down, B− tilts the tool axis towards A's direction (here the base X axis).
    joints = kin.cartesian_step(POWER_ON, CartesianAxis.B, -45.0, 0.1)
    assert joints is not None
    after = kin.fk(joints)
    assert (after.x, after.y, after.z, after.b) == pytest.approx((368.0, 0.0, 438.5, 175.5), abs=1e-6)
    assert turn_between((after.a, after.b, after.c), (0.0, 175.5, 0.0)) < 1e-6


def test_steps_follow_each_other_smoothly(kin: Kinematics) -> None:
    joints: tuple[float, ...] = START
    start = kin.fk(START)
    for _ in range(50):
        nxt = kin.cartesian_step(joints, CartesianAxis.Y, 100.0, 0.01)
        assert nxt is not None
        assert max(abs(a - b) for a, b in zip(nxt, joints, strict=True)) < 2.0
        joints = nxt
    assert kin.fk(joints).y - start.y == pytest.approx(50.0, abs=1e-6)


def test_step_past_a_joint_limit_is_refused(params: RobotParameters, kin: Kinematics) -> None:
    tight = dataclasses.replace(params, limits=tuple(JointLimit(q - 0.01, q + 0.01) for q in START))
    arm = make_kinematics(tight, kin.name)
    assert arm.cartesian_step(START, CartesianAxis.X, 0.01, 0.01) is not None
    assert arm.cartesian_step(START, CartesianAxis.X, 100.0, 0.1) is None


def test_step_out_of_reach_is_refused(kin: Kinematics, params: RobotParameters) -> None:
    dh = params.dh
    # Upper arm and the J3→wrist line both horizontal and forward: the wrist centre is as far from J2
    # as it gets. Out is unreachable, in is not.
    stretched = (0.0, -90.0, -math.degrees(math.atan2(dh.d3, dh.h4)), 0.0, -90.0, 0.0)
    assert kin.cartesian_step(stretched, CartesianAxis.X, 10.0, 0.1) is None
    assert kin.cartesian_step(stretched, CartesianAxis.X, -10.0, 0.1) is not None
