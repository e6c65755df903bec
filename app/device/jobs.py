"""Long operations (mode changes, uploads, read-backs) run one at a time on a worker thread."""

from __future__ import annotations

import itertools
import logging
import threading
from collections import deque
from collections.abc import Callable
from concurrent.futures import Future
from dataclasses import dataclass, field
from typing import Any

from app.device.events import JobFinished, JobKind, JobProgress, SessionEvent
from app.device.faults import FaultWatch
from app.findings import Text

_log = logging.getLogger(__name__)


class _Explained(Exception):
    """An exception whose message a technician reads, in English and Chinese; str() is the English."""

    def __init__(self, message: Text | str) -> None:
        self.text = message if isinstance(message, Text) else Text(message, message)
        super().__init__(self.text.en)


class JobCancelled(_Explained):
    """Raised inside a job when its cancel was asked for."""


class JobFailed(_Explained):
    """A job could not do what it was asked; the message says why, for the person who asked."""


@dataclass(eq=False)
class Job:
    """A handle on a queued or running operation: its result future, progress and cancel."""

    id: int
    kind: JobKind
    future: Future = field(default_factory=Future)
    _cancel: threading.Event = field(default_factory=threading.Event)
    _halt: threading.Event = field(default_factory=threading.Event)

    def cancel(self, *, halt: bool = False) -> None:
        """`halt`: cancelled by an emergency stop or a lost port (JobRunner.cancel_all), after which the job
        must send nothing more, not even a mode byte that would restore the mode it found."""
        if halt:
            self._halt.set()
        self._cancel.set()

    @property
    def cancelled(self) -> bool:
        return self._cancel.is_set()

    @property
    def halted(self) -> bool:
        return self._halt.is_set()

    def check_cancelled(self) -> None:
        if self._cancel.is_set():
            raise JobCancelled(Text(f"{self.kind.value} cancelled", "已取消"))

    def pause(self, seconds: float) -> None:
        """Inside the job: wait `seconds` (none where it is 0 or less), JobCancelled as soon as cancelled."""
        if seconds > 0:
            self._cancel.wait(seconds)
        self.check_cancelled()

    def result(self, timeout: float | None = None) -> Any:
        """For worker threads and tests only: wait for the outcome (raises what the job raised)."""
        return self.future.result(timeout)


class JobRunner:
    """One worker thread executing jobs in order; reports progress and the end of each as events. An `emit`
    that raises is logged and reported once (faults.py): neither the job nor the thread ends with it."""

    def __init__(self, emit: Callable[[SessionEvent], None], faults: FaultWatch | None = None) -> None:
        self._emit_to = emit
        self._faults = faults if faults is not None else FaultWatch(_log)
        self._ids = itertools.count(1)
        # One lock over the queue and the running job: a job is always in one of them (or done), so that
        # cancel_all never misses one being handed from the queue to the worker.
        self._lock = threading.Condition()
        self._queue: deque[tuple[Job, Callable[[Job], Any]]] = deque()
        self._stopping = False
        self._current: Job | None = None
        self._thread = threading.Thread(target=self._loop, name="session-jobs", daemon=True)
        self._thread.start()

    def submit(self, kind: JobKind, work: Callable[[Job], Any]) -> Job:
        job = Job(next(self._ids), kind)
        with self._lock:
            stopped = self._stopping
            if not stopped:
                self._queue.append((job, work))
                self._lock.notify_all()
        if stopped:  # the session is closed: the job would wait for ever
            job.cancel()
            self._finish(job, JobCancelled(Text(f"{kind.value} cancelled", "已取消")))
        return job

    @property
    def running_kind(self) -> JobKind | None:
        """The kind of the job running now; None between jobs."""
        with self._lock:
            return None if self._current is None else self._current.kind

    def progress(self, job: Job, done: int, total: int, detail: str = "") -> None:
        self._emit(JobProgress(job.id, job.kind, done, total, detail))

    def cancel_all(self) -> None:
        """Cancel the running job and everything queued (after an emergency stop or a lost port)."""
        with self._lock:
            if self._current is not None:
                self._current.cancel(halt=True)
            queued = [job for job, _ in self._queue]
            self._queue.clear()
            for job in queued:
                job.cancel(halt=True)
        for job in queued:  # outside the lock: the emit runs the session's listener
            self._finish(job, JobCancelled(Text(f"{job.kind.value} cancelled", "已取消")))

    def stop(self, timeout: float = 2.0) -> None:
        with self._lock:
            self._stopping = True  # first: a job submitted from here on is cancelled, never left queued
            self._lock.notify_all()
        self.cancel_all()
        if threading.current_thread() is not self._thread:
            self._thread.join(timeout)

    def _emit(self, event: SessionEvent) -> None:
        try:
            self._emit_to(event)
        except Exception as exc:
            self._faults.caught("job runner: emit", exc)

    def _next(self) -> tuple[Job, Callable[[Job], Any]] | None:
        """The next job, made the running one in the same step as it leaves the queue."""
        with self._lock:
            while not self._queue and not self._stopping:
                self._lock.wait()
            if self._stopping:
                return None
            item = self._queue.popleft()
            self._current = item[0]
            return item

    def _loop(self) -> None:
        while (item := self._next()) is not None:
            try:
                self._run(*item)
            except Exception as exc:  # a bug here must not leave every later job waiting forever
                self._faults.caught("job runner", exc)

    def _run(self, job: Job, work: Callable[[Job], Any]) -> None:
        try:
            if job.cancelled:
                raise JobCancelled(Text(f"{job.kind.value} cancelled", "已取消"))
            result = work(job)
        except Exception as exc:  # every failure is reported as an event, never lost in a thread
            self._finish(job, exc)
        else:
            job.future.set_result(result)
            self._emit(JobFinished(job.id, job.kind, True))
        finally:
            with self._lock:
                self._current = None

    def _finish(self, job: Job, exc: Exception) -> None:
        if not job.future.done():
            job.future.set_exception(exc)
        text = exc.text if isinstance(exc, _Explained) else Text(str(exc), str(exc))
        self._emit(JobFinished(job.id, job.kind, False, text))
