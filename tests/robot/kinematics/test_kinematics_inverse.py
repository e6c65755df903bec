"""Inverse kinematics: every reachable pose solved within the limits, nearest the seed; the rest reported."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import numpy as np
import pytest

from app.robot.kinematics import Kinematics, Pose, make_kinematics
from app.robot.kinematics.backends import make_chain, parse_backend
from app.robot.kinematics.base import IkMethod
from app.robot.kinematics.dls import solve_dls
from app.robot.kinematics.geometry import ArmGeometry
from app.robot.kinematics.orientation import matrix_from_abc
from app.robot.params.model import DH, JointLimit, RobotParameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

Sampler = Callable[[int, int], np.ndarray]
POWER_ON = (0.0, 0.0, -90.0, 0.0, -90.0, 0.0)


def rotation(pose: Pose) -> np.ndarray:
    return matrix_from_abc(pose.a, pose.b, pose.c)


def pose_gap(kin: Kinematics, joints: tuple[float, ...], target: Pose) -> tuple[float, float]:
    """How far the pose of `joints` is from the target: mm, and ° of the rotation between them."""
    reached = kin.fk(joints)
    relative = rotation(reached).T @ rotation(target)
    sin_angle = np.linalg.norm(relative - relative.T) / (2.0 * math.sqrt(2.0))  # precise for small angles
    angle = math.degrees(math.atan2(sin_angle, (np.trace(relative) - 1.0) / 2.0))
    return math.dist(reached.as_tuple()[:3], target.as_tuple()[:3]), angle


def within_limits(joints: tuple[float, ...], params: RobotParameters) -> bool:
    return all(limit.contains(q, 1e-6) for q, limit in zip(joints, params.limits, strict=True))


def distance(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    return math.dist(a, b)


def test_round_trip_from_power_on_on_1000_random_poses(
    kin: Kinematics, params: RobotParameters, sample_joints: Sampler
) -> None:
    solved = 0
    for joints in sample_joints(1000, 21):
        target = kin.fk(joints.tolist())
        result = kin.ik(target, POWER_ON)
        if result.joints is None:
            continue
        solved += 1
        position, orientation = pose_gap(kin, result.joints, target)
        assert position < 0.01 and orientation < 0.01
        assert result.position_error_mm == pytest.approx(position, abs=1e-6)
        assert within_limits(result.joints, params)
    assert solved >= 990


def test_seeded_with_its_own_joints_gives_them_back(kin: Kinematics, sample_joints: Sampler) -> None:
    for joints in sample_joints(200, 22):
        q = tuple(joints.tolist())
        result = kin.ik(kin.fk(q), q)
        assert result.joints == pytest.approx(q, abs=1e-6)


def test_no_solution_lies_nearer_the_seed(kin: Kinematics, sample_joints: Sampler) -> None:
    targets, seeds = sample_joints(300, 23), sample_joints(300, 24)
    for joints, seed in zip(targets, seeds, strict=True):
        q, s = tuple(joints.tolist()), tuple(seed.tolist())
        result = kin.ik(kin.fk(q), s)
        assert result.joints is not None
        assert distance(result.joints, s) <= distance(q, s) + 1e-9


@pytest.mark.parametrize("seed_j6", [290.0, -70.0])
def test_j6_takes_the_turn_nearest_the_seed(kin: Kinematics, seed_j6: float) -> None:
    # J6's range (±359°) holds two angles for each orientation of the flange.
    target = kin.fk((10.0, 20.0, -70.0, 30.0, -50.0, 300.0))
    result = kin.ik(target, (10.0, 20.0, -70.0, 30.0, -50.0, seed_j6))
    assert result.joints is not None
    assert result.joints[5] == pytest.approx(300.0 if seed_j6 > 0 else -60.0, abs=1e-6)


def test_aligned_wrist_is_solved_near_the_seed(kin: Kinematics) -> None:
    # J5 = 0: J4 and J6 turn about the same line; any split of their sum is a solution.
    target = kin.fk((10.0, 20.0, -60.0, 30.0, 0.0, 40.0))
    seed = (12.0, 18.0, -61.0, 50.0, 3.0, 10.0)
    result = kin.ik(target, seed)
    assert result.joints is not None
    position, orientation = pose_gap(kin, result.joints, target)
    assert position < 1e-6 and orientation < 1e-6
    assert distance(result.joints, seed) <= distance((10.0, 20.0, -60.0, 30.0, 0.0, 40.0), seed) + 1e-9


def test_wrist_centre_on_the_j1_axis_keeps_the_seeds_j1(kin: Kinematics) -> None:
    # All joints 0: the wrist centre lies on J1's axis (J1 free) and the wrist is aligned.
    target = kin.fk((0.0,) * 6)
    seed = (20.0, 1.0, -1.0, 10.0, 2.0, -5.0)
    result = kin.ik(target, seed)
    assert result.joints is not None
    position, orientation = pose_gap(kin, result.joints, target)
    assert position < 1e-6 and orientation < 1e-6
    assert distance(result.joints, seed) <= distance((0.0,) * 6, seed) + 1e-9


def test_far_target_is_unreachable_with_its_remaining_error(kin: Kinematics, params: RobotParameters) -> None:
    dh = params.dh
    # No point of the arm gets further from the base origin than its links laid end to end.
    longest = dh.h0 + dh.d1 + dh.h2 + math.hypot(dh.d3, dh.h4) + dh.h5 + dh.d6
    target = Pose(2000.0, 0.0, 0.0, 0.0, 180.0, 0.0)
    result = kin.ik(target, POWER_ON)
    assert result.joints is None and not result.reachable
    assert result.position_error_mm >= 2000.0 - longest
    assert not kin.reachable(target)


def test_pose_outside_the_limits_is_unreachable(params: RobotParameters, kin: Kinematics) -> None:
    narrow = dataclasses.replace(params, limits=tuple(JointLimit(-10.0, 10.0) for _ in range(6)))
    tight = make_kinematics(narrow, kin.name)
    target = kin.fk((0.0, 45.0, -90.0, 0.0, -45.0, 0.0))
    assert kin.ik(target, POWER_ON).reachable
    result = tight.ik(target, (0.0,) * 6)
    assert result.joints is None
    assert result.position_error_mm > 1.0
    assert not tight.reachable(target)


def test_reachable_agrees_with_ik(kin: Kinematics) -> None:
    rng = np.random.default_rng(25)
    verdicts = []
    for x, y, z, a, b, c in zip(
        rng.uniform(-700, 700, 40), rng.uniform(-700, 700, 40), rng.uniform(-300, 900, 40),
        rng.uniform(-180, 180, 40), rng.uniform(0, 180, 40), rng.uniform(-180, 180, 40),
        strict=True,
    ):  # fmt: skip
        target = Pose(x, y, z, a, b, c)
        verdict = kin.reachable(target, POWER_ON)
        assert verdict == kin.ik(target, POWER_ON).reachable
        verdicts.append(verdict)
    assert any(verdicts) and not all(verdicts)


def test_damped_least_squares_alone_solves_from_power_on(
    kin: Kinematics, params: RobotParameters, sample_joints: Sampler
) -> None:
    chain = make_chain(ArmGeometry.from_dh(params.dh), parse_backend(kin.name))
    lower = np.radians([limit.negative for limit in params.limits])
    upper = np.radians([limit.positive for limit in params.limits])
    solved = 0
    for index, joints in enumerate(sample_joints(100, 26)):
        target = kin.fk(joints.tolist())
        restarts = np.random.default_rng(index).uniform(lower, upper, size=(6, 6))
        outcome = solve_dls(
            chain, rotation(target), np.array(target.as_tuple()[:3]),
            [np.radians(POWER_ON), *restarts], lower, upper,
        )  # fmt: skip
        if outcome.converged:
            solved += 1
            found = tuple(math.degrees(q) for q in outcome.joints)
            assert within_limits(found, params)
            position, orientation = pose_gap(kin, found, target)
            assert position < 1e-5 and orientation < 1e-5
    assert solved >= 98


def test_without_the_closed_form_the_numeric_solver_answers(kin: Kinematics, params: RobotParameters) -> None:
    # A forearm of zero length (which the validator rejects, R009) leaves nothing for the two-link
    # solution; the general solver still finds poses near a seed.
    dh = dataclasses.replace(params.dh, d3=0.0, h4=0.0)
    odd = make_kinematics(dataclasses.replace(params, dh=dh), kin.name)
    rng = np.random.default_rng(27)
    for _ in range(20):
        q = (
            rng.uniform(-150, 150), rng.uniform(-80, 80), rng.uniform(-170, 20), rng.uniform(-150, 150),
            rng.uniform(-110, 110), rng.uniform(-300, 300),
        )  # fmt: skip
        seed = tuple(v + d for v, d in zip(q, rng.normal(0.0, 3.0, 6), strict=True))
        target = odd.fk(q)
        result = odd.ik(target, seed)
        assert result.method is IkMethod.DLS
        assert result.joints is not None
        position, orientation = pose_gap(odd, result.joints, target)
        assert position < 1e-5 and orientation < 1e-5


def test_closed_form_is_what_answers_with_a_valid_model(kin: Kinematics) -> None:
    assert kin.ik(kin.fk((10.0, 20.0, -70.0, 30.0, -50.0, 60.0)), POWER_ON).method is IkMethod.CLOSED_FORM


def test_a_seed_of_the_wrong_length_is_refused(kin: Kinematics) -> None:
    with pytest.raises(ValueError, match="6 joint angles"):
        kin.ik(kin.fk(POWER_ON), (0.0, 0.0))


def test_dh_values_other_than_the_vendors_round_trip(params: RobotParameters, kin: Kinematics) -> None:
    other = dataclasses.replace(
        params, dh=DH(h0=150.0, d1=40.0, h2=300.0, d3=20.0, h4=250.0, h5=80.0, d6=0.0)
    )
    arm = make_kinematics(other, kin.name)
    rng = np.random.default_rng(28)
    lower = [limit.negative for limit in params.limits]
    upper = [limit.positive for limit in params.limits]
    for joints in rng.uniform(lower, upper, size=(200, 6)):
        q = tuple(joints.tolist())
        result = arm.ik(arm.fk(q), q)
        assert result.joints == pytest.approx(q, abs=1e-6)
