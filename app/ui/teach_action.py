"""Teach: `0` to the controller, its teach line back, and the program line (joint or Cartesian form) out."""

from __future__ import annotations

from PySide6.QtCore import QObject, Signal, Slot
from PySide6.QtGui import QAction, QKeySequence, QTextCursor
from PySide6.QtWidgets import QPlainTextEdit

from app.device.conventions import format_teach_cartesian, format_teach_joint
from app.device.events import JobFinished, StateChanged
from app.device.jobs import Job
from app.device.messages import Mode, TeachForm, TeachPosition
from app.device.position_trust import NOT_HOMED_REFUSAL, PositionTrust
from app.robot.kinematics.base import Pose
from app.ui import settings as keys
from app.ui.context import StudioContext
from app.ui.language import message_language


class TeachAction(QObject):
    """`action` (Ctrl+T) sends `0` and takes the teach line; `line_taught` carries the program line in the
    chosen form, `failed` says why none came. Available while connected in debug mode."""

    line_taught = Signal(str)
    point_taught = Signal(object)  # the taught point's joint angles (a tuple of six), after line_taught
    failed = Signal(str)

    def __init__(self, context: StudioContext, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._context = context
        self._connected = context.session.state.is_open
        self._mode: Mode | None = context.session.mode
        self._jobs: dict[int, Job] = {}
        self._form = TeachForm.CARTESIAN if context.settings.get(keys.TEACH_CARTESIAN) else TeachForm.JOINT
        self.action = QAction(self.tr("Teach point"), self)
        self.action.setObjectName("teach_action")
        self.action.setShortcut(QKeySequence("Ctrl+T"))
        self.action.setToolTip(
            self.tr("Sends 0 (stop, report the position) and inserts the position as a program line (Ctrl+T)")
        )
        self.action.triggered.connect(self.teach)
        context.bridge.state_changed.connect(self._on_state)
        context.bridge.mode_changed.connect(self._on_mode)
        context.bridge.job_finished.connect(self._on_job_finished)
        self._update_available()

    @property
    def form(self) -> TeachForm:
        return self._form

    @property
    def available(self) -> bool:
        """Connected and in debug mode: where teaching (and the position panel's read) is offered."""
        return self._connected and self._mode is Mode.DEBUG

    def set_form(self, form: TeachForm) -> None:
        self._form = form
        self._context.settings.set(keys.TEACH_CARTESIAN, form is TeachForm.CARTESIAN)

    @Slot()
    def teach(self) -> None:
        if not self.available:
            return
        if self._context.session.position_trust is PositionTrust.NOT_HOMED:
            # The counters restarted at the power-on angles: a taught point would be somewhere else.
            self.failed.emit(NOT_HOMED_REFUSAL.pick(message_language()))
            return
        job = self._context.session.teach()
        self._jobs[job.id] = job

    def program_line(self, position: TeachPosition) -> str | None:
        """The teach output in the chosen form; our kinematics convert where the controller's GCM gave the
        other form. None where the conversion has no solution."""
        kinematics = self._context.robot.kinematics
        if position.form is TeachForm.JOINT:
            if self._form is TeachForm.JOINT:
                return format_teach_joint(position.values)
            pose = kinematics.fk(position.values)
            return format_teach_cartesian(pose.x, pose.y, pose.z, pose.a, pose.b, pose.c, 0.0)
        if self._form is TeachForm.CARTESIAN:
            x, y, z, a, b, c, *rest = position.values
            return format_teach_cartesian(x, y, z, a, b, c, rest[0] if rest else 0.0)
        joints = self.joints(position)
        return format_teach_joint(joints) if joints is not None else None

    def joints(self, position: TeachPosition) -> tuple[float, ...] | None:
        """The taught point's joint angles: as taught, or by our inverse kinematics from a Cartesian teach
        output, seeded with the known position (None: no solution)."""
        if position.form is TeachForm.JOINT:
            return tuple(position.values)
        x, y, z, a, b, c, *rest = position.values
        params = self._context.robot.parameters
        known = self._context.session.positions.degrees(params)
        seed = (
            [float(v) for v in known if v is not None]
            if all(v is not None for v in known)
            else list(params.power_on_angles)
        )
        result = self._context.robot.kinematics.ik(Pose(x, y, z, a, b, c, rest[0] if rest else 0.0), seed)
        return tuple(result.joints) if result.joints is not None else None

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        job = self._jobs.pop(event.job_id, None)
        if job is None:
            return
        if not event.ok:
            error = event.error.pick(message_language())
            self.failed.emit(self.tr("Teach failed: {error}").format(error=error))
            return
        position = job.future.result(0)
        line = self.program_line(position) if isinstance(position, TeachPosition) else None
        if line is None:
            self.failed.emit(
                self.tr("Teach failed: the controller's position {text} has no joint solution in our model")
                .format(text=getattr(position, "text", ""))
            )  # fmt: skip
            return
        self.line_taught.emit(line)
        joints = self.joints(position)
        if joints is not None:
            self.point_taught.emit(joints)

    def _update_available(self) -> None:
        self.action.setEnabled(self.available)

    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self._connected = event.state.is_open
        if not self._connected:
            self._mode = None
        self._update_available()

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        self._mode = mode
        self._update_available()


def insert_taught_line(editor: QPlainTextEdit, line: str) -> None:
    """Put `line` into the program as a line of its own at the cursor: on an empty line, before the cursor's
    line where the cursor stands at its start, after it otherwise; the cursor ends where the next one goes."""
    cursor = editor.textCursor()
    cursor.clearSelection()
    if cursor.atBlockStart() and cursor.block().text():
        cursor.insertText(line + "\n")
    elif cursor.block().text():
        cursor.movePosition(QTextCursor.MoveOperation.EndOfBlock)
        cursor.insertText("\n" + line)
    else:
        cursor.insertText(line)
        if not cursor.atEnd():
            cursor.movePosition(QTextCursor.MoveOperation.NextBlock)
        else:
            cursor.insertText("\n")
    editor.setTextCursor(cursor)
