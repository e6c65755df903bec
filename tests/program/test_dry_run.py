"""The dry run for the path preview: targets, times at the speed settings in force, bounded loops."""

from __future__ import annotations

import math

import pytest

from app.program.dry_run import MoveKind, StopReason, dry_run
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters

pytestmark = pytest.mark.kinematics  # on the backend in use: scripts/test.sh runs it on NumPy too

PARAMS = vendor_parameters()
KIN = make_kinematics(PARAMS)


def trapezoid_s(distance: float, v: float, a: float) -> float:
    """Rest to rest with equal acceleration and deceleration (independent of the code under test)."""
    if distance >= v * v / a:
        return distance / v + v / a
    return 2.0 * math.sqrt(distance / a)


def preview(text: str, **kwargs: object):
    return dry_run(parse_program(text), PARAMS, kinematics=KIN, **kwargs)  # type: ignore[arg-type]


def test_joint_moves_take_the_trapezoid_of_the_longest_travel_at_the_current_speed() -> None:
    result = preview("G00 J1=90 J2=10\nG07 VP=50\nG01 J1=0\nG00 J2'-10 J3=-89.99\n")
    ve, ac = PARAMS.vpp * PARAMS.vp / 100.0, PARAMS.ac
    first, second, third = result.moves
    j1 = 90 * PARAMS.pulses_per_rev[0] / 360.0
    assert first.seconds == pytest.approx(trapezoid_s(j1, ve, ac))
    assert second.seconds == pytest.approx(trapezoid_s(j1, PARAMS.vpp * 0.5, ac))
    j3 = 0.01 * PARAMS.pulses_per_rev[2] / 360.0
    j2 = 10 * PARAMS.pulses_per_rev[1] / 360.0
    assert third.seconds == pytest.approx(trapezoid_s(max(j2, j3), PARAMS.vpp * 0.5, ac))
    assert third.joints == pytest.approx((0, 0, -89.99, 0, -90, 0))
    assert second.start_s == pytest.approx(first.seconds) and result.stop is StopReason.END
    assert result.total_s == pytest.approx(sum(m.seconds for m in result.moves))


def test_cartesian_targets_come_with_joints_and_waits_add_time() -> None:
    result = preview(
        "G20 X=300 Y=100 Z=400 A=0 B=180 C=0 D=0\nG06 T=1500\nG21 X=300 Y=0 Z=400 A=0 B=180 C=0 D=0\n"
    )
    ptp, line = result.moves
    assert (ptp.kind, line.kind) == (MoveKind.POINT_TO_POINT, MoveKind.LINE)
    pose = KIN.fk(ptp.joints)
    assert (pose.x, pose.y, pose.z) == pytest.approx((300, 100, 400), abs=1e-3)
    assert line.start_s == pytest.approx(ptp.seconds + 1.5)
    # the line: 100 mm at VP % of 100 mm/s at most
    assert line.seconds >= 100.0 / (100.0 * PARAMS.vp / 100.0) - 1e-9


def test_the_vendors_arc_is_sampled_and_timed() -> None:
    text = (
        "G21 X=200 Y=0 Z=200 A=-180 B=150 C=0 D=0\nG22 X=300 Y=100 Z=200 A=-180 B=150 C=90 D=0\n"
        "G23 X=400 Y=0 Z=200 A=-180 B=150 C=300 D=0\nG06 DEGREE=ARC\n"
    )
    result = preview(text)
    arc = result.moves[-1]
    assert arc.kind is MoveKind.ARC and arc.line == 4
    assert (arc.pose.x, arc.pose.y, arc.pose.z) == pytest.approx((400, 0, 200), abs=1e-6)
    assert len(arc.path) > 100
    assert arc.seconds >= math.pi * 100 / (100.0 * PARAMS.vp / 100.0) - 1e-9


def test_loops_are_bounded_by_the_step_limit() -> None:
    result = preview("G08 L:\nG08 ADD V1=V1+#1\nG08 AJMP L\n", step_limit=1000)
    assert result.stop is StopReason.STEP_LIMIT and result.steps == 1000
    assert result.registers[1] == pytest.approx(1000 / 3, abs=1)


def test_exit_faults_and_notes() -> None:
    result = preview("G06 I=P3.0\nG06 REPOS=J2\nG08 STO\nG08 EXIT\nG00 J1=5\n")
    assert result.stop is StopReason.EXIT and result.moves == ()
    assert [n.line for n in result.notes] == [1, 2, 3]
    far = preview("G00 J1=5\nG20 X=3000 Y=0 Z=400 A=0 B=180 C=0 D=0\nG00 J1=9\n")
    assert far.stop is StopReason.FAULT and far.fault is not None and far.fault.line == 2
    assert far.fault.quote.startswith("G20 X=3000") and len(far.moves) == 1


def test_targets_beyond_the_soft_limits_are_marked() -> None:
    result = preview("G00 J3=40\nG00 J3=0\n")
    assert [m.within_limits for m in result.moves] == [False, True]
