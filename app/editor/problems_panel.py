"""The Problems panel: the findings of the program being edited, errors first; a click goes to the line."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Protocol

from PySide6.QtCore import (
    QAbstractTableModel,
    QLocale,
    QModelIndex,
    QPersistentModelIndex,
    Qt,
    Signal,
    SignalInstance,
    Slot,
)
from PySide6.QtGui import QColor
from PySide6.QtWidgets import QAbstractItemView, QHBoxLayout, QPushButton, QTableView, QVBoxLayout, QWidget

from app.findings import Finding, Fix, Severity

_Index = QModelIndex | QPersistentModelIndex
_SEVERITY_COLOUR = {Severity.ERROR: QColor("#d32f2f"), Severity.WARNING: QColor("#b26a00")}


class ProblemSource(Protocol):
    """What the panel follows: a program editor, or a parameter page (duck-typed)."""

    @property
    def findings_changed(self) -> SignalInstance: ...

    @property
    def findings(self) -> tuple[Finding, ...]: ...

    def apply_fixes(self, fixes: Iterable[Fix]) -> bool: ...

    def fixes_like(self, finding: Finding) -> list[Fix]: ...

    def go_to(self, line: int, col: int) -> None: ...


def problem_order(findings: Iterable[Finding]) -> list[Finding]:
    """Errors before warnings, each by line and column."""
    return sorted(findings, key=lambda f: (not f.is_error, f.line, f.col, f.code))


class ProblemsModel(QAbstractTableModel):
    """Rows of findings: code, message (in the window's language), line."""

    CODE, MESSAGE, LINE = range(3)

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._findings: list[Finding] = []
        self._headers = (self.tr("Code"), self.tr("Message"), self.tr("Line"))

    def set_findings(self, findings: Iterable[Finding]) -> None:
        self.beginResetModel()
        self._findings = problem_order(findings)
        self.endResetModel()

    def finding(self, row: int) -> Finding:
        return self._findings[row]

    def rowCount(self, parent: _Index = QModelIndex()) -> int:  # noqa: B008 (Qt's signature)
        return 0 if parent.isValid() else len(self._findings)

    def columnCount(self, parent: _Index = QModelIndex()) -> int:  # noqa: B008 (Qt's signature)
        return 0 if parent.isValid() else 3

    def headerData(self, section: int, orientation: Qt.Orientation, role: int = Qt.ItemDataRole.DisplayRole):
        if orientation is Qt.Orientation.Horizontal and role == Qt.ItemDataRole.DisplayRole:
            return self._headers[section]
        return None

    def data(self, index: _Index, role: int = Qt.ItemDataRole.DisplayRole):
        if not index.isValid():
            return None
        finding = self._findings[index.row()]
        column = index.column()
        if role == Qt.ItemDataRole.DisplayRole:
            if column == self.CODE:
                return finding.code
            if column == self.MESSAGE:
                return finding.message.pick(QLocale().name())
            return finding.line
        if role == Qt.ItemDataRole.ForegroundRole and column == self.CODE:
            return _SEVERITY_COLOUR[finding.severity]
        if role == Qt.ItemDataRole.ToolTipRole:
            severity = self.tr("Error") if finding.is_error else self.tr("Warning")
            text = f"{severity} {finding.code}: {finding.message.pick(QLocale().name())}"
            if finding.fix is not None:
                text += "\n" + self.tr("Quick fix: %1").replace(
                    "%1", finding.fix.description.pick(QLocale().name())
                )
            return text
        return None


class ProblemsPanel(QWidget):
    """Shows the findings of one editor at a time (`set_editor`); goes to a finding's place on a click;
    applies its quick fix, or the fixes of every finding like it in the file."""

    line_chosen = Signal(int, int)  # 1-based line and column

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._editor: ProblemSource | None = None
        self.model = ProblemsModel(self)
        self.table = QTableView(self)
        self.table.setModel(self.model)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.verticalHeader().hide()
        self.table.horizontalHeader().setStretchLastSection(False)
        self.table.horizontalHeader().setSectionResizeMode(
            ProblemsModel.MESSAGE, self.table.horizontalHeader().ResizeMode.Stretch
        )
        self.table.clicked.connect(self._on_clicked)
        self.table.activated.connect(self._on_clicked)
        self.table.selectionModel().currentRowChanged.connect(self._enable_fixes)
        self.fix_button = QPushButton(self.tr("Apply fix"), self)
        self.fix_all_button = QPushButton(self.tr("Fix all like it in the file"), self)
        self.fix_button.clicked.connect(self.apply_fix)
        self.fix_all_button.clicked.connect(self.fix_all_like_it)
        buttons = QHBoxLayout()
        buttons.addWidget(self.fix_button)
        buttons.addWidget(self.fix_all_button)
        buttons.addStretch(1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.table)
        layout.addLayout(buttons)
        self._enable_fixes()

    def set_editor(self, editor: ProblemSource | None) -> None:
        """Follow the findings of this editor or parameter page (None: show none)."""
        if self._editor is not None:
            self._editor.findings_changed.disconnect(self.show_findings)
        self._editor = editor
        if editor is not None:
            editor.findings_changed.connect(self.show_findings)
        self.show_findings(editor.findings if editor is not None else ())

    @Slot(object)
    def show_findings(self, findings: Iterable[Finding]) -> None:
        self.model.set_findings(findings)
        self._enable_fixes()

    def selected(self) -> Finding | None:
        index = self.table.currentIndex()
        return self.model.finding(index.row()) if index.isValid() else None

    @Slot()
    def apply_fix(self) -> None:
        finding = self.selected()
        if self._editor is not None and finding is not None and finding.fix is not None:
            self._editor.apply_fixes([finding.fix])

    @Slot()
    def fix_all_like_it(self) -> None:
        finding = self.selected()
        if self._editor is not None and finding is not None:
            self._editor.apply_fixes(self._editor.fixes_like(finding))

    @Slot(QModelIndex)
    def _on_clicked(self, index: QModelIndex) -> None:
        finding = self.model.finding(index.row())
        if self._editor is not None:
            self._editor.go_to(finding.line, finding.col)
        self.line_chosen.emit(finding.line, finding.col)

    @Slot()
    def _enable_fixes(self) -> None:
        finding = self.selected()
        fixable = self._editor is not None and finding is not None and finding.fix is not None
        self.fix_button.setEnabled(fixable)
        self.fix_all_button.setEnabled(fixable)
