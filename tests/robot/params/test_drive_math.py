"""Drive-train arithmetic: pulses per revolution from the motor, driver and gear; joint speeds from VE."""

from __future__ import annotations

import math

import pytest

from app.robot.params import vendor_parameters
from app.robot.params.drive_math import joint_speeds, pulses_per_revolution


def test_pulses_per_revolution_is_steps_times_microsteps_times_gear() -> None:
    assert pulses_per_revolution(200, 16, 50) == 160000
    assert pulses_per_revolution(200, 32, 50) == 320000  # the vendor's _j1pul
    assert pulses_per_revolution(200, 16, 102) == 326400  # the vendor's _j2pul


def test_a_fractional_result_is_returned_as_it_is() -> None:
    assert pulses_per_revolution(200, 1, 50.5) == 10100
    assert pulses_per_revolution(3, 1, 50.5) == 151.5


@pytest.mark.parametrize("bad", [0, -1, math.inf, -math.inf, math.nan])
@pytest.mark.parametrize("where", [0, 1, 2])
def test_a_value_not_above_zero_or_not_finite_is_refused(bad: float, where: int) -> None:
    args = [200.0, 16.0, 50.0]
    args[where] = bad
    with pytest.raises(ValueError):
        pulses_per_revolution(*args)


def test_joint_speeds_of_the_vendor_file() -> None:
    params = vendor_parameters()
    assert params.ve == 10000.0
    speeds = joint_speeds(params.ve, params.pulses_per_rev)
    assert len(speeds) == 6
    assert speeds[0] == pytest.approx(11.25)  # 10000 pulses/s × 360° / 320000 pulses
    assert speeds[1] == pytest.approx(10000 * 360 / 326400)
    assert speeds[0] == pytest.approx(params.pulses_to_degrees(1, params.ve))


def test_a_bad_pulses_count_names_its_joint() -> None:
    with pytest.raises(ValueError, match="J2"):
        joint_speeds(100.0, [1000, 0, 1000])


def test_joint_speed_zero_ve_and_empty() -> None:
    assert joint_speeds(0.0, [1000, 2000]) == (0.0, 0.0)
    assert joint_speeds(5.0, []) == ()


@pytest.mark.parametrize(
    ("ve", "pulses"), [(-1.0, [1000]), (math.nan, [1000]), (100.0, [1000, 0]), (1.0, [-5])]
)
def test_joint_speeds_refuses_what_has_no_speed(ve: float, pulses: list[int]) -> None:
    with pytest.raises(ValueError):
        joint_speeds(ve, pulses)
