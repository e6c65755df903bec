"""Checking a program as it is typed: after a pause in typing, a parse and check off the GUI thread."""

from __future__ import annotations

import logging
from dataclasses import dataclass

from PySide6.QtCore import QObject, QTimer, Signal, Slot
from PySide6.QtGui import QTextDocument

from app.findings import Finding
from app.program.checker import check
from app.program.parsed import Program
from app.program.parser import parse_program
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.model import RobotParameters
from app.widgets.background import BackgroundCall, Outcome

DEBOUNCE_MS = 300  # after the last keystroke: a re-check per keystroke would only be thrown away
_log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class CheckResult:
    """The findings of one version of the text (`edition` counts the document's edits)."""

    edition: int
    program: Program
    findings: tuple[Finding, ...]


class _Checker:
    """What runs on the worker: the parse (lending the previous one's lines) and the check, with the
    kinematics of the parameters in use made once per parameters (and only ever used on that thread)."""

    def __init__(self) -> None:
        self._params: RobotParameters | None = None
        self._kinematics: Kinematics | None = None

    def run(
        self, text: str, edition: int, params: RobotParameters | None, previous: Program | None, encoding: str
    ) -> CheckResult:
        if params is not self._params:
            self._params = params
            self._kinematics = make_kinematics(params) if params is not None else None
        program = parse_program(text, previous)
        return CheckResult(edition, program, tuple(check(program, params, self._kinematics, encoding)))


class LiveCheck(QObject):
    """Re-checks `document` `debounce_ms` after its last edit; `checked` carries findings that belong to
    the text as it stands (a result overtaken by an edit is dropped and the check runs again)."""

    checked = Signal(object)  # CheckResult

    def __init__(
        self, document: QTextDocument, parent: QObject | None = None, debounce_ms: int = DEBOUNCE_MS
    ):
        super().__init__(parent)
        self._document = document
        self._edition = 0
        self._params: RobotParameters | None = None
        self._encoding = "gbk"
        self._previous: Program | None = None
        self._result: CheckResult | None = None
        self._again = False
        self._checker = _Checker()
        self._call = BackgroundCall("live-check", self)
        self._call.finished.connect(self._on_finished)
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.setInterval(debounce_ms)
        self._timer.timeout.connect(self.check_now)
        document.contentsChange.connect(self._on_change)

    @property
    def result(self) -> CheckResult | None:
        """The latest result, which may be of an earlier version of the text (see `current`)."""
        return self._result

    @property
    def current(self) -> bool:
        """Whether the latest result is of the text as it stands."""
        return self._result is not None and self._result.edition == self._edition

    @property
    def running(self) -> bool:
        """A check runs on the worker."""
        return self._call.busy

    @property
    def pending(self) -> bool:
        """A check waits for the pause after typing, or runs."""
        return self._timer.isActive() or self._call.busy

    def set_parameters(self, params: RobotParameters | None) -> None:
        """The parameters in use for the limit (P010) and reach (P017) checks; the text is checked again."""
        self._params = params
        self._edition += 1  # findings of the other parameters no longer hold
        self.check_now()

    def set_encoding(self, encoding: str) -> None:
        """The encoding an upload would use, for the header's length (P023)."""
        self._encoding = encoding
        self._edition += 1
        self.check_now()

    @Slot(int, int, int)
    def _on_change(self, _position: int, removed: int, added: int) -> None:
        if removed or added:  # a change of layout alone (the highlighter's) is no edit
            self._edition += 1
            self._timer.start()

    @Slot()
    def check_now(self) -> None:
        """Check at once (or as soon as the running check ends), without waiting for the pause."""
        self._timer.stop()
        if self._call.busy:
            self._again = True
            return
        text = self._document.toPlainText()
        edition, params, previous, encoding = self._edition, self._params, self._previous, self._encoding
        self._call.start(lambda: self._checker.run(text, edition, params, previous, encoding))

    @Slot(object)
    def _on_finished(self, outcome: Outcome) -> None:
        if outcome.error is not None:
            _log.error("the live check failed", exc_info=outcome.error)
        else:
            result: CheckResult = outcome.value
            self._previous = result.program
            if result.edition == self._edition:
                self._result = result
                self.checked.emit(result)
        if self._again or (not self.current and not self._timer.isActive() and outcome.error is None):
            self._again = False
            self.check_now()
