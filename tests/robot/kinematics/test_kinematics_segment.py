"""Straight Cartesian segments: the points sampled along a line, and the joints that follow it or why not."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from app.robot.kinematics import Kinematics, Pose
from app.robot.kinematics.orientation import axis_angle, matrix_from_abc
from app.robot.kinematics.segment import LINE_POINTS_MAX, Obstacle, follow_line, line_path
from app.robot.params.model import RobotParameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

POWER_ON = (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)
MAX_JUMP_DEG = 30.0


def _xyz(pose: Pose) -> np.ndarray:
    return np.array([pose.x, pose.y, pose.z])


def _turn_deg(first: Pose, second: Pose) -> float:
    r0, r1 = matrix_from_abc(first.a, first.b, first.c), matrix_from_abc(second.a, second.b, second.c)
    return math.degrees(axis_angle(r0.T @ r1)[1])


def _moved(kin: Kinematics, joints: tuple[float, ...], **change: float) -> tuple[Pose, Pose]:
    start = kin.fk(joints)
    return start, replace(start, **{name: getattr(start, name) + v for name, v in change.items()})


def test_a_line_has_a_point_every_unit_on_the_straight_segment() -> None:
    start = Pose(300.0, 0.0, 400.0, 0.0, 180.0, 0.0)
    target = Pose(330.0, 40.0, 400.0, 0.0, 180.0, 0.0, 7.0)  # 50 mm long
    path = line_path(start, target, 2.0)
    assert len(path.poses) == 26
    assert path.poses[0] == start
    assert path.poses[-1] == pytest.approx(target)
    assert not path.turn
    assert path.lengths == pytest.approx([2.0 * i for i in range(26)])
    direction = (_xyz(target) - _xyz(start)) / 50.0
    for pose, along in zip(path.poses, path.lengths, strict=True):
        assert _xyz(pose) == pytest.approx(_xyz(start) + along * direction, abs=1e-9)
    assert all(pose.d == 7.0 for pose in path.poses[1:])  # D carried as the target gives it


def test_the_orientation_turns_evenly_about_one_axis_along_the_line() -> None:
    start = Pose(300.0, 0.0, 400.0, 0.0, 180.0, 0.0)
    target = Pose(300.0, 0.0, 420.0, 30.0, 150.0, 10.0)
    path = line_path(start, target, 2.0)  # 20 mm in 10 steps, turning 35.9° in those 10
    assert _turn_deg(start, target) == pytest.approx(35.93, abs=0.01)
    steps = [_turn_deg(a, b) for a, b in zip(path.poses, path.poses[1:], strict=False)]
    assert len(steps) == 36  # the turn, not the length, sets the count: a point every degree
    assert steps == pytest.approx([_turn_deg(start, target) / 36.0] * 36, abs=1e-6)
    assert _turn_deg(path.poses[-1], target) == pytest.approx(0.0, abs=1e-6)
    assert path.lengths == pytest.approx([20.0 * i / 36 for i in range(37)])  # still mm along the line
    assert not path.turn


def test_a_line_that_moves_and_turns_is_sampled_finely_enough_for_both() -> None:
    start = Pose(300.0, 0.0, 400.0, 0.0, 180.0, 0.0)
    target = Pose(300.0, 0.0, 420.0, 30.0, 150.0, 10.0)  # 20 mm, 35.9°
    for unit, count in ((1.0, 36), (0.5, 40), (0.25, 80)):
        path = line_path(start, target, unit)
        assert len(path.poses) == count + 1
        pairs = list(zip(path.poses, path.poses[1:], strict=False))
        assert max(_turn_deg(a, b) for a, b in pairs) <= 1.0 + 1e-9
        assert max(float(np.linalg.norm(_xyz(b) - _xyz(a))) for a, b in pairs) <= unit + 1e-9


@pytest.mark.parametrize("angle", ["a", "b", "c"])
def test_a_turn_to_a_rounded_target_from_an_unrounded_start_is_sampled_every_degree(angle: str) -> None:
    # the jog pad's step from where a jog left the arm: the G21 line rounds the target to three decimals,
    # the start is the arm's own pose, so the TCP "moves" by a fraction of a micrometre
    start = Pose(300.36373774129146, 75.4736637779472, 520.9686885917588,
                 40.0432779107131, 158.4324665877002, 29.873561063925266)  # fmt: skip
    moved = replace(start, **{angle: getattr(start, angle) + 10.0})
    target = Pose(*(round(v, 3) for v in moved.as_tuple()))
    assert 0.0 < float(np.linalg.norm(_xyz(target) - _xyz(start))) < 1e-3
    path = line_path(start, target, 1.0)
    assert path.turn
    turn = _turn_deg(start, target)
    assert turn == pytest.approx(10.0, abs=2e-3)  # the rounding may take it just past 10°: 11 steps
    count = math.ceil(turn)
    assert len(path.poses) == count + 1
    assert path.lengths == pytest.approx([turn * i / count for i in range(count + 1)])  # degrees of the turn
    steps = [_turn_deg(a, b) for a, b in zip(path.poses, path.poses[1:], strict=False)]
    assert steps == pytest.approx([turn / count] * count, abs=1e-6)
    assert max(steps) <= 1.0
    assert all(float(np.linalg.norm(_xyz(pose) - _xyz(start))) < 1e-3 for pose in path.poses)


def test_a_turn_moving_the_tcp_a_micrometre_or_more_is_a_line_sampled_every_degree() -> None:
    start = Pose(300.0, 0.0, 400.0, 0.0, 170.0, 0.0)
    target = replace(start, x=start.x + 0.002, b=180.0)
    path = line_path(start, target, 1.0)
    assert not path.turn
    assert len(path.poses) == 11  # every degree of the turn, though the line is far shorter than a unit
    assert path.extent == pytest.approx(0.002)


def test_a_pure_turn_keeps_the_tcp_and_has_a_point_per_degree() -> None:
    start = Pose(300.0, 0.0, 400.0, 0.0, 180.0, 0.0)
    path = line_path(start, replace(start, a=12.0), 1.0)
    assert path.turn
    assert len(path.poses) == 13
    assert path.extent == pytest.approx(12.0)
    assert all(_xyz(pose) == pytest.approx(_xyz(start)) for pose in path.poses)


def test_no_line_is_the_start_twice_and_a_long_one_is_capped() -> None:
    start = Pose(300.0, 0.0, 400.0, 0.0, 180.0, 0.0)
    assert line_path(start, start, 1.0).poses == (start, start)
    long = line_path(start, replace(start, x=-3000.0), 0.1)
    assert len(long.poses) == LINE_POINTS_MAX + 1


def test_the_joints_follow_the_whole_line(params: RobotParameters, kin: Kinematics) -> None:
    start, target = _moved(kin, POWER_ON, x=50.0)
    path = line_path(start, target, 1.0)
    followed = follow_line(kin, POWER_ON, path, params.limits, MAX_JUMP_DEG)
    assert followed.blocked is None
    assert len(followed.joints) == len(path.poses) == 51
    for joints, pose in zip(followed.joints, path.poses, strict=True):
        assert _xyz(kin.fk(joints)) == pytest.approx(_xyz(pose), abs=1e-6)
    assert followed.end == pytest.approx(kin.ik(target, POWER_ON).joints, abs=1e-6)


def test_a_line_leaving_the_reach_stops_at_its_first_point_out_of_reach(
    params: RobotParameters, kin: Kinematics
) -> None:
    stretched = (0.0, -30.0, -5.0, 0.0, -55.0, 0.0)
    start, target = _moved(kin, stretched, x=10.0)
    followed = follow_line(kin, stretched, line_path(start, target, 1.0), params.limits, MAX_JUMP_DEG)
    assert followed.blocked is not None
    assert followed.blocked.obstacle is Obstacle.OUT_OF_REACH
    assert followed.blocked.along == pytest.approx(6.0)
    assert followed.blocked.pose.x == pytest.approx(start.x + 6.0)
    assert len(followed.joints) == 6  # the start and the five points before


def test_a_line_through_a_joint_limit_names_the_joint_and_the_limit(
    params: RobotParameters, kin: Kinematics
) -> None:
    bent_back = (0.0, 0.0, 25.0, 0.0, -90.0, 0.0)
    start, target = _moved(kin, bent_back, z=-10.0)
    assert kin.ik(target, bent_back).reachable  # in another posture: only the line is blocked
    followed = follow_line(kin, bent_back, line_path(start, target, 1.0), params.limits, MAX_JUMP_DEG)
    blocked = followed.blocked
    assert blocked is not None
    assert blocked.obstacle is Obstacle.JOINT_LIMIT
    assert (blocked.joint, blocked.side, blocked.limit_deg) == (3, 1, 30.0)
    assert blocked.angle_deg is not None and blocked.angle_deg > 30.0
    assert blocked.along == pytest.approx(10.0)


def test_a_turn_through_a_joint_limit_is_stopped_there(params: RobotParameters, kin: Kinematics) -> None:
    tilted = (0.0, 0.0, -90.0, 0.0, -115.0, 0.0)
    start, target = _moved(kin, tilted, b=-10.0)
    followed = follow_line(kin, tilted, line_path(start, target, 1.0), params.limits, MAX_JUMP_DEG)
    blocked = followed.blocked
    assert blocked is not None
    assert (blocked.obstacle, blocked.joint, blocked.side, blocked.limit_deg) == (
        Obstacle.JOINT_LIMIT, 5, -1, -120.0
    )  # fmt: skip
    assert blocked.along == pytest.approx(6.0)  # degrees of the turn


def test_a_line_over_the_shoulder_needs_another_posture(params: RobotParameters, kin: Kinematics) -> None:
    # the wrist centre passes over the J1 axis: following the line would swing J1 round at once
    over = (2.3531921325128877, 31.651544984214738, -59.40008371185898, -6.244998856462509,
            -28.215177029089688, -0.11881942610034102)  # fmt: skip
    start, target = _moved(kin, over, x=-10.0)
    followed = follow_line(kin, over, line_path(start, target, 1.0), params.limits, MAX_JUMP_DEG)
    blocked = followed.blocked
    assert blocked is not None
    assert blocked.obstacle is Obstacle.POSTURE_FLIP
    assert blocked.joint == 1
    assert blocked.angle_deg is not None and blocked.angle_deg > MAX_JUMP_DEG


def test_follow_stays_in_the_posture_and_ignores_the_limits(params: RobotParameters, kin: Kinematics) -> None:
    bent_back = (0.0, 0.0, 29.9, 0.0, -90.0, 0.0)
    _start, target = _moved(kin, bent_back, z=-1.0)
    followed = kin.follow(bent_back, target)
    assert followed is not None
    assert followed[2] > params.limits[2].positive  # J3 past +30°, where the limited solver cannot go
    assert _xyz(kin.fk(followed)) == pytest.approx(_xyz(target), abs=1e-6)
    assert max(abs(a - b) for a, b in zip(followed, bent_back, strict=True)) < 5.0
    out_of_reach = replace(kin.fk(POWER_ON), x=2000.0)
    assert kin.follow(POWER_ON, out_of_reach) is None
