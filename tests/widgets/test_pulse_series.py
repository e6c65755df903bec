"""The pulse plot's numbers: the window pulled, held gaps and the newest values, ranges, peak decimation, the
CSV text."""

from __future__ import annotations

from datetime import datetime

import numpy as np
import pytest

from app.device.position_history import PositionHistory
from app.widgets.pulse_series import (
    WindowSamples,
    around_range,
    column_spans,
    csv_text,
    hold_gaps,
    hold_to,
    in_range,
    nearest,
    peak_decimate,
    reading_at,
)


def test_a_gap_in_the_polls_holds_the_last_position_until_one_interval_before_the_next():
    times = np.array([0.0, 0.1, 0.2, 5.0, 5.1])
    pulses = np.arange(30, dtype=float).reshape(5, 6)
    held_times, held = hold_gaps(times, pulses)
    np.testing.assert_allclose(held_times, [0.0, 0.1, 0.2, 4.9, 5.0, 5.1])
    np.testing.assert_array_equal(held[3], pulses[2])
    np.testing.assert_array_equal(held[[0, 1, 2, 4, 5]], pulses)
    steady = np.arange(10) * 0.1
    assert hold_gaps(steady, np.zeros((10, 6)))[0] is steady


def test_ranges_and_the_nearest_sample():
    times = np.arange(10.0)
    values = np.arange(60.0).reshape(10, 6)
    t, v = in_range(times, values, 2.5, 5.0)
    np.testing.assert_array_equal(t, [3.0, 4.0, 5.0])
    np.testing.assert_array_equal(v[:, 0], [18.0, 24.0, 30.0])
    np.testing.assert_array_equal(around_range(times, values, 2.5, 5.0)[0], [2.0, 3.0, 4.0, 5.0, 6.0])
    np.testing.assert_array_equal(around_range(times, values, -5.0, 100.0)[0], times)
    assert [nearest(times, x) for x in (-3.0, 2.4, 2.6, 42.0)] == [0, 2, 3, 9]
    assert nearest(np.empty(0), 1.0) is None


def test_peak_decimation_keeps_every_extreme_and_the_newest_samples():
    rng = np.random.default_rng(12)
    times = np.arange(6007) * 0.1
    values = rng.normal(size=(6007, 6)) * 1000
    values[1234, 3] = 1e6  # a spike of one sample in J4
    values[4321, 0] = -1e6
    x, y = peak_decimate(times, values, 700)
    assert len(x) <= 2 * 700 + 9
    np.testing.assert_array_equal(y.max(axis=0), values.max(axis=0))
    np.testing.assert_array_equal(y.min(axis=0), values.min(axis=0))
    values[:3000, 5] = np.nan  # J6 not reported for the first five minutes
    _, y = peak_decimate(times, values, 700)
    assert np.isnan(y[: 2 * (2997 // 9), 5]).all() and not np.isnan(y[2 * (3000 // 9 + 1) :, 5]).any()
    assert np.all(np.diff(x) >= 0)
    whole = (6007 // 9) * 9  # runs of 9 samples; the 4 after the last whole run kept as they are
    np.testing.assert_array_equal(x[-4:], times[whole:])
    np.testing.assert_array_equal(y[-4:], values[whole:])
    few_t, few_v = peak_decimate(times[:1000], values[:1000], 700)  # under two a bin: as they are
    np.testing.assert_array_equal(few_t, times[:1000])
    np.testing.assert_array_equal(few_v, values[:1000])


def test_the_csv_has_local_times_and_whole_pulses():
    times = np.array([10.0, 10.25])
    pulses = np.array([[1, 2, 3, 4, 5, np.nan], [-1, 0, 2.5, 4, 5, 6]], dtype=float)
    lines = csv_text(times, pulses, wall_offset=1_780_000_000.0).splitlines()
    assert lines[0] == "time,J1,J2,J3,J4,J5,J6"
    stamp, *rest = lines[2].split(",")
    assert datetime.fromisoformat(stamp).timestamp() == pytest.approx(1_780_000_010.25)
    assert rest == ["-1", "0", "2.5", "4", "5", "6"]
    assert lines[1].endswith(",1,2,3,4,5,")  # J6 not reported yet


def test_column_spans_pass_over_joints_not_reported_yet():
    nan = float("nan")
    values = np.array([[1.0, nan, nan], [-4.0, 2.0, nan], [3.0, 7.0, nan]])
    lows, highs = column_spans(values)
    assert list(lows[:2]) == [-4.0, 2.0] and list(highs[:2]) == [3.0, 7.0]
    assert np.isnan(lows[2]) and np.isnan(highs[2])  # never reported: no span, and no warning


def test_a_long_series_without_gaps_is_returned_as_it_is():
    times = np.arange(100) * 0.1
    pulses = np.zeros((100, 6))
    held_times, held = hold_gaps(times, pulses)
    assert held_times is times and held is pulses


class CountingHistory(PositionHistory):
    """The session's history, counting the samples each read copies."""

    def __init__(self) -> None:
        super().__init__(seconds=3600.0, rate_hz=10.0)
        self.copied: list[int] = []

    def window(self, seconds: float) -> tuple[np.ndarray, np.ndarray]:
        times, pulses = super().window(seconds)
        self.copied.append(len(times))
        return times, pulses


def add(history: PositionHistory, start: float, count: int, j1: float = 0.0) -> None:
    for n in range(count):
        history.append(start + n * 0.1, [j1 + n, 0.0, 0.0, 0.0, 0.0, 0.0])


def test_a_window_is_pulled_with_the_sample_before_it_which_is_then_carried_from_pull_to_pull():
    history = CountingHistory()
    add(history, 0.0, 100)  # 0 … 9.9 s, J1 0 … 99
    add(history, 500.0, 10, j1=1000.0)  # 500 … 500.9 s
    pull = WindowSamples()
    times, pulses = pull.pull(history, 400.0)  # the first: the whole history is looked in
    assert times[0] == pytest.approx(9.9) and pulses[0][0] == 99.0 and len(times) == 11
    history.copied.clear()
    times, pulses = pull.pull(history, 450.0)  # the one before is not read again: carried over
    assert times[0] == pytest.approx(9.9) and pulses[0][0] == 99.0 and len(times) == 11
    times, pulses = pull.pull(history, 500.45)  # part of the motion has left the window
    assert times[0] == pytest.approx(500.4) and len(times) == 6
    times, pulses = pull.pull(history, 700.0)  # all of it has: its last sample holds at the start
    assert list(times) == [pytest.approx(500.9)] and pulses[0][0] == 1009.0
    add(history, 800.0, 5, j1=2000.0)
    times, _ = pull.pull(history, 750.0)
    assert times[0] == pytest.approx(500.9) and len(times) == 6
    assert max(history.copied) <= 16  # never the whole history again


def test_samples_that_came_and_left_the_window_between_two_pulls_give_the_one_before():
    history = PositionHistory(seconds=3600.0, rate_hz=10.0)
    pull = WindowSamples()
    assert len(pull.pull(history, 0.0)[0]) == 0  # nothing yet
    add(history, 10.0, 10)  # a jog while the plot was hidden, long out of the window when it is shown again
    times, pulses = pull.pull(history, 900.0)
    assert list(times) == [pytest.approx(10.9)] and pulses[0][0] == 9.0
    pull.forget()
    assert len(pull.pull(history, 0.0)[0]) == 10  # a start moved back: the whole history is looked in


def test_the_newest_values_are_held_to_a_later_time_only():
    times, values = np.array([1.0, 2.0]), np.array([[1.0] * 6, [2.0] * 6])
    held_times, held = hold_to(times, values, 5.0)
    np.testing.assert_array_equal(held_times, [1.0, 2.0, 5.0])
    np.testing.assert_array_equal(held[-1], values[-1])
    assert hold_to(times, values, 2.0)[0] is times and hold_to(times, values, float("inf"))[0] is times
    assert len(hold_to(np.empty(0), np.empty((0, 6)), 5.0)[0]) == 0


def test_two_samples_far_apart_hold_the_first_until_just_before_the_second():
    times, values = np.array([0.0, 600.0]), np.array([[1.0] * 6, [2.0] * 6])
    held_times, held = hold_gaps(times, values)
    np.testing.assert_allclose(held_times, [0.0, 599.9, 600.0])
    np.testing.assert_array_equal(held[1], values[0])
    close = np.array([0.0, 0.5])
    assert hold_gaps(close, values)[0] is close  # a poll interval, not a gap


def test_the_cursor_reads_a_sample_near_it_or_between_two_polls_of_a_motion():
    times = np.array([0.0, 0.1, 0.2, 5.0, 5.1])
    assert reading_at(times, 0.14, reach=0.01) == 1  # between two polls: the nearest
    assert reading_at(times, 2.5, reach=0.01) is None  # the arm stood: no poll near
    assert reading_at(times, 4.95, reach=0.1) == 3  # near enough
    assert reading_at(times, 5.5, reach=0.1) is None and reading_at(np.empty(0), 1.0, reach=1.0) is None
