"""A one-line label that elides its text where space is short, so a long message never widens the window."""

from __future__ import annotations

from PySide6.QtCore import QSize, Qt
from PySide6.QtGui import QPainter, QPaintEvent
from PySide6.QtWidgets import QLabel, QSizePolicy, QStyleOption, QWidget


class ElidedLabel(QLabel):
    """`text()` keeps the whole text; only the painting is cut short with "…". Wanting its whole width but
    needing only `min_chars` characters, it takes what the layout can give. Where the text is cut, the
    tooltip shows all of it, above the owner's own tooltip (`setToolTip`) where there is one."""

    def __init__(self, text: str = "", parent: QWidget | None = None, min_chars: int = 8) -> None:
        super().__init__(text, parent)
        self._min_chars = min_chars
        self._own_tooltip = ""
        self.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Fixed)
        self.setTextFormat(Qt.TextFormat.PlainText)

    def minimumSizeHint(self) -> QSize:
        hint = super().minimumSizeHint()
        return QSize(self.fontMetrics().averageCharWidth() * self._min_chars, hint.height())

    def setToolTip(self, text: str) -> None:
        self._own_tooltip = text
        super().setToolTip(text)

    def elided(self) -> bool:
        return self.fontMetrics().horizontalAdvance(self.text()) > self.contentsRect().width()

    def paintEvent(self, event: QPaintEvent) -> None:
        rect = self.contentsRect()
        text = self.fontMetrics().elidedText(self.text(), Qt.TextElideMode.ElideRight, rect.width())
        # Shown whole where it is cut, before the owner's own tooltip where it has one.
        whole = self.text() if text != self.text() and self.text() not in self._own_tooltip else ""
        super().setToolTip("\n".join(part for part in (whole, self._own_tooltip) if part))
        painter = QPainter(self)
        option = QStyleOption()
        option.initFrom(self)
        enabled, role = self.isEnabled(), self.foregroundRole()
        self.style().drawItemText(painter, rect, int(self.alignment()), option.palette, enabled, text, role)
