"""The ring buffer of joint positions: wrap-around, windows in time order, two threads appending, the speeds
of a window."""

from __future__ import annotations

import threading

import numpy as np
import pytest

from app.device.position_history import PositionHistory, joint_speeds


def _fill(history: PositionHistory, n: int, dt: float = 0.1) -> None:
    for i in range(n):
        history.append(i * dt, [i, 2 * i, -i, 0, None, 1000])


def test_a_full_ring_keeps_the_newest_samples_in_time_order() -> None:
    history = PositionHistory(seconds=1.0, rate_hz=10.0)
    assert history.capacity == 10
    _fill(history, 25)
    times, pulses = history.all()
    assert len(history) == 10
    assert times == pytest.approx([i * 0.1 for i in range(15, 25)])
    assert pulses[:, 0].tolist() == list(range(15, 25))
    assert np.isnan(pulses[:, 4]).all()  # a joint not reported is NaN
    latest = history.latest()
    assert latest is not None and latest[0] == pytest.approx(2.4) and latest[1][1] == 48


def test_window_takes_the_last_seconds_across_the_wrap() -> None:
    history = PositionHistory(seconds=1.0, rate_hz=10.0)
    _fill(history, 17)  # the ring has wrapped: the oldest kept sample sits after the newest in memory
    times, pulses = history.window(0.35)
    assert times == pytest.approx([1.3, 1.4, 1.5, 1.6])
    assert pulses[:, 0].tolist() == [13, 14, 15, 16]
    times[:] = 0  # a copy: the history is not changed through it
    assert history.window(0.35)[0][0] == pytest.approx(1.3)
    assert len(history.window(100.0)[0]) == 10


def test_empty() -> None:
    history = PositionHistory(seconds=1.0, rate_hz=10.0)
    assert len(history) == 0 and history.latest() is None
    times, pulses = history.window(5.0)
    assert times.shape == (0,) and pulses.shape == (0, 6)
    assert joint_speeds(times, pulses).shape == (0, 6)


def test_two_threads_append_without_losing_or_tearing_samples() -> None:
    history = PositionHistory(seconds=100.0, rate_hz=100.0)
    per_thread = 2000

    def writer(sign: int) -> None:
        for i in range(per_thread):
            history.append(float(i), [sign * i] * 6)

    threads = [threading.Thread(target=writer, args=(s,)) for s in (1, -1)]
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):
        history.window(10.0)  # a reader meanwhile, as a view's timer
    for t in threads:
        t.join()
    times, pulses = history.all()
    assert len(times) == 2 * per_thread
    assert (pulses == pulses[:, :1]).all()  # every row written whole by one thread
    expected = sorted(float(s * i) for s in (1, -1) for i in range(per_thread))
    assert sorted(pulses[:, 0].tolist()) == expected


def test_speeds_are_pulses_per_second() -> None:
    history = PositionHistory(seconds=10.0, rate_hz=10.0)
    for i in range(20):
        history.append(i * 0.1, [500 * i * 0.1, 0, -100 * i * 0.1, 0, 0, 0])  # 500 and -100 pulses/s
    times, pulses = history.window(1.05)
    speeds = joint_speeds(times, pulses)
    assert len(times) == 11
    assert speeds[:, 0] == pytest.approx([500.0] * 11)
    assert speeds[:, 2] == pytest.approx([-100.0] * 11)
    assert speeds[:, 1] == pytest.approx([0.0] * 11)


def test_a_repeated_time_stamp_takes_the_speed_before_it() -> None:
    times = np.array([0.0, 1.0, 1.0, 2.0])
    pulses = np.array([[0.0] * 6, [10.0] * 6, [10.0] * 6, [30.0] * 6])
    speeds = joint_speeds(times, pulses)
    assert np.isfinite(speeds).all()
    assert speeds[:, 0].tolist() == pytest.approx([10.0, 15.0, 15.0, 20.0])
