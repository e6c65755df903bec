"""The parameter form: every listed key of a Parameter.ini in its group, explained, checked and editable."""

from __future__ import annotations

from collections import defaultdict

from PySide6.QtCore import QSize, Qt, Signal, Slot
from PySide6.QtGui import QFont, QFontMetrics, QPalette, QResizeEvent, QTextLayout
from PySide6.QtWidgets import (
    QFrame,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QScrollArea,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from app.findings import Finding, Text
from app.robot.params.document import ParamDocument
from app.robot.params.drive_math import joint_speeds
from app.robot.params.field_info import GROUPS, GroupId, field_info
from app.robot.params.model import JOINTS, SPEC_BY_KEY, KeyKind
from app.robot.params.risk import risk_of
from app.robot.params.value_text import is_whole, parse_number
from app.ui.language import message_language
from app.ui.parameters.field_editors import DirectionEditor, FieldEditor, FlagEditor, NumberEditor
from app.ui.parameters.pulses_helper import PulsesHelper
from app.widgets.arm_sketch import LENGTH_KEYS, ArmSketch
from app.widgets.limit_bar import LimitBar

_ERROR_STYLE = "color: #c62828;"
_AMBER_STYLE = "color: #b26a00;"
_HELP_LINES = 2  # at most; a longer meaning is elided, whole in the tooltip
_HELP_MARGIN = 2
_NO_VALUE = "—"
_FOCUS_IN_PLACE = (
    Qt.FocusReason.MouseFocusReason,
    Qt.FocusReason.ActiveWindowFocusReason,
    Qt.FocusReason.PopupFocusReason,
)


class ParameterForm(QScrollArea):
    """`show_document` refreshes every field from a document without emitting `value_edited`; a field the
    technician changes emits `value_edited(key, text)` with the text as typed or chosen. The help line for
    the focused field stays above the scrolling groups."""

    value_edited = Signal(str, str)
    key_focused = Signal(str)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._lang = message_language()
        self._editors: dict[str, FieldEditor] = {}
        self._limit_bars: dict[int, LimitBar] = {}
        self._file_texts: list[tuple[str, bool]] = []
        self.pulses_helper: PulsesHelper | None = None
        self._pulses_key: str | None = None
        self.setWidgetResizable(True)
        self.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAsNeeded)

        self.help_line = QLabel(self)
        self.help_line.setObjectName("parameter_help")
        self.help_line.setTextFormat(Qt.TextFormat.PlainText)
        self.help_line.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignTop)
        self.help_line.setMargin(_HELP_MARGIN)
        self.help_line.setAutoFillBackground(True)
        self.help_line.setBackgroundRole(QPalette.ColorRole.ToolTipBase)
        self.help_line.setForegroundRole(QPalette.ColorRole.ToolTipText)
        self._help_text = self.tr("Click a field to read what it means.")
        self._help_lines = 1
        self._help_height = self._help_height_for(1)
        # In the viewport's top margin, so it stays in view while the groups scroll under it.
        self.setViewportMargins(0, self._help_height, 0, 0)
        self._show_help()

        content = QWidget(self)
        content.setObjectName("parameter_form_content")
        self._column = QVBoxLayout(content)
        self._column.setContentsMargins(4, 4, 4, 4)
        self._column.setSpacing(6)
        self._build_file_box()
        titles = {group: (title, keys) for group, title, keys in GROUPS}
        for group, title, keys in GROUPS:
            if group is GroupId.DH:
                self._build_dh(title, keys)
            elif group is GroupId.JOINT_PUL:
                self._build_pulses(title, keys)
            elif group is GroupId.VELOCITY:
                self._build_velocity(title, keys)
            elif group is GroupId.REPOS:
                self._build_limits(keys, titles.get(GroupId.LIMIT, (title, ()))[1])
            elif group is not GroupId.LIMIT:
                _box, layout = self._group_box(title)
                for key in keys:
                    layout.addWidget(self._editor_for(key))
        self._align_units()
        self._build_other_keys()
        self._column.addStretch(1)
        self.setWidget(content)

    # --- what the page and the tests use -----------------------------------------------------------
    def editor(self, key: str) -> FieldEditor:
        """The field of a listed key; KeyError for any other."""
        return self._editors[key]

    def field_keys(self) -> tuple[str, ...]:
        return tuple(self._editors)

    def focus_key(self, key: str) -> None:
        """The field of `key` takes the focus, scrolled into view (KeyError for a key without one)."""
        editor = self._editors[key]
        # Also where the window is not active, and so no focus event comes to do it.
        self.ensureWidgetVisible(editor)
        self._explain(key)
        editor.input.setFocus(Qt.FocusReason.OtherFocusReason)

    def flush(self) -> None:
        """A value typed and waiting for its pause is handed on now."""
        for editor in self._editors.values():
            if isinstance(editor, NumberEditor):
                editor.flush()

    def show_key(self, key: str) -> None:
        """Scroll to the field of `key` and explain it, the focus left where it is (the raw view's cursor on
        its line); a key without a field is ignored."""
        editor = self._editors.get(key)
        if editor is not None:
            self.ensureWidgetVisible(editor)
            self._explain(key)

    def limit_bar(self, joint: int) -> LimitBar:
        """Joint 1…6."""
        return self._limit_bars[joint]

    def file_problems(self) -> list[str]:
        """The lines of the File box, as shown."""
        return [text for text, _error in self._file_texts]

    def other_keys_text(self) -> str:
        return self.other_list.text()

    def show_document(
        self, doc: ParamDocument, findings: list[Finding], baseline: ParamDocument | None
    ) -> None:
        """Every field from `doc`, the findings on their fields (the rest in the File box), risky changes
        against `baseline` marked. Emits nothing; the field being typed in keeps its text and cursor."""
        self._lang = message_language()
        values = doc.values()
        on_field, in_file = self._sort_findings(doc, findings)
        base = baseline.values() if baseline is not None else None
        for key, editor in self._editors.items():
            editor.show_value(values.get(key))
            editor.show_findings(on_field.get(key, []))
            editor.show_risk(risk_of(key, base.get(key), values.get(key)) if base is not None else None)
        self._show_file_box(in_file)
        self._show_other_keys(values)
        self.arm_sketch.set_lengths({key: _number(values.get(key)) for key in LENGTH_KEYS})
        for joint, bar in self._limit_bars.items():
            bar.set_values(
                _number(values.get(f"_sLn{joint - 1}")),
                _number(values.get(f"_sLp{joint - 1}")),
                _number(values.get(f"_rePosJ{joint}")),
            )
        self._show_velocity(values)

    # --- QScrollArea -----------------------------------------------------------------------------
    def minimumSizeHint(self) -> QSize:
        """As narrow as the groups allow (their own minimum plus the scroll bar), a few fields high."""
        widget = self.widget()
        width = widget.minimumSizeHint().width() if widget is not None else 0
        extra = self.verticalScrollBar().sizeHint().width() + 2 * self.frameWidth()
        return QSize(width + extra, self._help_height + 160)

    def sizeHint(self) -> QSize:
        widget = self.widget()
        width = widget.sizeHint().width() if widget is not None else 0
        extra = self.verticalScrollBar().sizeHint().width() + 2 * self.frameWidth()
        return QSize(width + extra, 600)

    def resizeEvent(self, event: QResizeEvent) -> None:
        super().resizeEvent(event)
        self._place_help()
        self._show_help()

    # --- the help line -----------------------------------------------------------------------------
    def help_text(self) -> str:
        """The help line's whole text (it shows at most two lines of it; the tooltip has it all)."""
        return self._help_text

    def _help_height_for(self, lines: int) -> int:
        return self.help_line.fontMetrics().lineSpacing() * lines + 2 * _HELP_MARGIN + 2

    def _place_help(self) -> None:
        area = self.viewport().geometry()
        self.help_line.setGeometry(area.x(), area.y() - self._help_height, area.width(), self._help_height)

    def _show_help(self) -> None:
        """The text in as many lines as it needs up to two, the rest elided. The line grows and never
        shrinks, and the groups are scrolled by as much, so that nothing moves under the pointer (a
        button pressed would be released beside itself)."""
        width = max(1, self.viewport().width() - 2 * _HELP_MARGIN)
        # Not shown yet, the width is not the one it will have: no growing on it.
        most = _HELP_LINES if self.isVisible() else self._help_lines
        shown, lines = _elided_lines(self._help_text, self.help_line.font(), width, most)
        self.help_line.setText(shown)
        self.help_line.setToolTip(self._help_text if shown != self._help_text else "")
        if lines > self._help_lines:
            grown = self._help_height_for(lines) - self._help_height
            self._help_lines, self._help_height = lines, self._help_height + grown
            self.setViewportMargins(0, self._help_height, 0, 0)
            bar = self.verticalScrollBar()
            bar.setValue(bar.value() + grown)
            self._place_help()

    # --- building ----------------------------------------------------------------------------------
    def _group_box(self, title: Text | str) -> tuple[QGroupBox, QVBoxLayout]:
        box = QGroupBox(title if isinstance(title, str) else title.pick(self._lang))
        layout = QVBoxLayout(box)
        layout.setContentsMargins(6, 4, 6, 4)
        layout.setSpacing(4)
        self._column.addWidget(box)
        return box, layout

    def _editor_for(self, key: str, compact: bool = False) -> FieldEditor:
        kind = SPEC_BY_KEY[key].kind
        info = field_info(key)
        if kind is KeyKind.DIRECTION and info.choices:
            editor: FieldEditor = DirectionEditor(info, self._lang, compact)
        elif kind is KeyKind.FLAG and info.choices:
            editor = FlagEditor(info, self._lang, compact)
        else:
            editor = NumberEditor(info, self._lang, compact)
        editor.edited.connect(self.value_edited)
        editor.focused.connect(self._on_focused)
        self._editors[key] = editor
        return editor

    def _align_units(self) -> None:
        """One unit width per group, so that the inputs of a group line up."""
        by_group: dict[GroupId, list[FieldEditor]] = defaultdict(list)
        for editor in self._editors.values():
            by_group[editor.info.group].append(editor)
        for editors in by_group.values():
            width = max(e.unit_label.sizeHint().width() for e in editors)
            for e in editors:
                e.unit_label.setMinimumWidth(width)

    def _build_file_box(self) -> None:
        self.file_box, layout = self._group_box(self.tr("File"))
        self.file_box.setObjectName("file_box")
        self._file_layout = layout
        self._file_labels: list[QLabel] = []
        self.file_box.hide()

    def _build_dh(self, title: Text, keys: tuple[str, ...]) -> None:
        box, layout = self._group_box(title)
        row = QHBoxLayout()
        row.setSpacing(6)
        fields = QVBoxLayout()
        fields.setSpacing(4)
        for key in keys:
            fields.addWidget(self._editor_for(key))
        fields.addStretch(1)
        row.addLayout(fields, 1)
        self.arm_sketch = ArmSketch(box)
        # At its smallest: the fields beside it need the width more than the drawing.
        self.arm_sketch.setFixedSize(self.arm_sketch.minimumSizeHint().expandedTo(QSize(180, 160)))
        row.addWidget(self.arm_sketch, 0, Qt.AlignmentFlag.AlignTop)
        layout.addLayout(row)

    def _build_pulses(self, title: Text, keys: tuple[str, ...]) -> None:
        _box, layout = self._group_box(title)
        for key in keys:
            editor = self._editor_for(key)
            button = QToolButton(editor)
            button.setText("…")
            button.setObjectName(f"pulses_helper_{key}")
            button.setToolTip(self.tr("Work it out from motor steps, driver microsteps and gear ratio"))
            button.clicked.connect(self._on_pulses_button)
            editor.add_button(button)
            layout.addWidget(editor)

    def _build_velocity(self, title: Text, keys: tuple[str, ...]) -> None:
        _box, layout = self._group_box(title)
        for key in keys:
            layout.addWidget(self._editor_for(key))
        self.ve_label = QLabel(self)
        self.ve_label.setObjectName("ve")
        self.ve_label.setWordWrap(True)
        layout.addWidget(self.ve_label)
        speeds = QGridLayout()
        speeds.setContentsMargins(0, 0, 0, 0)
        speeds.setHorizontalSpacing(12)
        speeds.setVerticalSpacing(0)
        self.speed_labels: list[QLabel] = []
        for j in range(JOINTS):
            label = QLabel(self)
            label.setObjectName(f"speed_J{j + 1}")
            self.speed_labels.append(label)
            speeds.addWidget(label, j // 3, j % 3)
        layout.addLayout(speeds)

    def _build_limits(self, repos_keys: tuple[str, ...], limit_keys: tuple[str, ...]) -> None:
        _box, layout = self._group_box(self.tr("Power-on angles and soft limits"))
        left = set(repos_keys) | set(limit_keys)
        for j in range(JOINTS):
            row_keys = [k for k in (f"_sLn{j}", f"_rePosJ{j + 1}", f"_sLp{j}") if k in left]
            left -= set(row_keys)
            if j > 0:
                line = QFrame(self)
                line.setFrameShape(QFrame.Shape.HLine)
                line.setFrameShadow(QFrame.Shadow.Sunken)
                layout.addWidget(line)
            row = QHBoxLayout()
            row.setSpacing(6)
            for key in row_keys:
                row.addWidget(self._editor_for(key, compact=True), 1)
            layout.addLayout(row)
            bar = LimitBar(self)
            bar.setObjectName(f"limit_bar_J{j + 1}")
            self._limit_bars[j + 1] = bar
            layout.addWidget(bar)
        for key in [*repos_keys, *limit_keys]:
            if key in left:  # a key the joint rows do not name: still editable
                layout.addWidget(self._editor_for(key))

    def _build_other_keys(self) -> None:
        self.other_box, layout = self._group_box(self.tr("Other keys"))
        self.other_box.setObjectName("other_keys")
        note = QLabel(self.tr("Kept as they are; edit them in the raw view."), self)
        note.setWordWrap(True)
        note.setStyleSheet("color: #6b6b6b;")
        layout.addWidget(note)
        self.other_list = QLabel(self)
        self.other_list.setTextFormat(Qt.TextFormat.PlainText)
        self.other_list.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.other_list.setWordWrap(True)
        layout.addWidget(self.other_list)
        self.other_box.hide()

    # --- showing -----------------------------------------------------------------------------------
    def _sort_findings(
        self, doc: ParamDocument, findings: list[Finding]
    ) -> tuple[dict[str, list[Finding]], list[Finding]]:
        """Findings on their fields (by the key defined on the finding's line), and those for the File box:
        lines that define no listed key (R001, R012, R013), and every R002 (a missing key has no line)."""
        line_key = {entry.line: entry.key for entry in doc.entries() if entry.key in self._editors}
        on_field: dict[str, list[Finding]] = defaultdict(list)
        in_file: list[Finding] = []
        for finding in findings:
            if finding.code == "R002":
                # Its line is where the key would go, which is another key's line; the message names it.
                key = finding.message.en.split(" ", 1)[0]
                in_file.append(finding)
            else:
                key = line_key.get(finding.line, "")
            if key in self._editors:
                on_field[key].append(finding)
            elif finding.code != "R002":
                in_file.append(finding)
        return on_field, in_file

    def _show_file_box(self, findings: list[Finding]) -> None:
        texts = [(self._file_text(f), f.is_error) for f in findings]
        if texts == self._file_texts:
            return
        self._file_texts = texts
        for label in self._file_labels:
            label.deleteLater()
        self._file_labels = []
        for text, error in texts:
            label = QLabel(text, self.file_box)
            label.setTextFormat(Qt.TextFormat.PlainText)
            label.setWordWrap(True)
            label.setStyleSheet(_ERROR_STYLE if error else _AMBER_STYLE)
            self._file_layout.addWidget(label)
            self._file_labels.append(label)
        self.file_box.setVisible(bool(texts))

    def _file_text(self, finding: Finding) -> str:
        message = finding.message.pick(self._lang)
        if finding.code == "R002":  # a missing key has no line of its own: its number would mislead
            return self.tr("{code}: {message}").format(code=finding.code, message=message)
        return self.tr("line {line}: {code}: {message}").format(
            line=finding.line, code=finding.code, message=message
        )

    def _show_other_keys(self, values: dict[str, str]) -> None:
        others = [f"{key} = {value}" for key, value in values.items() if key not in SPEC_BY_KEY]
        text = "\n".join(others)
        if text != self.other_list.text():
            self.other_list.setText(text)
        self.other_box.setVisible(bool(others))

    def _show_velocity(self, values: dict[str, str]) -> None:
        vpp, vp = _number(values.get("_vpp")), _number(values.get("_vp"))
        ve = vpp * vp / 100.0 if vpp is not None and vp is not None and vpp * vp >= 0 else None
        self.ve_label.setText(
            self.tr("VE = _vpp·_vp/100 = {ve} pulses/s").format(ve=_NO_VALUE if ve is None else _short(ve))
        )
        for j, label in enumerate(self.speed_labels, start=1):
            pulses = _number(values.get(f"_j{j}pul"))
            speed = None
            if ve is not None and pulses is not None and pulses > 0 and is_whole(pulses):
                speed = joint_speeds(ve, [int(pulses)])[0]
            if speed is None:
                label.setText(f"J{j} {_NO_VALUE}")
            else:
                label.setText(self.tr("J{joint} {speed} °/s").format(joint=j, speed=_short(speed)))

    # --- reacting ----------------------------------------------------------------------------------
    @Slot(str)
    def _on_focused(self, key: str) -> None:
        editor = self._editors[key]
        # Taken by a click the field is in view, and scrolling now would move it from under the pointer
        # before the button is released; back from another window or a popup, it stays where it was put.
        if editor.focus_reason not in _FOCUS_IN_PLACE:
            self.ensureWidgetVisible(editor)
        self._explain(key)
        self.key_focused.emit(key)

    def _explain(self, key: str) -> None:
        info = field_info(key)
        self._help_text = f"{info.label.pick(self._lang)} ({key}): {info.meaning.pick(self._lang)}"
        self._show_help()
        self.arm_sketch.set_highlight(key if key in LENGTH_KEYS else None)

    @Slot()
    def _on_pulses_button(self) -> None:
        button = self.sender()
        key = button.objectName().removeprefix("pulses_helper_")
        editor = self._editors.get(key)
        if not isinstance(editor, NumberEditor):
            return
        number = _number(editor.line_edit.text())
        current = int(number) if number is not None and number > 0 and is_whole(number) else None
        if self.pulses_helper is not None:
            self.pulses_helper.deleteLater()
        self._pulses_key = key
        self.pulses_helper = PulsesHelper(int(key[2]), current, self)
        self.pulses_helper.accepted.connect(self._on_pulses_accepted)
        self.pulses_helper.open()

    @Slot()
    def _on_pulses_accepted(self) -> None:
        if self.pulses_helper is None or self._pulses_key is None:
            return
        value = self.pulses_helper.result_value()
        editor = self._editors[self._pulses_key]
        if value is not None and isinstance(editor, NumberEditor):
            editor.enter(str(value))


def _elided_lines(text: str, font: QFont, width: int, most: int) -> tuple[str, int]:
    """`text` broken into lines of `width` pixels, at most `most` of them, the last elided where more
    would be needed; and how many lines that is."""
    layout = QTextLayout(text, font)
    layout.beginLayout()
    starts: list[int] = []
    while True:
        line = layout.createLine()
        if not line.isValid():
            break
        line.setLineWidth(width)
        starts.append(line.textStart())
    layout.endLayout()
    if len(starts) <= 1:
        return text, 1
    lines = [text[a:b].rstrip() for a, b in zip(starts, [*starts[1:], len(text)], strict=True)]
    if len(lines) <= most:
        return "\n".join(lines), len(lines)
    rest = text[starts[most - 1] :]
    last = QFontMetrics(font).elidedText(rest, Qt.TextElideMode.ElideRight, width)
    return "\n".join([*lines[: most - 1], last]), most


def _number(text: str | None) -> float | None:
    return None if text is None else parse_number(text)


def _short(value: float) -> str:
    """At most two decimals, no trailing zeros: 10000, 11.25, 11.03."""
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text
