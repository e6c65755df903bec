"""Host-enforced soft limits: active only while the controller's are off; jogs, moves, stopping ahead."""

from __future__ import annotations

import dataclasses

from app.device.motion_guard import MotionGuard
from app.robot.params.document import vendor_parameters

PARAMS = vendor_parameters()  # _sIRQ=1: soft limits off in the controller; J2 limits −90 … 90


def test_active_while_the_controller_does_not_enforce() -> None:
    assert MotionGuard(PARAMS).active
    assert not MotionGuard(dataclasses.replace(PARAMS, sirq=0)).active
    assert not MotionGuard(PARAMS, v188=0).active  # V188 read from the controller overrides the file
    assert MotionGuard(dataclasses.replace(PARAMS, sirq=0), v188=1).active


def test_jog_refused_at_the_limit_towards_it_only() -> None:
    guard = MotionGuard(PARAMS)
    refusal = guard.check_jog(2, +1, 90.0)
    assert refusal is not None and refusal.joint == 2 and refusal.side == 1 and refusal.limit_deg == 90
    assert "soft limit" in refusal.message.en and "软限位" in refusal.message.zh
    assert guard.check_jog(2, -1, 90.0) is None
    assert guard.check_jog(2, +1, 45.0) is None
    assert guard.check_jog(2, -1, -89.99) is not None


def test_moves_beyond_a_limit_are_refused() -> None:
    guard = MotionGuard(PARAMS)
    assert guard.check_move({1: 10.0, 2: 91.0}) is not None
    assert guard.check_move({3: -181.0}).side == -1
    assert guard.check_move({1: 175.0, 3: -180.0}) is None
    assert MotionGuard(PARAMS, v188=0).check_move({2: 200.0}) is None


def test_must_stop_looks_ahead_by_the_poll_period_and_braking_distance() -> None:
    guard = MotionGuard(PARAMS)
    ve, de = 10_000.0, 100_000.0  # J2: 326400 pulses/rev → 11.03 °/s, braking 0.61°
    speed = 10_000 * 360 / 326400
    braking = speed**2 / (2 * 100_000 * 360 / 326400)
    stop_at = 90.0 - speed * 0.1 - braking
    assert not guard.must_stop(2, +1, stop_at - 0.2, ve, de, lookahead_s=0.1)
    assert guard.must_stop(2, +1, stop_at + 0.01, ve, de, lookahead_s=0.1)
    assert not guard.must_stop(2, -1, stop_at + 0.01, ve, de, lookahead_s=0.1)


def test_typed_joint_moves_are_checked_absolute_and_relative() -> None:
    guard = MotionGuard(PARAMS)
    here = (0.0, 85.0, -90.0, 0.0, -90.0, 0.0)
    assert guard.check_line("G00 J1=10 J2=95", here).joint == 2
    assert guard.check_line("G00 J2'10", here).side == 1  # 85 + 10 beyond 90
    assert guard.check_line("G00 J2'-10", here) is None
    assert guard.check_line("G00 J1=V10", here) is None  # a register: unknown here
    assert guard.check_line("G01 J3=-200 // comment", here).joint == 3
    assert guard.check_line("P=VE", here) is None
    assert guard.check_line("G00 J2'10", (None,) * 6) is None
    assert MotionGuard(PARAMS, v188=0).check_line("G00 J2=200", here) is None
