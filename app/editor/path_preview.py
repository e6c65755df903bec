"""The path preview of the program being edited: its dry run on a worker after a pause in typing, from where
the arm stands where that is known, drawn in the arm view (the geometry made on the worker too, up to where a
loop repeats itself or PREVIEW_MOVES moves); the ghost at the target of the line under the cursor; a click on
a target point goes to its line; lines the dry run cannot place go to the Problems panel with the checker's
findings."""

from __future__ import annotations

import logging
from collections.abc import Callable, Sequence
from typing import Protocol

from PySide6.QtCore import QObject, QTimer, Signal, SignalInstance, Slot

from app.editor.live_check import DEBOUNCE_MS
from app.editor.program_editor import ProgramEditor
from app.program.parser import parse_program
from app.program.path_points import EMPTY_PLAN, PathPlan, PreviewCut, plan_path
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.model import RobotParameters
from app.widgets.arm_path import PathGeometry, path_geometry
from app.widgets.background import BackgroundCall, Outcome

_log = logging.getLogger(__name__)


class PathView(Protocol):
    """What the preview draws in (the arm view)."""

    @property
    def point_clicked(self) -> SignalInstance: ...  # int: the line of the target point clicked

    def set_path(self, path: PathGeometry, note: str) -> None: ...

    def set_ghost(self, degrees: Sequence[float] | None) -> None: ...


class _Planner:
    """Plans on the worker with kinematics of its own, made once per parameters (a backend keeps state
    per call, so the arm view's on the GUI thread is not shared)."""

    def __init__(self) -> None:
        self._params: RobotParameters | None = None
        self._kinematics: Kinematics | None = None

    def run(
        self, text: str, params: RobotParameters, start: Sequence[float] | None
    ) -> tuple[PathPlan, PathGeometry]:
        if params is not self._params:
            self._params, self._kinematics = params, make_kinematics(params)
        assert self._kinematics is not None
        plan = plan_path(parse_program(text), params, self._kinematics, start)
        return plan, path_geometry(plan.segments)  # here, not on the GUI thread


class PathPreview(QObject):
    """Follows one editor at a time (`set_editor`) with the parameters in use (`set_parameters`); while
    `active` (the view is open), plans its text `debounce_ms` after the last edit, from `start_joints()`
    (read at each plan; None: the power-on angles). `planned` carries each plan of the text as it stands (a
    plan overtaken by an edit is dropped and the text planned again). An edit while not active withdraws
    the preview's findings (they would name lines that have moved) until the text is planned again."""

    planned = Signal(object)  # PathPlan

    def __init__(
        self,
        view: PathView | None,
        params: RobotParameters,
        parent: QObject | None = None,
        debounce_ms: int = DEBOUNCE_MS,
        start_joints: Callable[[], Sequence[float] | None] | None = None,
    ) -> None:
        super().__init__(parent)
        self._view = view
        self._params = params
        self._start_joints = start_joints
        self._editor: ProgramEditor | None = None
        self._edition = 0  # counts edits, editor and parameter changes: a plan of an older one is dropped
        self._plan = EMPTY_PLAN
        self._geometry = PathGeometry()
        self._taught: tuple[tuple[float, ...], int | None] | None = None  # a point just taught, cursor then
        self._plan_edition = -1
        self._active = True
        self._again = False
        self._planner = _Planner()
        self._call = BackgroundCall("path-preview", self)
        self._call.finished.connect(self._on_finished)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(debounce_ms)
        self._timer.timeout.connect(self.plan_now)
        if view is not None:
            view.point_clicked.connect(self.go_to_line)

    @property
    def plan(self) -> PathPlan:
        """The latest plan (of the text as it stands where `current`)."""
        return self._plan

    @property
    def geometry(self) -> PathGeometry:
        """What the view draws of the latest plan."""
        return self._geometry

    @property
    def current(self) -> bool:
        return self._plan_edition == self._edition

    @property
    def pending(self) -> bool:
        """A plan waits for the pause after typing, or runs."""
        return self._timer.isActive() or self._call.busy

    @property
    def editor(self) -> ProgramEditor | None:
        return self._editor

    def set_parameters(self, params: RobotParameters) -> None:
        self._params = params
        self._changed(at_once=True)

    def set_editor(self, editor: ProgramEditor | None) -> None:
        """The editor to preview (None: a tab that is no program; the path is cleared)."""
        if editor is self._editor:
            return
        old = self._editor
        if old is not None:
            old.view.document().contentsChange.disconnect(self._on_change)
            old.view.cursorPositionChanged.disconnect(self.show_ghost)
            old.destroyed.disconnect(self._on_editor_destroyed)
        self._editor = editor
        if editor is not None:
            editor.view.document().contentsChange.connect(self._on_change)
            editor.view.cursorPositionChanged.connect(self.show_ghost)
            editor.destroyed.connect(self._on_editor_destroyed)
        self._show(EMPTY_PLAN)
        self._changed(at_once=True)

    @Slot(bool)
    def set_active(self, active: bool) -> None:
        """Plan only while the view is open (a dry run holds the interpreter while it runs)."""
        self._active = active
        if active and not self.current:
            self.plan_now()

    @Slot(int)
    def go_to_line(self, line: int) -> None:
        """A target point clicked: the editor's cursor to the start of its line."""
        if self._editor is not None:
            self._editor.go_to(line, 1)

    @Slot(object)
    def show_taught(self, joints: Sequence[float]) -> None:
        """A point just taught: the ghost there until the editor's cursor moves (where the cursor's line has
        no planned target of its own)."""
        cursor = self._editor.view.textCursor().position() if self._editor is not None else None
        self._taught = (tuple(float(v) for v in joints), cursor)
        self.show_ghost()

    @Slot()
    def show_ghost(self) -> None:
        """The ghost arm at the target of the line under the editor's cursor, else at a point just taught
        while the cursor stays where the teach left it (none: no ghost)."""
        if self._view is None:
            return
        joints = None
        cursor = self._editor.view.textCursor() if self._editor is not None else None
        if cursor is not None and self.current:
            joints = self._plan.targets.get(cursor.blockNumber() + 1)
        if joints is None and self._taught is not None:
            taught, at = self._taught
            if (cursor.position() if cursor is not None else None) == at:  # no program tab: shown till one is
                joints = taught
            else:
                self._taught = None  # the cursor moved on: the taught point is a line like any other now
        self._view.set_ghost(joints)

    @Slot()
    def plan_now(self) -> None:
        self._timer.stop()
        if not self._active:
            return
        if self._call.busy:
            self._again = True
            return
        editor, edition, params = self._editor, self._edition, self._params
        if editor is None:
            self._deliver(edition, EMPTY_PLAN, PathGeometry())
            return
        text = editor.text()
        # Where the arm stands as the plan starts (a position read later waits for the next edit).
        start = self._start_joints() if self._start_joints is not None else None
        start = tuple(float(v) for v in start) if start is not None else None
        planner = self._planner
        self._call.start(lambda: (edition, *planner.run(text, params, start)))

    def _changed(self, at_once: bool) -> None:
        self._edition += 1
        if not self._active and self._editor is not None and self._plan.findings:
            # Not planned till the view is shown again: findings of the text as it was would stay put.
            self._editor.add_findings(self, ())
            self._plan = EMPTY_PLAN
        if at_once:
            self.plan_now()
        else:
            self._timer.start()

    @Slot(int, int, int)
    def _on_change(self, _position: int, removed: int, added: int) -> None:
        if removed or added:  # a change of layout alone (the highlighter's) is no edit
            self._changed(at_once=False)

    @Slot()
    def _on_editor_destroyed(self) -> None:
        self._editor = None
        self._show(EMPTY_PLAN)
        self._edition += 1

    @Slot(object)
    def _on_finished(self, outcome: Outcome) -> None:
        if outcome.error is not None:
            _log.error("the path preview failed", exc_info=outcome.error)
        else:
            self._deliver(*outcome.value)
        if self._again or (not self.current and not self._timer.isActive() and outcome.error is None):
            self._again = False
            self.plan_now()

    def _deliver(self, edition: int, plan: PathPlan, geometry: PathGeometry) -> None:
        if edition != self._edition:
            return
        self._plan_edition = edition
        self._show(plan, geometry)
        self.planned.emit(plan)

    def _show(self, plan: PathPlan, geometry: PathGeometry | None = None) -> None:
        """On the GUI thread: nothing in here grows with the program (the geometry is made on the worker)."""
        self._plan = plan
        self._geometry = geometry if geometry is not None else PathGeometry()
        if self._editor is not None:
            self._editor.add_findings(self, plan.findings)
        if self._view is not None:
            self._view.set_path(self._geometry, self._note(plan))
        self.show_ghost()

    def _note(self, plan: PathPlan) -> str:
        """What the view says where the preview stops short of the program's end."""
        moves = len(plan.run.moves) if plan.run is not None else len(plan.segments)
        if plan.cut is PreviewCut.REPEATS:
            return self.tr("Path preview: {count} moves, then the program repeats itself").format(count=moves)
        if plan.cut is PreviewCut.LIMIT and moves:
            return self.tr("Path preview: the first {count} moves").format(count=moves)
        return ""
