"""What the editor repaints: a key the line it changed, the colouring pass only what it colours in view."""

from __future__ import annotations

from PySide6.QtCore import QEvent, QObject, QRect
from PySide6.QtGui import QTextCursor

from app.editor.program_editor import ProgramEditor

LINE = "G00 J1=10.5 J2=-20 J3=30 J4=0 J5=45 J6=90"


class _Paints(QObject):
    """The rectangles of a widget's paint events."""

    def __init__(self, widget) -> None:
        super().__init__(widget)
        self.rects: list[QRect] = []
        widget.installEventFilter(self)

    def eventFilter(self, watched, event) -> bool:
        if event.type() == QEvent.Type.Paint:
            self.rects.append(event.rect())
        return False


def _shown(qtbot, text: str) -> ProgramEditor:
    editor = ProgramEditor()
    qtbot.addWidget(editor)
    editor.resize(800, 500)
    editor.set_text(text)
    editor.show()
    qtbot.waitExposed(editor)
    editor.activateWindow()
    editor.view.setFocus()
    qtbot.waitUntil(editor.view.hasFocus)  # a window made active repaints whole: before what is measured
    return editor


def _formats(editor: ProgramEditor, number: int) -> list[tuple[int, int]]:
    return [(r.start, r.length) for r in editor.view.document().findBlockByNumber(number).layout().formats()]


def test_a_key_in_a_coloured_line_repaints_that_line_alone(qtbot) -> None:
    editor = _shown(qtbot, "\n".join([LINE] * 300))
    view = editor.view
    view.go_to_line(10)
    view.moveCursor(QTextCursor.MoveOperation.NextWord)  # early in the line: the worst case in Qt
    qtbot.waitUntil(lambda: not editor.highlighter.in_progress)
    view.viewport().repaint()  # what is due to be painted, painted now
    paints = _Paints(view.viewport())
    qtbot.keyClick(view, "7")
    qtbot.waitUntil(lambda: paints.rects != [])
    line = view.fontMetrics().height()
    assert max(r.height() for r in paints.rects) <= 2 * line, [(r.y(), r.height()) for r in paints.rects]
    text = view.document().findBlockByNumber(9).text()
    assert text.startswith("G00 7J1=")
    expected = [(r.start, r.length) for r in editor.highlighter._format_ranges(text)]
    assert _formats(editor, 9) == expected  # coloured anew all the same


def test_the_pass_repaints_only_what_it_colours_in_view(qtbot) -> None:
    lines = 20000
    editor = _shown(qtbot, "\n".join([LINE] * lines))
    view = editor.view
    assert editor.highlighter.in_progress
    view.viewport().repaint()  # the first screen, coloured with the text
    paints = _Paints(view.viewport())
    qtbot.waitUntil(lambda: not editor.highlighter.in_progress, timeout=20000)
    assert _formats(editor, lines - 1) != []
    # The slices were all below the first screen (coloured with the text): none repainted the view.
    assert all(r.height() <= 2 * view.fontMetrics().height() for r in paints.rects)  # a cursor's blink

    editor.set_text("\n".join([LINE] * lines))
    view.go_to_line(lines)  # the end, which the pass reaches last
    view.viewport().repaint()  # shown uncoloured: the pass starts after that first paint
    assert editor.highlighter.in_progress and _formats(editor, lines - 1) == []
    paints.rects.clear()
    qtbot.waitUntil(lambda: not editor.highlighter.in_progress, timeout=20000)
    qtbot.waitUntil(lambda: any(r.height() >= view.viewport().height() // 2 for r in paints.rects))


def test_lines_deleted_above_where_the_pass_goes_on_leave_none_uncoloured(qtbot) -> None:
    lines = 5000
    editor = _shown(qtbot, "\n".join(f"G00 J1={n}" for n in range(lines)))
    assert editor.highlighter.in_progress
    cursor = QTextCursor(editor.view.document())
    cursor.setPosition(
        editor.view.document().findBlockByNumber(100).position(), QTextCursor.MoveMode.KeepAnchor
    )
    cursor.removeSelectedText()  # lines 0-99 (coloured), before the pass has gone on
    qtbot.waitUntil(lambda: not editor.highlighter.in_progress, timeout=20000)
    assert [n for n in range(lines - 100) if _formats(editor, n) == []] == []


def test_a_short_text_after_a_long_one_is_coloured_whole_at_once(qtbot) -> None:
    editor = _shown(qtbot, "\n".join([LINE] * 5000))
    assert editor.highlighter.in_progress
    editor.set_text("\n".join([LINE] * 100))  # while the long one's pass has lines to go
    assert not editor.highlighter.in_progress
    assert all(_formats(editor, n) for n in range(100))


def test_typing_within_a_line_leaves_the_selections_as_they_are(qtbot) -> None:
    editor = _shown(qtbot, "\n".join([LINE] * 50))
    view = editor.view
    view.go_to_line(10)
    handed: list[int] = []
    set_selections = view.setExtraSelections
    view.setExtraSelections = lambda selections: (handed.append(len(selections)), set_selections(selections))
    qtbot.keyClicks(view, "G08")
    assert handed == []  # the line's highlight and the underlines move with the text by themselves
    assert view.extraSelections()[0].cursor.block().blockNumber() == 9
    qtbot.keyClick(view, "\r")
    assert handed != []
    assert view.extraSelections()[0].cursor.block().blockNumber() == 10  # the highlight follows
