"""Benchmarks of the GUI: a hold-jog press to its bytes on the wire, and the event loop's longest stall."""

from __future__ import annotations

import statistics
import tempfile
import threading
import time
from pathlib import Path

from harness import benchmark
from PySide6.QtCore import QEventLoop, QSettings, Qt, QTimer
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QApplication, QHBoxLayout, QWidget

from app.device.events import SessionEvent, TrafficPassed
from app.device.link import Direction
from app.device.messages import Mode
from app.device.session import Session
from app.robot.params.document import vendor_parameters
from app.ui.context import StudioContext
from app.ui.jog_panel import JogPanel
from app.ui.position_panel import PositionPanel
from app.ui.robot_model import RobotModel
from app.ui.session_bridge import SessionBridge
from app.ui.settings import Settings
from app.ui.speed_panel import SpeedPanel
from app.widgets.jog_pad import JogKey, JogMode

PRESSES = 100
STALL_WINDOW_S = 3.0


class _Wire:
    """The session's listener: the time each outgoing chunk left the writer, then the bridge as usual."""

    def __init__(self, bridge: SessionBridge) -> None:
        self._bridge = bridge
        self.out: list[tuple[float, bytes]] = []
        self.cond = threading.Condition()

    def __call__(self, event: SessionEvent) -> None:
        if isinstance(event, TrafficPassed) and event.traffic.direction is Direction.OUT:
            with self.cond:
                self.out.append((event.traffic.time, event.traffic.data))
                self.cond.notify_all()
        self._bridge.post(event)

    def mark(self) -> int:
        with self.cond:
            return len(self.out)

    def wait_for(self, data: bytes, since: int, timeout: float = 2.0) -> float:
        """When `data` left the writer, among the chunks after `since` (a worker writes it: waiting here on
        the GUI thread holds up nothing the measurement needs)."""
        with self.cond:
            found = self.cond.wait_for(lambda: any(d == data for _, d in self.out[since:]), timeout)
            if not found:
                raise RuntimeError(f"{data!r} never left the writer")
            return next(t for t, d in self.out[since:] if d == data)


def _application() -> QApplication:
    app = QApplication.instance()
    return app if isinstance(app, QApplication) else QApplication([])


def _context(folder: Path, url: str) -> tuple[StudioContext, _Wire]:
    params = vendor_parameters()
    bridge = SessionBridge()
    wire = _Wire(bridge)
    session = Session(wire, parameters=params)
    settings = Settings(QSettings(str(folder / "settings.ini"), QSettings.Format.IniFormat))
    context = StudioContext(session, bridge, settings, RobotModel(params))
    session.connect(url).result(5)
    if session.set_mode(Mode.DEBUG).result(5) is not Mode.DEBUG:
        raise RuntimeError("the simulated controller did not enter debug mode")
    return context, wire


def _wait(predicate, timeout_s: float = 5.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError("timed out")
        QTest.qWait(10)


def _window(context: StudioContext) -> tuple[QWidget, JogPanel]:
    window = QWidget()
    layout = QHBoxLayout(window)
    jog = JogPanel(context, window)
    layout.addWidget(jog)
    layout.addWidget(SpeedPanel(context, window))
    layout.addWidget(PositionPanel(context, window))
    jog.pad.set_jog_mode(JogMode.HOLD)
    window.show()
    _wait(lambda: jog.pad.button(JogKey(1, +1)).isEnabled() and context.session.positions.complete)
    return window, jog


@benchmark("ui_jog_press_to_wire_ms", "ms", "< 5")
def ui_jog_press_to_wire_ms() -> float:
    """Median time from a real mouse press on the J1+ hold button (QTest.mousePress) to `J1+` leaving
    the link's writer (the Traffic OUT time)."""
    _application()
    with tempfile.TemporaryDirectory() as folder:
        context, wire = _context(Path(folder), f"sim://?state={folder}&clock=manual")
        window, jog = _window(context)
        try:
            button = jog.pad.button(JogKey(1, +1))
            samples = []
            for _ in range(PRESSES):
                seen = wire.mark()
                start = time.monotonic()
                QTest.mousePress(button, Qt.MouseButton.LeftButton)
                samples.append((wire.wait_for(b"J1+\r\n", seen) - start) * 1000)
                seen = wire.mark()
                QTest.mouseRelease(button, Qt.MouseButton.LeftButton)
                wire.wait_for(b"J10\r\n", seen)
                QTest.qWait(5)  # the queued position reports and traffic reach the panels
            return statistics.median(samples)
        finally:
            jog.stop_all_motion()
            window.close()
            context.session.close()


@benchmark("ui_max_stall_ms", "ms", "< 16")
def ui_max_stall_ms() -> float:
    """Longest gap between ticks of a 1 ms timer over 3 s, while the mode is polled at 4 Hz, positions at
    10 Hz, and J1 is hold-jogged to and fro on the wall-clock simulator, with the jog, speed and position
    panels shown."""
    app = _application()
    with tempfile.TemporaryDirectory() as folder:
        context, _wire = _context(Path(folder), f"sim://?state={folder}")
        window, jog = _window(context)
        try:
            gaps: list[float] = []
            last = [time.perf_counter()]

            def tick() -> None:
                now = time.perf_counter()
                gaps.append(now - last[0])
                last[0] = now

            ticker = QTimer()
            ticker.setTimerType(Qt.TimerType.PreciseTimer)
            ticker.setInterval(1)
            ticker.timeout.connect(tick)
            plus, minus = jog.pad.button(JogKey(1, +1)), jog.pad.button(JogKey(1, -1))
            jogs = QTimer()
            jogs.setInterval(500)
            held: list[QWidget] = []

            def swap() -> None:
                if held:
                    QTest.mouseRelease(held[-1], Qt.MouseButton.LeftButton)
                held.append(minus if held and held[-1] is plus else plus)
                QTest.mousePress(held[-1], Qt.MouseButton.LeftButton)

            jogs.timeout.connect(swap)
            loop = QEventLoop()
            QTimer.singleShot(int(STALL_WINDOW_S * 1000), loop.quit)
            swap()
            last[0] = time.perf_counter()
            ticker.start()
            jogs.start()
            loop.exec()
            ticker.stop()
            jogs.stop()
            QTest.mouseRelease(held[-1], Qt.MouseButton.LeftButton)
            app.processEvents()
            return max(gaps) * 1000
        finally:
            jog.stop_all_motion()
            window.close()
            context.session.close()
