"""The parameter form's editor of one value: a number, a motor direction or a flag, with its findings."""

from __future__ import annotations

import html

from PySide6.QtCore import QEvent, QObject, QRectF, Qt, QTimer, Signal, Slot
from PySide6.QtGui import QColor, QFocusEvent, QPainter, QPaintEvent, QPen, QWheelEvent
from PySide6.QtWidgets import (
    QComboBox,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from app.findings import Finding
from app.robot.params.field_info import FieldInfo
from app.robot.params.risk import RiskyChange
from app.robot.params.value_text import parse_number

ERROR_COLOR = QColor("#c62828")
WARNING_COLOR = QColor("#b26a00")
TYPING_PAUSE_MS = 250  # a value is checked this long after the last key, as well as on Enter and leaving
_GREY = "color: #6b6b6b;"
_ERROR_STYLE = "color: #c62828;"
_AMBER_STYLE = "color: #b26a00;"


class MarkFrame(QWidget):
    """Holds an input and draws a frame around it in the colour of its mark (none: no frame). Painted by
    hand rather than by a style sheet, which would change how the input inside it looks."""

    def __init__(self, inner: QWidget, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._color: QColor | None = None
        self._dashed = False
        layout = QHBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addWidget(inner)

    def set_mark(self, color: QColor | None, dashed: bool = False) -> None:
        if color != self._color or dashed != self._dashed:
            self._color, self._dashed = color, dashed
            self.update()

    def mark(self) -> QColor | None:
        return self._color

    def paintEvent(self, event: QPaintEvent) -> None:
        if self._color is None:
            return
        painter = QPainter(self)
        pen = QPen(self._color, 2, Qt.PenStyle.DashLine if self._dashed else Qt.PenStyle.SolidLine)
        painter.setPen(pen)
        painter.drawRoundedRect(QRectF(self.rect()).adjusted(1, 1, -1, -1), 3, 3)


class FieldEditor(QWidget):
    """One listed key: its label with the key in small grey, the input, the unit, the vendor's default and
    the range, and below them the findings on it and the consequence of a risky change. `compact` stacks
    label and input for three editors side by side (a joint's limits)."""

    edited = Signal(str, str)  # key, the value text as typed or chosen
    focused = Signal(str)
    wide_input = False

    def __init__(self, info: FieldInfo, lang: str, compact: bool = False, parent: QWidget | None = None):
        super().__init__(parent)
        self.key = info.key
        self.info = info
        self._lang = lang
        self._findings: list[Finding] = []
        self._risk: RiskyChange | None = None
        self.focus_reason = Qt.FocusReason.OtherFocusReason  # how the input last took the focus
        self._meaning = info.meaning.pick(lang)
        label = html.escape(info.label.pick(lang))
        self.name_label = QLabel(f'{label} <span style="{_GREY} font-size: small;">{info.key}</span>', self)
        self.name_label.setTextFormat(Qt.TextFormat.RichText)
        self.name_label.setWordWrap(True)
        self.unit_label = QLabel(info.unit, self)
        self.details = _small_label(self._details_text(), self)
        self.problem = _small_label("", self)
        self.problem.hide()
        self.risk_line = _small_label("", self)
        self.risk_line.setStyleSheet(_AMBER_STYLE)
        self.risk_line.hide()
        self.input = self._make_input()
        self.input.installEventFilter(self)
        self.frame = MarkFrame(self.input, self)
        self.buttons = QHBoxLayout()
        self.buttons.setContentsMargins(0, 0, 0, 0)
        if compact:
            self._lay_out_compact()
        else:
            self._lay_out_row()
        self._update_tooltips()

    # --- what subclasses provide -----------------------------------------------------------------
    def _make_input(self) -> QWidget:
        raise NotImplementedError

    def show_value(self, value: str | None) -> None:
        """The document's value text (None: the key is missing); never emits `edited`."""
        raise NotImplementedError

    # --- findings and risk -----------------------------------------------------------------------
    def show_findings(self, findings: list[Finding]) -> None:
        if findings == self._findings:
            return
        self._findings = list(findings)
        text = self.problem_text()
        self.problem.setText(text)
        self.problem.setStyleSheet(_ERROR_STYLE if self.marked_error() else _AMBER_STYLE)
        self.problem.setVisible(bool(text))
        self._update_mark()

    def show_risk(self, risk: RiskyChange | None) -> None:
        if risk == self._risk:
            return
        self._risk = risk
        if risk is None:
            self.risk_line.hide()
        else:
            self.risk_line.setText(self._risk_text())
            self.risk_line.show()
        self._update_mark()
        self._update_tooltips()

    def problem_text(self) -> str:
        """The findings on this field, one a line ("" where none)."""
        return "\n".join(f"{f.code}: {f.message.pick(self._lang)}" for f in self._findings)

    def marked_error(self) -> bool:
        return any(f.is_error for f in self._findings)

    def marked_warning(self) -> bool:
        return bool(self._findings) and not self.marked_error()

    def marked_risky(self) -> bool:
        return self._risk is not None

    def risk(self) -> RiskyChange | None:
        return self._risk

    def add_button(self, button: QWidget) -> None:
        """A button after the unit (the pulses helper's "…")."""
        self.buttons.addWidget(button)

    # --- internals -------------------------------------------------------------------------------
    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if watched is self.input and event.type() == QEvent.Type.FocusIn:
            assert isinstance(event, QFocusEvent)
            self.focus_reason = event.reason()
            self.focused.emit(self.key)
        return super().eventFilter(watched, event)

    def _details_text(self) -> str:
        parts = []
        default = self.info.default
        if default is not None:
            index = _choice_index(self.info, default)
            if index is not None:
                default = f"{default} ({self.info.choices[index][1].pick(self._lang)})"
            parts.append(self.tr("default {value}").format(value=default))
        if self.info.range is not None:
            parts.append(self.info.range.pick(self._lang))
        return " · ".join(parts)

    def _risk_text(self) -> str:
        consequence = "" if self._risk is None else self._risk.consequence.pick(self._lang)
        return self.tr("Risky change: {consequence}").format(consequence=consequence)

    def _not_a_choice(self, value: str | None) -> str:
        """How a direction or flag shows a value that is none of its choices."""
        return self.tr("missing") if value is None else self.tr("invalid: {value}").format(value=value)

    def _update_mark(self) -> None:
        if self.marked_error():
            self.frame.set_mark(ERROR_COLOR)
        elif self._findings:
            self.frame.set_mark(WARNING_COLOR)
        elif self._risk is not None:
            self.frame.set_mark(WARNING_COLOR, dashed=True)
        else:
            self.frame.set_mark(None)
        self.name_label.setStyleSheet(_AMBER_STYLE if self._risk is not None else "")

    def _update_tooltips(self) -> None:
        tip = self._meaning
        if self._risk is not None:
            tip += "\n\n" + self._risk_text()
        self.name_label.setToolTip(tip)
        self.input.setToolTip(tip)

    def _lay_out_row(self) -> None:
        grid = QGridLayout(self)
        grid.setContentsMargins(0, 0, 0, 2)
        grid.setHorizontalSpacing(6)
        grid.setVerticalSpacing(0)
        grid.addWidget(self.name_label, 0, 0)
        if self.wide_input:
            # Choices in plain words are long: the input gets a line of its own.
            grid.addWidget(self.frame, 1, 0, 1, 4)
        else:
            grid.addWidget(self.frame, 0, 1)
            grid.addWidget(self.unit_label, 0, 2)
            grid.addLayout(self.buttons, 0, 3)
        grid.addWidget(self.details, 2, 0, 1, 4)
        grid.addWidget(self.problem, 3, 0, 1, 4)
        grid.addWidget(self.risk_line, 4, 0, 1, 4)
        grid.setColumnStretch(0, 1)

    def _lay_out_compact(self) -> None:
        box = QVBoxLayout(self)
        box.setContentsMargins(0, 0, 0, 2)
        box.setSpacing(0)
        box.addWidget(self.name_label)
        row = QHBoxLayout()
        row.setSpacing(4)
        row.addWidget(self.frame)  # the input's width: a risky mark's frame hugs it, the unit beside it
        row.addWidget(self.unit_label)
        row.addLayout(self.buttons)
        row.addStretch(1)
        box.addLayout(row)
        box.addWidget(self.details)
        box.addWidget(self.problem)
        box.addWidget(self.risk_line)
        box.addStretch(1)


class NumberEditor(FieldEditor):
    """A number as the text the file holds. No validator: whatever is typed reaches the document, so a
    full-width digit gets its R003 on this field rather than being silently refused by the input."""

    def _make_input(self) -> QWidget:
        self.line_edit = QLineEdit(self)
        self.line_edit.setFixedWidth(self.fontMetrics().horizontalAdvance("0") * 11 + 10)
        self.line_edit.setPlaceholderText(self.tr("missing"))
        self._sent = ""  # the text last shown from the document or handed on: what an edit is measured by
        self._typing = False  # typed into since the field took focus or last Enter
        self._pause = QTimer(self)
        self._pause.setSingleShot(True)
        self._pause.setInterval(TYPING_PAUSE_MS)
        self._pause.timeout.connect(self._hand_on)
        self.line_edit.textEdited.connect(self._on_text_edited)
        self.line_edit.returnPressed.connect(self._on_return)
        self.line_edit.editingFinished.connect(self._hand_on)
        return self.line_edit

    def show_value(self, value: str | None) -> None:
        if self._typing and self.line_edit.hasFocus():
            return  # the technician's text stands until it is handed on; the document follows it
        shown = "" if value is None else value
        self._sent = shown
        if self.line_edit.text() == shown:
            return
        if self.line_edit.hasFocus():
            position = self.line_edit.cursorPosition()
            self.line_edit.setText(shown)
            self.line_edit.setCursorPosition(min(position, len(shown)))
        else:
            self.line_edit.setText(shown)

    def flush(self) -> None:
        """Hand on a value still waiting for its pause at once."""
        if self._pause.isActive():
            self._hand_on()

    def enter(self, text: str) -> None:
        """Put a value in as if typed and confirmed (the pulses helper's result)."""
        self._pause.stop()
        self.line_edit.setText(text)
        self._hand_on()

    def eventFilter(self, watched: QObject, event: QEvent) -> bool:
        if watched is self.line_edit and event.type() == QEvent.Type.FocusOut:
            self._typing = False
            self._hand_on()
        return super().eventFilter(watched, event)

    @Slot(str)
    def _on_text_edited(self, _text: str) -> None:
        self._typing = True
        self._pause.start()

    @Slot()
    def _on_return(self) -> None:
        self._typing = False
        self._hand_on()

    @Slot()
    def _hand_on(self) -> None:
        self._pause.stop()
        text = self.line_edit.text()
        if text == self._sent:
            return
        self._sent = text
        self.edited.emit(self.key, text)


class DirectionEditor(FieldEditor):
    """±1 as a toggle button: "+1 forward" / "−1 reversed"; a click turns to the other value."""

    def _make_input(self) -> QWidget:
        self.toggle = QPushButton(self)
        self.toggle.setCheckable(True)
        self.toggle.setMinimumWidth(self.fontMetrics().horizontalAdvance("−1 reversed") + 24)
        self.toggle.clicked.connect(self._on_clicked)
        self._value: str | None = None
        return self.toggle

    def show_value(self, value: str | None) -> None:
        self._value = value
        index = _choice_index(self.info, value)
        if index is None:
            shown = self._not_a_choice(value)
        else:
            choice, words = self.info.choices[index]
            shown = f"{_signed(choice)} {words.pick(self._lang)}"
        self.toggle.setText(shown)
        # Checked reads as "reversed": every choice after the first (the forward one).
        self.toggle.setChecked(index is not None and index > 0)

    @Slot()
    def _on_clicked(self) -> None:
        index = _choice_index(self.info, self._value)
        values = [choice for choice, _words in self.info.choices]
        chosen = values[0] if index is None else values[(index + 1) % len(values)]
        self.show_value(chosen)
        self.edited.emit(self.key, chosen)


class FlagEditor(FieldEditor):
    """A flag as a combo box of plain words; a value that is none of them gets an item naming it."""

    wide_input = True

    def _make_input(self) -> QWidget:
        self.combo = WheelSafeCombo(self)
        self.combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.combo.setMinimumContentsLength(16)
        self.combo.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self._filling = False
        self._shown = False
        self._value: str | None = None
        self.combo.currentIndexChanged.connect(self._on_index_changed)
        return self.combo

    def show_value(self, value: str | None) -> None:
        if self._shown and value == self._value:
            return
        self._shown, self._value = True, value
        self._filling = True
        try:
            self.combo.clear()
            index = _choice_index(self.info, value)
            if index is None:
                self.combo.addItem(self._not_a_choice(value), None)
            for choice, words in self.info.choices:
                self.combo.addItem(words.pick(self._lang), choice)
            self.combo.setCurrentIndex(0 if index is None else index)
        finally:
            self._filling = False

    @Slot(int)
    def _on_index_changed(self, index: int) -> None:
        if self._filling or index < 0:
            return
        chosen = self.combo.itemData(index)
        if chosen is None:
            return  # the item naming an invalid value: nothing to write
        self.edited.emit(self.key, chosen)


class WheelSafeCombo(QComboBox):
    """A combo box the mouse wheel changes only once it has the focus: scrolling the form past it with the
    wheel must scroll the form, not switch a protection off on the way."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)  # not WheelFocus: the wheel gives it no focus

    def wheelEvent(self, event: QWheelEvent) -> None:
        if self.hasFocus():
            super().wheelEvent(event)
        else:
            event.ignore()  # on to the scroll area


def _choice_index(info: FieldInfo, value: str | None) -> int | None:
    """Which choice a value text is: the same text, else the same number (`1.0` is `1`)."""
    if value is None:
        return None
    for i, (choice, _words) in enumerate(info.choices):
        if value.strip() == choice:
            return i
    number = parse_number(value)
    for i, (choice, _words) in enumerate(info.choices):
        if number is not None and number == parse_number(choice):
            return i
    return None


def _signed(choice: str) -> str:
    """`1` as +1, `-1` as −1 (the minus sign a reader expects)."""
    if choice.startswith("-"):
        return "−" + choice[1:]
    return choice if choice.startswith("+") else "+" + choice


def _small_label(text: str, parent: QWidget) -> QLabel:
    label = QLabel(text, parent)
    label.setTextFormat(Qt.TextFormat.PlainText)
    label.setWordWrap(True)
    font = label.font()
    font.setPointSizeF(font.pointSizeF() * 0.9)
    label.setFont(font)
    label.setStyleSheet(_GREY)
    return label
