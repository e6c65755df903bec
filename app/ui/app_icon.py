"""The application's icon (a stylised arm), drawn from its SVG at the sizes Windows asks for."""

from __future__ import annotations

from PySide6.QtCore import QByteArray, Qt
from PySide6.QtGui import QIcon, QPainter, QPixmap
from PySide6.QtSvg import QSvgRenderer

from app.resources import resource

ICON_SVG = "icons/robotanno-studio.svg"
SIZES = (16, 20, 24, 32, 40, 48, 64, 128, 256)  # title bar, taskbar and Alt+Tab at 100–250 % scaling


def application_icon() -> QIcon:
    """Rendered here rather than left to Qt's SVG icon plugin, which a frozen build may lack; an empty
    icon (Qt's default then) where the SVG cannot be read."""
    renderer = QSvgRenderer(QByteArray(resource(ICON_SVG).read_bytes()))
    icon = QIcon()
    if not renderer.isValid():
        return icon
    for size in SIZES:
        pixmap = QPixmap(size, size)
        pixmap.fill(Qt.GlobalColor.transparent)
        painter = QPainter(pixmap)
        renderer.render(painter)
        painter.end()
        icon.addPixmap(pixmap)
    return icon
