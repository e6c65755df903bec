"""The status bar's word on jobs: a failed job, an internal error, the emergency stop sent."""

from __future__ import annotations

import time

from PySide6.QtCore import QObject, Slot
from PySide6.QtWidgets import QStatusBar

from app.device.events import InternalError, JobFinished, JobKind
from app.ui.language import message_language
from app.ui.session_bridge import SessionBridge

_ESTOP_SHOWN_S = 30.0


class JobMessages(QObject):
    """Shows on `status_bar` each failure of a job on `bridge`, until a job of its kind succeeds or it times
    out; an emergency stop's text (`show_emergency_stop`) stays in front of the failures it caused."""

    def __init__(self, bridge: SessionBridge, status_bar: QStatusBar, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._bar = status_bar
        self._estop_text = ""
        self._estop_until = 0.0  # time.monotonic() when the emergency stop's text may go
        self._failure_shown: tuple[JobKind, str] | None = None  # the job failure the status bar shows
        bridge.job_finished.connect(self._on_job_finished)
        bridge.internal_error.connect(self._show_internal_error)

    @Slot(str)
    def show_emergency_stop(self, text: str) -> None:
        self._estop_text = text
        self._estop_until = time.monotonic() + _ESTOP_SHOWN_S
        self._bar.showMessage(text, int(_ESTOP_SHOWN_S * 1000))

    @Slot(object)
    def _on_job_finished(self, event: JobFinished) -> None:
        if not event.ok:
            text = self.tr("{job} failed: {error}")
            error = event.error.pick(message_language())
            message = text.format(job=self._job_name(event.kind), error=error)
            # An emergency stop cancels the jobs under way: their failures must not hide what it sent.
            if self._estop_text and self._bar.currentMessage().startswith(self._estop_text):
                message = f"{self._estop_text} {message}"
            # Shown for a while, then gone: a stale failure must not look like the present state.
            self._bar.showMessage(message, 15_000)
            self._failure_shown = (event.kind, message)
        elif self._failure_shown == (event.kind, self._bar.currentMessage()):
            # A failure still shown is over once a job of its kind succeeds: it must not stand beside a
            # panel's "confirmed" as if it were the present state. What an emergency stop sent stays its time.
            left = self._estop_until - time.monotonic()
            if self._estop_text and self._failure_shown[1].startswith(self._estop_text) and left > 0:
                self._bar.showMessage(self._estop_text, int(left * 1000))
            else:
                self._bar.clearMessage()
            self._failure_shown = None

    @Slot(object)
    def _show_internal_error(self, event: InternalError) -> None:
        # Once per kind of failure (faults.py): the window goes on, but the technician should tell support.
        text = self.tr("Internal error in {where}: {error}. The application goes on; the details are logged.")
        self._bar.showMessage(text.format(where=event.where, error=event.text), 30_000)

    def _job_name(self, kind: JobKind) -> str:
        return {
            JobKind.CONNECT: self.tr("Connecting"),
            JobKind.RECONNECT: self.tr("Reconnecting"),
            JobKind.MODE_CHANGE: self.tr("The mode change"),
            JobKind.UPLOAD: self.tr("The upload"),
            JobKind.READ_BACK: self.tr("The read-back"),
            JobKind.QUERY: self.tr("The query"),
            JobKind.TEACH: self.tr("Teaching"),
            JobKind.READ_PARAMETERS: self.tr("Reading the controller's parameter file"),
            JobKind.FIRMWARE: self.tr("Asking the firmware version"),
            JobKind.BACKUP: self.tr("The backup"),
            JobKind.RESTORE: self.tr("The restore"),
        }[kind]
