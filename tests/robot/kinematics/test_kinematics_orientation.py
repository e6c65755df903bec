"""A B C angles: Z-Y-Z Euler, B in [0, 180], others in (−180, 180], C = 0 where the tool is vertical."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.robot.kinematics.orientation import (
    abc_from_matrix,
    axis_angle,
    matrix_from_abc,
    normalize_deg,
    rotation_about,
)

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too


def rz(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def ry(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def test_matrix_is_rz_ry_rz() -> None:
    assert np.allclose(matrix_from_abc(30.0, 150.0, -70.0), rz(30.0) @ ry(150.0) @ rz(-70.0), atol=1e-15)


def test_angles_come_back_from_their_matrix() -> None:
    rng = np.random.default_rng(7)
    for a, b, c in zip(
        rng.uniform(-179.9, 180.0, 500), rng.uniform(0.01, 179.99, 500), rng.uniform(-179.9, 180.0, 500),
        strict=True,
    ):  # fmt: skip
        assert abc_from_matrix(rz(a) @ ry(b) @ rz(c)) == pytest.approx((a, b, c), abs=1e-9)


def test_tool_straight_up_puts_the_whole_turn_in_a() -> None:
    a, b, c = abc_from_matrix(rz(30.0) @ ry(0.0) @ rz(20.0))
    assert (a, b, c) == pytest.approx((50.0, 0.0, 0.0), abs=1e-12)


def test_tool_straight_down_puts_the_difference_in_a() -> None:
    a, b, c = abc_from_matrix(rz(30.0) @ ry(180.0) @ rz(20.0))
    assert (a, b, c) == pytest.approx((10.0, 180.0, 0.0), abs=1e-12)
    assert np.allclose(matrix_from_abc(a, b, c), rz(30.0) @ ry(180.0) @ rz(20.0), atol=1e-15)


def test_singular_turns_wrap_into_range() -> None:
    assert abc_from_matrix(rz(170.0) @ rz(30.0)) == pytest.approx((-160.0, 0.0, 0.0), abs=1e-12)
    assert abc_from_matrix(rz(-170.0) @ ry(180.0) @ rz(30.0)) == pytest.approx((160.0, 180.0, 0.0), abs=1e-12)


def test_a_half_turn_reads_as_plus_180() -> None:
    a, b, c = abc_from_matrix(rz(180.0) @ ry(90.0) @ rz(-180.0))
    assert (a, b, c) == pytest.approx((180.0, 90.0, 180.0), abs=1e-12)


@pytest.mark.parametrize(
    ("angle", "expected"),
    [(180.0, 180.0), (-180.0, 180.0), (540.0, 180.0), (-190.0, 170.0), (359.0, -1.0), (90.0, 90.0)],
)
def test_normalize_deg(angle: float, expected: float) -> None:
    assert normalize_deg(angle) == pytest.approx(expected, abs=1e-12)


def test_normalize_deg_never_gives_negative_zero() -> None:
    assert math.copysign(1.0, normalize_deg(-0.0)) == 1.0
    assert math.copysign(1.0, normalize_deg(-360.0)) == 1.0


@pytest.mark.parametrize(
    ("a", "b", "c"), [(30.0, 150.0, -70.0), (0.0, 0.0, 0.0), (90.0, 180.0, 90.0), (0.0, 180.0, 0.0)]
)
def test_axis_and_angle_rebuild_the_rotation(a: float, b: float, c: float) -> None:
    # the last two are half-turns, where the axis is read from R + I
    rotation = rz(a) @ ry(b) @ rz(c)
    axis, angle = axis_angle(rotation)
    assert 0.0 <= angle <= math.pi and np.linalg.norm(axis) == pytest.approx(1.0, abs=1e-12)
    assert np.allclose(rotation_about(axis, angle), rotation, atol=1e-9)


def test_a_turn_about_z_has_the_z_axis_and_its_angle() -> None:
    axis, angle = axis_angle(rz(40.0))
    assert np.allclose(axis, (0.0, 0.0, 1.0)) and math.degrees(angle) == pytest.approx(40.0, abs=1e-12)
    assert np.allclose(rotation_about(axis, math.radians(10.0)), rz(10.0), atol=1e-15)
