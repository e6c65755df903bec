"""Trapezoidal profiles: they cover the distance, respect the speed and the ramps, and end at rest."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from app.device.simulator.motion import integrate_velocity
from app.device.simulator.profile import Profile

positive = st.floats(min_value=1.0, max_value=1e6, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(distance=st.floats(min_value=0.0, max_value=1e6), vmax=positive, accel=positive, decel=positive)
def test_a_trapezoid_covers_its_distance_within_its_limits(
    distance: float, vmax: float, accel: float, decel: float
) -> None:
    profile = Profile.trapezoid(distance, vmax, accel, decel)
    total = profile.total_time
    assert profile.sample(total) == (pytest.approx(distance), 0.0)
    previous_u, previous_v = 0.0, 0.0
    for i in range(1, 101):
        t = total * i / 100
        u, v = profile.sample(t)
        assert -1e-9 <= v <= vmax * (1 + 1e-9)
        assert u >= previous_u - 1e-6 * max(distance, 1.0)
        dt = total / 100
        assert abs(v - previous_v) <= max(accel, decel) * dt * (1 + 1e-6) + 1e-9
        previous_u, previous_v = u, v


def test_short_moves_run_a_triangle() -> None:
    profile = Profile.trapezoid(100.0, 10_000.0, 100_000.0, 100_000.0)
    peak = max(profile.sample(profile.total_time * i / 1000)[1] for i in range(1001))
    assert peak == pytest.approx(math.sqrt(100.0 * 100_000.0), rel=1e-3)
    assert profile.total_time == pytest.approx(2 * math.sqrt(100.0 / 100_000.0))


def test_braking_stops_after_v_squared_over_two_d() -> None:
    profile = Profile.braking(5.0, 1000.0, 4000.0)
    assert profile.total_time == pytest.approx(0.25)
    assert profile.end == pytest.approx(5.0 + 1000.0**2 / (2 * 4000.0))


@settings(max_examples=60, deadline=None)
@given(
    v=st.floats(min_value=-1e4, max_value=1e4),
    target=st.floats(min_value=-1e4, max_value=1e4),
    steps=st.integers(min_value=1, max_value=50),
)
def test_integrating_in_steps_equals_integrating_at_once(v: float, target: float, steps: int) -> None:
    whole = integrate_velocity(0.0, v, target, 5e4, 2e4, 0.5)
    p, speed = 0.0, v
    for _ in range(steps):
        p, speed = integrate_velocity(p, speed, target, 5e4, 2e4, 0.5 / steps)
    assert p == pytest.approx(whole[0], abs=1e-6)
    assert speed == pytest.approx(whole[1], abs=1e-6)
