"""Failures caught inside worker threads: logged with their traceback, reported once, repeats counted.

A thread that runs callbacks (the link's reader and writer, the job runner, the poller, the simulator's
ticker) must outlive a bug in one of them: it catches the exception, hands it to a `FaultWatch`, and goes on.
The same failure repeating every few milliseconds must not flood the log or the user, so each kind (where
it happened, the exception's type and the line that raised it) is logged in full the first time and
reported once; later ones are counted and summed up every `every` failures or after `quiet_s` seconds.
"""

from __future__ import annotations

import logging
import threading
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass

REPEATS_LOGGED_EVERY = 1000
QUIET_S = 60.0


@dataclass(frozen=True, slots=True)
class Fault:
    """The first failure of its kind: where it happened ("link reader: on_receive") and what was raised."""

    where: str
    error: str  # "ValueError: text"


@dataclass(slots=True)
class _Seen:
    count: int  # failures of this kind so far
    logged_count: int  # `count` when it was last logged
    logged_at: float


def describe(exc: BaseException) -> str:
    text = str(exc)
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _kind(where: str, exc: BaseException) -> tuple[str, str, str, int]:
    frames = traceback.extract_tb(exc.__traceback__)
    last = frames[-1] if frames else None
    return where, type(exc).__qualname__, last.filename if last else "", (last.lineno or 0) if last else 0


class FaultWatch:
    """`caught(where, exc)` from any thread, in or after an `except`; `report` gets the first of each kind.

    `report` may itself fail (it usually emits to the same listener that just raised): that is caught and
    counted like any other failure, never raised into the thread that called `caught`."""

    def __init__(
        self,
        logger: logging.Logger,
        report: Callable[[Fault], None] | None = None,
        *,
        every: int = REPEATS_LOGGED_EVERY,
        quiet_s: float = QUIET_S,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self._logger = logger
        self._report = report
        self._every = every
        self._quiet_s = quiet_s
        self._clock = clock
        self._lock = threading.Lock()
        self._seen: dict[tuple[str, str, str, int], _Seen] = {}

    def count(self, where: str | None = None) -> int:
        """Failures caught so far (at `where`, or anywhere)."""
        with self._lock:
            return sum(s.count for k, s in self._seen.items() if where is None or k[0] == where)

    def caught(self, where: str, exc: BaseException) -> None:
        self._caught(where, exc, tell=True)

    def _caught(self, where: str, exc: BaseException, tell: bool) -> None:
        key = _kind(where, exc)
        now = self._clock()
        with self._lock:
            seen = self._seen.get(key)
            if seen is None:
                self._seen[key] = _Seen(1, 1, now)
                first, repeats, total = True, 0, 1
            else:
                seen.count += 1
                due = seen.count - seen.logged_count >= self._every or now - seen.logged_at >= self._quiet_s
                if not due:
                    return
                first, repeats, total = False, seen.count - seen.logged_count, seen.count
                seen.logged_count, seen.logged_at = seen.count, now
        if first:
            self._logger.error("%s failed, and goes on: %s", where, describe(exc), exc_info=exc)
            if tell:
                self._tell(Fault(where, describe(exc)))
        else:
            self._logger.error(
                "%s failed %d more times (%d in all), and goes on; the latest: %s",
                where,
                repeats,
                total,
                describe(exc),
                exc_info=exc,
            )

    def _tell(self, fault: Fault) -> None:
        if self._report is None:
            return
        try:
            self._report(fault)
        except Exception as exc:  # the reporter is often the listener that raised: never into the thread
            self._caught(f"reporting a failure of {fault.where}", exc, tell=False)
