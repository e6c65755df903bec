"""The path preview: the program in the editor dry-run into TCP segments where the robot model's forward
kinematics puts them, the ghost at the line under the cursor, a click on a target going to its line, and
lines the dry run cannot place marked in the path and listed in the Problems panel."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QTextCursor

from app.editor.path_preview import PathPreview
from app.editor.problems_panel import ProblemsPanel
from app.editor.program_editor import ProgramEditor
from app.program.dry_run import MoveKind
from app.program.path_points import PREVIEW_MOVES
from app.robot.params.document import vendor_parameters
from app.ui.robot_model import RobotModel
from app.widgets.arm_path import PathGeometry

DATA = Path(__file__).parents[1] / "program" / "data"
OUT_OF_REACH = (
    "G20 X=300 Y=100 Z=400 A=0 B=180 C=0 D=0\n"
    "G21 X=3000 Y=0 Z=400 A=0 B=180 C=0 D=0\n"  # 3 m away
    "G00 J2'200\n"  # after a Cartesian move: the checker cannot tell J2, the dry run can
    "G00 J1=10 J2=0\n"
)


class RecordingView(QObject):
    """Stands in for the arm view where only what the preview hands it matters."""

    point_clicked = Signal(int)

    def __init__(self) -> None:
        super().__init__()
        self.path = PathGeometry()
        self.note = ""
        self.ghost: tuple[float, ...] | None = None

    def set_path(self, path: PathGeometry, note: str) -> None:
        self.path, self.note = path, note

    def set_ghost(self, degrees: Sequence[float] | None) -> None:
        self.ghost = None if degrees is None else tuple(degrees)


@pytest.fixture
def robot(qtbot) -> RobotModel:
    return RobotModel(vendor_parameters())


@pytest.fixture
def editor(qtbot) -> ProgramEditor:
    widget = ProgramEditor(debounce_ms=20)
    qtbot.addWidget(widget)
    return widget


def _preview(qtbot, editor: ProgramEditor, robot: RobotModel, text: str) -> tuple[PathPreview, RecordingView]:
    view = RecordingView()
    preview = PathPreview(view, robot.parameters, editor, debounce_ms=20)
    editor.set_parameters(robot.parameters)
    editor.set_text(text)
    preview.set_editor(editor)
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    return preview, view


def _xyz(robot: RobotModel, joints: Sequence[float]) -> np.ndarray:
    pose = robot.kinematics.fk(joints)
    return np.array([pose.x, pose.y, pose.z])


def test_the_vendors_arc_has_its_points_where_the_robot_model_puts_them(qtbot, editor, robot) -> None:
    preview, view = _preview(qtbot, editor, robot, (DATA / "vendor_arc.txt").read_text(encoding="utf-8"))
    line, arc = preview.plan.segments
    assert view.path.lines == (1, 4)  # the view is handed the geometry, made on the worker
    moves = preview.plan.run.moves
    assert (line.kind, line.line, arc.kind, arc.line) == (MoveKind.LINE, 1, MoveKind.ARC, 4)
    start = _xyz(robot, vendor_parameters().power_on_angles)
    assert np.allclose(line.points, [start, _xyz(robot, moves[0].joints)], atol=1e-6)
    assert np.allclose(line.points[-1], (200, 0, 200), atol=1e-3)
    # The circle through (200,0,200) (300,100,200) (400,0,200): centre (300,0,200), radius 100; 300° of it
    # at UNIT=1 mm is 523.6 mm, so 524 steps and 525 points.
    assert len(arc.points) == math.ceil(100 * math.radians(300)) + 1 == 525
    assert np.allclose(np.linalg.norm(arc.points - (300, 0, 200), axis=1), 100, atol=1e-6)
    assert np.allclose(arc.points[:, 2], 200, atol=1e-6)
    assert np.allclose(arc.points[0], line.points[-1], atol=1e-3)
    assert np.allclose(arc.points[-1], _xyz(robot, moves[1].joints), atol=1e-3)  # the joints reach the end
    assert line.reachable and arc.reachable and editor.findings == ()


def test_clicking_a_target_point_puts_the_cursor_on_its_line(qtbot, editor, robot) -> None:
    _, view = _preview(qtbot, editor, robot, (DATA / "vendor_arc.txt").read_text(encoding="utf-8"))
    view.point_clicked.emit(4)
    cursor = editor.view.textCursor()
    assert (cursor.blockNumber() + 1, cursor.positionInBlock()) == (4, 0)
    view.point_clicked.emit(1)
    assert editor.view.textCursor().blockNumber() == 0


def test_the_ghost_stands_at_the_target_of_the_line_under_the_cursor(qtbot, editor, robot) -> None:
    text = "G00 J1=30 J2=10\nG07 VP=50\nG01 J1=-20\n"
    _, view = _preview(qtbot, editor, robot, text)
    editor.view.go_to(1, 3)
    assert view.ghost == pytest.approx((30, 10, -90, 0, -90, 0))
    editor.view.go_to(2, 1)  # a setting: nothing to show
    assert view.ghost is None
    editor.view.go_to(3, 1)
    assert view.ghost == pytest.approx((-20, 10, -90, 0, -90, 0))


def test_an_unreachable_target_is_marked_and_listed_in_the_problems_panel(qtbot, editor, robot) -> None:
    problems = ProblemsPanel()
    qtbot.addWidget(problems)
    problems.set_editor(editor)
    preview, _ = _preview(qtbot, editor, robot, OUT_OF_REACH)
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=10_000)
    placed = [(s.line, s.kind, s.reachable) for s in preview.plan.segments]
    assert placed == [
        (1, MoveKind.POINT_TO_POINT, True),
        (2, MoveKind.LINE, False),
        (3, MoveKind.JOINT, False),  # J2 ends outside its soft limits
        (4, MoveKind.JOINT, True),
    ]
    missed = preview.plan.segments[1]
    assert np.allclose(missed.points[0], preview.plan.segments[0].points[-1])  # the arm stays where it was
    assert missed.points[-1][0] == pytest.approx(3000)
    assert {("P017", 2), ("P010", 3)} <= _listed(problems)
    assert [(f.code, f.line) for f in editor.findings].count(("P017", 2)) == 1  # the checker's, or ours: once
    p010 = next(f for f in editor.findings if f.code == "P010")
    assert "J2" in p010.message.en and "dry run" in p010.message.en


def test_an_edit_is_planned_again_after_the_pause(qtbot, editor, robot) -> None:
    preview, _ = _preview(qtbot, editor, robot, "G00 J1=30\n")
    assert [s.line for s in preview.plan.segments] == [1]
    cursor = editor.view.textCursor()
    cursor.movePosition(QTextCursor.MoveOperation.End)
    cursor.insertText("G00 J1=0\n")
    assert not preview.current
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    assert [s.line for s in preview.plan.segments] == [1, 2]
    assert np.allclose(preview.plan.segments[1].points[-1], _xyz(robot, vendor_parameters().power_on_angles))


def test_in_the_window_the_arm_view_draws_the_targets_and_a_click_selects_the_line(qtbot, window) -> None:
    window.docks["arm_dock"].raise_()  # the preview plans while the view can be seen
    editor = window.documents.current_editor()
    editor.set_text((DATA / "vendor_arc.txt").read_text(encoding="utf-8"))
    preview = window.monitor.preview
    qtbot.waitUntil(
        lambda: preview.current and not preview.pending and bool(preview.plan.segments), timeout=10_000
    )
    targets, lines = window.monitor.arm_view.path_targets
    assert lines == (1, 4)
    kinematics = window.context.robot.kinematics
    expected = [_xyz_of(kinematics.fk(move.joints)) for move in preview.plan.run.moves]
    assert np.allclose(targets, expected, atol=1e-3)
    window.monitor.arm_view.point_clicked.emit(4)
    assert editor.view.textCursor().blockNumber() + 1 == 4
    editor.set_text(OUT_OF_REACH)
    qtbot.waitUntil(lambda: {("P017", 2), ("P010", 3)} <= _listed(window.problems), timeout=10_000)


def _listed(problems: ProblemsPanel) -> set[tuple[str, int]]:
    model = problems.model
    return {(model.finding(row).code, model.finding(row).line) for row in range(model.rowCount())}


def _xyz_of(pose) -> np.ndarray:
    return np.array([pose.x, pose.y, pose.z])


def test_a_point_taught_without_a_program_tab_stands_as_the_ghost(qtbot, robot) -> None:
    view = RecordingView()
    preview = PathPreview(view, robot.parameters, debounce_ms=20)
    preview.show_taught((10.0, -20.0, -60.0, 0.0, -90.0, 0.0))
    assert view.ghost == (10.0, -20.0, -60.0, 0.0, -90.0, 0.0)


def test_a_looping_program_is_previewed_once_round_and_the_view_says_so(qtbot, editor, robot) -> None:
    loop = "G08 A:\nG00 J1=30 J2=10\nG00 J1=-30\nG08 AJMP A\n"
    preview, view = _preview(qtbot, editor, robot, loop)
    assert [s.line for s in preview.plan.segments] == [2, 3, 2]  # 10,000 moves (seconds of work) before
    assert view.path.lines == (2, 3, 2)
    assert view.note == "Path preview: 3 moves, then the program repeats itself"
    editor.set_text("G08 A:\nG00 J1'1\nG08 AJMP A\n")  # never the same state twice: cut at the limit
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    assert len(view.path.lines) == PREVIEW_MOVES
    assert view.note == f"Path preview: the first {PREVIEW_MOVES} moves"
    editor.set_text("G00 J1=30\n")
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    assert view.note == ""


def test_an_edit_while_the_view_is_hidden_withdraws_the_dry_runs_findings_till_it_is_shown(
    qtbot, editor, robot
) -> None:
    preview, view = _preview(qtbot, editor, robot, OUT_OF_REACH)
    assert ("P010", 3) in _codes(editor)
    preview.set_active(False)  # the Arm dock hidden: no dry run
    editor.view.go_to(1, 1)
    editor.view.textCursor().insertText("G07 VP=50\n")  # every line one down
    qtbot.waitUntil(lambda: editor.live_check.current, timeout=10_000)
    assert not any(code == "P010" for code, _ in _codes(editor))  # not left at line 3, which moved
    preview.set_active(True)
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    assert ("P010", 4) in _codes(editor)
    assert view.path.lines == (2, 3, 4, 5)


def test_the_preview_starts_where_it_is_told_the_arm_stands_read_at_each_plan(qtbot, editor, robot) -> None:
    here: list[tuple[float, ...] | None] = [None]
    view = RecordingView()
    preview = PathPreview(view, robot.parameters, editor, debounce_ms=20, start_joints=lambda: here[0])
    editor.set_parameters(robot.parameters)
    editor.set_text("G00 J1'10\n")
    preview.set_editor(editor)
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    power_on = vendor_parameters().power_on_angles
    assert preview.plan.targets[1][0] == pytest.approx(power_on[0] + 10)  # nothing known: the power-on pose
    here[0] = (20.0, 5.0, -80.0, 0.0, -90.0, 0.0)
    assert preview.current  # a new position alone plans nothing
    editor.view.textCursor().insertText(" ")
    qtbot.waitUntil(lambda: preview.current and not preview.pending, timeout=10_000)
    assert preview.plan.targets[1] == pytest.approx((30.0, 5.0, -80.0, 0.0, -90.0, 0.0))
    assert np.allclose(preview.plan.segments[0].points[0], _xyz(robot, here[0]))


def _codes(editor: ProgramEditor) -> set[tuple[str, int]]:
    return {(f.code, f.line) for f in editor.findings}
