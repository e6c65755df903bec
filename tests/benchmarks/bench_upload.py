"""Benchmark of the GUI's upload: a 64 KiB program sent from the upload dialog (event loop running, progress
shown) to the line-rate simulator, its time and its fraction of the line rate."""

from __future__ import annotations

import tempfile
import threading
import time
from pathlib import Path

from harness import benchmark
from PySide6.QtCore import QEventLoop, QSettings, QTimer
from PySide6.QtWidgets import QApplication

from app.device import conventions
from app.device.events import MessageReceived, SessionEvent, TrafficPassed
from app.device.link import Direction, Origin
from app.device.messages import Ok
from app.device.protocol import Slot
from app.device.session import Session
from app.editor.program_editor import ProgramEditor
from app.robot.params.document import vendor_parameters
from app.ui.context import StudioContext
from app.ui.robot_model import RobotModel
from app.ui.session_bridge import SessionBridge
from app.ui.settings import Settings
from app.ui.upload_dialog import UploadDialog

_LINE = "G00 J1=10.000 J2=-20.000 J3=-80.000 J4=0.000 J5=-90.000 J6=0.000 // 点\n"
_BODY = _LINE * (64 * 1024 // len(_LINE.encode("gbk")) + 1)


class _Watch:
    """The session's listener: times of outgoing upload chunks and of OK replies, then the bridge."""

    def __init__(self, bridge: SessionBridge) -> None:
        self._bridge = bridge
        self.lock = threading.Lock()
        self.out: list[tuple[float, bytes]] = []
        self.ok: list[float] = []

    def __call__(self, event: SessionEvent) -> None:
        with self.lock:
            if isinstance(event, TrafficPassed) and event.traffic.direction is Direction.OUT:
                if event.traffic.origin is Origin.UPLOAD:
                    self.out.append((event.traffic.time, event.traffic.data))
            elif isinstance(event, MessageReceived) and isinstance(event.message, Ok):
                self.ok.append(time.monotonic())
        self._bridge.post(event)


def _until(condition, timeout: float) -> None:
    """Run the event loop until `condition()` holds (checked every 10 ms)."""
    loop = QEventLoop()
    timer = QTimer()
    timer.timeout.connect(lambda: loop.quit() if condition() else None)
    timer.start(10)
    deadline = time.monotonic() + timeout
    while not condition() and time.monotonic() < deadline:
        loop.exec()
    timer.stop()
    if not condition():
        raise RuntimeError("timed out")


def _measure() -> tuple[float, float]:
    """(seconds from the click to the controller's OK, fraction of the line rate while the body went out)."""
    app = QApplication.instance() or QApplication([])
    assert app is not None
    with tempfile.TemporaryDirectory() as folder:
        params = vendor_parameters()
        bridge = SessionBridge()
        watch = _Watch(bridge)
        session = Session(watch, parameters=params)
        settings = Settings(QSettings(str(Path(folder) / "settings.ini"), QSettings.Format.IniFormat))
        context = StudioContext(session, bridge, settings, RobotModel(params))
        try:
            session.connect(f"sim://?state={folder}&line_rate=1").result(5)
            editor = ProgramEditor()
            editor.set_text(_BODY)
            _until(lambda: editor.live_check.current, 30)
            dialog = UploadDialog(context, editor, Slot.run(1), "bench")
            dialog.show()
            if dialog.errors():
                raise RuntimeError(f"the benchmark program has {dialog.errors()} errors")
            _until(dialog.start_button.isEnabled, 5)
            with watch.lock:
                oks = len(watch.ok)
            t0 = time.monotonic()
            dialog.start_button.click()
            _until(lambda: not dialog.follower.running, 60)
            if "Uploaded and verified" not in dialog.status.text():
                raise RuntimeError(dialog.status.text())
            with watch.lock:
                start = next(i for i, (_, data) in enumerate(watch.out) if data.startswith(b"WR="))
                first = watch.out[start][
                    0
                ]  # times are taken as each write returns: from the first chunk's end
                sent = sum(len(data) for _, data in watch.out[start + 1 :])
                done = watch.ok[oks]
            dialog.close()
            return done - t0, sent / (done - first) / conventions.LINE_RATE_BYTES_PER_S
        finally:
            session.close()


_figures: dict[str, float] = {}  # one upload measures both figures


def _figure(name: str) -> float:
    if name not in _figures:
        _figures["upload_64k_s"], _figures["fraction"] = _measure()
    return _figures[name]


@benchmark("upload_64k_s", "s")
def upload_64k_s() -> float:
    """A 64 KiB program from the upload dialog's click to the controller's OK: the line itself needs 5.7 s,
    entering file mode (0x05 answered, 0x11, 0.3 s of silence to 0x05) about 0.4 s more."""
    return _figure("upload_64k_s")


@benchmark("upload_gui_line_rate_fraction", "fraction", ">= 0.99")
def upload_gui_line_rate_fraction() -> float:
    """The same upload: body bytes per second while it went out, over 11,520."""
    return _figure("fraction")
