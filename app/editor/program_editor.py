"""One program's editor: the code view with its highlighter, the live check and the quick fixes."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import replace

from PySide6.QtCore import QEvent, QObject, QTimer, Signal, Slot
from PySide6.QtGui import QTextCursor
from PySide6.QtWidgets import QVBoxLayout, QWidget

from app.editor.code_view import CodeView
from app.editor.completion import ProgramCompleter
from app.editor.find_bar import FindBar
from app.editor.highlighter import ProgramHighlighter
from app.editor.hover_help import HoverHelp
from app.editor.live_check import DEBOUNCE_MS, CheckResult, LiveCheck
from app.findings import Finding, Fix
from app.program.fixes import apply_fixes
from app.robot.params.model import RobotParameters

PROGRESSIVE_FROM_LINES = 3000  # below, colouring the whole text at once takes 60 ms at most
# The pass starts after the first screen is painted (it would hold that paint up by a slice), or after
# this long where the editor is not shown (a tab behind another).
PASS_WAITS_FOR_PAINT_MS = 300


class ProgramEditor(QWidget):
    """A program's text, coloured and checked as it is typed; `findings_changed` after each check."""

    findings_changed = Signal(object)  # tuple[Finding, ...] of the text as it stands

    def __init__(self, parent: QWidget | None = None, debounce_ms: int = DEBOUNCE_MS) -> None:
        super().__init__(parent)
        self.view = CodeView(self)
        self.highlighter = ProgramHighlighter(self.view.document())
        self.live_check = LiveCheck(self.view.document(), self, debounce_ms)
        self.live_check.checked.connect(self._on_checked)
        self.highlighter.finished.connect(self.live_check.release)
        self.highlighter.coloured.connect(self.view.repaint_blocks)
        self._first_paint = _FirstPaint(self.view.viewport(), self.highlighter.start_pass)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.view)
        self.find_bar = FindBar(self.view, self, self)  # below the view: opening it does not move the text
        layout.addWidget(self.find_bar)
        self.completion = ProgramCompleter(self.view)
        self.hover_help = HoverHelp(self.view)
        self._added: dict[object, tuple[Finding, ...]] = {}  # others' findings (the path preview), by source

    @property
    def findings(self) -> tuple[Finding, ...]:
        """The findings of the latest check (of the text as it stands only where `live_check.current`)."""
        result = self.live_check.result
        own = result.findings if result is not None else ()
        known = {(f.code, f.line) for f in own}
        added = [f for found in self._added.values() for f in found if (f.code, f.line) not in known]
        return own + tuple(added)

    def add_findings(self, source: object, findings: Iterable[Finding]) -> None:
        """Findings `source` worked out for this text (the path preview's dry run), shown with the
        checker's until `source` adds others; one the checker reports too (code and line) is shown once."""
        self._added[source] = tuple(findings)
        self._show(self.findings)

    def set_text(self, text: str) -> None:
        """A new text (undo history cleared). A long one is coloured first screen first, the rest
        progressively: slower in all (each slice costs a turn of the event loop) but never a frozen window."""
        progressive = text.count("\n") >= PROGRESSIVE_FROM_LINES
        if progressive:
            self.live_check.hold()  # the first check after the colouring: both need the interpreter
        with self.highlighter.detached():
            self.view.setPlainText(text)
        if progressive:
            self.highlighter.colour_new_text(start_pass=False)
            self._first_paint.arm(PASS_WAITS_FOR_PAINT_MS)
        else:
            self.highlighter.colour_new_text(None)

    def text(self) -> str:
        return self.view.toPlainText()

    def set_parameters(self, params: RobotParameters | None) -> None:
        """The parameter file in use: its soft limits and reach feed the checks."""
        self.live_check.set_parameters(params)

    def apply_fixes(self, fixes: Iterable[Fix]) -> bool:
        """Apply fixes of the latest check as one step to undo; False (and nothing changed) where the text
        was edited since that check, as the fixes' columns may no longer hold."""
        if not self.live_check.current:
            return False
        by_line: dict[int, list[Fix]] = {}
        for fix in fixes:
            by_line.setdefault(fix.line, []).append(replace(fix, line=1))
        document = self.view.document()
        cursor = QTextCursor(document)
        cursor.beginEditBlock()
        for number, line_fixes in by_line.items():
            block = document.findBlockByNumber(number - 1)
            if not block.isValid():
                continue
            old = block.text()
            new = apply_fixes(old, line_fixes)  # one line's text: its fixes as line 1
            if new != old:
                cursor.setPosition(block.position())
                cursor.setPosition(block.position() + block.length() - 1, QTextCursor.MoveMode.KeepAnchor)
                cursor.insertText(new)
        cursor.endEditBlock()
        self.live_check.check_now()
        return True

    def go_to(self, line: int, col: int) -> None:
        """Put the cursor at a finding's place (the Problems panel's click)."""
        self.view.go_to(line, col)

    def fixes_like(self, finding: Finding) -> list[Fix]:
        """The fixes of every finding of the same code in the file (all full-width slips, say)."""
        return [f.fix for f in self.findings if f.code == finding.code and f.fix is not None]

    @Slot(object)
    def _on_checked(self, _result: CheckResult) -> None:
        self._show(self.findings)

    def _show(self, findings: tuple[Finding, ...]) -> None:
        self.view.show_findings(findings)
        self.findings_changed.emit(findings)


class _FirstPaint(QObject):
    """Calls `then` once after the next paint of `widget` (or after a timeout, whichever comes first)."""

    def __init__(self, widget: QWidget, then: Callable[[], None]) -> None:
        super().__init__(widget)
        self._widget = widget
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._fire)
        self._then = QTimer(self)  # after the paint, at the next turn of the event loop
        self._then.setSingleShot(True)
        self._then.setInterval(0)
        self._then.timeout.connect(then)

    def arm(self, timeout_ms: int) -> None:
        self._widget.installEventFilter(self)
        self._timer.start(timeout_ms)

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if event.type() == QEvent.Type.Paint:
            self._fire()
        return False

    @Slot()
    def _fire(self) -> None:
        self._widget.removeEventFilter(self)
        self._timer.stop()
        self._then.start()
