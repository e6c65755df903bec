"""A StudioContext on a session connected to the simulated controller (manual clock), with the bytes sent,
for the jog, speed, position and teach panel tests (imported explicitly)."""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from pathlib import Path

from PySide6.QtCore import QSettings
from PySide6.QtWidgets import QWidget
from round_trip import round_trip

from app.device.events import SessionEvent, TrafficPassed
from app.device.link import Direction, Traffic
from app.device.messages import Mode
from app.device.session import Session, SessionOptions
from app.device.simulator.controller import SimulatedController
from app.robot.params.document import vendor_parameters
from app.ui.context import StudioContext
from app.ui.robot_model import RobotModel
from app.ui.session_bridge import SessionBridge
from app.ui.settings import Settings


class SentTraffic:
    """The session's listener: records what left the writer (on the writer's thread), then posts every
    event to the bridge as the application does."""

    def __init__(self, bridge: SessionBridge) -> None:
        self._bridge = bridge
        self._lock = threading.Lock()
        self._out: list[Traffic] = []

    def __call__(self, event: SessionEvent) -> None:
        if isinstance(event, TrafficPassed) and event.traffic.direction is Direction.OUT:
            with self._lock:
                self._out.append(event.traffic)
        self._bridge.post(event)

    def out(self) -> list[Traffic]:
        with self._lock:
            return list(self._out)

    def sent(self) -> bytes:
        return b"".join(t.data for t in self.out())

    def lines(self) -> list[str]:
        """Every line sent, without CR LF; control bytes (0x05 polls, mode bytes) left out."""
        text = bytes(b for b in self.sent() if b >= 0x20 or b in (0x0D, 0x0A)).decode("gbk")
        return [line for line in text.split("\r\n") if line]

    def count(self, line: str) -> int:
        return self.lines().count(line)


@dataclass
class MotionStudio:
    context: StudioContext
    traffic: SentTraffic
    controller: SimulatedController
    windows: list[QWidget] = field(default_factory=list)  # top-level test windows, alive for the test

    @property
    def session(self) -> Session:
        return self.context.session

    def wait_delivered(self, timeout: float = 5.0) -> None:
        """Until every byte recorded as sent has reached the controller. The link records bytes just
        before it writes them, and the write needs the controller's lock, which `advance` holds while it
        simulates: a stop seen in `traffic` may still be on its way, and time passed before it arrives is
        time the jog runs on (on a real wire that gap is microseconds, not the seconds a test advances)."""
        sent = len(self.traffic.sent())
        arrived = self.controller.wait_received(sent, timeout)
        assert arrived, f"{sent - self.controller.bytes_received} bytes recorded as sent never reached it"

    def round_trip(self) -> None:
        """Until everything the panels asked the session to send so far has gone out and been taken in (a
        0x05 queued behind it is answered): before a check that something was *not* sent."""
        round_trip(self.session)

    def advance(self, seconds: float) -> None:
        """Let simulated time pass once what the host has sent so far has arrived."""
        self.wait_delivered()
        self.controller.advance(seconds)

    def advance_until_at_rest(self, step: float = 0.05, limit: float = 60.0) -> None:
        """Let simulated time pass until every axis has stopped (a move queued behind a line is started)."""
        waited = 0.0
        self.advance(step)
        while not self.controller.at_rest and waited < limit:
            self.advance(step)
            waited += step
        assert self.controller.at_rest, "the arm did not come to rest"

    def close(self) -> None:
        self.context.session.close()


def studio_settings(tmp_path: Path) -> Settings:
    return Settings(QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat))


def open_studio(
    tmp_path: Path, settings: Settings | None = None, options: SessionOptions | None = None
) -> MotionStudio:
    """Connected to `sim://` on a manual clock; the panels are built by the test afterwards."""
    params = vendor_parameters()
    bridge = SessionBridge()
    traffic = SentTraffic(bridge)
    session = Session(traffic, options or SessionOptions(), parameters=params)
    context = StudioContext(session, bridge, settings or studio_settings(tmp_path), RobotModel(params))
    state = tmp_path / "sim"
    state.mkdir(exist_ok=True)
    session.connect(f"sim://?state={state}&clock=manual").result(5)
    assert session.link is not None
    return MotionStudio(context, traffic, session.link.port.controller)


def enter_debug_mode(studio: MotionStudio) -> None:
    assert studio.session.set_mode(Mode.DEBUG).result(5) is Mode.DEBUG
