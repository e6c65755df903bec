"""The numbers behind the pulse plot, without Qt: the window pulled, gaps held, a time range, peak decimation,
the cursor's reading, the CSV."""

from __future__ import annotations

import csv
import io
import math
from datetime import datetime
from pathlib import Path
from typing import Protocol

import numpy as np

from app.device.position_polling import STILL_S

JOINT_COUNT = 6
MIN_GAP_S = STILL_S  # the session stops polling after that long at rest: a longer gap is the arm standing
GAP_FACTOR = 3.0  # ... and so is any gap three times the usual interval between samples
# Where two samples give no usual interval: the session's default poll period (positions/poll_hz 10).
DEFAULT_STEP_S = 0.1
# A pull reaches this far before the window's start: a sample appended between its two reads of the history
# would otherwise leave a hole at the window's start.
CARRY_S = 1.0


class PulseSource(Protocol):
    """What the plot pulls from (app.device.position_history.PositionHistory)."""

    def window(self, seconds: float) -> tuple[np.ndarray, np.ndarray]:
        """The samples of the last `seconds`: times (N,) in seconds, pulses (N, 6), oldest first."""
        ...


class WindowSamples:
    """The samples of a plot's time window and the newest one before it (the value at the window's start), as
    pulled from a PulseSource. The one before is looked for in the whole history at the first pull (or when
    the start moves back); later pulls reach back to the start or to the newest sample of the pull before,
    whichever is earlier, and otherwise carry the one before over, so that a pull copies about the window."""

    def __init__(self) -> None:
        self._start: float | None = None  # the window's start at the last pull; None: the whole history next
        self._times = np.empty(0)
        self._pulses = np.empty((0, JOINT_COUNT))
        self._newest = -math.inf  # the newest sample's time at the last pull

    def forget(self) -> None:
        """The next pull looks in the whole history (a new history)."""
        self._start = None

    def pull(self, source: PulseSource, start: float) -> tuple[np.ndarray, np.ndarray]:
        """The samples at `start` or later and the newest one before it (where there is one), oldest first."""
        newest, _ = source.window(0.0)  # the newest sample (window() counts back from it)
        if not len(newest):
            times, pulses = np.empty(0), np.empty((0, JOINT_COUNT))
        else:
            whole = self._start is None or start < self._start
            # Back to the last pull's newest too: what came since may have left the window already.
            reach = min(start, self._newest)
            seconds = math.inf if whole else max(float(newest[-1]) - reach, 0.0) + CARRY_S
            times, pulses = source.window(seconds)
            times, pulses = np.asarray(times, dtype=np.float64), np.asarray(pulses, dtype=np.float64)
            cut = int(np.searchsorted(times, start, side="left"))
            if cut > 0:
                times, pulses = times[cut - 1 :], pulses[cut - 1 :]
            elif not whole:  # none pulled before the start: the newest one the last pull held before it
                held = int(np.searchsorted(self._times, start, side="left"))
                if held > 0:
                    times = np.concatenate((self._times[held - 1 : held], times))
                    pulses = np.concatenate((self._pulses[held - 1 : held], pulses))
        self._start, self._times, self._pulses = start, times, pulses
        self._newest = float(times[-1]) if len(times) else -math.inf
        return times, pulses


def usual_interval(times: np.ndarray) -> float:
    """The median interval between samples; 0 with fewer than two."""
    if len(times) < 2:
        return 0.0
    return float(np.median(np.diff(times)))


def hold_gaps(times: np.ndarray, pulses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The samples with a held copy of the previous row one usual interval before each sample that ends
    a gap: no polls came because the arm stood still, so its position stayed put until the motion began,
    rather than drifting along a straight line across the gap (of two samples: held until the default poll
    period before the second)."""
    if len(times) < 2:
        return times, pulses
    dt = np.diff(times)
    if not (dt > MIN_GAP_S).any():  # no gap can be shorter: the median is not needed
        return times, pulses
    step = float(np.median(dt)) if len(dt) > 1 else min(DEFAULT_STEP_S, float(dt[0]) / 2)
    ends = np.nonzero(dt > max(MIN_GAP_S, GAP_FACTOR * step))[0] + 1  # the indices of the samples after
    if len(ends) == 0:
        return times, pulses
    held_times = times[ends] - step
    out_times = np.insert(times, ends, held_times)
    out_pulses = np.insert(pulses, ends, pulses[ends - 1], axis=0)
    return out_times, out_pulses


def hold_to(times: np.ndarray, values: np.ndarray, until: float) -> tuple[np.ndarray, np.ndarray]:
    """The samples and, where `until` is later than the newest, its values again at `until`: the arm stands
    where it was last read as long as nothing says it may have moved."""
    if not len(times) or not (math.isfinite(until) and until > times[-1]):
        return times, values
    return np.append(times, until), np.concatenate((values, values[-1:]))


def in_range(times: np.ndarray, values: np.ndarray, low: float, high: float) -> tuple[np.ndarray, np.ndarray]:
    """The samples with `low <= time <= high` (times sorted)."""
    start = int(np.searchsorted(times, low, side="left"))
    stop = int(np.searchsorted(times, high, side="right"))
    return times[start:stop], values[start:stop]


def around_range(
    times: np.ndarray, values: np.ndarray, low: float, high: float
) -> tuple[np.ndarray, np.ndarray]:
    """The samples in `low … high` and one more on each side, so that lines run on to the edges."""
    start = max(int(np.searchsorted(times, low, side="left")) - 1, 0)
    stop = min(int(np.searchsorted(times, high, side="right")) + 1, len(times))
    return times[start:stop], values[start:stop]


def column_spans(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each column's lowest and highest number (NaN where a column has none), without a warning. Reduced
    along rows of a transposed copy: numpy's reduce down the columns of an (N, 6) array took seven times
    as long."""
    rows = np.ascontiguousarray(values.T, dtype=np.float64)
    return np.fmin.reduce(rows, axis=1), np.fmax.reduce(rows, axis=1)


def peak_decimate(times: np.ndarray, values: np.ndarray, bins: int) -> tuple[np.ndarray, np.ndarray]:
    """At most `2 · bins` points and a partial run: runs of consecutive samples, each as its lowest and
    highest value per column (all a 1 px line can show of a pixel's column), at the run's middle time. The
    samples past the last whole run are kept as they are, so the newest stay exact. Fewer than `2 · bins`:
    unchanged."""
    n = len(times)
    if bins < 1 or n <= 2 * bins:
        return times, values
    run = -(-n // bins)  # at most `bins` whole runs
    whole = (n // run) * run
    blocks = values[:whole].reshape(whole // run, run, values.shape[1])
    # A loop over the run's few positions, whole arrays each: five times faster than min(axis=1) here.
    # fmin and fmax pass NaN (a joint not reported yet) over where a run has a number.
    low = blocks[:, 0].astype(np.float64)
    high = low.copy()
    for k in range(1, run):
        np.fmin(low, blocks[:, k], out=low)
        np.fmax(high, blocks[:, k], out=high)
    peaks = np.empty((2 * len(low), values.shape[1]), dtype=np.result_type(values, np.float64))
    peaks[0::2], peaks[1::2] = low, high
    middles = np.repeat(times[run // 2 : whole : run], 2)
    return np.concatenate((middles, times[whole:])), np.concatenate((peaks, values[whole:]))


def nearest(times: np.ndarray, x: float) -> int | None:
    """The index of the sample nearest to `x` (times sorted); None without samples."""
    if len(times) == 0:
        return None
    i = int(np.searchsorted(times, x))
    if i <= 0:
        return 0
    if i >= len(times):
        return len(times) - 1
    return i - 1 if x - times[i - 1] <= times[i] - x else i


def reading_at(times: np.ndarray, t: float, reach: float) -> int | None:
    """The sample a cursor at `t` reads: the nearest, where it is within `reach` (a few pixels' time) or `t`
    lies between two polls of a motion (at most `MIN_GAP_S` apart); else None (the arm stood, or nothing
    was read there)."""
    i = nearest(times, t)
    if i is None or abs(float(times[i]) - t) <= reach:
        return i
    after = int(np.searchsorted(times, t))
    polled = 0 < after < len(times) and times[after] - times[after - 1] <= MIN_GAP_S
    return i if polled else None


def reading_text(value: float) -> str:
    """A value as the cursor quotes it: whole, else to a tenth; a dash for a joint not reported."""
    if not math.isfinite(float(value)):
        return "—"
    number = round(float(value), 1)
    return str(int(number)) if number.is_integer() else f"{number:.1f}"


def span_text(low: float, high: float) -> str:
    """A time range (seconds since the epoch) in local time with its date, which the time axis leaves out."""
    start, end = (datetime.fromtimestamp(t).astimezone() for t in (low, high))
    end_format = "%H:%M:%S" if start.date() == end.date() else "%Y-%m-%d %H:%M:%S"
    return f"{start:%Y-%m-%d %H:%M:%S} – {end.strftime(end_format)}"


def wall_time_text(wall: float, with_date: bool = False) -> str:
    """A wall-clock time (seconds since the epoch) in local time, to the millisecond."""
    moment = datetime.fromtimestamp(wall).astimezone()
    text = moment.isoformat(timespec="milliseconds") if with_date else moment.strftime("%H:%M:%S.%f")[:-3]
    return text


def csv_text(times: np.ndarray, pulses: np.ndarray, wall_offset: float) -> str:
    """`time,J1,…,J6`: the local time of each sample (ISO 8601, ms) and its pulses (empty where a joint
    was not reported yet)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["time", *(f"J{j}" for j in range(1, pulses.shape[1] + 1))])
    for t, row in zip(times, pulses, strict=True):
        writer.writerow([wall_time_text(float(t) + wall_offset, with_date=True), *(_number(v) for v in row)])
    return out.getvalue()


def write_csv(path: Path, times: np.ndarray, pulses: np.ndarray, wall_offset: float) -> Path:
    """Writes the samples to `path` (UTF-8, LF) in one step; returns the path."""
    text = csv_text(times, pulses, wall_offset)
    partial = path.with_name(path.name + ".partial")
    partial.write_text(text, encoding="utf-8", newline="")
    partial.replace(path)
    return path


def _number(value: float) -> str:
    number = float(value)
    if not math.isfinite(number):
        return ""
    return str(int(number)) if number.is_integer() else f"{number:g}"
