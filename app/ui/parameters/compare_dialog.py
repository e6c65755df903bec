"""Two parameter files compared by key (as `params diff` does): a table key / left / right, risky changes
first and marked with their consequence; the table is shared with the commissioning dialog."""

from __future__ import annotations

from PySide6.QtCore import Qt, Slot
from PySide6.QtGui import QBrush, QColor, QShowEvent
from PySide6.QtWidgets import (
    QAbstractItemView,
    QDialog,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from app.robot.params.document import KeyChange, ParamDocument
from app.robot.params.field_info import field_info
from app.robot.params.risk import RiskyChange, ordered_diff
from app.ui.language import message_language

RISKY_BACKGROUND = QColor("#fff3cd")
RISKY_TEXT = QColor("#b26a00")
MISSING_TEXT = QColor("#757575")

Change = tuple[KeyChange, RiskyChange | None]


class ChangesTable(QTableWidget):
    """`show_changes` fills it: one row a key, its value on each side ("(missing)" where a side lacks it),
    and for a risky change its consequence, the row in amber."""

    KEY, OLD, NEW, RISK = range(4)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(0, 4, parent)
        self.setObjectName("parameter_changes")
        self.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.setWordWrap(True)
        self.verticalHeader().hide()
        header = self.horizontalHeader()
        for column in (self.KEY, self.OLD, self.NEW):
            header.setSectionResizeMode(column, QHeaderView.ResizeMode.ResizeToContents)
        header.setSectionResizeMode(self.RISK, QHeaderView.ResizeMode.Stretch)
        # A wrapped consequence takes the height it needs at the width the column has once laid out.
        header.sectionResized.connect(self._fit_rows)
        self.changes: list[Change] = []

    def show_changes(self, changes: list[Change], old_title: str, new_title: str) -> None:
        self.changes = list(changes)
        self.setHorizontalHeaderLabels([self.tr("Key"), old_title, new_title, self.tr("Risk")])
        self.setRowCount(len(changes))
        lang = message_language()
        for row, (change, risk) in enumerate(changes):
            consequence = risk.consequence.pick(lang) if risk is not None else ""
            key = QTableWidgetItem(change.key)
            try:
                info = field_info(change.key)
                key.setToolTip(f"{info.label.pick(lang)}: {info.meaning.pick(lang)}")
            except KeyError:
                key.setToolTip(self.tr("A key the form does not know: kept as it is."))
            cells = [key, self._value(change.old), self._value(change.new), QTableWidgetItem(consequence)]
            for column, item in enumerate(cells):
                if risk is not None:
                    item.setBackground(QBrush(RISKY_BACKGROUND))
                    if column == self.RISK:
                        item.setForeground(QBrush(RISKY_TEXT))
                    item.setToolTip(consequence if column != self.KEY else key.toolTip())
                self.setItem(row, column, item)
        self.resizeRowsToContents()

    @Slot()
    def _fit_rows(self, *_args: object) -> None:
        self.resizeRowsToContents()

    def showEvent(self, event: QShowEvent) -> None:
        # Filled while hidden (the commissioning dialog's table, during the read), the rows were fitted to
        # the hidden table's narrow columns: a one-line consequence stood in a row hundreds of pixels high.
        super().showEvent(event)
        self.resizeRowsToContents()

    def _value(self, text: str | None) -> QTableWidgetItem:
        if text is None:
            item = QTableWidgetItem(self.tr("(missing)"))
            item.setForeground(QBrush(MISSING_TEXT))
            return item
        return QTableWidgetItem(text)

    def row_texts(self) -> list[tuple[str, str, str, str]]:
        """What each row shows, in order (for tests)."""
        return [
            tuple(self.item(row, column).text() for column in range(4))  # type: ignore[misc]
            for row in range(self.rowCount())
        ]

    def risky_rows(self) -> list[int]:
        return [row for row, (_change, risk) in enumerate(self.changes) if risk is not None]


class CompareDialog(QDialog):
    """Non-modal (opened with `show()`): what differs from `left` to `right`, by key; risky rows are the
    changes that would be risky were `right` to replace `left` on the controller."""

    def __init__(
        self,
        left_title: str,
        left: ParamDocument,
        right_title: str,
        right: ParamDocument,
        parent: QWidget | None = None,
    ) -> None:
        super().__init__(parent)
        self.setObjectName("parameter_compare")
        self.setWindowTitle(self.tr("Compare parameter files"))
        self.setModal(False)
        self.resize(700, 440)  # fits 1366x768 with room around it
        self.changes = ordered_diff(left, right)
        risky = sum(1 for _change, risk in self.changes if risk is not None)
        self.summary = QLabel(self)
        self.summary.setObjectName("compare_summary")
        self.summary.setWordWrap(True)
        self.summary.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        if not self.changes:
            same_bytes = left.body_bytes() == right.body_bytes()
            text = (
                self.tr("No difference: “{left}” and “{right}” hold the same file.")
                if same_bytes
                else self.tr(
                    "No value differs between “{left}” and “{right}”; only comments, spacing or order do."
                )
            )
        elif risky:
            text = self.tr(
                "Changes from “{left}” to “{right}”: {count}; risky (marked, listed first): {risky}."
            )
        else:
            text = self.tr("Changes from “{left}” to “{right}”: {count}; none of them is risky.")
        self.summary.setText(
            text.format(count=len(self.changes), risky=risky, left=left_title, right=right_title)
        )
        self.table = ChangesTable(self)
        self.table.show_changes(self.changes, left_title, right_title)
        self.table.setVisible(bool(self.changes))
        self.close_button = QPushButton(self.tr("C&lose"), self)
        self.close_button.setAutoDefault(False)
        self.close_button.clicked.connect(self.close)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(self.close_button)
        column = QVBoxLayout(self)
        column.addWidget(self.summary)
        column.addWidget(self.table, 1)
        column.addLayout(buttons)
