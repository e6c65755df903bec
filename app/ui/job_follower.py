"""One session job followed from the GUI thread: its progress with bytes/s and time left, and its end."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from PySide6.QtCore import QObject, Signal, Slot

from app.device.events import JobFinished, JobProgress
from app.device.jobs import Job
from app.ui.session_bridge import SessionBridge


@dataclass(frozen=True, slots=True)
class TransferProgress:
    """Progress of one phase of a job (a phase starts again where the total changes: sending, then the
    read-back); rate and time left are None until a little of the phase has passed."""

    done: int
    total: int
    bytes_per_s: float | None
    seconds_left: float | None

    @property
    def fraction(self) -> float:
        return self.done / self.total if self.total else 0.0


_RATE_AFTER_S = 0.2  # a rate over less time than this says more about scheduling than about the line


class JobFollower(QObject):
    """`progressed` and `finished` fire for the job given to `follow` only (other jobs' events pass by)."""

    progressed = Signal(object)  # TransferProgress
    finished = Signal(object)  # JobFinished

    def __init__(
        self,
        bridge: SessionBridge,
        parent: QObject | None = None,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        super().__init__(parent)
        self._clock = clock
        self.job: Job | None = None  # the job followed now; None once it has ended
        self.last_job: Job | None = None  # the job followed last, running or ended (its result, its error)
        self._phase_total = -1
        self._phase_start = (0.0, 0)  # time and bytes done when the phase began
        bridge.job_progress.connect(self._on_progress)
        bridge.job_finished.connect(self._on_finished)

    @property
    def running(self) -> bool:
        return self.job is not None

    def follow(self, job: Job) -> None:
        self.job = self.last_job = job
        self._phase_total = -1

    def cancel(self) -> None:
        if self.job is not None:
            self.job.cancel()

    @Slot(object)
    def _on_progress(self, event: JobProgress) -> None:
        if self.job is None or event.job_id != self.job.id:
            return
        now = self._clock()
        if event.total != self._phase_total:
            self._phase_total = event.total
            self._phase_start = (now, event.done)
        started, done_then = self._phase_start
        elapsed = now - started
        rate = left = None
        if elapsed >= _RATE_AFTER_S and event.done > done_then:
            rate = (event.done - done_then) / elapsed
            left = max(0, event.total - event.done) / rate
        self.progressed.emit(TransferProgress(event.done, event.total, rate, left))

    @Slot(object)
    def _on_finished(self, event: JobFinished) -> None:
        if self.job is None or event.job_id != self.job.id:
            return
        self.job = None
        self.finished.emit(event)
