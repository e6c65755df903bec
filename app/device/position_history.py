"""The last hour of joint positions as a numpy ring buffer: appended by the reader thread, pulled by views."""

from __future__ import annotations

import threading
from collections.abc import Sequence

import numpy as np

from app.robot.params.model import JOINTS

HISTORY_SECONDS = 3600.0
MAX_RATE_HZ = 50.0  # more samples per second than any poll rate the settings allow


class PositionHistory:
    """(time, J1…J6 pulses) samples, oldest overwritten once `capacity` is reached. `append` is O(1) under a
    lock; every read returns copies in time order, so a view may keep them while samples go on arriving."""

    def __init__(self, seconds: float = HISTORY_SECONDS, rate_hz: float = MAX_RATE_HZ) -> None:
        if seconds <= 0 or rate_hz <= 0:
            raise ValueError("a history needs a positive duration and rate")
        self.capacity = int(np.ceil(seconds * rate_hz))
        self._lock = threading.Lock()
        self._times = np.zeros(self.capacity, dtype=np.float64)
        self._pulses = np.zeros((self.capacity, JOINTS), dtype=np.float64)
        self._next = 0  # where the next sample goes
        self._count = 0

    def __len__(self) -> int:
        with self._lock:
            return self._count

    def append(self, time: float, pulses: Sequence[float | None]) -> None:
        """One sample; a joint not reported yet is NaN."""
        row = [np.nan if p is None else float(p) for p in pulses]
        if len(row) != JOINTS:
            raise ValueError(f"a sample has {JOINTS} joints, not {len(row)}")
        with self._lock:
            i = self._next
            self._times[i] = time
            self._pulses[i] = row
            self._next = (i + 1) % self.capacity
            self._count = min(self._count + 1, self.capacity)

    def latest(self) -> tuple[float, np.ndarray] | None:
        """The newest sample (time, pulses), or None when empty."""
        with self._lock:
            if self._count == 0:
                return None
            i = (self._next - 1) % self.capacity
            return float(self._times[i]), self._pulses[i].copy()

    def all(self) -> tuple[np.ndarray, np.ndarray]:
        """Every sample kept: times (n,) and pulses (n, 6), oldest first."""
        with self._lock:
            return self._ordered(self._count)

    def window(self, seconds: float) -> tuple[np.ndarray, np.ndarray]:
        """The samples of the last `seconds` before the newest one, oldest first."""
        with self._lock:
            if self._count == 0:
                return self._ordered(0)
            since = self._times[(self._next - 1) % self.capacity] - seconds
            return self._ordered(self._count_since(since))

    def _count_since(self, since: float) -> int:
        """How many of the samples kept are at `since` or later (caller holds the lock): a binary search in
        each of the ring's two runs, which are each in time order, without copying them."""
        start = (self._next - self._count) % self.capacity
        if start + self._count <= self.capacity:
            runs = [self._times[start : start + self._count]]
        else:
            runs = [self._times[start:], self._times[: self._next]]
        return sum(len(run) - int(np.searchsorted(run, since, side="left")) for run in runs)

    def _ordered(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Copies of the newest `n` samples in time order (caller holds the lock)."""
        start = (self._next - n) % self.capacity
        if start + n <= self.capacity:
            return self._times[start : start + n].copy(), self._pulses[start : start + n].copy()
        first = self.capacity - start
        times = np.concatenate((self._times[start:], self._times[: n - first]))
        pulses = np.concatenate((self._pulses[start:], self._pulses[: n - first]))
        return times, pulses


def joint_speeds(times: np.ndarray, pulses: np.ndarray) -> np.ndarray:
    """Pulses/s per joint at each sample (np.gradient: central differences inside, one-sided at the ends).
    A sample with the time of the one before it (a repeated reading) takes that one's speed."""
    if len(times) < 2:
        return np.zeros((len(times), JOINTS))
    distinct = np.concatenate(([True], np.diff(times) > 0))
    kept = np.flatnonzero(distinct)
    if len(kept) < 2:
        return np.zeros((len(times), JOINTS))
    speeds = np.gradient(pulses[kept], times[kept], axis=0)
    return speeds[np.cumsum(distinct) - 1]
