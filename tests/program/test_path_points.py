"""The path preview's plan (no Qt): a loop planned up to where it comes round to a state it was in, a loop
that never does cut at PREVIEW_MOVES, a loop that ends planned to its end, and the start where the arm is."""

from __future__ import annotations

import time

import numpy as np
import pytest

from app.program.dry_run import StopReason
from app.program.parser import parse_program
from app.program.path_points import PREVIEW_MOVES, PreviewCut, plan_path
from app.robot.kinematics import make_kinematics
from app.robot.params.document import vendor_parameters

PARAMS = vendor_parameters()
KIN = make_kinematics(PARAMS)
LOOP = "G08 A:\nG00 J1=30 J2=10\nG00 J1=-30\nG08 AJMP A\n"


def _plan(text: str, start=None):
    return plan_path(parse_program(text), PARAMS, KIN, start)


def _xyz(joints) -> np.ndarray:
    pose = KIN.fk(joints)
    return np.array([pose.x, pose.y, pose.z])


def test_a_loop_is_planned_once_round_and_back_to_its_first_move() -> None:
    started = time.perf_counter()
    plan = _plan(LOOP)
    seconds = time.perf_counter() - started
    # Line 2 from the power-on pose, line 3, and line 2 again from line 3's target: all the loop ever draws.
    assert [s.line for s in plan.segments] == [2, 3, 2]
    assert plan.cut is PreviewCut.REPEATS and plan.run.stop is StopReason.REPEATS
    assert np.allclose(plan.segments[2].points[0], plan.segments[1].points[-1])
    assert np.allclose(plan.segments[2].points[-1], plan.segments[0].points[-1])
    assert seconds < 1.0  # it planned 10,000 moves (seconds) before; generous for a loaded machine


def test_a_loop_whose_state_keeps_changing_is_cut_at_the_move_limit() -> None:
    plan = _plan("G08 A:\nG08 ADD V1=V1+#1\nG00 J1=10\nG00 J1=20\nG08 AJMP A\n")
    assert len(plan.run.moves) == PREVIEW_MOVES
    assert plan.cut is PreviewCut.LIMIT and plan.run.stop is StopReason.MOVE_LIMIT
    # The same moves round after round: each drawn once (from the power-on pose, back and forth).
    assert [s.line for s in plan.segments] == [3, 4, 3]


def test_a_loop_that_never_comes_back_is_drawn_move_by_move_up_to_the_limit() -> None:
    plan = _plan("G08 A:\nG00 J1'1\nG08 AJMP A\n")
    assert len(plan.segments) == len(plan.run.moves) == PREVIEW_MOVES
    assert plan.cut is PreviewCut.LIMIT


def test_a_counted_loop_is_planned_to_the_end_of_the_program() -> None:
    # The same two moves three times over, then line 7: the registers tell the rounds apart.
    text = "G08 MOV V0=#0\nG08 A:\nG00 J1=10\nG00 J1=20\nG08 ADD V0=V0+#1\nG08 IF V0<#3 AJMP A\nG00 J1=90\n"
    plan = _plan(text)
    assert [m.line for m in plan.run.moves] == [3, 4, 3, 4, 3, 4, 7]
    assert [s.line for s in plan.segments] == [3, 4, 3, 7]  # each way drawn once
    assert plan.cut is None and plan.run.stop is StopReason.END


def test_a_subroutine_called_from_two_places_is_not_taken_for_a_repeat() -> None:
    # The same state inside SUB, but it returns to two different lines: only the call stack tells them apart.
    text = (
        "G08 ACALL SUB\nG00 J2=10\nG08 ACALL SUB\nG00 J2=20\nG08 EXIT\n"
        "G08 SUB:\nG00 J1=10\nG00 J1=0\nG08 END\n"
    )
    plan = _plan(text)
    assert [s.line for s in plan.segments] == [7, 8, 2, 7, 8, 4]
    assert plan.cut is None and plan.run.stop is StopReason.EXIT


def test_a_loop_without_moves_ends_at_the_step_limit() -> None:
    plan = _plan("G00 J1=10\nG08 A:\nG08 ADD V1=V1+#1\nG08 AJMP A\n")
    assert [s.line for s in plan.segments] == [1]
    assert plan.cut is PreviewCut.LIMIT and plan.run.stop is StopReason.STEP_LIMIT


def test_the_plan_starts_where_it_is_told_the_arm_stands() -> None:
    start = (10.0, 5.0, -80.0, 0.0, -90.0, 0.0)
    plan = _plan("G00 J2'5\nG00 J1=0\n", start)
    first, second = plan.segments
    assert np.allclose(first.points[0], _xyz(start))  # not the power-on pose
    assert plan.targets[1] == pytest.approx((10.0, 10.0, -80.0, 0.0, -90.0, 0.0))  # J2 5° on from there
    assert plan.targets[2] == pytest.approx((0.0, 10.0, -80.0, 0.0, -90.0, 0.0))
    assert np.allclose(second.points[0], first.points[-1])


def test_a_loop_that_reads_the_clock_is_not_taken_for_a_repeat() -> None:
    # Each round puts the time in V176–V179, which the next round may test: no two rounds are the same state.
    plan = _plan("G08 A:\nG06 SCAN=RTC\nG00 J1=10\nG00 J1=20\nG08 AJMP A\n")
    assert plan.cut is PreviewCut.LIMIT and len(plan.run.moves) == PREVIEW_MOVES
    assert [s.line for s in plan.segments] == [3, 4, 3]


def test_a_loop_after_a_clock_read_repeats_like_any_other() -> None:
    plan = _plan("G06 SCAN=RTC\nG08 A:\nG00 J1=10\nG00 J1=20\nG08 AJMP A\n")
    assert plan.cut is PreviewCut.REPEATS and [s.line for s in plan.segments] == [3, 4, 3]
