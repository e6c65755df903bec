"""The console dock: every byte in and out with time stamps, filters, search, a command line, save and log.

Traffic arrives one signal per record at up to ~300 records/s; the panel only collects records and a
50 ms timer splits them and hands the batch to the view in one insertion (views pull on a timer).

Command line syntax: a line is sent as typed (CR LF added); `!NAME` or `!0xNN` sends a control byte
alone (`!DEBUG`, `!0x05`, `!STOP`).
"""

from __future__ import annotations

import contextlib
import logging
import re
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

from PySide6.QtCore import QCoreApplication, QStandardPaths, Qt, QTimer, Signal, Slot
from PySide6.QtGui import QAction, QKeyEvent, QKeySequence
from PySide6.QtWidgets import (
    QCheckBox,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from app.device.events import StateChanged
from app.device.link import Traffic
from app.device.messages import ControlByte, Mode
from app.device.traffic_format import RowFormatter, TrafficSplitter
from app.robot.params.atomic_file import write_atomic
from app.ui.context import StudioContext
from app.ui.language import message_language
from app.ui.settings import CONSOLE_HIDE_POLLS, CONSOLE_HISTORY
from app.ui.traffic_log import LogFolderOpener, TrafficLog, default_log_folder
from app.widgets.traffic_view import TrafficModel, TrafficView

FLUSH_MS = 50
UNFINISHED_WAIT_S = 0.3  # a line still without its end after this long is shown as it is
HISTORY_CAP = 200
# Closing the window waits this long for a save, then for the log writer: under a second in all.
SAVE_WAIT_S = 0.3
LOG_STOP_WAIT_S = 0.4
CONTROL_PREFIX = "!"
_CONTROL_VALUE = re.compile(r"0X([0-9A-F]{1,2})")
# Hold-jogs and swings run until a stop line: from the console nothing would stop them at a soft limit.
_HOLD_MOTION = re.compile(r"(J[1-6][+\-<>]|T[XYZABC][+\-])", re.IGNORECASE)
# Mode bytes that start motion by themselves (reset, run, homing; also run's and homing's continue).
_MOVING_BYTES = frozenset({ControlByte.HOMING, ControlByte.RUN, ControlByte.RESET})
_log = logging.getLogger(__name__)


# --- the command line's language ------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class LineCommand:
    text: str


@dataclass(frozen=True, slots=True)
class ControlCommand:
    byte: ControlByte


@dataclass(frozen=True, slots=True)
class CommandRefused:
    message: str


ConsoleCommand = LineCommand | ControlCommand | CommandRefused


def control_byte_named(word: str) -> ControlByte | None:
    """`DEBUG`, `debug`, `soft-reset`, `0x14`: the control byte, or None where it names none."""
    key = word.strip().upper().replace("-", "_").replace(" ", "_")
    value = _CONTROL_VALUE.fullmatch(key)
    if value is not None:
        number = int(value.group(1), 16)
        return ControlByte(number) if number in ControlByte._value2member_map_ else None
    squeezed = key.replace("_", "")
    return next((b for b in ControlByte if b.name.replace("_", "") == squeezed), None)


def parse_command(text: str) -> ConsoleCommand | None:
    """What a typed command asks for; None for a blank one. Never raises: a bad one is CommandRefused."""
    stripped = text.strip()
    if not stripped:
        return None
    if not stripped.startswith(CONTROL_PREFIX):
        return LineCommand(stripped)
    word = stripped[len(CONTROL_PREFIX) :]
    byte = control_byte_named(word)
    if byte is not None:
        return ControlCommand(byte)
    names = " ".join(CONTROL_PREFIX + b.name for b in ControlByte)
    message = QCoreApplication.translate(
        "ConsolePanel", "{command} names no control byte: use one of {names}, or a value such as !0x05"
    )
    return CommandRefused(message.format(command=stripped, names=names))


class CommandHistory:
    """Commands sent, oldest first: capped, no repeat in a row; `older`/`newer` walk it like a shell."""

    def __init__(self, entries: Iterable[object] = (), cap: int = HISTORY_CAP) -> None:
        self._cap = cap
        # Entries come from a settings file a person may have edited: keep only non-empty text.
        self._entries = [e for e in entries if isinstance(e, str) and e][-cap:]
        self._pos = len(self._entries)
        self._draft = ""

    @property
    def entries(self) -> list[str]:
        return list(self._entries)

    def add(self, text: str) -> None:
        if text and (not self._entries or self._entries[-1] != text):
            self._entries.append(text)
            del self._entries[: -self._cap]
        self._pos = len(self._entries)
        self._draft = ""

    def older(self, current: str) -> str | None:
        """The entry before the one shown; `current` is kept as the draft when leaving it."""
        if self._pos == 0:
            return None
        if self._pos == len(self._entries):
            self._draft = current
        self._pos -= 1
        return self._entries[self._pos]

    def newer(self) -> str | None:
        """The entry after the one shown, then the draft; None at the draft already."""
        if self._pos >= len(self._entries):
            return None
        self._pos += 1
        return self._entries[self._pos] if self._pos < len(self._entries) else self._draft


class CommandLine(QLineEdit):
    """A line edit where Up and Down walk the command history."""

    def __init__(self, history: CommandHistory, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.history = history

    def keyPressEvent(self, event: QKeyEvent) -> None:
        if event.key() == Qt.Key.Key_Up:
            text = self.history.older(self.text())
        elif event.key() == Qt.Key.Key_Down:
            text = self.history.newer()
        else:
            super().keyPressEvent(event)
            return
        if text is not None:
            self.setText(text)
        event.accept()


# --- the panel -------------------------------------------------------------------------------------


class ConsolePanel(QWidget):
    """Built with the context; the main window puts it in a dock, `open_log_folder_action` in its Help menu,
    and calls `shutdown()` from its closeEvent (stops the log writer after writing what is queued)."""

    saved = Signal(str, int, str)  # path, records written, error ("" when written)
    _save_finished = Signal(str, int, str)  # emitted on the writer thread, delivered on the GUI thread

    def __init__(
        self, context: StudioContext, parent: QWidget | None = None, *, log_folder: Path | None = None
    ) -> None:
        super().__init__(parent)
        self._context = context
        self._clock_offset = time.time() - time.monotonic()
        self._splitter = TrafficSplitter()
        self._log_rows = RowFormatter(self._clock_offset)
        self._incoming: list[Traffic] = []
        self._save_threads: list[threading.Thread] = []

        self.model = TrafficModel(self._clock_offset, parent=self)
        self.model.set_hide_polls(context.settings.get(CONSOLE_HIDE_POLLS))
        self.view = TrafficView(self.model, self)
        self.view.setObjectName("console_traffic")

        self.hide_polls = QCheckBox(self.tr("Hide polls"), self)
        self.hide_polls.setToolTip(
            self.tr("Hide the mode queries (0x05) and position queries sent by polling, and their answers")
        )
        self.hide_polls.setChecked(self.model.hide_polls)
        self.hex_view = QCheckBox(self.tr("Hex"), self)
        self.hex_view.setToolTip(self.tr("Show the raw bytes in hexadecimal"))
        self.search = QLineEdit(self)
        self.search.setObjectName("console_search")
        self.search.setPlaceholderText(self.tr("Find"))
        self.search.setClearButtonEnabled(True)
        self.find_previous_button = QToolButton(self)
        self.find_previous_button.setArrowType(Qt.ArrowType.UpArrow)
        self.find_previous_button.setToolTip(self.tr("Find previous (Shift+F3)"))
        self.find_next_button = QToolButton(self)
        self.find_next_button.setArrowType(Qt.ArrowType.DownArrow)
        self.find_next_button.setToolTip(self.tr("Find next (F3)"))

        self.history = CommandHistory(context.settings.get(CONSOLE_HISTORY))
        self.command = CommandLine(self.history, self)
        self.command.setObjectName("console_command")
        self.command.setPlaceholderText(
            self.tr("Line to send, e.g. P=VE; a control byte with !, e.g. !DEBUG, !0x05, !STOP")
        )
        self.send_button = QPushButton(self.tr("Send"), self)
        self.message = QLabel(self)
        self.message.setObjectName("console_message")
        self.message.setWordWrap(True)

        self._make_actions()
        self._lay_out()
        self._open_log(log_folder if log_folder is not None else default_log_folder())

        self._flush_timer = QTimer(self)
        self._flush_timer.setSingleShot(True)
        self._flush_timer.setInterval(FLUSH_MS)
        self._flush_timer.timeout.connect(self._flush)

        self.hide_polls.toggled.connect(self._on_hide_polls)
        self.hex_view.toggled.connect(self.model.set_hex_view)
        self.search.textChanged.connect(self.model.set_highlight)
        self.search.returnPressed.connect(self.find_next)
        self.find_next_button.clicked.connect(self.find_next)
        self.find_previous_button.clicked.connect(self.find_previous)
        self.command.returnPressed.connect(self._on_command_entered)
        self.send_button.clicked.connect(self._on_command_entered)
        self._save_finished.connect(self._on_save_finished)
        context.bridge.traffic.connect(self._on_traffic)
        context.bridge.state_changed.connect(self._on_state)
        self._set_connected(context.session.state.is_open)

    def _make_actions(self) -> None:
        within = Qt.ShortcutContext.WidgetWithChildrenShortcut  # the editor keeps its own F3 and Ctrl+F
        self.copy_action = self.view.copy_action
        self.save_action = QAction(self.tr("Save console…"), self)
        self.save_action.setToolTip(self.tr("Save the records shown to a text file"))
        self.save_action.triggered.connect(self._ask_save)
        self.clear_action = QAction(self.tr("Clear console"), self)
        self.clear_action.triggered.connect(self.clear)
        self.find_action = QAction(self.tr("Find in console"), self)
        self.find_action.setShortcut(QKeySequence.StandardKey.Find)
        self.find_action.triggered.connect(self._focus_search)
        self.find_next_action = QAction(self.tr("Find next"), self)
        self.find_next_action.setShortcut(QKeySequence.StandardKey.FindNext)
        self.find_next_action.triggered.connect(self.find_next)
        self.find_previous_action = QAction(self.tr("Find previous"), self)
        self.find_previous_action.setShortcut(QKeySequence.StandardKey.FindPrevious)
        self.find_previous_action.triggered.connect(self.find_previous)
        for action in (self.find_action, self.find_next_action, self.find_previous_action):
            action.setShortcutContext(within)
            self.addAction(action)
        self.view.addActions([self.save_action, self.clear_action])

    def _lay_out(self) -> None:
        copy = QToolButton(self)
        copy.setDefaultAction(self.copy_action)
        save = QToolButton(self)
        save.setDefaultAction(self.save_action)
        clear = QToolButton(self)
        clear.setDefaultAction(self.clear_action)
        tools = QHBoxLayout()
        tools.setContentsMargins(0, 0, 0, 0)
        for widget in (self.hide_polls, self.hex_view):
            tools.addWidget(widget)
        tools.addWidget(self.search, 1)
        for widget in (self.find_previous_button, self.find_next_button, copy, save, clear):
            tools.addWidget(widget)
        entry = QHBoxLayout()
        entry.setContentsMargins(0, 0, 0, 0)
        entry.addWidget(self.command, 1)
        entry.addWidget(self.send_button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addLayout(tools)
        layout.addWidget(self.view, 1)
        layout.addLayout(entry)
        layout.addWidget(self.message)

    def _open_log(self, folder: Path) -> None:
        self._log_opener = LogFolderOpener(folder, self)
        self.open_log_folder_action = self._log_opener.action
        try:
            self.traffic_log: TrafficLog | None = TrafficLog(folder)
        except OSError as exc:
            self.traffic_log = None
            self._say(self.tr("The traffic log cannot be written: {error}").format(error=exc), error=True)

    # --- public -----------------------------------------------------------------------------------
    def confirm_motion(self, mode: Mode) -> bool:
        """Whether a raw mode byte that moves the arm (homing, run, reset) may go out. The main window
        puts the device panel's question here; alone, the console sends none of them."""
        return False

    def focus_command_line(self) -> None:
        self.command.setFocus(Qt.FocusReason.ShortcutFocusReason)
        self.command.selectAll()

    def send_command(self, text: str) -> bool:
        """Send what the command line holds; True where it went out (it is then kept in the history)."""
        command = parse_command(text)
        if command is None:
            return False
        session = self._context.session
        if isinstance(command, CommandRefused):
            return self._refuse(command.message)
        guarded = self._context.robot.guard.active
        if isinstance(command, LineCommand) and guarded and _HOLD_MOTION.fullmatch(command.text):
            message = self.tr(
                "{line} runs until stopped, and soft limits are off in the controller: use the jog panel"
            )
            return self._refuse(message.format(line=command.text))
        if isinstance(command, LineCommand):
            joints = session.positions.degrees(self._context.robot.parameters)
            refusal = self._context.robot.guard.check_line(command.text, joints)
            if refusal is not None:
                return self._refuse(refusal.message.pick(message_language()))
        moving = isinstance(command, ControlCommand) and command.byte in _MOVING_BYTES
        if moving and not self.confirm_motion(Mode(command.byte)):
            message = self.tr("Not sent: {line} moves the arm and was not confirmed")
            return self._refuse(message.format(line=text.strip()))
        try:
            if isinstance(command, ControlCommand):
                ticket = session.send_control(command.byte)
            else:
                ticket = session.send_line(command.text)
        except ValueError as exc:
            return self._refuse(self.tr("Not sent: {reason}").format(reason=exc))
        if ticket is None:
            return self._refuse(self.tr("Not sent: not connected"))
        entered = text.strip()
        self.history.add(entered)
        self._context.settings.set(CONSOLE_HISTORY, self.history.entries)
        self._say("")
        return True

    @Slot()
    def find_next(self) -> bool:
        return self._find(forward=True)

    @Slot()
    def find_previous(self) -> bool:
        return self._find(forward=False)

    @Slot()
    def clear(self) -> None:
        self.model.clear()

    def save_to(self, path: Path) -> None:
        """Write the records shown, with dates, to `path` on a small thread; `saved` tells the outcome. The
        file is replaced in one step, so a save cut short (the process ends) leaves the old one whole."""
        # Formatting 50,000 rows takes ~170 ms: done on the save thread, not here. A daemon: closing the
        # window waits for it only SAVE_WAIT_S.
        make_lines = self.model.text_maker(with_date=True)
        thread = threading.Thread(
            target=self._write_file, args=(Path(path), make_lines), name=f"console-save {path}", daemon=True
        )
        self._save_threads = [t for t in self._save_threads if t.is_alive()]
        self._save_threads.append(thread)
        thread.start()

    def shutdown(self) -> None:
        """For the main window's closeEvent: show and log what is still collected, finish a save, then
        stop the log writer (it writes what is queued and closes the file). Safe to call twice. Bounded in
        time: a save or a log writer held up by a slow disk goes on in the background (and is logged)."""
        self._flush_timer.stop()
        self._flush(final=True)
        self._join_save(SAVE_WAIT_S)
        if self.traffic_log is not None and not self.traffic_log.stop(LOG_STOP_WAIT_S):
            _log.warning("the traffic log is still being written; it goes on in the background")

    # --- traffic ----------------------------------------------------------------------------------
    @Slot(object)
    def _on_traffic(self, record: Traffic) -> None:
        self._incoming.append(record)
        if not self._flush_timer.isActive():
            self._flush_timer.start()

    @Slot()
    def _flush(self, final: bool = False) -> None:
        records, self._incoming = self._incoming, []
        encoding = self._context.session.encoding
        entries = self._splitter.feed_all(records, encoding)
        entries += self._splitter.flush(encoding, None if final else time.monotonic() - UNFINISHED_WAIT_S)
        if entries:
            self.view.append(entries)
            if self.traffic_log is not None:
                self.traffic_log.write(self._log_rows.row(e, with_date=True) for e in entries)
        if self._splitter.has_unfinished and not final:
            self._flush_timer.start()

    # --- slots ------------------------------------------------------------------------------------
    @Slot(object)
    def _on_state(self, event: StateChanged) -> None:
        self._set_connected(event.state.is_open)
        if not event.state.is_open:
            # The link is gone: a line it left unfinished ends here, not in the next connection's bytes.
            self._flush(final=True)
            self._splitter = TrafficSplitter()

    def _set_connected(self, connected: bool) -> None:
        self.command.setEnabled(connected)
        self.send_button.setEnabled(connected)

    @Slot()
    def _on_command_entered(self) -> None:
        if self.send_command(self.command.text()):
            self.command.clear()

    @Slot(bool)
    def _on_hide_polls(self, hide: bool) -> None:
        self.view.set_hide_polls(hide)
        self._context.settings.set(CONSOLE_HIDE_POLLS, hide)

    @Slot()
    def _focus_search(self) -> None:
        self.search.setFocus(Qt.FocusReason.ShortcutFocusReason)
        self.search.selectAll()

    @Slot()
    def _ask_save(self) -> None:
        folder = QStandardPaths.writableLocation(QStandardPaths.StandardLocation.DocumentsLocation)
        name = datetime.now().strftime("traffic-%Y%m%d-%H%M%S.txt")
        path, _ = QFileDialog.getSaveFileName(
            self,
            self.tr("Save console"),
            str(Path(folder) / name),
            self.tr("Text files (*.txt);;All files (*)"),
        )
        if path:
            self.save_to(Path(path))

    @Slot(str, int, str)
    def _on_save_finished(self, path: str, count: int, error: str) -> None:
        if error:
            self._say(self.tr("Not saved: {error}").format(error=error), error=True)
        else:
            self._say(self.tr("{count} records saved to {path}").format(count=count, path=path))
        self.saved.emit(path, count, error)

    # --- helpers ----------------------------------------------------------------------------------
    def _find(self, forward: bool) -> bool:
        term = self.search.text()
        if not term:
            return False
        found = self.view.find(term, forward)
        self._say("" if found else self.tr("Not found: {text}").format(text=term))
        return found

    def _refuse(self, message: str) -> bool:
        self._say(message, error=True)
        return False

    def _say(self, text: str, error: bool = False) -> None:
        self.message.setText(text)
        self.message.setStyleSheet("color: #b71c1c;" if error else "")

    def _write_file(self, path: Path, make_lines: Callable[[], list[str]]) -> None:
        """On the save thread: no widget is touched here, the outcome goes back through a signal."""
        lines = make_lines()
        count = len(lines)
        try:
            write_atomic(path, "".join(line + "\n" for line in lines).encode("utf-8"), keep_backup=False)
            error = ""
        except OSError as exc:
            error = f"{path}: {exc.strerror or exc}"
        with contextlib.suppress(RuntimeError):  # the panel was deleted while the file was being written
            self._save_finished.emit(str(path), count, error)

    def _join_save(self, timeout: float) -> None:
        threads, self._save_threads = self._save_threads, []
        deadline = time.monotonic() + timeout
        for thread in threads:
            thread.join(max(0.0, deadline - time.monotonic()))
            if thread.is_alive():  # the file is replaced only once complete: never a half-written one
                _log.warning("%s still runs; it goes on in the background", thread.name)
