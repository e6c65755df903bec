"""The run monitor: the editor of the running program marks the line the controller echoes (RCM=1), and a
small run toolbar above the editor holds pause, continue and stop.

The console needs nothing from here: it shows every byte received already, PRINT output (`V1=7`) and
lines of no known kind included, so they are not shown a second time. The toolbar's buttons are the Device
panel's own (clicked through, their enabled state and tooltips mirrored): the rules of what may be sent
when, and any confirmation, stay in one place."""

from __future__ import annotations

from collections.abc import Callable

from PySide6.QtCore import QEvent, QObject, Signal, Slot
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QAbstractButton, QHBoxLayout, QToolBar, QToolButton, QWidget

from app.device.messages import EchoLine, Message, Mode, TeachPosition, Unknown
from app.editor.documents import DocumentTabs
from app.editor.program_editor import ProgramEditor
from app.editor.run_follower import RunFollower
from app.ui.session_bridge import SessionBridge
from app.widgets.elided_label import ElidedLabel

# Echoes arrive in these modes. The mode is learned by polling, so the first echoes of a run come while
# the session still knows idle: only modes that never echo program lines (debug's teach output looks
# like an echo) keep the monitor out.
_NOT_RUNNING = frozenset({Mode.DEBUG, Mode.FILE, Mode.RESET})
RUNNING = frozenset({Mode.RUN, Mode.HOMING})

EditorChoice = Callable[[Mode | None], ProgramEditor | None]


def running_editor(documents: DocumentTabs, mode: Mode | None) -> ProgramEditor | None:
    """The tab the run monitor follows: the one holding the running file (oq in homing mode, else the run
    file T_0, also called ST), or the current tab where no tab holds it."""
    for slot in ("OQ",) if mode is Mode.HOMING else ("T_0", "ST"):
        document = documents.document_for_slot(slot)
        if document is not None:
            return document.editor
    return documents.current_editor()


class RunMonitor(QObject):
    """Follows the echoes on `bridge` in the editor `editor_for(mode)` names (mode: run, homing, or not yet
    known at the very start of a run); `line_followed(n)` each time line n is marked, `line_followed(None)`
    when the mark goes: once the controller is known to have left run or homing mode."""

    line_followed = Signal(object)  # int | None

    def __init__(
        self, bridge: SessionBridge, editor_for: EditorChoice, parent: QObject | None = None
    ) -> None:
        super().__init__(parent)
        self._editor_for = editor_for
        self._mode: Mode | None = None
        self._editor: ProgramEditor | None = None
        self._follower: RunFollower | None = None
        self._revision = -1
        self.echoes = 0  # echoes seen in this run
        bridge.mode_changed.connect(self._on_mode)
        bridge.message_received.connect(self._on_message)

    @property
    def editor(self) -> ProgramEditor | None:
        """The editor that shows the run (None before the first echo)."""
        return self._editor

    @property
    def line(self) -> int | None:
        return self._follower.line if self._follower is not None else None

    def clear(self) -> None:
        """The mark taken away; the next echo starts a new run."""
        marked = self._editor is not None and self._editor.view.run_line() is not None
        if self._editor is not None:
            self._editor.view.show_run_line(None)
        self._editor = None
        self._follower = None
        self.echoes = 0
        if marked:
            self.line_followed.emit(None)

    @Slot(object)
    def _on_mode(self, mode: Mode | None) -> None:
        was_running = self._mode in RUNNING
        self._mode = mode
        if was_running and mode not in RUNNING:
            self.clear()

    @Slot(object)
    def _on_message(self, message: Message) -> None:
        if self._mode in _NOT_RUNNING or not isinstance(message, EchoLine | TeachPosition | Unknown):
            return
        self.echoes += 1
        follower = self._follower_for(self._editor_for(self._mode))
        if follower is None:
            return
        line = follower.follow(message.text)
        if line is not None:
            assert self._editor is not None
            self._editor.view.show_run_line(line)
            self.line_followed.emit(line)

    @Slot()
    def _on_editor_destroyed(self) -> None:
        self._editor = None
        self._follower = None

    def _follower_for(self, editor: ProgramEditor | None) -> RunFollower | None:
        if editor is not self._editor:
            if self._editor is not None:
                self._editor.view.show_run_line(None)
                self._editor.destroyed.disconnect(self._on_editor_destroyed)
            self._editor, self._follower = editor, None
            if editor is not None:
                editor.destroyed.connect(self._on_editor_destroyed)  # its tab closed during the run
        if editor is None:
            return None
        revision = editor.view.document().revision()
        if self._follower is None or revision != self._revision:
            # Edited during the run: the lines moved, the next echo is looked for in the whole text.
            self._follower = RunFollower(editor.text())
            self._revision = revision
        return self._follower


class _MirrorButton(QToolButton):
    """Clicks `source` and shows its enabled state and tooltip as they change."""

    def __init__(self, source: QAbstractButton, text: str, parent: QWidget) -> None:
        super().__init__(parent)
        self._source = source
        self.setText(text)
        self.clicked.connect(source.click)
        source.installEventFilter(self)
        self._sync()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if watched is self._source and event.type() in (QEvent.Type.EnabledChange, QEvent.Type.ToolTipChange):
            self._sync()
        return False

    def _sync(self) -> None:
        self.setEnabled(self._source.isEnabled())
        self.setToolTip(self._source.toolTip())


class RunToolbar(QWidget):
    """One row above the editor: Pause (F7), Continue (F8), Stop (to idle), and the line executing."""

    def __init__(
        self,
        pause: QAbstractButton,
        resume: QAbstractButton,
        stop: QAbstractButton,
        monitor: RunMonitor,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("run_toolbar")
        # The keys belong to the window's Controller menu: a second shortcut here would be ambiguous.
        self.pause = _MirrorButton(pause, self.tr("Pause (F7)"), self)
        self.resume = _MirrorButton(resume, self.tr("Continue (F8)"), self)
        self.stop = _MirrorButton(stop, self.tr("Stop"), self)
        self.line = ElidedLabel(parent=self)
        self.line.setObjectName("run_line")
        # A tool bar folds the buttons that do not fit into its » menu: the row never widens the workspace,
        # which on a laptop would squeeze the docks beside it.
        self.buttons = QToolBar(self)
        self.buttons.setObjectName("run_buttons")
        for button in (self.pause, self.resume, self.stop):
            self.buttons.addWidget(button)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(2, 0, 2, 0)
        layout.addWidget(self.buttons, 1)  # the buttons first; the line's text takes what is left
        layout.addWidget(self.line)
        self._monitor = monitor
        monitor.line_followed.connect(self._show_line)
        self._show_line(None)

    def add_action(self, action: QAction, text: str) -> QToolButton:
        """A button for a window action (upload, try on simulator) at the row's end, at hand in the editor;
        `text` short: the row must not widen the workspace on a laptop (the action's tooltip says more)."""
        button = QToolButton(self)
        button.setText(text)
        button.clicked.connect(action.trigger)

        def sync() -> None:
            button.setEnabled(action.isEnabled())
            button.setToolTip(action.toolTip())

        action.changed.connect(sync)  # same thread, both owned by the window: a plain callable is safe here
        sync()
        self.buttons.addWidget(button)
        return button

    @Slot(object)
    def _show_line(self, line: int | None) -> None:
        self.line.setText("" if line is None else self.tr("Executing line {line}").format(line=line))
