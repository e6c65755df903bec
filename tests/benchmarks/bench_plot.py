"""Benchmarks of the pulse plot: six curves of 6,000 points each, redrawn at 20 Hz (per redraw, and CPU)."""

from __future__ import annotations

import functools
import statistics
import time

import numpy as np
from harness import benchmark
from PySide6.QtCore import QEventLoop, QTimer
from PySide6.QtWidgets import QApplication

from app.widgets.pulse_plot import PlotView, PulsePlot

POINTS = 6000  # ten minutes at the 10 Hz poll: the default window, full
STEP_S = 0.1
REDRAWS = 300
CPU_WINDOW_S = 5.0


class _MovingHistory:
    """A full window that gains one sample per call of `advance`: every redraw has new data to draw."""

    def __init__(self) -> None:
        total = POINTS + 20_000  # enough for every frame measured (and the scripts that profile them)
        self.times = 1000.0 + np.arange(total) * STEP_S
        phase = np.arange(total)[:, None] * STEP_S / np.array([30.0, 45.0, 20.0, 60.0, 15.0, 25.0])
        self.pulses = np.round(np.sin(phase) * np.array([80e3, 60e3, 40e3, 20e3, 10e3, 5e3]))
        self.end = POINTS

    def advance(self) -> None:
        self.end += 1

    def now(self) -> float:
        return float(self.times[self.end - 1])

    def window(self, seconds: float) -> tuple[np.ndarray, np.ndarray]:
        start = int(np.searchsorted(self.times[: self.end], self.times[self.end - 1] - seconds))
        return self.times[start : self.end], self.pulses[start : self.end]


def _application() -> QApplication:
    app = QApplication.instance()
    return app if isinstance(app, QApplication) else QApplication([])


@functools.cache
def _measure() -> tuple[float, float, float, float, float]:
    """(median ms, p95 ms, median CPU ms) of one redraw (pull, cut to the view, decimate, set the six
    curves, paint the shown view), and the share of one core, in %, of the plot refreshing on its own 20 Hz
    timer with a new sample at every frame, and with one every other frame (the session's 10 Hz poll while
    the arm moves). The wall times count the waits for a core on a busy machine; the CPU time does not."""
    app = _application()
    history = _MovingHistory()
    plot = PulsePlot(history, clock=history.now)
    plot.resize(800, 600)
    plot.show()
    app.processEvents()
    view = plot.plot_widget(PlotView.PULSES).viewport()
    try:
        samples, cpu = [], []
        for n in range(REDRAWS + 10):
            history.advance()
            t0, c0 = time.perf_counter(), time.process_time()
            plot.refresh()
            view.repaint()
            if n >= 10:  # warm-up
                samples.append((time.perf_counter() - t0) * 1000)
                cpu.append((time.process_time() - c0) * 1000)
        samples.sort()
        median = statistics.median(samples)
        p95 = samples[int(len(samples) * 0.95) - 1]

        return median, p95, statistics.median(cpu), _cpu_share(history, 50), _cpu_share(history, 100)
    finally:
        plot.close()
        app.processEvents()


def _cpu_share(history: _MovingHistory, every_ms: int) -> float:
    """This process's CPU time over CPU_WINDOW_S of the event loop, in % of the wall time, while the plot
    refreshes on its own timer and the history gains a sample every `every_ms`."""
    feeder = QTimer()
    feeder.setInterval(every_ms)
    feeder.timeout.connect(history.advance)
    loop = QEventLoop()
    QTimer.singleShot(int(CPU_WINDOW_S * 1000), loop.quit)
    feeder.start()
    wall0, cpu0 = time.perf_counter(), time.process_time()
    loop.exec()
    share = (time.process_time() - cpu0) / (time.perf_counter() - wall0) * 100
    feeder.stop()
    return share


@benchmark("plot_update_ms", "ms", "< 8")
def plot_update_ms() -> float:
    """Median time of one redraw: six curves of 6,000 points (and their six speeds), 800×600."""
    return _measure()[0]


@benchmark("plot_update_p95_ms", "ms", "< 16")
def plot_update_p95_ms() -> float:
    return _measure()[1]


@benchmark("plot_update_cpu_ms", "ms", "< 8")
def plot_update_cpu_ms() -> float:
    """Median CPU time of one redraw (what the wall time is on an idle machine)."""
    return _measure()[2]


@benchmark("plot_update_cpu_20hz", "% of one core", "< 16")
def plot_update_cpu_20hz() -> float:
    """The plot on its own 20 Hz timer for 5 s, one new sample per frame (this process's CPU time; the X
    server's drawing is not in it)."""
    return _measure()[3]


@benchmark("plot_update_cpu_10hz_data", "% of one core")
def plot_update_cpu_10hz_data() -> float:
    """As plot_update_cpu_20hz with a new sample every 100 ms, the poll rate while the arm moves (at rest
    nothing is polled and a refresh finds nothing to draw)."""
    return _measure()[4]
