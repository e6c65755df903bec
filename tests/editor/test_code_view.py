"""The code view: line numbers, the current line, `//` comments, go to line, zoom, finding marks."""

from __future__ import annotations

from PySide6.QtCore import QPoint, QPointF, Qt
from PySide6.QtGui import QTextCharFormat, QTextCursor, QTextFormat, QWheelEvent
from PySide6.QtWidgets import QApplication

from app.editor.code_view import CodeView
from app.findings import Finding, Fix, Severity, Text

PROGRAM = "G00 J1=10\nG00 J2=20\n\nG08 END\n"


def _view(qtbot, text: str = PROGRAM) -> CodeView:
    view = CodeView()
    qtbot.addWidget(view)
    view.setPlainText(text)
    view.resize(600, 400)
    return view


def _select_lines(view: CodeView, first: int, last: int) -> None:
    document = view.document()
    cursor = QTextCursor(document.findBlockByNumber(first - 1))
    end = document.findBlockByNumber(last - 1)
    cursor.setPosition(end.position() + end.length() - 1, QTextCursor.MoveMode.KeepAnchor)
    view.setTextCursor(cursor)


def test_the_gutter_makes_room_for_the_line_numbers(qtbot) -> None:
    view = _view(qtbot)
    narrow = view.gutter_width()
    assert view.viewportMargins().left() == narrow > 0
    view.setPlainText("\n".join(["G00 J1=1"] * 12000))
    assert view.gutter_width() > narrow  # five digits take more room than three
    assert view.viewportMargins().left() == view.gutter_width()


def test_the_current_line_is_highlighted_across_the_width(qtbot) -> None:
    view = _view(qtbot)
    view.go_to_line(2)
    current = view.extraSelections()[0]
    assert current.format.property(QTextFormat.Property.FullWidthSelection) is True
    assert current.cursor.block().blockNumber() == 1
    view.go_to_line(4)
    assert view.extraSelections()[0].cursor.block().blockNumber() == 3


def test_go_to_line_clamps_to_the_text(qtbot) -> None:
    view = _view(qtbot)
    view.go_to_line(3)
    assert view.textCursor().blockNumber() == 2
    view.go_to_line(99)
    assert view.textCursor().blockNumber() == view.blockCount() - 1
    view.go_to_line(0)
    assert view.textCursor().blockNumber() == 0
    view.go_to(2, 5)
    assert (view.textCursor().blockNumber(), view.textCursor().positionInBlock()) == (1, 4)


def test_toggle_comment_comments_the_selected_lines_and_undoes_in_one_step(qtbot) -> None:
    view = _view(qtbot, "G00 J1=10\n  G00 J2=20\n\nG08 END")
    _select_lines(view, 1, 3)
    view.toggle_comment()
    assert view.toPlainText() == "// G00 J1=10\n//   G00 J2=20\n\nG08 END"
    view.toggle_comment()
    assert view.toPlainText() == "G00 J1=10\n  G00 J2=20\n\nG08 END"
    view.toggle_comment()
    view.undo()
    assert view.toPlainText() == "G00 J1=10\n  G00 J2=20\n\nG08 END"


def test_toggle_comment_on_the_current_line_and_on_a_mixed_selection(qtbot) -> None:
    view = _view(qtbot, "G00 J1=10\n// G00 J2=20")
    view.go_to_line(1)
    view.toggle_comment()
    assert view.toPlainText() == "// G00 J1=10\n// G00 J2=20"
    view.toggle_comment()
    assert view.toPlainText() == "G00 J1=10\n// G00 J2=20"
    _select_lines(view, 1, 2)
    view.toggle_comment()  # one line is no comment yet: every line becomes one
    assert view.toPlainText() == "// G00 J1=10\n// // G00 J2=20"


def test_the_toggle_comment_shortcut(qtbot) -> None:
    view = _view(qtbot, "G00 J1=10")
    view.show()
    view.activateWindow()
    view.setFocus()
    qtbot.waitUntil(view.hasFocus)
    qtbot.keyClick(view, Qt.Key.Key_Slash, Qt.KeyboardModifier.ControlModifier)
    assert view.toPlainText() == "// G00 J1=10"


def test_zoom_with_the_keys_and_ctrl_wheel(qtbot) -> None:
    view = _view(qtbot)
    view.show()
    size = view.font().pointSizeF()
    view.zoom_in_action.trigger()
    assert view.zoom == 1 and view.font().pointSizeF() > size
    view.zoom_out_action.trigger()
    view.zoom_out_action.trigger()
    assert view.zoom == -1 and view.font().pointSizeF() < size
    view.zoom_reset_action.trigger()
    assert view.zoom == 0 and view.font().pointSizeF() == size
    assert [a.shortcut().toString() for a in (view.zoom_in_action, view.zoom_out_action)] == [
        "Ctrl+=",
        "Ctrl+-",
    ]
    wheel = QWheelEvent(
        QPointF(10, 10),
        QPointF(view.mapToGlobal(QPoint(10, 10))),
        QPoint(0, 0),
        QPoint(0, 120),
        Qt.MouseButton.NoButton,
        Qt.KeyboardModifier.ControlModifier,
        Qt.ScrollPhase.NoScrollPhase,
        False,
    )
    QApplication.sendEvent(view.viewport(), wheel)
    assert view.zoom == 1
    for _ in range(100):
        view.zoom_in()
    assert view.zoom == 24  # bounded


def _finding(line: int, col: int, severity: Severity, fix: Fix | None = None) -> Finding:
    return Finding("P999", severity, line, col, Text("x", "x"), fix)


def test_findings_are_wavy_underlines_and_gutter_marks(qtbot) -> None:
    view = _view(qtbot, "G00 J1=10\nG08 LABEL1：\nG00 J9=1")
    fix = Fix(2, 11, 12, ":", Text("x", "x"))
    view.show_findings(
        [
            _finding(2, 11, Severity.ERROR, fix),
            _finding(3, 5, Severity.WARNING),
            _finding(3, 1, Severity.ERROR),
            _finding(40, 1, Severity.ERROR),  # past the text (the text changed since): left out
        ]
    )
    assert view.marks() == {2: Severity.ERROR, 3: Severity.ERROR}
    assert view.underlines() == [
        (2, 10, 11, Severity.ERROR),  # the fix's columns: the full-width colon
        (3, 4, 6, Severity.WARNING),  # the token at the column: J9
        (3, 0, 3, Severity.ERROR),
    ]
    selections = view.extraSelections()
    wavy = QTextCharFormat(selections[1].format)
    assert wavy.underlineStyle() == wavy.UnderlineStyle.SpellCheckUnderline
    view.show_findings([])
    assert view.marks() == {} and view.underlines() == []
    assert len(view.extraSelections()) == 1  # the current line alone


def test_the_gutter_paints_a_bar_beside_a_line_with_an_error(qtbot) -> None:
    view = _view(qtbot, "G00 J1=10\nG00 J9=1")
    view.show()
    qtbot.waitExposed(view)
    view.show_findings([_finding(2, 5, Severity.ERROR)])
    image = view.gutter.grab().toImage()
    second_line = view.blockBoundingGeometry(view.document().findBlockByNumber(1))
    y = round(second_line.translated(view.contentOffset()).center().y())
    assert image.pixelColor(1, y).name() == "#d32f2f"
    first_line = round(view.blockBoundingGeometry(view.document().firstBlock()).center().y())
    assert image.pixelColor(1, first_line).name() != "#d32f2f"
