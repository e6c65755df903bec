"""The console against a real session over sim://: bytes out and in, filters, search, history, save, log."""

from __future__ import annotations

import re
import time
from collections.abc import Iterator
from datetime import datetime
from importlib.resources import as_file
from pathlib import Path

import pytest
from PySide6.QtCore import QSettings, Qt, QTranslator
from PySide6.QtWidgets import QApplication

from app.device.events import SessionState, StateChanged
from app.device.link import Direction, Origin, Traffic
from app.device.messages import Mode
from app.device.session import Session, SessionOptions
from app.device.traffic_format import TrafficSplitter
from app.resources import resource
from app.robot.params.document import vendor_document, vendor_parameters
from app.robot.params.model import RobotParameters
from app.ui.console_panel import ConsolePanel
from app.ui.context import StudioContext
from app.ui.robot_model import RobotModel
from app.ui.session_bridge import SessionBridge
from app.ui.settings import CONSOLE_HISTORY, Settings
from app.widgets.traffic_view import TrafficModel, TrafficView

_STAMP = r"\d\d:\d\d:\d\d\.\d{3}"


def _settings(path: Path) -> Settings:
    return Settings(QSettings(str(path), QSettings.Format.IniFormat))


def _context(tmp_path: Path, params: RobotParameters | None = None) -> StudioContext:
    params = params or vendor_parameters()
    bridge = SessionBridge()
    session = Session(bridge.post, SessionOptions(poll_hz=20.0), parameters=params)
    return StudioContext(session, bridge, _settings(tmp_path / "settings.ini"), RobotModel(params))


@pytest.fixture
def context(tmp_path) -> Iterator[StudioContext]:
    context = _context(tmp_path)
    yield context
    context.session.close()


@pytest.fixture
def panel(qtbot, context, tmp_path) -> Iterator[ConsolePanel]:
    panel = ConsolePanel(context, log_folder=tmp_path / "log")
    qtbot.addWidget(panel)
    yield panel
    panel.shutdown()


def _connect(qtbot, context: StudioContext, tmp_path: Path) -> None:
    state = tmp_path / "sim"
    state.mkdir(exist_ok=True)
    context.session.connect(f"sim://?state={state}&clock=manual")
    qtbot.waitUntil(lambda: context.session.mode is not None, timeout=5000)


def _rows(panel: ConsolePanel) -> list[str]:
    model = panel.model
    return [model.data(model.index(row)) for row in range(model.rowCount())]


def _row_matching(panel: ConsolePanel, pattern: str) -> int | None:
    return next((i for i, row in enumerate(_rows(panel)) if re.search(pattern, row)), None)


def _wait_row(qtbot, panel: ConsolePanel, pattern: str) -> int:
    qtbot.waitUntil(lambda: _row_matching(panel, pattern) is not None, timeout=5000)
    row = _row_matching(panel, pattern)
    assert row is not None
    return row


def _type(qtbot, panel: ConsolePanel, text: str) -> None:
    qtbot.keyClicks(panel.command, text)
    qtbot.keyClick(panel.command, Qt.Key.Key_Return)


def _debug_mode(qtbot, panel: ConsolePanel, context: StudioContext, tmp_path: Path) -> None:
    _connect(qtbot, context, tmp_path)
    qtbot.waitUntil(panel.command.isEnabled, timeout=5000)
    _type(qtbot, panel, "!DEBUG")
    qtbot.waitUntil(lambda: context.session.mode is Mode.DEBUG, timeout=5000)


def test_a_line_typed_goes_out_and_its_answer_comes_in(qtbot, panel, context, tmp_path) -> None:
    assert not panel.command.isEnabled()  # nothing can be sent before the session is connected
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "P=VE")
    sent = _wait_row(qtbot, panel, rf"^{_STAMP} OUT user   P=VE$")
    _wait_row(qtbot, panel, rf"^{_STAMP} IN         VE=\d+$")
    assert panel.command.text() == ""
    # Wall-clock time stamps: the row's time is now (give or take the test's own run time).
    stamp = datetime.strptime(_rows(panel)[sent][:12], "%H:%M:%S.%f").time()
    now = datetime.now().time()
    seconds = (stamp.hour - now.hour) * 3600 + (stamp.minute - now.minute) * 60 + stamp.second - now.second
    assert abs(seconds) <= 5 or abs(abs(seconds) - 86400) <= 5  # (a test run across midnight)


def test_a_control_byte_typed_with_a_bang_goes_out_alone(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    assert context.session.link is not None
    assert context.session.link.port.controller.mode is Mode.DEBUG
    row = _wait_row(qtbot, panel, rf"^{_STAMP} OUT user   0x14 DEBUG$")
    panel.hex_view.setChecked(True)
    assert _rows(panel)[row].endswith("OUT user   14")
    panel.hex_view.setChecked(False)
    # A command naming no control byte is refused with a message; nothing goes out.
    _type(qtbot, panel, "!DEBUGG")
    assert "!DEBUGG" in panel.message.text() and "!SOFT_RESET" in panel.message.text()
    assert panel.command.text() == "!DEBUGG"  # kept, to be corrected
    panel.command.clear()
    _type(qtbot, panel, "!0x05")
    _wait_row(qtbot, panel, r"OUT user   0x05 QUERY$")
    user_rows = [r.split("OUT user   ")[1] for r in _rows(panel) if "OUT user" in r]
    assert user_rows == ["0x14 DEBUG", "0x05 QUERY"]


def test_what_protocol_line_refuses_is_not_sent(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "0.5")  # a leading 0 would stop the arm instead of being read
    assert "Not sent" in panel.message.text() and "'0.5'" in panel.message.text()
    assert panel.command.text() == "0.5"
    panel.command.clear()
    _type(qtbot, panel, "P=VE")
    _wait_row(qtbot, panel, r"OUT user   P=VE$")
    assert _row_matching(panel, rf"^{_STAMP} OUT .*0\.5") is None  # (a time stamp may hold `0.5` too)
    assert panel.history.entries == ["!DEBUG", "P=VE"]


def test_hold_jogs_are_refused_while_the_host_enforces_soft_limits(qtbot, panel, context, tmp_path) -> None:
    assert context.robot.guard.active  # the vendor's file has _sIRQ=1: the controller does not enforce them
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "J2+")
    assert "J2+" in panel.message.text() and "jog panel" in panel.message.text()
    panel.command.clear()
    _type(qtbot, panel, "P=VE")  # what follows goes out, the refused jog never did
    _wait_row(qtbot, panel, r"OUT user   P=VE$")
    assert _row_matching(panel, r"J2\+") is None
    assert context.session.link is not None
    assert context.session.link.port.controller.joints_deg[1] == 0.0


def test_typed_moves_beyond_a_soft_limit_are_refused_while_the_host_enforces_them(
    qtbot, panel, context, tmp_path
) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "G00 J1=10 J2=95")
    assert "J2" in panel.message.text() and "soft limit" in panel.message.text()
    assert panel.command.text() == "G00 J1=10 J2=95"  # kept, to be corrected
    panel.command.clear()
    _type(qtbot, panel, "G00 J2=45")
    _wait_row(qtbot, panel, r"OUT user   G00 J2=45$")
    assert _row_matching(panel, r"J2=95") is None


def test_hold_jogs_go_out_where_the_controller_enforces_the_soft_limits(qtbot, tmp_path) -> None:
    doc = vendor_document()
    doc.set("_sIRQ", "0")
    context = _context(tmp_path, doc.parameters())
    panel = ConsolePanel(context, log_folder=tmp_path / "log")
    qtbot.addWidget(panel)
    try:
        _debug_mode(qtbot, panel, context, tmp_path)
        _type(qtbot, panel, "J2+")
        _wait_row(qtbot, panel, r"OUT user   J2\+$")
        _type(qtbot, panel, "J20")
        _wait_row(qtbot, panel, r"OUT user   J20$")
    finally:
        panel.shutdown()
        context.session.close()


def test_polls_are_shown_or_hidden(qtbot, panel, context, tmp_path) -> None:
    assert panel.hide_polls.isChecked()  # the default: polls would drown everything else
    _connect(qtbot, context, tmp_path)
    qtbot.waitUntil(lambda: context.session.health[0] >= 5, timeout=5000)
    qtbot.waitUntil(lambda: panel.model.total >= 10, timeout=5000)
    assert _row_matching(panel, r"OUT poll   0x05 QUERY") is None
    assert _row_matching(panel, r"IN         0x10 IDLE") is None
    panel.hide_polls.setChecked(False)
    assert _row_matching(panel, rf"^{_STAMP} OUT poll   0x05 QUERY$") is not None
    assert _row_matching(panel, rf"^{_STAMP} IN         0x10 IDLE$") is not None
    # Position polls while jogging, and their answers, are polls too.
    _type(qtbot, panel, "!DEBUG")
    qtbot.waitUntil(lambda: context.session.mode is Mode.DEBUG, timeout=5000)
    context.session.request_positions()
    _wait_row(qtbot, panel, r"OUT poll   P=J6$")
    _wait_row(qtbot, panel, r"IN         J6=-?\d+$")
    debug = _row_matching(panel, r"OUT user   0x14 DEBUG$")
    assert debug is not None
    panel.view.setCurrentIndex(panel.model.index(debug))
    panel.hide_polls.setChecked(True)
    assert _row_matching(panel, r" poll ") is None
    # What the user sent stays, and stays the current row.
    assert panel.view.selected_rows() == [_row_matching(panel, r"OUT user   0x14 DEBUG$")]


def test_search_finds_and_highlights_a_record(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    for line in ("P=VE", "P=AC", "P=VE"):
        _type(qtbot, panel, line)
    _wait_row(qtbot, panel, r"IN         AC=\d+$")
    qtbot.waitUntil(lambda: len([r for r in _rows(panel) if re.search(r"IN\s+VE=", r)]) == 2, timeout=5000)
    hits = [i for i, r in enumerate(_rows(panel)) if re.search(r"VE=\d", r)]
    qtbot.keyClicks(panel.search, "ve=")
    qtbot.keyClick(panel.search, Qt.Key.Key_Return)
    assert panel.view.selected_rows() == [hits[0]]
    assert panel.find_next()
    assert panel.view.selected_rows() == [hits[1]]
    assert panel.find_next()  # wraps around
    assert panel.view.selected_rows() == [hits[0]]
    assert panel.find_previous()
    assert panel.view.selected_rows() == [hits[1]]
    model = panel.model
    background = Qt.ItemDataRole.BackgroundRole
    assert model.data(model.index(hits[0]), background) is not None
    other = _row_matching(panel, r"AC=\d")
    assert other is not None and model.data(model.index(other), background) is None
    panel.search.setText("no such text")
    assert not panel.find_next()
    assert "no such text" in panel.message.text()


def test_hex_view_shows_the_raw_bytes(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "P=VE")
    row = _wait_row(qtbot, panel, r"OUT user   P=VE$")
    panel.hex_view.setChecked(True)
    assert _rows(panel)[row].endswith("OUT user   50 3D 56 45 0D 0A")
    panel.hex_view.setChecked(False)
    assert _rows(panel)[row].endswith("OUT user   P=VE")
    assert panel.model.data(panel.model.index(row), Qt.ItemDataRole.ToolTipRole) == "50 3D 56 45 0D 0A"


def test_selected_records_are_copied_as_text(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "P=VE")
    sent = _wait_row(qtbot, panel, r"OUT user   P=VE$")
    answer = _wait_row(qtbot, panel, r"IN         VE=\d+$")
    selection = panel.view.selectionModel()
    for row in (answer, sent):
        selection.select(panel.model.index(row), selection.SelectionFlag.Select)
    panel.copy_action.trigger()
    copied = QApplication.clipboard().text().splitlines()
    assert copied == [_rows(panel)[sent], _rows(panel)[answer]]


def test_history_walks_up_and_down_and_is_kept_for_the_next_panel(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    for line in ("P=VE", "P=VE", "P=AC"):
        _type(qtbot, panel, line)
    assert panel.history.entries == ["!DEBUG", "P=VE", "P=AC"]  # no repeat in a row
    qtbot.keyClicks(panel.command, "P=D")  # a draft, given back after walking the history
    seen = []
    for _ in range(4):
        qtbot.keyClick(panel.command, Qt.Key.Key_Up)
        seen.append(panel.command.text())
    assert seen == ["P=AC", "P=VE", "!DEBUG", "!DEBUG"]
    qtbot.keyClick(panel.command, Qt.Key.Key_Down)
    assert panel.command.text() == "P=VE"
    qtbot.keyClick(panel.command, Qt.Key.Key_Down)
    qtbot.keyClick(panel.command, Qt.Key.Key_Down)
    assert panel.command.text() == "P=D"

    context.settings.sync()
    again = ConsolePanel(
        StudioContext(context.session, context.bridge, _settings(tmp_path / "settings.ini"), context.robot),
        log_folder=tmp_path / "log2",
    )
    qtbot.addWidget(again)
    try:
        again.command.setEnabled(True)  # walking the history needs no connection; sending does
        qtbot.keyClick(again.command, Qt.Key.Key_Up)
        assert again.command.text() == "P=AC"
    finally:
        again.shutdown()


def test_history_is_capped(qtbot, tmp_path, context) -> None:
    context.settings.set(CONSOLE_HISTORY, [f"P=J{i % 6 + 1} {i}" for i in range(250)])
    panel = ConsolePanel(context, log_folder=tmp_path / "log")
    qtbot.addWidget(panel)
    try:
        assert len(panel.history.entries) == 200
        assert panel.history.entries[-1] == "P=J4 249"
    finally:
        panel.shutdown()


def test_save_to_writes_the_records_shown(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "P=VE")
    _wait_row(qtbot, panel, r"IN         VE=\d+$")
    shown = _rows(panel)
    target = tmp_path / "saved" / "console.txt"
    target.parent.mkdir()
    with qtbot.waitSignal(panel.saved, timeout=5000) as blocker:
        panel.save_to(target)
    assert blocker.args == [str(target), len(shown), ""]
    lines = target.read_text(encoding="utf-8").splitlines()
    assert len(lines) == len(shown)
    for line, row in zip(lines, shown, strict=True):
        assert re.fullmatch(r"\d{4}-\d\d-\d\d " + re.escape(row), line)
    assert any(line.endswith("OUT user   P=VE") for line in lines)
    assert str(target) in panel.message.text()


def test_a_save_that_fails_says_why(qtbot, panel, tmp_path) -> None:
    target = tmp_path / "no such folder" / "console.txt"
    with qtbot.waitSignal(panel.saved, timeout=5000) as blocker:
        panel.save_to(target)
    assert blocker.args[0] == str(target) and blocker.args[2]
    assert "Not saved" in panel.message.text()


def test_the_log_file_receives_every_record(qtbot, panel, context, tmp_path) -> None:
    _debug_mode(qtbot, panel, context, tmp_path)
    _type(qtbot, panel, "P=VE")
    _wait_row(qtbot, panel, r"IN         VE=\d+$")
    assert panel.traffic_log is not None
    panel.traffic_log.flush()
    text = panel.traffic_log.path.read_text(encoding="utf-8")
    assert re.search(rf"^\d{{4}}-\d\d-\d\d {_STAMP} OUT user   P=VE$", text, re.MULTILINE)
    assert re.search(rf"^\d{{4}}-\d\d-\d\d {_STAMP} IN         VE=\d+$", text, re.MULTILINE)
    assert re.search(r"OUT poll   0x05 QUERY$", text, re.MULTILINE)  # hidden in the view, kept in the log


def test_a_burst_of_records_reaches_the_view_in_one_batch(qtbot, panel, context) -> None:
    inserts: list[tuple[int, int]] = []
    panel.model.rowsInserted.connect(lambda _parent, first, last: inserts.append((first, last)))
    now = time.monotonic()
    for i in range(300):
        context.bridge.traffic.emit(Traffic(now, Direction.OUT, f"P=J{i % 6 + 1}\r\n".encode(), Origin.USER))
    qtbot.waitUntil(lambda: panel.model.rowCount() == 300, timeout=5000)
    assert inserts == [(0, 299)]


def test_the_console_disables_sending_when_the_session_closes(qtbot, panel, context, tmp_path) -> None:
    _connect(qtbot, context, tmp_path)
    qtbot.waitUntil(panel.command.isEnabled, timeout=5000)
    assert panel.send_button.isEnabled()
    context.session.disconnect()
    qtbot.waitUntil(lambda: not panel.command.isEnabled(), timeout=5000)
    assert not panel.send_button.isEnabled()
    assert context.session.state is SessionState.DISCONNECTED


def test_the_view_keeps_the_newest_records_up_to_its_capacity(qtbot) -> None:
    splitter = TrafficSplitter()
    model = TrafficModel(clock_offset=0.0, capacity=1_000)
    model.set_hide_polls(True)
    view = TrafficView(model)
    qtbot.addWidget(view)
    for batch in range(40):
        records = []
        for i in range(50):
            n = batch * 50 + i
            origin = Origin.POLL if n % 2 else Origin.USER
            records.append(Traffic(float(n), Direction.OUT, f"G00 J1={n}\r\n".encode(), origin))
        view.append(splitter.feed_all(records, "gbk"))
    assert model.total == 1_000  # records 1000 … 1999
    assert model.rowCount() == 500  # the user's half of them
    assert model.row_text(0).endswith("J1=1000") and model.row_text(499).endswith("J1=1998")
    model.set_hide_polls(False)
    assert model.rowCount() == 1_000
    assert model.row_text(0).endswith("J1=1000") and model.row_text(1).endswith("J1=1001")


def test_a_log_folder_that_cannot_be_made_is_reported(qtbot, context, tmp_path) -> None:
    blocker = tmp_path / "a file"
    blocker.write_text("")
    panel = ConsolePanel(context, log_folder=blocker / "log")
    qtbot.addWidget(panel)
    assert panel.traffic_log is None
    assert "traffic log" in panel.message.text()
    panel.shutdown()


def test_the_console_speaks_chinese(qtbot, context, tmp_path) -> None:
    app = QApplication.instance()
    translator = QTranslator()
    with as_file(resource("translations/robotanno_zh_CN.qm")) as qm:
        assert translator.load(str(qm))
    app.installTranslator(translator)
    try:
        panel = ConsolePanel(context, log_folder=tmp_path / "log")
        qtbot.addWidget(panel)
        assert panel.send_button.text() == "发送"
        assert panel.open_log_folder_action.text() == "打开日志文件夹"
        panel.shutdown()
    finally:
        app.removeTranslator(translator)


def test_a_line_left_unfinished_by_a_lost_link_ends_with_it(qtbot, panel, context) -> None:
    now = time.monotonic()
    context.bridge.traffic.emit(Traffic(now, Direction.IN, b"VE=1"))
    context.bridge.state_changed.emit(StateChanged(SessionState.LOST, "read failed"))
    assert _rows(panel)[-1].endswith("IN         VE=1")
    context.bridge.traffic.emit(Traffic(now, Direction.IN, b"0\r\n"))
    qtbot.waitUntil(lambda: panel.model.rowCount() == 2, timeout=5000)
    assert _rows(panel)[-1].endswith("IN         0")
