"""Replies matched to the requests that asked for them: the message log and the queries still on the line.

A query (`0x05`, `P=NAME`) is answered by the first reply of its kind that no earlier query of that kind
is still waiting for: the controller answers in the order it was asked. So the session counts, per
kind, the queries sent and not yet answered (the poller's, the console's and the jobs' alike), and a job
takes the (count + 1)-th reply of its kind after its mark. A job that gave up leaves its count standing,
so that its late reply is taken by nobody rather than by the next query of the same name. Value queries
(`P=`) that will not be answered are not waited for: those sent while the controller ignores lines (idle,
file, reset) are not counted, and the counts are forgotten on entering those modes and by an emergency stop
(which drops what is queued).
"""

from __future__ import annotations

import re
import threading
import time
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from app.device import conventions
from app.device.messages import ControlByte, Message, ModeReport, ValueReply


@dataclass(frozen=True, slots=True)
class QueryKind:
    """What a query asks for: the mode (`0x05`, `name` None) or the value of `P=NAME` (upper case)."""

    name: str | None


MODE_QUERY = QueryKind(None)


def value_query(name: str) -> QueryKind:
    return QueryKind(name.upper())


def answered_kind(message: Message) -> QueryKind | None:
    """The kind of query `message` answers; None where it answers none."""
    if isinstance(message, ModeReport):
        return MODE_QUERY
    if isinstance(message, ValueReply):
        return value_query(message.name)
    return None


_QUERY_LINE = re.compile(rb"(?:^|\n)[ \t]*P[ \t]*=[ \t]*(\w+)[ \t]*(?://[^\r\n]*)?\r?(?=\n)", re.IGNORECASE)
_QUERY_BYTE = bytes([ControlByte.QUERY])


def queries_in(data: bytes) -> list[QueryKind]:
    """The queries in bytes about to be sent, in their order on the wire (0x05 never occurs in text)."""
    kinds = [MODE_QUERY] * data.count(_QUERY_BYTE)
    kinds += [value_query(m.group(1).decode("ascii", "replace")) for m in _QUERY_LINE.finditer(data)]
    return kinds


class OutstandingQueries:
    """Queries sent and not yet answered, per kind, oldest first. Not thread-safe: its owner's lock."""

    def __init__(self, forget_after_s: float, clock: Callable[[], float] = time.monotonic) -> None:
        self._forget_after = forget_after_s
        self._clock = clock
        self._sent: dict[QueryKind, deque[float]] = {}  # kind -> when each unanswered one was sent

    def sent(self, kind: QueryKind) -> int:
        """One more query of `kind` on the line; returns how many were waiting ahead of it."""
        times = self._pruned(kind)
        ahead = len(times)
        self._sent.setdefault(kind, times).append(self._clock())
        return ahead

    def answered(self, kind: QueryKind) -> None:
        """A reply of `kind` came: it answers the oldest query of that kind still waiting."""
        times = self._pruned(kind)
        if times:
            times.popleft()
        if not times:
            self._sent.pop(kind, None)

    def count(self, kind: QueryKind) -> int:
        return len(self._pruned(kind))

    def forget(self, kind: QueryKind | None = None) -> None:
        """No reply of `kind` (None: of any kind) will come for what was sent so far."""
        if kind is None:
            self._sent.clear()
        else:
            self._sent.pop(kind, None)

    def forget_values(self) -> None:
        """No reply will come to the `P=` queries sent so far (0x05 counts are kept)."""
        for kind in [k for k in self._sent if k != MODE_QUERY]:
            del self._sent[kind]

    def _pruned(self, kind: QueryKind) -> deque[float]:
        # A reply lost on the line (or a query the controller never answers, as in idle mode) would
        # otherwise make every later query of its kind wait for one reply too many, for good: after
        # QUERY_FORGET_S, far longer than any reply is late, it stops being waited for.
        times = self._sent.get(kind)
        if times is None:
            return deque()
        oldest_kept = self._clock() - self._forget_after
        while times and times[0] < oldest_kept:
            times.popleft()
        if not times:
            del self._sent[kind]
        return times


@dataclass(frozen=True, slots=True)
class Asked:
    """Where a request stands: the log's mark when it was sent and, per kind of query in it, how many
    queries of that kind were still unanswered ahead of it (their replies come first)."""

    mark: int
    ahead: Mapping[QueryKind, int]
    ticket: int | None  # what the send returned

    @property
    def kind(self) -> QueryKind | None:
        """The one kind of query the request makes; None for none, or more than one."""
        return next(iter(self.ahead)) if len(self.ahead) == 1 else None


class MessageLog:
    """Recent messages with sequence numbers, and the queries not yet answered, so that a job can wait for
    the reply to its own request (also when it arrives before the job looks)."""

    def __init__(self, keep: int = 512, forget_after_s: float = conventions.QUERY_FORGET_S) -> None:
        self._items: deque[tuple[int, Message]] = deque(maxlen=keep)
        self._seq = 0
        self._cond = threading.Condition()
        self._outstanding = OutstandingQueries(forget_after_s)
        self._values_answered = True  # whether `P=` queries are answered in the mode the session knows

    def mark(self) -> int:
        with self._cond:
            return self._seq

    def add(self, message: Message) -> None:
        with self._cond:
            kind = answered_kind(message)
            if kind is not None:
                self._outstanding.answered(kind)
            self._seq += 1
            self._items.append((self._seq, message))
            self._cond.notify_all()

    def ask(self, data: bytes, send: Callable[[bytes], int | None]) -> Asked:
        """Count the queries in `data` and `send` it, at one instant as far as replies are concerned: a
        reply is either before the mark and counted off, or after it. `send` only queues (it runs under
        the log's lock), so that queries are counted in the order they go on the wire."""
        with self._cond:
            ahead: dict[QueryKind, int] = {}
            for kind in queries_in(data):
                if kind == MODE_QUERY or self._values_answered:
                    waiting = self._outstanding.sent(kind)
                else:  # ignored by the controller: its reply would never come, and never count off
                    waiting = self._outstanding.count(kind)
                ahead.setdefault(kind, waiting)
            return Asked(self._seq, ahead, send(data))

    def unanswered(self, kind: QueryKind) -> int:
        with self._cond:
            return self._outstanding.count(kind)

    def forget(self, kind: QueryKind | None = None) -> None:
        """The queries of `kind` (None: all) sent so far will not be answered (file mode, a new link)."""
        with self._cond:
            self._outstanding.forget(kind)

    def forget_values(self) -> None:
        """The `P=` queries sent so far will not be answered (an emergency stop dropped them)."""
        with self._cond:
            self._outstanding.forget_values()

    def values_answered(self, answered: bool) -> None:
        """Whether the controller answers `P=` in the mode the session now knows (debug, run, homing, not
        known) or ignores it (idle, file, reset): then the counts so far are forgotten, and queries sent
        meanwhile are not counted."""
        with self._cond:
            self._values_answered = answered
            if not answered:
                self._outstanding.forget_values()

    def since(self, mark: int) -> list[tuple[int, Message]]:
        """Messages after `mark`, with their sequence numbers, oldest first."""
        with self._cond:
            return [(seq, m) for seq, m in self._items if seq > mark]

    def wait_for(
        self,
        accept: Callable[[Message], bool],
        since: int,
        timeout: float,
        cancelled: Callable[[], bool],
        skip: int = 0,
    ) -> Message | None:
        """The first message after `since` that `accept`s, once `skip` such messages have passed; None on
        timeout or cancel."""
        deadline = time.monotonic() + timeout
        seen, passed = since, 0
        with self._cond:
            while True:
                for seq, message in self._items:
                    if seq <= seen:
                        continue
                    seen = seq
                    if accept(message):
                        if passed == skip:
                            return message
                        passed += 1
                remaining = deadline - time.monotonic()
                if remaining <= 0 or cancelled():
                    return None
                self._cond.wait(min(remaining, 0.05))

    def wake(self) -> None:
        with self._cond:
            self._cond.notify_all()
