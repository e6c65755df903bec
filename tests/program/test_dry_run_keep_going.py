"""The dry run past an unreachable target, as the path preview runs it: a move recorded as not reached."""

from __future__ import annotations

import pytest

from app.program.dry_run import MoveKind, StopReason, dry_run
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters

pytestmark = pytest.mark.kinematics

PARAMS = vendor_parameters()
KIN = make_kinematics(PARAMS)
TEXT = "G20 X=300 Y=100 Z=400 A=0 B=180 C=0 D=0\nG21 X=3000 Y=0 Z=400 A=0 B=180 C=0 D=0\nG00 J1=10\n"


def test_without_keep_going_the_run_ends_at_the_unreachable_line() -> None:
    result = dry_run(parse_program(TEXT), PARAMS, kinematics=KIN)
    assert result.stop is StopReason.FAULT and result.fault is not None and result.fault.line == 2
    assert [m.line for m in result.moves] == [1]


def test_keep_going_records_the_move_not_reached_and_runs_on_from_where_the_arm_stayed() -> None:
    result = dry_run(parse_program(TEXT), PARAMS, kinematics=KIN, keep_going=True)
    assert result.stop is StopReason.END
    first, missed, last = result.moves
    assert (missed.line, missed.kind, missed.reachable, missed.seconds) == (2, MoveKind.LINE, False, 0.0)
    assert missed.joints == first.joints and missed.pose is not None and missed.pose.x == pytest.approx(3000)
    assert first.reachable and last.reachable and last.joints[0] == pytest.approx(10)
    assert last.joints[1:] == pytest.approx(first.joints[1:])
    assert any(note.line == 2 and "out of reach" in note.text for note in result.notes)


def test_an_arc_out_of_reach_keeps_its_points_and_is_not_reached() -> None:
    text = (
        "G21 X=200 Y=0 Z=200 A=-180 B=150 C=0 D=0\n"
        "G22 X=1300 Y=1100 Z=200 A=-180 B=150 C=90 D=0\n"
        "G23 X=2400 Y=0 Z=200 A=-180 B=150 C=300 D=0\n"
        "G06 DEGREE=300\n"
    )
    result = dry_run(parse_program(text), PARAMS, kinematics=KIN, keep_going=True)
    arc = result.moves[-1]
    assert (arc.line, arc.kind, arc.reachable) == (4, MoveKind.ARC, False) and len(arc.path) > 100
    assert arc.joints == result.moves[0].joints
