"""Checking a program as it is typed: after a pause in typing, the lines edited are checked again.

A new text (or a large edit) is read and checked whole on a worker; a small edit is then checked on the
GUI thread by the same incremental check, which reads only the changed lines again (a few ms on 10,000
lines). On the worker a check would hold the interpreter for as long as it runs, and the GUI thread, which
needs it for every key, would wait as well (a pure-Python loop in a thread does not let go of it)."""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

from PySide6.QtCore import QObject, QTimer, Signal, Slot
from PySide6.QtGui import QTextDocument

from app.findings import Finding
from app.program.incremental import IncrementalCheck
from app.program.parsed import Program
from app.robot.kinematics import make_kinematics
from app.robot.kinematics.base import Kinematics
from app.robot.params.model import RobotParameters
from app.widgets.background import BackgroundCall, Outcome

DEBOUNCE_MS = 300  # after the last keystroke: a re-check per keystroke would only be thrown away
# Edits of up to this many characters since the last check are checked on the GUI thread (reading a
# line costs tens of µs): a paste of a hundred lines and more goes to the worker.
GUI_THREAD_CHARS = 4000
_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class CheckResult:
    """The findings of one version of the text (`edition` counts the document's edits), and the seconds
    the check took. `program`, the parse, is built from the check's lines when first asked for."""

    edition: int
    findings: tuple[Finding, ...]
    seconds: float
    make_program: Callable[[], Program] = field(repr=False, compare=False)

    @cached_property
    def program(self) -> Program:
        return self.make_program()


class _Checker:
    """Makes the incremental check of the parameters and encoding in use, with the kinematics of the
    parameters made once per parameters; `run` runs on whichever thread holds the check."""

    def __init__(self) -> None:
        self._params: RobotParameters | None = None
        self._kinematics: Kinematics | None = None

    def run(
        self,
        text: str,
        edition: int,
        params: RobotParameters | None,
        encoding: str,
        incremental: IncrementalCheck | None,
    ) -> tuple[CheckResult, IncrementalCheck]:
        started = time.perf_counter()
        if incremental is None:
            if params is not self._params:
                self._params = params
                self._kinematics = make_kinematics(params) if params is not None else None
            incremental = IncrementalCheck(params, self._kinematics, encoding)
        findings = incremental.update(text)
        result = CheckResult(edition, findings, time.perf_counter() - started, incremental.program())
        return result, incremental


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
        # The incremental check of the text as last checked; None while the worker has it.
        self._incremental: IncrementalCheck | None = None
        self._edited_chars = 0  # since the last check started
        self._result: CheckResult | None = None
        self._again = False
        self._held = False  # checks wait for `release` (and then the latest edit is checked)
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
        """A check waits for the pause after typing (or for `release`), or runs."""
        return self._timer.isActive() or self._call.busy or (self._held and not self.current)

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

    def hold(self) -> None:
        """Checks wait until `release`: a first check of a long text holds the interpreter on the worker
        for a few hundred ms, which would slow the highlighter's progressive pass (GUI thread) as much."""
        self._held = True

    @Slot()
    def release(self) -> None:
        if self._held:
            self._held = False
            if not self.current and not self._timer.isActive():
                self.check_now()

    @Slot(int, int, int)
    def _on_change(self, _position: int, removed: int, added: int) -> None:
        if removed or added:  # a change of layout alone (the highlighter's) is no edit
            self._edition += 1
            self._edited_chars += removed + added
            self._timer.start()

    @Slot()
    def check_now(self) -> None:
        """Check at once (or as soon as the running check ends), without waiting for the pause."""
        self._timer.stop()
        if self._held:
            return  # `release` checks
        if self._call.busy:
            self._again = True
            return
        text = self._document.toPlainText()
        edition, params, encoding = self._edition, self._params, self._encoding
        incremental = self._incremental
        if incremental is not None and not incremental.made_for(params, encoding):
            incremental = None  # its findings are of other parameters: a new one reads the text whole
        small = self._edited_chars <= GUI_THREAD_CHARS
        self._edited_chars = 0
        self._incremental = None
        if incremental is not None and small:
            try:
                result, self._incremental = self._checker.run(text, edition, params, encoding, incremental)
            except Exception:
                _log.exception("the live check failed")
                return
            self._deliver(result)
            return
        self._call.start(lambda: self._checker.run(text, edition, params, encoding, incremental))

    def _deliver(self, result: CheckResult) -> None:
        if result.edition == self._edition:
            self._result = result
            self.checked.emit(result)

    @Slot(object)
    def _on_finished(self, outcome: Outcome) -> None:
        if outcome.error is not None:
            _log.error("the live check failed", exc_info=outcome.error)
        else:
            result, incremental = outcome.value
            if incremental.made_for(self._params, self._encoding):  # else for parameters no longer in use
                self._incremental = incremental
            self._deliver(result)
        if self._again or (not self.current and not self._timer.isActive() and outcome.error is None):
            self._again = False
            self.check_now()
